#!/usr/bin/env bash
# `ila check` against the referee tools/meshcheck on the fixtures of tests/data/quality: same
# verdict and exit code, min / mean scaled Jacobian within 1e-6. Also: exit 2 on an unreadable
# file, --min-sj / --expect-area, and --svg.
set -euo pipefail
: "${ILA:?ILA must name the ila binary}" "${MESHCHECK:?}" "${ILA_TMP:?}"
PY=${PYTHON:-/usr/bin/python3}  # Debian's python has numpy and meshio (pyenv's may not)
src=${ILA_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
data=$src/tests/data/quality
mkdir -p "$ILA_TMP"
fail=0

compare() {  # compare FILE NAME: ila check and meshcheck agree on FILE
  local f=$1 name=$2 a b rc_a rc_b
  a=$ILA_TMP/$name.ila.json
  b=$ILA_TMP/$name.ref.json
  rm -f "$a" "$b"
  set +e
  "$ILA" check "$f" --json "$a" >"$ILA_TMP/$name.ila.txt" 2>&1
  rc_a=$?
  "$PY" "$MESHCHECK" "$f" --json "$b" >"$ILA_TMP/$name.ref.txt" 2>&1
  rc_b=$?
  set -e
  if ! "$PY" - "$a" "$b" "$rc_a" "$rc_b" "$name" <<'PYEOF'; then
import json, sys
a_path, b_path, rc_a, rc_b, name = sys.argv[1:]
try:
    a, b = json.load(open(a_path)), json.load(open(b_path))
except Exception as e:  # noqa: BLE001
    print(f"FAIL {name}: missing or bad JSON ({e}); ila exit {rc_a}, meshcheck exit {rc_b}")
    sys.exit(1)
key = "quad_scaled_jacobian" if b.get("dim") == "surface" else "scaled_jacobian"
errs = []
if a["valid"] != b["valid"]:
    errs.append(f"verdict ila {a['valid']} vs meshcheck {b['valid']}")
if rc_a != rc_b:
    errs.append(f"exit code ila {rc_a} vs meshcheck {rc_b}")
d = {}
for s in ("min", "mean"):
    x, y = a.get(key, {}).get(s), b.get(key, {}).get(s)
    if x is None or y is None:
        errs.append(f"{key}.{s} missing")
        continue
    d[s] = abs(x - y)
    if d[s] > 1e-6:
        errs.append(f"{key}.{s} ila {x!r} vs meshcheck {y!r}")
for p in b["problems"]:
    if p not in a["problems"]:
        errs.append(f"meshcheck problem not reported: {p}")
diffs = " ".join(f"|d {s}|={v:.1e}" for s, v in d.items())
print(f"{'FAIL' if errs else 'ok  '} {name}: valid={a['valid']} exit={rc_a} "
      f"sj min={a.get(key, {}).get('min', float('nan')):.6f} {diffs}")
for e in errs:
    print(f"     {e}")
sys.exit(1 if errs else 0)
PYEOF
    fail=1
  fi
}

for f in "$data"/*.msh; do
  compare "$f" "$(basename "$f" .msh)"
done

# The same valid meshes through the other formats (written by `ila convert`, read by both).
conv=$ILA_TMP/converted
mkdir -p "$conv"
for spec in quad2d:vtu quad2d:vtk quad2d:obj quad2d:msh22 hex3d:vtu hex3d:vtk hex3d:msh22 \
            surf3d:vtu surf3d:vtk surf3d:obj surf3d:msh22; do
  name=${spec%%:*} ext=${spec##*:}
  out=$conv/$name.$ext
  extra=()
  if [ "$ext" = msh22 ]; then  # meshio knows only the .msh extension
    out=$conv/${name}_22.msh
    extra=(--msh-version 22)
  fi
  if ! "$ILA" -q convert "$data/$name.msh" -o "$out" "${extra[@]}"; then
    echo "FAIL ila convert $name.msh -> $out"
    fail=1
    continue
  fi
  compare "$out" "$(basename "$out")"
done

expect_rc() {  # expect_rc WANT DESCRIPTION CMD...
  local want=$1 what=$2 rc
  shift 2
  set +e
  "$@" >"$ILA_TMP/last.txt" 2>&1
  rc=$?
  set -e
  if [ "$rc" != "$want" ]; then
    echo "FAIL $what: exit $rc, wanted $want"
    cat "$ILA_TMP/last.txt"
    fail=1
  else
    echo "ok   $what (exit $rc)"
  fi
}

echo "not a mesh" >"$ILA_TMP/garbage.msh"
expect_rc 2 "unreadable file" "$ILA" check "$ILA_TMP/garbage.msh"
expect_rc 2 "missing file" "$ILA" check "$ILA_TMP/does-not-exist.msh"
expect_rc 1 "--min-sj above the minimum" "$ILA" check "$data/quad2d.msh" --min-sj 0.7
expect_rc 0 "--min-sj below the minimum" "$ILA" check "$data/quad2d.msh" --min-sj 0.5
expect_rc 1 "--expect-area wrong" "$ILA" check "$data/quad2d.msh" --expect-area 6
area=$("$PY" -c "import json,sys; print(repr(json.load(open(sys.argv[1]))['area']))" \
  "$ILA_TMP/quad2d.ref.json")
expect_rc 0 "--expect-area right" "$ILA" check "$data/quad2d.msh" --expect-area "$area"
rm -f "$ILA_TMP/quad2d.svg"
expect_rc 0 "--svg" "$ILA" check "$data/quad2d.msh" --svg "$ILA_TMP/quad2d.svg"
if ! head -c 4 "$ILA_TMP/quad2d.svg" 2>/dev/null | grep -q "<svg"; then
  echo "FAIL --svg wrote no SVG"
  fail=1
fi
grep -q "VALID" "$ILA_TMP/quad2d.ila.txt" || { echo "FAIL no verdict in the text report"; fail=1; }

exit $fail
