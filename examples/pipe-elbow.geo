// A 90-degree pipe elbow: a pipe of outer radius 1 and wall 0.3 bent about the line x = -3
// (bend radius 3). OpenCASCADE revolves the annulus; `ila hex` recognises the revolution,
// meshes the annulus with 2-D ILA and sweeps it around the bend.
SetFactory("OpenCASCADE");
Disk(1) = {0, 0, 0, 1};
Disk(2) = {0, 0, 0, 0.7};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
out[] = Extrude{ {0, 1, 0}, {-3, 0, 0}, Pi/2 } { Surface{1}; };
MeshSize{ PointsOf{ Volume{out[1]}; } } = 0.15;
Physical Surface("inlet") = {1};
Physical Surface("outlet") = {out[0]};
Physical Surface("wall") = {out[2], out[3]};
Physical Volume("pipe") = {out[1]};
