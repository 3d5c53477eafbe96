// Source of box.step (a 3-D model ila quad must refuse).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
