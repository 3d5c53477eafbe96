// The last resort of `ila hex --allow-boundary-change` (issue 4, part 9; paper section 4: "it is
// also possible to modify some of these surface patches ... if they lead to inconsistency"):
// when no strategy can keep the input quads, the body is tetrahedralised with the quads' triangles
// kept (geom::tetrahedralise) and every tet is split into four hexes (its vertex, three edge
// midpoints, three face centres and its centre each; Cubit's THex scheme). Every tet splits into
// valid hexes, and tets that share a face split it alike, so the mesh is conforming and always
// finishes; the price is the boundary: each input quad becomes six quads on its two triangles
// (the same surface, refined), which is why it needs the flag and the report says so.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "front3d/smooth3d.hpp"
#include "ila/mesh.hpp"

namespace ila::front3d {

/// Parameters of the split.
struct TetSplitOptions {
  double radius_edge = 1.5;  ///< TetGen's radius-edge bound for the tets (0 = none)
  /// Hex edge wanted at a point (the size field; empty: the boundary's sizes, as TetGen grades
  /// them). The tets are asked for twice it: splitting halves their edges.
  std::function<double(Vec3)> size;
  bool optimise = true;         ///< relax + min-SJ ascent of the interior nodes afterwards
  OptimiseOptions optimiser{};  ///< its settings
};

/// A body filled by split tets.
struct TetSplitResult {
  std::vector<Vec3> nodes;    ///< the given nodes (unchanged), then the new ones
  std::vector<Hex> hexes;     ///< 4 per tet, positively oriented
  std::vector<Quad> quads;    ///< the new boundary: 6 per input quad, same orientation
  std::vector<Index> parent;  ///< per new boundary quad: the input quad (index) it lies on
  std::size_t tets = 0;       ///< tets split
  Index first_interior = 0;   ///< new nodes from here on are inside the volume (may move)
  std::size_t optimised = 0;  ///< node moves accepted by the optimiser
  std::string error;          ///< why it failed (no hexes), else empty
};

/// Fill the body bounded by `quads` (over `nodes`; outer shell and cavities, outward, validated
/// by prepare_hex_surface) with split tets. Each quad is cut along its shorter diagonal when it
/// is planar and convex (both cuts lie in it), else along (0, 2), the cut the input validation
/// tested for self-intersections. Deterministic.
TetSplitResult tet_split(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads,
                         const TetSplitOptions& options);

}  // namespace ila::front3d
