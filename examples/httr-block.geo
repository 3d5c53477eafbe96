// Cross-section of an HTTR-like prismatic fuel block (graphite), in centimetres.
//
// A regular hexagon 36 cm across flats with, on a triangular lattice of pitch 5.15 cm aligned with
// the flats: a central fuel handling hole (radius 2.3), 33 coolant / fuel-rod holes (radius
// 2.05: the full first and second rings, 15 of the 18 positions of the third ring) and 3 small
// burnable-poison holes (radius 0.75) at the alternate corners of the third ring. The figures
// follow the published HTTR fuel block (360 mm across flats, 41 mm fuel holes, 51.5 mm pitch)
// but are an approximation for meshing, not a design drawing.
//
// Element size 0.45 cm (about a fifth of a fuel-hole radius; a tenth would give ~16 000 quads,
// more than a quick example wants): the ligaments between neighbouring holes are 1.1 cm, i.e.
// only two to three elements wide, and the holes are 2.5 cm from the hexagon's flats.
//
// Exercises: the OpenCASCADE kernel (disks cut from a polygon by a boolean difference, so the
// curve tags are OCC's), 37 holes, many narrow ligaments, 120 deg corners.
//
//   ila quad examples/httr-block.geo -o httr.msh --svg httr.svg
SetFactory("OpenCASCADE");
h = 0.45;
flat = 36.0;
R = flat / Sqrt(3);        // circumradius: vertices at 30 + 60k degrees, flats facing 0, 60, ...
pitch = 5.15;
r_fuel = 2.05;
r_handling = 2.3;
r_bp = 0.75;
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFromCurvature = 0;

For k In {0:5}
  Point(1 + k) = {R * Cos((30 + 60 * k) * Pi / 180), R * Sin((30 + 60 * k) * Pi / 180), 0, h};
EndFor
For k In {0:5}
  Line(1 + k) = {1 + k, 1 + (k + 1) % 6};
EndFor
Curve Loop(1) = {1:6};
Plane Surface(1) = {1};

// Lattice positions of ring n (n = 1, 2, 3): walk the six sides of the hexagonal ring; the
// corners point at the block's vertices (30 + 60k degrees).
Disk(100) = {0, 0, 0, r_handling};
d = 101;
For n In {1:3}
  For side In {0:5}
    a0 = (30 + 60 * side) * Pi / 180;
    a1 = (30 + 60 * (side + 1)) * Pi / 180;
    For j In {0:n-1}
      x = n * pitch * ((n - j) * Cos(a0) + j * Cos(a1)) / n;
      y = n * pitch * ((n - j) * Sin(a0) + j * Sin(a1)) / n;
      r = r_fuel;
      If (n == 3 && j == 0 && side % 2 == 1)
        r = r_bp;  // burnable poison at alternate corners of the third ring
      EndIf
      Disk(d) = {x, y, 0, r};
      d = d + 1;
    EndFor
  EndFor
EndFor
BooleanDifference(1000) = {Surface{1}; Delete;}{Surface{100:d-1}; Delete;};
Physical Surface("block") = {1000};
