SetFactory("OpenCASCADE");
Disk(1) = {0, 0, 0, 5};
Disk(2) = {0, 0, 0, 4.8};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
