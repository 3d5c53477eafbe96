// An L-shaped plate, quad-meshed unstructured, extruded obliquely in 3 layers into an all-hex mesh.
lc = 0.35;
Point(1) = {0, 0, 0, lc}; Point(2) = {2, 0, 0, lc}; Point(3) = {2, 1, 0, lc};
Point(4) = {1, 1, 0, lc}; Point(5) = {1, 2, 0, lc}; Point(6) = {0, 2, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
Recombine Surface {1};
Mesh.RecombinationAlgorithm = 3;
out[] = Extrude {0.2, 0.1, 0.8} { Surface{1}; Layers{3}; Recombine; };
Physical Surface("boundary") = {1, out[0], out[2], out[3], out[4], out[5], out[6], out[7]};
Physical Volume("solid") = {out[1]};
