#!/usr/bin/env bash
# `ila hex` on example surfaces built with the project itself, as a user would:
#   ila quad GEOMETRY -> ila extrude-surface -> ila hex -> meshcheck --boundary SURFACE,
# plus the two-shell example examples/box-cavity.obj, two rings meshed by the rotational sweep (a
# torus: the disk's boundary revolved by `ila extrude-surface --revolve-axis`; a perturbed ring
# from examples/make_ring.py), cube-spheres and their deformations (general front + mapped core)
# and `ila refine` (1 -> 8) of hex meshes (the cylinder and the subway station, the paper's
# Figure 13 (e) -> (f)).
# Asserted: every step exits 0; meshcheck says VALID with every input quad kept; `ila check`
# agrees (verdict, hex count, min/mean scaled Jacobian within 1e-6); the volume is the 2-D area
# times the height (1e-9 relative); the report's hex count and strategy; the hexes' min scaled
# Jacobian is at least MIN (0.5 for the prismatic examples whose 2-D mesh allows it) and never
# below the 2-D mesh's (a straight sweep must not lose quality).
set -uo pipefail
: "${ILA:?ILA must name the ila binary}" "${MESHCHECK:?}" "${ILA_TMP:?}"
PY=${PYTHON:-/usr/bin/python3}
src=${ILA_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
ex=$src/examples
mkdir -p "$ILA_TMP"

# name | geometry | ila quad arguments | height | layers | MIN scaled Jacobian of the hexes
PRISMATIC=(
  "cylinder|$ex/disk.geo|--size 1.0 --smooth 30|8|8|0.5"
  "bearing|$ex/annulus.geo|--smooth 20|3|4|0.5"
  "plate-with-hole|$ex/plate-with-hole.geo|--smooth 20|2|3|0.5"
  "spur-gear|$ex/spur-gear.json|--smooth 10|4|4|0.5"
  "httr-block|$ex/httr-block.geo|--smooth 10|10|5|0.5"
  "subway-station|$ex/subway-station.geo|--smooth 20|48|24|0.5"
  "subway-concourse|$ex/subway-concourse.json|--smooth 20|4.5|5|0.5"
)
fail=0
failed=()

# referee NAME DIR SURFACE HEXMESH MIN [2-D mesh] [height]: meshcheck + ila check + report.
referee() {
  local name=$1 d=$2 surf=$3 mesh=$4 min=$5 m2d=${6:-} height=${7:-0}
  "$PY" "$MESHCHECK" "$mesh" --boundary "$surf" --json "$d/m.json" >"$d/meshcheck.txt" 2>&1
  local rc_m=$?
  "$ILA" check "$mesh" --json "$d/c.json" >"$d/check.txt" 2>&1
  local rc_c=$?
  local rc_2=0
  if [ -n "$m2d" ]; then
    "$PY" "$MESHCHECK" "$m2d" --json "$d/m2d.json" >/dev/null 2>&1
    rc_2=$?
  fi
  "$PY" - "$name" "$d" "$rc_m" "$rc_c" "$rc_2" "$min" "$m2d" "$height" <<'PYEOF'
import json, sys
name, d, rc_m, rc_c, rc_2, min_sj, m2d, height = sys.argv[1:]
errs = []
m = json.load(open(f"{d}/m.json"))
c = json.load(open(f"{d}/c.json"))
r = json.load(open(f"{d}/r.json"))
if rc_m != "0" or not m.get("valid"):
    errs.append(f"meshcheck: exit {rc_m}, problems {m.get('problems')}")
kept = m.get("boundary_quads_kept")
if kept is None or (isinstance(kept, str) and kept.split("/")[0] != kept.split("/")[1]):
    errs.append(f"boundary quads kept: {kept}")
if rc_c != "0" or c.get("valid") != m.get("valid"):
    errs.append(f"ila check: exit {rc_c}, valid {c.get('valid')} vs meshcheck {m.get('valid')}")
if not (c.get("elements") == m.get("elements") == r.get("hexes")):
    errs.append(f"hexes: report {r.get('hexes')}, ila check {c.get('elements')}, meshcheck {m.get('elements')}")
for s in ("min", "mean"):
    x, y = c["scaled_jacobian"].get(s), m["scaled_jacobian"].get(s)
    if x is None or y is None or abs(x - y) > 1e-6:
        errs.append(f"scaled Jacobian {s}: ila check {x!r} vs meshcheck {y!r}")
sj = m["scaled_jacobian"]["min"]
if sj < float(min_sj):
    errs.append(f"min scaled Jacobian {sj:.4f} < {min_sj}")
if m2d:
    q = json.load(open(f"{d}/m2d.json"))
    if sj < q["scaled_jacobian"]["min"] - 1e-6:
        errs.append(f"min scaled Jacobian {sj:.4f} below the 2-D mesh's {q['scaled_jacobian']['min']:.4f}")
    want = q["area"] * float(height)
    if abs(m["volume"] - want) > 1e-9 * want:
        errs.append(f"volume {m['volume']!r} is not area x height {want!r}")
    if "directional sweep along +z" not in r.get("strategy", "") and "along -z" not in r.get("strategy", ""):
        errs.append(f"strategy: {r.get('strategy')!r}")
print(f"  {name}: {m['elements']} hexes, scaled Jacobian min {sj:.3f} mean "
      f"{m['scaled_jacobian']['mean']:.3f}, boundary kept {kept}; {r.get('strategy')}")
for e in errs:
    print(f"FAIL {name}: {e}")
sys.exit(1 if errs else 0)
PYEOF
}

for entry in "${PRISMATIC[@]}"; do
  IFS='|' read -r name geo qargs height layers min <<<"$entry"
  d=$ILA_TMP/$name
  rm -rf "$d"
  mkdir -p "$d"
  # shellcheck disable=SC2086
  if ! "$ILA" quad "$geo" -o "$d/m2d.msh" $qargs >"$d/quad.txt" 2>&1; then
    echo "FAIL $name: ila quad $geo $qargs"; tail -3 "$d/quad.txt"; fail=1; failed+=("$name"); continue
  fi
  if ! "$ILA" extrude-surface "$d/m2d.msh" -o "$d/surf.vtu" --height "$height" --layers "$layers" \
      >"$d/extrude.txt" 2>&1; then
    echo "FAIL $name: ila extrude-surface"; cat "$d/extrude.txt"; fail=1; failed+=("$name"); continue
  fi
  # The surface itself: a closed, manifold, oriented, outward quad surface for the referee.
  if ! "$PY" "$MESHCHECK" "$d/surf.vtu" >"$d/surf-check.txt" 2>&1; then
    echo "FAIL $name: meshcheck rejects the extruded surface"; tail -5 "$d/surf-check.txt"; fail=1
  fi
  if ! "$ILA" hex "$d/surf.vtu" -o "$d/hex.vtu" --report "$d/r.json" --trace "$d/t.jsonl" \
      >"$d/hex.txt" 2>&1; then
    echo "FAIL $name: ila hex"; cat "$d/hex.txt"; fail=1; failed+=("$name"); continue
  fi
  if [ "$(wc -l <"$d/t.jsonl")" -ne "$("$PY" -c "import json;print(json.load(open('$d/r.json'))['hexes'])")" ]; then
    echo "FAIL $name: trace lines != hexes"; fail=1; failed+=("$name")
  fi
  referee "$name" "$d" "$d/surf.vtu" "$d/hex.vtu" "$min" "$d/m2d.msh" "$height" || {
    fail=1
    failed+=("$name")
  }
done

# Two-shell sweep: box with an off-centre box cavity (examples/make_box_cavity.py).
d=$ILA_TMP/box-cavity
rm -rf "$d"
mkdir -p "$d"
if "$ILA" hex "$ex/box-cavity.obj" -o "$d/hex.msh" --size 0.5 --report "$d/r.json" >"$d/hex.txt" 2>&1; then
  referee box-cavity "$d" "$ex/box-cavity.obj" "$d/hex.msh" 0.4 || { fail=1; failed+=(box-cavity); }
  grep -q "two-shell sweep" "$d/r.json" || { echo "FAIL box-cavity: strategy"; fail=1; }
else
  echo "FAIL box-cavity: ila hex"; cat "$d/hex.txt"; fail=1; failed+=(box-cavity)
fi

# Rings (rotational sweep): the torus, the boundary of the cylinder's disk (radius 5) revolved
# about x = -10 in 40 slices, and examples/make_ring.py's perturbed ring (elliptic, rising and
# falling centre line, elliptic tube of varying radius that twists, 2 % jitter; 36 x 20). The
# sweep meshes a cross-section with 2-D ILA and carries it around the ring. Asserted as above
# (the refereed checks, MIN), plus the strategy, the volume = the surface's enclosed volume, and
# the same file again with --threads 1.
# ring_case NAME SURFACE MIN SLICES
ring_case() {
  local name=$1 d=$ILA_TMP/$1 surf=$2 min=$3 slices=$4
  if "$PY" "$MESHCHECK" "$surf" --json "$d/surf.json" >"$d/surf-check.txt" 2>&1 &&
      "$ILA" hex "$surf" -o "$d/hex.vtu" --report "$d/r.json" >"$d/hex.txt" 2>&1; then
    referee "$name" "$d" "$surf" "$d/hex.vtu" "$min" || { fail=1; failed+=("$name"); }
    "$PY" - "$d" "$name" "$slices" <<'PYEOF' || { fail=1; failed+=("$name"); }
import json, sys
d, name, slices = sys.argv[1:]
m, s, r = (json.load(open(f"{d}/{f}.json")) for f in ("m", "surf", "r"))
want = s.get("enclosed_volume", s.get("volume"))
errs = []
if not r["strategy"].startswith(f"rotational sweep, {slices} slices"):
    errs.append(f"strategy {r['strategy']!r}")
if want is None or abs(m["volume"] - want) > 1e-9 * abs(want):
    errs.append(f"volume {m['volume']!r} is not the surface's enclosed volume {want!r}")
for e in errs:
    print(f"FAIL {name}: {e}")
sys.exit(1 if errs else 0)
PYEOF
    # Deterministic whatever the threads of the cross-section's 2-D ILA.
    "$ILA" hex "$surf" -o "$d/again.vtu" --threads 1 -q && cmp -s "$d/hex.vtu" "$d/again.vtu" ||
      { echo "FAIL $name: --threads 1 gives another mesh"; fail=1; failed+=("$name"); }
  else
    echo "FAIL $name: meshcheck of the surface / ila hex"; tail -3 "$d"/*.txt; fail=1; failed+=("$name")
  fi
}
d=$ILA_TMP/torus
rm -rf "$d"
mkdir -p "$d"
if "$ILA" quad "$ex/disk.geo" -o "$d/m2d.msh" --size 1.0 --smooth 30 >"$d/quad.txt" 2>&1 &&
    "$ILA" extrude-surface "$d/m2d.msh" -o "$d/surf.vtu" --revolve-axis -10 --slices 40 \
      >"$d/extrude.txt" 2>&1; then
  ring_case torus "$d/surf.vtu" 0.5 40
else
  echo "FAIL torus: ila quad / extrude-surface --revolve-axis"; tail -3 "$d"/*.txt; fail=1; failed+=(torus)
fi
d=$ILA_TMP/perturbed-ring
rm -rf "$d"
mkdir -p "$d"
if "$PY" "$ex/make_ring.py" 36 20 "$d/surf.obj"; then
  ring_case perturbed-ring "$d/surf.obj" 0.5 36
else
  echo "FAIL perturbed-ring: make_ring.py"; fail=1; failed+=(perturbed-ring)
fi

# General 3-D front: cube-spheres and smooth deformations of them (examples/make_cube_sphere.py,
# 6 x N x N quads), which no sweep fits: inward ILA layers and a mapped core. Asserted beyond the referee: the strategy
# names the mapped core, the mesh volume equals the volume the input quads enclose (meshcheck's
# enclosed_volume of the surface, 1e-9 relative: the hexes' boundary is the input quads), and
# the output is byte-identical with --threads 1 and 2.
# name | N | shape (make_cube_sphere.py) | MIN scaled Jacobian (measured 2026-12-15 minus ~0.05)
GENERAL=(
  "cube-sphere-4|4|sphere|0.7"
  "cube-sphere-8|8|sphere|0.7"
  "flat-ellipsoid-8|8|ellipsoid|0.42"
  "rounded-box-8|8|rounded-box|0.48"
  "peanut-8|8|peanut|0.64"
)
for entry in "${GENERAL[@]}"; do
  IFS='|' read -r name n shape min <<<"$entry"
  d=$ILA_TMP/$name
  rm -rf "$d"
  mkdir -p "$d"
  "$PY" "$ex/make_cube_sphere.py" "$n" "$d/surf.obj" 1 "$shape" >/dev/null
  "$PY" "$MESHCHECK" "$d/surf.obj" --json "$d/surf.json" >/dev/null 2>&1
  if "$ILA" hex "$d/surf.obj" -o "$d/hex.vtu" --report "$d/r.json" --threads 2 >"$d/hex.txt" 2>&1; then
    referee "$name" "$d" "$d/surf.obj" "$d/hex.vtu" "$min" || { fail=1; failed+=("$name"); }
    "$PY" - "$d" <<'PYEOF' || { fail=1; failed+=("$name"); }
import json, sys
d = sys.argv[1]
m, s, r = (json.load(open(f"{d}/{f}.json")) for f in ("m", "surf", "r"))
errs = []
if "mapped core" not in r.get("strategy", ""):
    errs.append(f"strategy {r.get('strategy')!r}")
if abs(m["volume"] - s["enclosed_volume"]) > 1e-9 * s["enclosed_volume"]:
    errs.append(f"volume {m['volume']!r} != enclosed {s['enclosed_volume']!r}")
for e in errs:
    print(f"FAIL {d}: {e}")
sys.exit(1 if errs else 0)
PYEOF
    # Again with 1 thread and the debug replay through the front guard (--validate): the same
    # bytes, and every hex touches the front only where it shares nodes.
    "$ILA" hex "$d/surf.obj" -o "$d/again.vtu" --threads 1 -q --validate &&
      cmp -s "$d/hex.vtu" "$d/again.vtu" ||
      { echo "FAIL $name: --threads 1 --validate and --threads 2 differ"; fail=1; failed+=("$name"); }
  else
    echo "FAIL $name: ila hex"; cat "$d/hex.txt"; fail=1; failed+=("$name")
  fi
done

# ila refine on hex meshes: 1 -> 8, still valid, boundary quads 1 -> 4, same volume (the subway
# station's coarse mesh refined as in the paper's Figure 13 (f)). And determinism: the cylinder
# meshed again (with --threads 1, and the sweep replayed through the front guard: --validate)
# gives a byte-identical file.
d=$ILA_TMP/cylinder
if [ -f "$d/hex.vtu" ]; then
  "$ILA" hex "$d/surf.vtu" -o "$d/again.vtu" --threads 1 -q --validate &&
    cmp -s "$d/hex.vtu" "$d/again.vtu" && echo "  deterministic: yes" ||
    { echo "FAIL determinism: $d/hex.vtu and $d/again.vtu differ"; fail=1; }
fi
for name in cylinder subway-station; do
  d=$ILA_TMP/$name
  [ -f "$d/hex.vtu" ] || continue
  "$ILA" refine "$d/hex.vtu" -o "$d/fine.vtu" >/dev/null 2>&1 || { echo "FAIL refine $name"; fail=1; }
  "$PY" "$MESHCHECK" "$d/fine.vtu" --json "$d/fine.json" >/dev/null 2>&1 || { echo "FAIL refine $name: meshcheck"; fail=1; }
  "$PY" - "$d" "$name" <<'PYEOF' || fail=1
import json, sys
d, name = sys.argv[1:]
a, b = json.load(open(f"{d}/m.json")), json.load(open(f"{d}/fine.json"))
ok = b["valid"] and b["elements"] == 8 * a["elements"] and b["boundary_quads"] == 4 * a["boundary_quads"] \
    and abs(b["volume"] - a["volume"]) < 1e-9 * a["volume"]
print(f"  refine {name}: {a['elements']} -> {b['elements']} hexes, min SJ {b['scaled_jacobian']['min']:.3f}" + ("" if ok else "  FAIL"))
sys.exit(0 if ok else 1)
PYEOF
done

[ $fail = 0 ] && echo "hex_examples: all passed" || echo "hex_examples: FAILED: ${failed[*]:-refine}"
exit $fail
