#!/usr/bin/env bash
# Domains nobody tuned the mesher on, written as a new user would (Gmsh's tutorial t1 rectangle
# with point sizes, an OpenCASCADE ellipse with a slot and a hole cut out, a 7-point star), each
# at the sizes in its file and at --size 0.15: ila quad must finish (exit 0) and meshcheck must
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
fail=0
for g in t1 ellipse_slot star; do
  for size in "" 0.15; do
    out=$g${size:+-$size}.msh
    args=()
    [ -n "$size" ] && args=(--size "$size")
    if ! "$ILA" quad "$g.geo" "${args[@]}" -o "$out" -q 2>err.txt; then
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
