#!/usr/bin/env bash
# `ila hex` on closed quad surfaces the project did not make, as a new user would get them from
# Gmsh 4.8 (`gmsh -2` on a .geo; with the built-in kernel each surface patch of an extrusion is
# oriented by its own normal, so those surfaces are not coherent and ila flips quads with a
# warning):
#   - the skin of a recombined disk extruded in layers (the issue's example: prismatic);
#   - the skin of an annulus (bearing ring) extruded in layers, with Blossom quads;
#   - a transfinite box, every face a structured grid (a logical cube: the mapped core);
#   - not yet meshed, so checked to fail cleanly: a box whose faces are unstructured Blossom
#     quads (valence-3 and 5 nodes): exit 1 with one line, no output, and --dump-on-failure
#     writes the element-by-element front's hexes (some) and the front it left, which must not
#     intersect itself; with --allow-boundary-change the same box finishes (tets split into
#     hexes: valid, volume 1, six quads per input quad).
# Asserted: exit 0 with the orientation warning where expected (else a silent stderr); meshcheck VALID with every input quad kept; the
# mesh volume equals the volume the surface encloses (1e-9 relative); min scaled Jacobian >= MIN
# (0.5 for the prismatic ones, 0.3 otherwise; the issue's bounds).
set -uo pipefail
: "${ILA:?ILA must name the ila binary}" "${MESHCHECK:?}" "${ILA_TMP:?}"
PY=${PYTHON:-/usr/bin/python3}
if ! command -v gmsh >/dev/null 2>&1; then
  echo "SKIP: no gmsh on PATH"
  exit 0
fi
rm -rf "$ILA_TMP"
mkdir -p "$ILA_TMP"
cd "$ILA_TMP" || exit 1

cat >disk.geo <<'EOF'
r = 5; h = 1.0;
Point(1) = {0, 0, 0, h}; Point(2) = {r, 0, 0, h}; Point(3) = {0, r, 0, h};
Point(4) = {-r, 0, 0, h}; Point(5) = {0, -r, 0, h};
Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;
out[] = Extrude {0, 0, 6} { Surface{1}; Layers{6}; Recombine; };
Physical Surface("skin") = {1, out[0], out[2], out[3], out[4], out[5]};
EOF
cat >annulus.geo <<'EOF'
SetFactory("OpenCASCADE");
Disk(1) = {0, 0, 0, 4};
Disk(2) = {0, 0, 0, 2};
BooleanDifference(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };
Mesh.MeshSizeMin = 0.5; Mesh.MeshSizeMax = 0.5;
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;
out[] = Extrude {0, 0, 2} { Surface{3}; Layers{4}; Recombine; };
Physical Surface("skin") = {3, out[0], out[2], out[3]};
EOF
cat >box.geo <<'EOF'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 3, 2, 1};
Transfinite Curve{:} = 5;
Transfinite Surface{:};
Recombine Surface{:};
Physical Surface("skin") = {1, 2, 3, 4, 5, 6};
EOF

cat >ubox.geo <<'EOF'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.MeshSizeMin = 0.4; Mesh.MeshSizeMax = 0.4;
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 3;
EOF

fail=0
if gmsh -2 ubox.geo -o ubox-surf.msh -format msh41 >ubox-gmsh.txt 2>&1; then
  rm -rf ubox-dump
  timeout 120 "$ILA" hex ubox-surf.msh -o ubox-hex.vtu --dump-on-failure ubox-dump -q \
    2>ubox-err.txt
  rc=$?
  hexes=$("$PY" -c "import meshio, sys; m = meshio.read(sys.argv[1]); \
print(sum(len(c.data) for c in m.cells if c.type == 'hexahedron'))" ubox-dump/partial.vtu 2>/dev/null)
  if [ $rc = 0 ]; then
    echo "FAIL ubox: meshes now (exit 0): make it a meshing case above"; fail=1
  elif [ $rc != 1 ] || [ "$(grep -vc '^ila: state written' ubox-err.txt)" != 1 ] ||
    ! grep -q "element-by-element front: no front face can make a valid hex" ubox-err.txt ||
    [ -e ubox-hex.vtu ] || [ ! -f ubox-dump/front.vtu ] || [ "${hexes:-0}" -lt 50 ]; then
    echo "FAIL ubox: exit $rc, $hexes hexes dumped"; cat ubox-err.txt; fail=1
  elif "$ILA" hex ubox-dump/front.vtu -o ubox-left.vtu -q 2>ubox-left.txt;
    [ $? = 2 ] && grep -q "intersects itself" ubox-left.txt; then
    # The front left must be a valid surface: the element front never lets it cross itself.
    echo "FAIL ubox: the front left intersects itself: $(cat ubox-left.txt)"; fail=1
  else
    echo "ok   ubox (not yet meshed): exit 1 cleanly, $hexes hexes in the dump, the front left" \
      "does not intersect itself"
  fi
  # ... and with --allow-boundary-change it finishes: tets split into hexes, each quad six, the
  # unit cube's volume, valid for the referee (its own quads, as written, kept).
  quads=$("$PY" -c "import meshio, sys; m = meshio.read(sys.argv[1]); \
print(sum(len(c.data) for c in m.cells if c.type == 'quad'))" ubox-surf.msh | tail -1)
  rm -f ubox-bc.vtu
  if ! timeout 120 "$ILA" hex ubox-surf.msh -o ubox-bc.vtu --allow-boundary-change -q \
    --report ubox-bc.json 2>ubox-bc-err.txt ||
    ! "$PY" "$MESHCHECK" ubox-bc.vtu --expect-volume 1 --json ubox-bc-m.json >/dev/null 2>&1 ||
    ! "$PY" -c "import json, sys; r = json.load(open(sys.argv[1])); \
sys.exit(0 if r['boundary_changed_quads'] == int(sys.argv[2]) and \
r['boundary_quads'] == 6 * int(sys.argv[2]) else 1)" ubox-bc.json "$quads"; then
    echo "FAIL ubox --allow-boundary-change"; cat ubox-bc-err.txt; fail=1
  else
    echo "ok   ubox --allow-boundary-change: $quads quads -> $(grep -o '"hexes": [0-9]*' \
      ubox-bc.json), $(grep -o '"min": [0-9.]*' ubox-bc-m.json | head -1)"
  fi
else
  echo "FAIL ubox: gmsh"; tail -3 ubox-gmsh.txt; fail=1
fi
# name | MIN scaled Jacobian | orientation warning expected (OpenCASCADE orients a box's faces
# outward, the built-in kernel's extrusions do not)
for entry in "disk|0.5|1" "annulus|0.5|1" "box|0.3|0"; do
  IFS='|' read -r name min warn <<<"$entry"
  if ! gmsh -2 "$name.geo" -o "$name-surf.msh" -format msh41 >"$name-gmsh.txt" 2>&1; then
    echo "FAIL $name: gmsh"; tail -3 "$name-gmsh.txt"; fail=1; continue
  fi
  "$PY" "$MESHCHECK" "$name-surf.msh" --json "$name-surf.json" >/dev/null 2>&1
  "$ILA" hex "$name-surf.msh" -o "$name-hex.vtu" --report "$name-r.json" -q 2>"$name-err.txt"
  rc=$?
  "$PY" "$MESHCHECK" "$name-hex.vtu" --boundary "$name-surf.msh" --json "$name-m.json" \
    >/dev/null 2>&1
  "$PY" - "$name" "$rc" "$min" "$warn" <<'PYEOF' || fail=1
import json, sys
name, rc, min_sj, warn = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4] == "1"
errs = []
err = open(f"{name}-err.txt").read()
if rc != 0:
    errs.append(f"ila hex exited {rc}: {err.strip()}")
else:
    if warn and "orientation made consistent" not in err:
        errs.append(f"no orientation warning (stderr: {err.strip()!r})")
    if not warn and err.strip():
        errs.append(f"unexpected stderr: {err.strip()!r}")
    m = json.load(open(f"{name}-m.json"))
    s = json.load(open(f"{name}-surf.json"))
    kept = str(m.get("boundary_quads_kept"))
    if not m.get("valid"):
        errs.append(f"meshcheck: {m.get('problems')}")
    if "/" not in kept or kept.split("/")[0] != kept.split("/")[1]:
        errs.append(f"boundary quads kept: {kept}")
    want = abs(s.get("enclosed_volume") or 0)
    if not want or abs(m["volume"] - want) > 1e-9 * want:
        errs.append(f"volume {m.get('volume')!r} is not the enclosed {want!r}")
    sj = m["scaled_jacobian"]["min"]
    if sj < min_sj:
        errs.append(f"min scaled Jacobian {sj:.3f} < {min_sj}")
    r = json.load(open(f"{name}-r.json"))
for e in errs:
    print(f"FAIL {name}: {e}")
if not errs:
    print(f"ok   {name}: {m['elements']} hexes, {kept} quads kept, SJ min {sj:.3f} mean "
          f"{m['scaled_jacobian']['mean']:.3f}, {r.get('strategy')}; {err.strip()}")
sys.exit(1 if errs else 0)
PYEOF
done
exit $fail
