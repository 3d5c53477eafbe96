// Ear-clipping triangulation of a polygon with holes (holes joined to the outer loop by bridges,
// as earcut does). Used by the last-resort closure of the 2-D mesher.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "ila/geometry.hpp"

namespace ila::geom {

/// Triangles (counter-clockwise, indices into the concatenation outer ++ holes[0] ++ ...) of the
/// region inside `outer` (counter-clockwise) and outside every hole (clockwise). Ears with the
/// largest smallest angle are cut first. Empty when the input is not a valid polygon with holes.
std::optional<std::vector<std::array<int, 3>>> triangulate(
    const std::vector<Vec2>& outer, const std::vector<std::vector<Vec2>>& holes);

}  // namespace ila::geom
