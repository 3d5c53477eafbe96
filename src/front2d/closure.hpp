// Closure of the last small loops (issue part 9): templates for 6-segment loops, and a fill that
// works for any simple even loop. Loop positions in, quads over loop vertices and new points out.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "ila/geometry.hpp"
#include "ila/mesh.hpp"

namespace ila::front2d {

/// A fill of a loop: quads whose corner k < n is loop vertex k and k >= n is new_points[k - n].
struct Fill {
  std::vector<Vec2> new_points;           ///< interior nodes created
  std::vector<std::array<int, 4>> quads;  ///< counter-clockwise quads
  double min_sj = 0;                      ///< worst scaled Jacobian of the fill
};

/// Best template fill of a 6-segment loop (counter-clockwise): one diagonal into two quads, or one
/// interior node and three quads. Empty when no template gives valid quads.
std::optional<Fill> close_hexagon(const std::vector<Vec2>& loop);

/// The quads of a hexagon fill over mesh nodes: corner k < 6 is h[k], k >= 6 the fill's new point
/// k - 6, appended to the mesh's nodes here (in order).
std::vector<Quad> place_hexagon_fill(Mesh& mesh, const std::array<Index, 6>& h, const Fill& fill);

/// Quads q and r (whose union the quads `made` tile) become made[0] and made[1]; the others are
/// appended, tagged as q.
void replace_quad_pair(Mesh& mesh, std::size_t q, std::size_t r, const std::vector<Quad>& made);

/// Fill any simple even loop of 2m segments with quads, keeping its segments: the m-gon of every
/// other vertex is triangulated (ear clipping), the skipped vertices serve as the midpoints of its
/// sides, and each triangle is split into three quads through its centroid; interior nodes are
/// then smoothed. Empty when neither choice of "every other vertex" gives valid quads.
std::optional<Fill> fill_even_loop(const std::vector<Vec2>& loop);

/// fill_even_loop for a region with holes: loops[0] the outer loop (counter-clockwise), the rest
/// its holes (clockwise), every loop even. Corner ids index the loops' vertices concatenated in
/// order. The kept vertices are triangulated with hole bridges (geom::triangulate). Empty when
/// no variant gives valid quads.
std::optional<Fill> fill_even_region(const std::vector<std::vector<Vec2>>& loops);

/// Which region each hole lies in, for loops given by their positions (counter-clockwise loops
/// bound regions, clockwise ones are holes): for hole h, the smallest counter-clockwise loop
/// around the first vertex of h that is not one of its own vertices; loops.size() for region
/// loops and for holes that lie in none.
std::vector<std::size_t> enclosing_regions(const std::vector<std::vector<Vec2>>& loops);

}  // namespace ila::front2d
