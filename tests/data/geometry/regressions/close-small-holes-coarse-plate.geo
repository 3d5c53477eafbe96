// Found 2026-12-19 (session 10): two holes of radius 0.3 only 0.2 apart and a larger one, in a
// 10 x 10 plate at Gmsh's default sizes. The front stuck between the close holes; the last
// resort folded. Meshes since the bridge (P0Bridge) is allowed before giving up.
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 10, 10};
Disk(2) = {2, 2, 0, 0.3};
Disk(3) = {2.8, 2, 0, 0.3};
Disk(4) = {8, 8, 0, 1.5};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2,3,4}; Delete; }
