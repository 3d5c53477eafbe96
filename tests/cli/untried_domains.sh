#!/usr/bin/env bash
# Domains nobody tuned the mesher on, written as a new user would (Gmsh's tutorial t1 rectangle
# with point sizes, an OpenCASCADE ellipse with a slot and a hole cut out, a 7-point star; then
# an L bracket with a fillet and two bolt holes, a thin wedge, a comb with four slots and a hole
# (JSON), a plate with a disk, an ellipse and a slot cut out), each at the sizes in its file and
# at --size 0.15 (the first three) or 0.1 (the others): ila quad must finish (exit 0) and meshcheck must
# call the mesh valid (all-quad, conforming, nothing inverted). Quality is printed, not asserted.
set -uo pipefail
: "${ILA:?ILA must name the ila binary}" "${MESHCHECK:?}" "${ILA_TMP:?}"
PY=${PYTHON:-/usr/bin/python3}
mkdir -p "$ILA_TMP" && cd "$ILA_TMP" || exit 1
cat >t1.geo <<'GEO'
lc = 1e-2;
Point(1) = {0, 0, 0, lc};
Point(2) = {.1, 0, 0, lc};
Point(3) = {.1, .3, 0, lc};
Point(4) = {0, .3, 0, lc};
Line(1) = {1, 2};
Line(2) = {3, 2};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {4, 1, -2, 3};
Plane Surface(1) = {1};
GEO
cat >ellipse_slot.geo <<'GEO'
SetFactory("OpenCASCADE");
Disk(1) = {0, 0, 0, 5, 3};
Rectangle(2) = {-1, -0.4, 0, 4, 0.8};
Disk(3) = {-3, 0, 0, 0.6};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2,3}; Delete; }
Mesh.MeshSizeMin = 0.25; Mesh.MeshSizeMax = 0.25;
GEO
cat >star.geo <<'GEO'
n = 7; R = 5; r = 2; lc = 0.3;
For i In {0:2*n-1}
  rad = (i % 2 == 0) ? R : r;
  Point(i+1) = {rad*Cos(i*Pi/n), rad*Sin(i*Pi/n), 0, lc};
EndFor
For i In {0:2*n-1}
  Line(i+1) = {i+1, (i+1) % (2*n) + 1};
EndFor
Curve Loop(1) = {1:2*n};
Plane Surface(1) = {1};
GEO
cat >bracket.geo <<'GEO'
h = 0.4;
Point(1) = {0, 0, 0, h}; Point(2) = {8, 0, 0, h}; Point(3) = {8, 1.5, 0, h};
Point(4) = {3, 1.5, 0, h}; Point(5) = {1.5, 3, 0, h}; Point(6) = {1.5, 8, 0, h}; Point(7) = {0, 8, 0, h};
Point(8) = {3, 3, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Circle(4) = {4, 8, 5}; Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 1};
Point(10) = {6.5, 0.75, 0, h}; Point(11) = {6.9, 0.75, 0, h}; Point(12) = {6.1, 0.75, 0, h};
Circle(10) = {11, 10, 12}; Circle(11) = {12, 10, 11};
Point(20) = {0.75, 6.5, 0, h}; Point(21) = {1.15, 6.5, 0, h}; Point(22) = {0.35, 6.5, 0, h};
Circle(20) = {21, 20, 22}; Circle(21) = {22, 20, 21};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7}; Curve Loop(2) = {10, 11}; Curve Loop(3) = {20, 21};
Plane Surface(1) = {1, 2, 3};
GEO
cat >wedge.json <<'JSON'
{"outer": [[0,0],[10,0],[10,1.5],[0,0.2]], "size": 0.25}
JSON
cat >comb.json <<'JSON'
{"outer": [[0,0],[12,0],[12,4],[11,4],[11,1],[10,1],[10,4],[9,4],[9,1],[8,1],[8,4],[7,4],[7,1],[6,1],[6,4],[0,4]], "holes": [[[1,1],[1,3],[3,3],[3,1]]], "size": 0.3}
JSON
cat >plate_cuts.geo <<'GEO'
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 10, 6};
Disk(2) = {3, 3, 0, 1.5};
Disk(3) = {7.5, 2, 0, 0.8, 0.5};
Rectangle(4) = {6, 4, 0, 3, 0.6};
BooleanDifference(5) = { Surface{1}; Delete; }{ Surface{2,3,4}; Delete; };
Mesh.MeshSizeMax = 0.35; Mesh.MeshSizeMin = 0.35;
GEO
# A flange (6 bolt holes around a bore with a key) and a gasket (8 holes and an elliptic one),
# written without any mesh size (Gmsh's defaults: long edges, small circles with few
# segments). The flange stuck at the file sizes until the default size field's gradation was
# limited (2026-12-18).
cat >flange.geo <<'GEO'
SetFactory("OpenCASCADE");
Disk(1) = {0, 0, 0, 6};
Disk(2) = {0, 0, 0, 2};
For i In {0:5}
  Disk(10+i) = {4*Cos(i*Pi/3), 4*Sin(i*Pi/3), 0, 0.6};
EndFor
Rectangle(20) = {-0.4, 1.8, 0, 0.8, 0.6};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2, 10:15}; Delete; }
BooleanUnion{ Surface{1}; Delete; }{ Surface{20}; Delete; }
GEO
cat >gasket.geo <<'GEO'
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 10, 6, 1.0};
For i In {0:3}
  Disk(10+i) = {1.5 + i*2.3, 1.5, 0, 0.5};
  Disk(20+i) = {1.5 + i*2.3, 4.5, 0, 0.35};
EndFor
Disk(30) = {5, 3, 0, 1.2, 0.6};
BooleanDifference{ Surface{1}; Delete; }{ Surface{10:13, 20:23, 30}; Delete; }
GEO
fail=0
for entry in t1.geo:0.15 ellipse_slot.geo:0.15 star.geo:0.15 bracket.geo:0.1 wedge.json:0.1 \
  comb.json:0.1 plate_cuts.geo:0.1 flange.geo:0.3 gasket.geo:0.3; do
  file=${entry%%:*}
  g=${file%.*}
  for size in "" "${entry##*:}"; do
    out=$g${size:+-$size}.msh
    args=()
    [ -n "$size" ] && args=(--size "$size")
    if ! "$ILA" quad "$file" "${args[@]}" -o "$out" -q 2>err.txt; then
      echo "FAIL $g ${size:-(file sizes)}: ila quad exited non-zero: $(cat err.txt)"
      fail=1
      continue
    fi
    if ! "$PY" "$MESHCHECK" "$out" >check.txt 2>&1; then
      echo "FAIL $g ${size:-(file sizes)}: meshcheck says invalid"
      sed 's/^/     /' check.txt | head -20
      fail=1
      continue
    fi
    echo "ok   $g ${size:-(file sizes)}: $(grep -m1 scaled_jacobian check.txt | cut -c1-90)"
  done
done
exit $fail
