// Disk of radius 5 (the cross-section of the cylinder example for `ila hex`); element size 0.8.
h = 0.8;
Point(1) = {0, 0, 0, h};
Point(2) = {5, 0, 0, h};
Point(3) = {0, 5, 0, h};
Point(4) = {-5, 0, 0, h};
Point(5) = {0, -5, 0, h};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("rim") = {1, 2, 3, 4};
Physical Surface("disk") = {1};
