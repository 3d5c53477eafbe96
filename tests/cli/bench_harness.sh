#!/usr/bin/env bash
# The Gmsh comparison harnesses (scripts/compare_gmsh.py, compare_examples.py, compare_gmsh_3d.py)
# run end to end on tiny cases. compare_gmsh.py --quick (
# a few hundred quads): every tool's command line works, each run is timed and checked, the tables,
# the JSON and the PNG are written. Timings and quality are NOT asserted (other tests judge the
# mesher); this only guards the harness itself.
set -euo pipefail
: "${ILA:?ILA must name the ila binary}" "${ILA_TMP:?}"
PY=${PYTHON:-/usr/bin/python3}  # Debian's python has numpy, meshio and matplotlib
src=${ILA_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
MESHCHECK=${MESHCHECK:-$src/../shared/tools/meshcheck}
if ! command -v gmsh >/dev/null 2>&1; then
  echo "SKIP: no gmsh on PATH"
  exit 0
fi
rm -rf "$ILA_TMP"
mkdir -p "$ILA_TMP"
set +e
"$PY" "$src/scripts/compare_gmsh.py" --quick --ila "$ILA" --meshcheck "$MESHCHECK" \
  --python "$PY" --work "$ILA_TMP/work" --json "$ILA_TMP/runs.json" --png "$ILA_TMP/plot.png" \
  >"$ILA_TMP/out.txt" 2>&1
rc=$?
set -e
cat "$ILA_TMP/out.txt"
# 0: every mesh valid, 1: a mesh invalid (the mesher's business, reported above); else a crash.
if [ "$rc" -gt 1 ]; then
  echo "FAIL harness exited with $rc"
  exit 1
fi
"$PY" - "$ILA_TMP/runs.json" "$ILA_TMP/plot.png" <<'PYEOF'
import json, os, sys
runs = json.load(open(sys.argv[1]))["runs"]
errs = []
tools = {r["tool"] for r in runs}
if tools != {"ila", "blossom", "pack"}:
    errs.append(f"tools run: {sorted(tools)}")
for r in runs:
    if r["rc"] != 0:
        errs.append(f"{r['tool']} exited {r['rc']}: {r.get('error')}")
    if not (r["wall_s"] > 0 and r["peak_mb"] > 0):
        errs.append(f"{r['tool']}: no time / memory measured")
    if r["rc"] == 0 and not r["quality"].get("quads"):
        errs.append(f"{r['tool']}: meshcheck gave no element count")
    elif r["rc"] == 0 and not 50 <= r["quality"]["quads"] <= 3000:
        errs.append(f"{r['tool']}: {r['quality']['quads']} quads is not a tiny case")
if not (os.path.exists(sys.argv[2]) and os.path.getsize(sys.argv[2]) > 0):
    errs.append("no PNG written")
for e in errs:
    print("FAIL", e)
print("ok   harness ran: " + ", ".join(f"{r['tool']} {r['quality'].get('quads')} quads" for r in runs))
sys.exit(1 if errs else 0)
PYEOF
grep -q "Ratios ila / gmsh" "$ILA_TMP/out.txt" || { echo "FAIL no ratio table"; exit 1; }

# The per-example quality comparison (scripts/compare_examples.py) on a .geo and a JSON polygon
# (given to Gmsh as a generated .geo): both tools run, meshcheck judges both, the table is printed.
set +e
"$PY" "$src/scripts/compare_examples.py" --ila "$ILA" --python "$PY" \
  --shared "$(dirname "$(dirname "$MESHCHECK")")" --only plate-with-hole,hilbert \
  --json "$ILA_TMP/examples.json" >"$ILA_TMP/examples.txt" 2>&1
rc=$?
set -e
cat "$ILA_TMP/examples.txt"
[ "$rc" -le 1 ] || { echo "FAIL compare_examples.py exited with $rc"; exit 1; }
"$PY" - "$ILA_TMP/examples.json" <<'PYEOF'
import json, sys
rows = json.load(open(sys.argv[1]))
errs = []
if [r["example"] for r in rows] != ["plate-with-hole", "hilbert"]:
    errs.append(f"examples run: {[r['example'] for r in rows]}")
for r in rows:
    for tool in ("ila", "blossom"):
        q = r[tool]
        if q.get("rc") != 0 or not q.get("quads") or q.get("sj_min") is None:
            errs.append(f"{r['example']} {tool}: exit {q.get('rc')}, {q.get('quads')} quads")
for e in errs:
    print("FAIL", e)
print("ok   example comparison ran: " + ", ".join(
    f"{r['example']} ila {r['ila'].get('quads')} / gmsh {r['blossom'].get('quads')}" for r in rows))
sys.exit(1 if errs else 0)
PYEOF
grep -q "| hilbert | Gmsh Blossom |" "$ILA_TMP/examples.txt" || { echo "FAIL no table"; exit 1; }

# The 3-D comparison (scripts/compare_gmsh_3d.py --quick): the ila pipeline (quad, extrude-surface,
# hex), Gmsh extrusion and Gmsh tet splitting each run and are refereed; ila's input quads kept.
set +e
"$PY" "$src/scripts/compare_gmsh_3d.py" --quick --ila "$ILA" --meshcheck "$MESHCHECK" \
  --python "$PY" --work "$ILA_TMP/work3d" --json "$ILA_TMP/runs3d.json" \
  --png "$ILA_TMP/plot3d.png" >"$ILA_TMP/out3d.txt" 2>&1
rc=$?
set -e
cat "$ILA_TMP/out3d.txt"
[ "$rc" -le 1 ] || { echo "FAIL compare_gmsh_3d.py exited with $rc"; exit 1; }
"$PY" - "$ILA_TMP/runs3d.json" "$ILA_TMP/plot3d.png" <<'PYEOF'
import json, os, sys
runs = json.load(open(sys.argv[1]))["runs"]
errs = []
if sorted(r["tool"] for r in runs) != ["extrude", "ila", "tetsplit"]:
    errs.append(f"tools run: {sorted(r['tool'] for r in runs)}")
for r in runs:
    q = r.get("quality", {})
    if r["rc"] != 0 or not q.get("hexes") or q.get("sj_min") is None:
        errs.append(f"{r['tool']}: exit {r['rc']}, {q.get('hexes')} hexes")
    if r["tool"] == "ila":
        kept = str(q.get("kept"))
        if "/" not in kept or kept.split("/")[0] != kept.split("/")[1]:
            errs.append(f"ila: boundary quads kept {kept}")
if not (os.path.exists(sys.argv[2]) and os.path.getsize(sys.argv[2]) > 0):
    errs.append("no 3-D PNG written")
for e in errs:
    print("FAIL", e)
print("ok   3-D harness ran: " + ", ".join(f"{r['tool']} {r['quality'].get('hexes')} hexes" for r in runs))
sys.exit(1 if errs else 0)
PYEOF
