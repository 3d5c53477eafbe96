// Air of an underground subway station hall (the paper's Figure 13 (e)/(f) example, coarse):
// the cross-section across the tracks, in metres, swept along the station's length by
// `ila extrude-surface` and meshed by `ila hex` (a prismatic sweep), then refined 1 -> 8.
//
// Side-platform station, symmetric about x = 0:
//  - track trench 9 m wide (two tracks), floor at y = 0, platform edges at x = +-4.5;
//  - platforms 5.5 m wide at y = 1.1 (x = 4.5 .. 10 and -10 .. -4.5);
//  - a safety recess under each platform edge (0.8 deep, 0.4 high: refuge space for a person
//    who falls on the track), with a 0.4 m platform slab above it;
//  - side walls up to a 1.5 m wide service gallery soffit (ducts, signs) at y = 3.6;
//  - a shallow barrel vault over the hall from (+-8.5, 4.8) up to 7.0 at the crown
//    (circle centre (0, -10.52), radius 17.52).
// Element size 0.8 (coarse): ~170 quads in the section.
//
//   ila quad examples/subway-station.geo --smooth 20 -o station.msh
//   ila extrude-surface station.msh -o station.vtu --height 48 --layers 24
//   ila hex station.vtu -o station-hex.vtu && ila refine station-hex.vtu -o station-fine.vtu
h = 0.8;
yc = -10.52;
Point(1) = {-4.5, 0, 0, h};
Point(2) = {4.5, 0, 0, h};
Point(3) = {4.5, 0.3, 0, h};
Point(4) = {5.3, 0.3, 0, h};
Point(5) = {5.3, 0.7, 0, h};
Point(6) = {4.5, 0.7, 0, h};
Point(7) = {4.5, 1.1, 0, h};
Point(8) = {10, 1.1, 0, h};
Point(9) = {10, 3.6, 0, h};
Point(10) = {8.5, 3.6, 0, h};
Point(11) = {8.5, 4.8, 0, h};
Point(12) = {0, yc, 0, h};
Point(13) = {-8.5, 4.8, 0, h};
Point(14) = {-8.5, 3.6, 0, h};
Point(15) = {-10, 3.6, 0, h};
Point(16) = {-10, 1.1, 0, h};
Point(17) = {-4.5, 1.1, 0, h};
Point(18) = {-4.5, 0.7, 0, h};
Point(19) = {-5.3, 0.7, 0, h};
Point(20) = {-5.3, 0.3, 0, h};
Point(21) = {-4.5, 0.3, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 7};
Line(7) = {7, 8};
Line(8) = {8, 9};
Line(9) = {9, 10};
Line(10) = {10, 11};
Circle(11) = {11, 12, 13};
Line(12) = {13, 14};
Line(13) = {14, 15};
Line(14) = {15, 16};
Line(15) = {16, 17};
Line(16) = {17, 18};
Line(17) = {18, 19};
Line(18) = {19, 20};
Line(19) = {20, 21};
Line(20) = {21, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
Plane Surface(1) = {1};
Physical Curve("track-bed") = {1};
Physical Curve("trench-walls") = {2, 3, 4, 5, 6, 16, 17, 18, 19, 20};
Physical Curve("platforms") = {7, 15};
Physical Curve("walls") = {8, 9, 10, 12, 13, 14};
Physical Curve("vault") = {11};
Physical Surface("air") = {1};
