// The paper's cylinder (Figure 13 (a)) as a CAD solid for `ila hex`: radius 5, height 8. Mesh it
// with the paper's sizes, 1.0 in the lower part and 1.5 in the upper part:
//   ila hex examples/cylinder.geo -o cylinder.msh --size-expr "z < 4 ? 1.0 : 1.5" --smooth 20
// The faces and the volume carry physical names into the output.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 8, 5};
Physical Surface("bottom") = {3};
Physical Surface("top") = {2};
Physical Surface("wall") = {1};
Physical Volume("cylinder") = {1};
