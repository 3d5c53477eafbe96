// Plate with several holes and a graded size field.
//
// A 24 x 12 plate with five circular holes of different radii (0.8 .. 2.0), two of them close to
// each other and one close to the edge. Alone (no --fields) the boundary is split with the coarse
// size h = 1.2 set below. With plate-several-holes.fields.json the size is graded by FuzzyMesh-style
// rules (docs/fields.md): 0.3 on every hole, blended into the base 1.2 over a distance of 3, so
// the mesh is fine around the holes, coarse away from them, and must transition between the two
// (irregular vertices are expected in the transition zone).
//
// Exercises: a .geo input with several holes (Gmsh built-in kernel), circle arcs, size rules on
// curve tags (holes are curves 11..30), graded boundary discretisation following the size field,
// narrow ligaments (holes 2 and 3 are 0.9 apart; hole 5 is 0.7 from the top edge).
//
//   ila quad examples/plate-several-holes.geo --fields examples/plate-several-holes.fields.json \
//       -o plate.msh --svg plate.svg
h = 1.2;
Point(1) = {0, 0, 0, h};
Point(2) = {24, 0, 0, h};
Point(3) = {24, 12, 0, h};
Point(4) = {0, 12, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};

// Hole k: centre (cx, cy), radius r; its four arcs are curves 10 + 4(k-1) + 1 .. 4.
cx[] = {5.0, 12.0, 15.4, 19.5, 8.5};
cy[] = {6.0, 4.0, 4.0, 8.0, 10.5};
rr[] = {2.0, 1.5, 1.0, 1.2, 0.8};
For k In {0:4}
  c = 100 + 10 * k;
  Point(c) = {cx[k], cy[k], 0, h};
  Point(c + 1) = {cx[k] + rr[k], cy[k], 0, h};
  Point(c + 2) = {cx[k], cy[k] + rr[k], 0, h};
  Point(c + 3) = {cx[k] - rr[k], cy[k], 0, h};
  Point(c + 4) = {cx[k], cy[k] - rr[k], 0, h};
  t = 10 + 4 * k;
  Circle(t + 1) = {c + 1, c, c + 2};
  Circle(t + 2) = {c + 2, c, c + 3};
  Circle(t + 3) = {c + 3, c, c + 4};
  Circle(t + 4) = {c + 4, c, c + 1};
  Curve Loop(2 + k) = {t + 1, t + 2, t + 3, t + 4};
EndFor
Plane Surface(1) = {1, 2, 3, 4, 5, 6};
Physical Curve("edge") = {1, 2, 3, 4};
Physical Curve("holes") = {11:30};
Physical Surface("plate") = {1};
