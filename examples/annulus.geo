// Bearing ring: annulus between radii 3 and 6 (cross-section of the bearing example for
// `ila hex`); element size 0.6.
h = 0.6;
Point(1) = {0, 0, 0, h};
Point(2) = {6, 0, 0, h};
Point(3) = {-6, 0, 0, h};
Point(4) = {3, 0, 0, h};
Point(5) = {-3, 0, 0, h};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 2};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 4};
Curve Loop(1) = {1, 2};
Curve Loop(2) = {3, 4};
Plane Surface(1) = {1, 2};
Physical Curve("outer") = {1, 2};
Physical Curve("inner") = {3, 4};
Physical Surface("ring") = {1};
