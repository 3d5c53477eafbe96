// A flanged tube: the L profile (tube radii 1 / 1.3, 3 high; collar out to 2.5, 0.4 thick)
// revolved by a full turn about the y axis. No face of the solid is the profile: `ila hex`
// rebuilds it from the seams and the plane annuli, meshes it with 2-D ILA and fills the ring.
SetFactory("OpenCASCADE");
Point(1) = {1, 0, 0}; Point(2) = {2.5, 0, 0}; Point(3) = {2.5, 0.4, 0}; Point(4) = {1.3, 0.4, 0};
Point(5) = {1.3, 3, 0}; Point(6) = {1, 3, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1:6};
Plane Surface(1) = {1};
out[] = Extrude{ {0, 1, 0}, {0, 0, 0}, 2*Pi } { Surface{1}; };
MeshSize{ PointsOf{ Volume{out[1]}; } } = 0.1;
Physical Volume("flange") = {out[1]};
