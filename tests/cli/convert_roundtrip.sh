#!/usr/bin/env bash
# ila convert across every format pair on Gmsh-made fixtures. Each output is checked by the referee
# (meshcheck), read by meshio with its groups, and the .msh outputs are read back by the gmsh CLI.
# Needs ILA, ILA_TMP, MESHCHECK (set by tests/CMakeLists.txt); ILA_SRC locates the fixtures.
set -euo pipefail
: "${ILA:?ILA must name the ila binary}" "${ILA_TMP:?}" "${MESHCHECK:?}"
SRC=${ILA_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
DATA=$SRC/tests/data/io
# meshio is a Debian package: prefer the system interpreter over any python3 earlier on PATH.
PY=python3
if /usr/bin/python3 -c 'import meshio' 2>/dev/null; then PY=/usr/bin/python3; fi
rm -rf "$ILA_TMP"
mkdir -p "$ILA_TMP"
cd "$ILA_TMP"
fail() { echo "FAIL: $*" >&2; exit 1; }
convert() { "$ILA" --quiet convert "$@" || fail "ila convert $*"; }
referee() { "$PY" "$MESHCHECK" "$@" > meshcheck.log || { cat meshcheck.log; fail "meshcheck $*"; }; }

# Order-independent signature of a mesh read by meshio: per cell, type + tag + node coordinates.
# Tags come from "tag" (vtk/vtu), "gmsh:physical" (msh) or the Abaqus element sets.
cat > signature.py <<'PYEOF'
import hashlib, sys, meshio, numpy as np
m = meshio.read(sys.argv[1], file_format=sys.argv[2] if len(sys.argv) > 2 else None)
key = "tag" if "tag" in m.cell_data else "gmsh:physical" if "gmsh:physical" in m.cell_data else None
rows = []
for b, block in enumerate(m.cells):
    if block.type not in ("line", "quad", "hexahedron"):
        continue
    tags = np.asarray(m.cell_data[key][b]).ravel() if key else np.zeros(len(block.data), int)
    for cell, tag in zip(block.data, tags):
        pts = tuple(sorted(tuple(np.round(m.points[v], 12)) for v in cell))
        rows.append((block.type, int(tag), pts))
rows.sort()
print(len(rows), hashlib.sha1(repr(rows).encode()).hexdigest())
PYEOF
# meshio may print a blank line while reading .msh: keep only the last line.
sig() { "$PY" signature.py "$@" | tail -n 1; }

# 1. Planar square, physical groups on curves and surface: 4.1 -> 2.2 -> vtk -> vtu -> 4.1.
convert "$DATA/square_41_bin.msh" -o sq22.msh --msh-version 22
convert sq22.msh -o sq.vtk
convert sq.vtk -o sq.vtu
convert sq.vtu -o sq41.msh
convert sq41.msh -o sq.obj
convert sq.obj -o sq.off
convert sq.off -o sq_from_off.vtu
convert sq22.msh -o sq.inp
for f in sq22.msh sq.vtk sq.vtu sq41.msh sq.obj sq.inp sq_from_off.vtu; do referee "$f" --expect-area 1; done
grep -q "orientation: counter-clockwise" meshcheck.log || fail "planar quads not counter-clockwise"
s0=$(sig sq22.msh)
for f in sq.vtk sq.vtu sq41.msh; do [ "$(sig "$f")" = "$s0" ] || fail "square changed in $f"; done
"$PY" - <<'PYEOF' || fail "meshio groups of the square"
import meshio
m = meshio.read("sq22.msh")  # names come straight from the fixture (vtk/vtu do not carry them)
assert sorted(m.field_data) == ["bottom", "left", "plate", "right", "top"], m.field_data
m = meshio.read("sq41.msh")
tags = sorted({int(t) for a in m.cell_data["gmsh:physical"] for t in a})
assert tags == [11, 12, 13, 14, 20], tags
v = meshio.read("sq.vtu")
assert sorted({int(t) for a in v.cell_data["tag"] for t in a}) == [11, 12, 13, 14, 20]
i = meshio.read("sq.inp")
assert "plate" in i.cell_sets and "N_bottom" in i.point_sets, (i.cell_sets.keys(), i.point_sets.keys())
PYEOF

# 2. Hex box: 4.1 -> vtu -> vtk -> 2.2 -> 4.1 -> inp; volume 0.5, boundary quads kept.
convert "$DATA/box_41.msh" -o box.vtu
convert box.vtu -o box.vtk
convert box.vtk -o box22.msh22
cp box22.msh22 box22.msh
convert box22.msh -o box41.msh
convert box41.msh -o box.inp
for f in box.vtu box.vtk box22.msh box41.msh box.inp; do referee "$f" --expect-volume 0.5; done
s0=$(sig box.vtu)
for f in box.vtk box22.msh box41.msh; do [ "$(sig "$f")" = "$s0" ] || fail "box changed in $f"; done

# 3. Gmsh reads our 4.1 and 2.2 files with their physical groups and re-saves them; nothing lost.
for f in sq41.msh box41.msh box22.msh; do
  gmsh -v 1 "$f" -save -format msh41 -o "gmsh_$f" > gmsh.log 2>&1 || { cat gmsh.log; fail "gmsh cannot read $f"; }
  [ "$(sig "gmsh_$f")" = "$(sig "$f")" ] || fail "gmsh re-save of $f differs"
  convert "gmsh_$f" -o "gmsh_$f.vtu"
  [ "$(sig "gmsh_$f.vtu")" = "$(sig "$f")" ] || fail "ila reading gmsh's re-save of $f differs"
done

# 4. A closed quad surface (box boundary) through OBJ: checked as a surface by the referee.
"$PY" - <<'PYEOF' || fail "making the surface"
import meshio
m = meshio.read("box.vtu")
q = [b.data for b in m.cells if b.type == "quad"][0]
meshio.write_points_cells("surf_in.vtu", m.points, [("quad", q)], binary=False)
PYEOF
convert surf_in.vtu -o surf.obj
convert surf.obj -o surf.msh
referee surf.obj
referee surf.msh

# 5. Failures: exit code 2, one error line naming the file, no output left behind.
set +e
out=$("$ILA" convert "$DATA/tri_41.msh" -o tri.vtu 2>&1); rc=$?
set -e
[ "$rc" = 2 ] || fail "triangles: exit $rc"
echo "$out" | grep -q "tri_41.msh: contains .* triangles; ilamesh needs all-quad or all-hex" || fail "message: $out"
[ ! -e tri.vtu ] || fail "output written for a rejected input"
set +e
out=$("$ILA" convert missing.msh -o x.vtu 2>&1); rc=$?
set -e
[ "$rc" = 2 ] && echo "$out" | grep -q "missing.msh: cannot open" || fail "missing file: $rc $out"
set +e
"$ILA" convert box41.msh -o box.obj 2> err.log; rc=$?
set -e
[ "$rc" = 2 ] && grep -q "OBJ holds quad surfaces" err.log || fail "hexes to OBJ: $rc"
[ -z "$(ls -A | grep '\.tmp\.')" ] || fail "temporary files left behind"

# 6. Summary line, and none with --quiet.
line=$("$ILA" convert sq41.msh -o s.vtk)
echo "$line" | grep -q "planar quad mesh, 25 nodes, 16 quads, 16 segments" || fail "summary: $line"
[ -z "$("$ILA" --quiet convert sq41.msh -o s.vtk)" ] || fail "--quiet printed something"
echo "convert_roundtrip: OK"
