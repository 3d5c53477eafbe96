// Point in a closed quad surface, by ray parity: used by the hex input check and mesher (which
// shell a cavity is in, whether a ring's disk lies in the solid) and by the writers (which shells
// of a surface bound cavities, io/orientation.cpp).
#pragma once
#include <vector>

#include "ila/mesh.hpp"

namespace ila::geom {

/// True when point p is inside the closed surface made of quads (ray casting along a fixed
/// direction no mesh is aligned with, across the triangles (0, 1, 2), (0, 2, 3); parity).
bool point_inside(Vec3 p, const std::vector<Vec3>& nodes, const std::vector<Quad>& quads);

/// Per closed shell (disjoint, none empty): how many of the others contain it (tested at its
/// first node). A shell at odd depth bounds a cavity, whose normals point into it.
std::vector<int> nesting_depths(const std::vector<Vec3>& nodes,
                                const std::vector<std::vector<Quad>>& shells);

}  // namespace ila::geom
