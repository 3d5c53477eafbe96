// Uniform refinement: every quad into 4 (2-D meshes and quad surfaces), every hex into 8 (the
// paper's Figure 13 (f): the subway station refined from its coarse mesh). Tags are inherited.
#pragma once
#include "ila/mesh.hpp"

namespace ila {

/// Split every element: quads 1 -> 4 (edge midpoints and centre), hexes 1 -> 8 (edge, face and
/// cell centres); boundary segments 1 -> 2 and boundary quads 1 -> 4 follow, keeping their tags.
/// Shared edges and faces get one new node, so a conforming mesh stays conforming.
Mesh refine(const Mesh& mesh);

}  // namespace ila
