SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 10, 10};
Disk(2) = {3, 3, 0, 0.05};
Disk(3) = {7, 7, 0, 0.2};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2,3}; Delete; }
