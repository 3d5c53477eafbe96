// Source of plate_disk.step and plate_disk.brep: gmsh plate_disk_occ.geo -0 -o plate_disk.step
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 4, 3};
Disk(2) = {2, 1.5, 0, 0.5};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
