// Unit square, clockwise curve loop, sizes giving an odd number of segments (3 + 3 + 3 + 2).
Point(1) = {0, 0, 0, 0.34};
Point(2) = {0, 1, 0, 0.34};
Point(3) = {1, 1, 0, 0.34};
Point(4) = {1, 0, 0, 0.34};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Transfinite Curve{4} = 3;
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
