#!/usr/bin/env bash
# Every 2-D example of examples/ (and the shared real-world polygons dude.json, hilbert.json)
# meshed through the CLI as a user would, then refereed:
#   - `ila quad` exits 0 and writes the mesh, the report JSON and an SVG;
#   - meshcheck says VALID (exit 0): conforming, all-quad, no inverted element;
#   - `ila check --json` agrees with meshcheck: same verdict, same element count, min and mean
#     scaled Jacobian within 1e-6, area within 1e-9 relative;
#   - the area is that of the input domain: exactly (1e-9 relative) for straight-edged JSON
#     polygons, within 1 % for .geo inputs with circle arcs (chords cut a little off);
#   - the report's element count is the mesh's.
# Quality figures are printed, not asserted (the mesher is being improved).
# Examples in KNOWN_FAILING are skipped, loudly; each is a mesher bug to fix, not a feature.
set -uo pipefail
: "${ILA:?ILA must name the ila binary}" "${MESHCHECK:?}" "${ILA_TMP:?}"
PY=${PYTHON:-/usr/bin/python3}  # Debian's python has numpy and meshio (pyenv's may not)
src=${ILA_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
ex=$src/examples
polys=${ILA_SHARED:-$src/../shared}/data/polygons
mkdir -p "$ILA_TMP"

# name | geometry | fields file ("-" = none) | extra arguments | expected area ("poly" = shoelace
# area of the JSON polygon, exact; a number = true area of a curved domain, 1 % tolerance) |
# floor of the minimum scaled Jacobian (the measured value less about 0.01, 2026-12-18: a drop
# below it is a regression of the mesher's quality, e.g. dude's gap quad was 0.131 before the
# re-fill of poor quads and is 0.657 with it)
EXAMPLES=(
  "plate-with-hole|$ex/plate-with-hole.geo|-||100-4*pi|0.79"
  "plate-several-holes|$ex/plate-several-holes.geo|$ex/plate-several-holes.fields.json||288-pi*(4+2.25+1+1.44+0.64)|0.74"
  "spur-gear|$ex/spur-gear.json|-||poly|0.79"
  "l-shape-slots|$ex/l-shape-slots.json|-||poly|0.81"
  "boundary-layer|$ex/boundary-layer.json|$ex/boundary-layer.fields.json||poly|0.79"
  "httr-block|$ex/httr-block.geo|-||sqrt(3)/2*36**2-pi*(2.3**2+33*2.05**2+3*0.75**2)|0.72"
  "dude|$polys/dude.json|-|--size 6|poly|0.64"
  "hilbert|$polys/hilbert.json|-|--size 0.5|poly|0.69"
  "hilbert-0.25|$polys/hilbert.json|-|--size 0.25|poly|0.79"
  "composite-plate|$ex/composite-plate.geo|-||60|0.72"
)
# Examples the mesher cannot do yet (each one a bug report: "front stuck ... after N
# regenerations", exit 1, as of 2026-12-12); skipped, and listed in the log. Set
# ILA_RUN_KNOWN_FAILING=1 to run them anyway (then they must pass): remove an entry as soon as it
# does.
KNOWN_FAILING=()
[ "${ILA_RUN_KNOWN_FAILING:-0}" = 1 ] && KNOWN_FAILING=()

echo "KNOWN_FAILING: ${KNOWN_FAILING[*]:-(none)}"
fail=0
failed=()
for entry in "${EXAMPLES[@]}"; do
  IFS='|' read -r name geo fields extra area floor <<<"$entry"
  skip=0
  for k in "${KNOWN_FAILING[@]}"; do [ "$k" = "$name" ] && skip=1; done
  if [ $skip = 1 ]; then
    echo "SKIP $name (KNOWN_FAILING)"
    continue
  fi
  d=$ILA_TMP/$name
  rm -rf "$d"
  mkdir -p "$d"
  args=("$geo" -o "$d/x.msh" --report "$d/r.json" --svg "$d/x.svg")
  [ "$fields" != "-" ] && args+=(--fields "$fields")
  # shellcheck disable=SC2206
  [ -n "$extra" ] && args+=($extra)
  "$ILA" quad "${args[@]}" >"$d/quad.txt" 2>&1
  rc=$?
  if [ $rc != 0 ]; then
    echo "FAIL $name: ila quad exited $rc: $ILA quad ${args[*]}"
    sed 's/^/     /' "$d/quad.txt" | tail -5
    fail=1
    failed+=("$name")
    continue
  fi
  "$PY" "$MESHCHECK" "$d/x.msh" --json "$d/m.json" >"$d/meshcheck.txt" 2>&1
  rc_m=$?
  "$ILA" check "$d/x.msh" --json "$d/c.json" >"$d/check.txt" 2>&1
  rc_c=$?
  if ! "$PY" - "$name" "$geo" "$area" "$rc_m" "$rc_c" "$d" "$floor" <<'PYEOF'; then
import json, math, sys
name, geo, area_spec, rc_m, rc_c, d, floor = sys.argv[1:]
errs = []
def load(p):
    try:
        return json.load(open(p))
    except Exception as e:  # noqa: BLE001
        errs.append(f"cannot read {p}: {e}")
        return {}
m, c, r = load(f"{d}/m.json"), load(f"{d}/c.json"), load(f"{d}/r.json")
txt = open(f"{d}/meshcheck.txt").read()
if rc_m != "0" or "VALID" not in txt.split() or not m.get("valid"):
    errs.append(f"meshcheck: exit {rc_m}, problems {m.get('problems')}")
if m.get("other_elements"):
    errs.append(f"not all-quad: {m['other_elements']}")
if rc_c != "0" or not c.get("valid"):
    errs.append(f"ila check: exit {rc_c}, problems {c.get('problems')}")
if c.get("valid") != m.get("valid"):
    errs.append(f"verdict: ila check {c.get('valid')} vs meshcheck {m.get('valid')}")
if c.get("elements") != m.get("elements") or r.get("elements") != m.get("elements"):
    errs.append(f"element count: report {r.get('elements')}, ila check {c.get('elements')}, "
                f"meshcheck {m.get('elements')}")
for s in ("min", "mean"):
    x = c.get("scaled_jacobian", {}).get(s)
    y = m.get("scaled_jacobian", {}).get(s)
    if x is None or y is None or abs(x - y) > 1e-6:
        errs.append(f"scaled Jacobian {s}: ila check {x!r} vs meshcheck {y!r}")
ym = m.get("scaled_jacobian", {}).get("min")
if ym is None or ym < float(floor):
    errs.append(f"scaled Jacobian min {ym!r} (meshcheck) is below this example's floor {floor}")
am, ac = m.get("area"), c.get("area")
if am is None or ac is None or abs(am - ac) > 1e-9 * abs(am):
    errs.append(f"area: ila check {ac!r} vs meshcheck {am!r}")
if am is not None:
    if area_spec == "poly":
        g = json.load(open(geo))
        rings = [g["outer"]] + g.get("holes", []) if isinstance(g, dict) else g
        def shoelace(ring):
            return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(ring, ring[1:] + ring[:1]))
        want = abs(shoelace(rings[0])) - sum(abs(shoelace(h)) for h in rings[1:])
        tol = 1e-9
    else:
        want = eval(area_spec, {"pi": math.pi, "sqrt": math.sqrt})
        tol = 1e-2
    if abs(am - want) > tol * want:
        errs.append(f"area {am!r} is not the domain's {want!r} (relative tolerance {tol})")
try:
    svg = open(f"{d}/x.svg", "rb").read(200)
except OSError:
    svg = b""
if b"<svg" not in svg:
    errs.append("--svg wrote no SVG")
q = r.get("quality", {})
sj = q.get("scaled_jacobian", {})
size_ok = q.get("size_within_0.7_1.4")
print(f"{'FAIL' if errs else 'ok  '} {name}: {r.get('nodes')} nodes, {r.get('elements')} quads, "
      f"SJ min {sj.get('min', float('nan')):.3f} mean {sj.get('mean', float('nan')):.3f}, "
      f"irregular {100 * q.get('irregular_interior_vertices', float('nan')):.1f}%, "
      f"size in 0.7-1.4 {100 * size_ok if size_ok is not None else float('nan'):.1f}%, "
      f"{r.get('seconds', float('nan')):.2f} s")
for e in errs:
    print(f"     {e}")
sys.exit(1 if errs else 0)
PYEOF
    fail=1
    failed+=("$name")
  fi
done
[ ${#failed[@]} -gt 0 ] && echo "FAILED: ${failed[*]}"
exit $fail
