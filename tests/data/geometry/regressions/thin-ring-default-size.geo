// Found 2026-12-19 (session 10): a ring 0.2 thick (radii 5 and 4.8) at Gmsh's default sizes.
// With 24 segments on each circle (Transfinite) the front made nothing (no pattern 2 or 3 node
// fits across the ring) and the last resort folded: exit 1. Mapped since (map_annulus). Without
// the Transfinite line Gmsh gives 24 and 22 segments, which still fails (docs/algorithm.md).
SetFactory("OpenCASCADE");
Disk(1) = {0, 0, 0, 5};
Disk(2) = {0, 0, 0, 4.8};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Transfinite Curve{:} = 25;
