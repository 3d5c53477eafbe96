// Composite plate (10 x 6): a matrix with a circular inclusion (r 1.5) and a stiffening strip,
// made by BooleanFragments so that the four faces share their curves; each material is a
// physical surface. `ila quad` meshes the faces one by one and joins them conformingly.
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 10, 6};
Disk(2) = {3, 3, 0, 1.5};
Rectangle(3) = {6, 0, 0, 1, 6};
BooleanFragments{ Surface{1}; Delete; }{ Surface{2, 3}; Delete; }
Physical Surface("matrix") = {4, 5};
Physical Surface("inclusion") = {2};
Physical Surface("strip") = {3};
MeshSize{ PointsOf{ Surface{:}; } } = 0.4;
