// Half disk of radius 1: the diameter in 8 segments, the arc in 3 (11 in all, odd).
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Point(3) = {-1, 0, 0};
Circle(1) = {2, 1, 3};
Line(2) = {3, 2};
Transfinite Curve{1} = 4;
Transfinite Curve{2} = 9;
Curve Loop(1) = {1, 2};
Plane Surface(1) = {1};
