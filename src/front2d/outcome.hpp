// The raw result of one run of the 2-D mesher, before it becomes an ila::Mesh.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "ila/domain.hpp"
#include "ila/fields.hpp"
#include "ila/mesh.hpp"
#include "ila/quad.hpp"

namespace ila::front2d {

/// "(x, y)" for messages (6 significant digits).
std::string where(Vec2 p);

/// Nodes and quads as the mesher made them, plus what was left open.
struct Outcome {
  std::vector<Vec2> nodes;                   ///< every node made (some may be unused)
  std::vector<Quad> quads;                   ///< quads (counter-clockwise)
  std::vector<std::vector<Index>> boundary;  ///< the domain's loops as node ids
  std::vector<std::vector<Index>> leftover;  ///< loops left open (leftover mode only)
  QuadStats stats;                           ///< what was done
};

/// One run of the 2-D ILA front (quad_mesher.cpp): the place, local information, category,
/// pattern, placement and front update loop with regeneration and the closures. `scale`
/// multiplies the size field; with `leftover_ok` a stuck run returns what it made and the loops
/// left (Outcome::leftover) instead of throwing MeshingError (the coarse pass of the last
/// resort). Must run inside the caller's TBB arena (the thread count).
Outcome run_front(const Domain2D& domain, const Fields& fields, const QuadOptions& options,
                  double scale = 1.0, bool leftover_ok = false);

/// The domain with each loop started at the vertex (0 or 1) that makes the skipped (odd) vertices
/// the flattest: sharp corners then stay coarse vertices, so the split quads next to them keep
/// their shape.
Domain2D align_for_coarsening(const Domain2D& domain);

/// The small holes of a domain (4 and 6 segments), each wrapped in a frame of 2k quads for the
/// coarse pass: every other vertex of a 4-segment loop is 2 points (no polygon), of a 6-segment
/// one a triangle whose sides cut the skipped vertices off by half a segment (the split cells
/// there fold: all 6 failures of the last resort alone on 300 random domains had one). The
/// frame's outer ring has 3k segments (every other vertex: a hexagon or a 9-gon). For k = 4 it
/// is the 3 x 3 grid minus its centre cell.
struct FramedHoles {
  Domain2D domain;  ///< the input with each framed hole replaced by its ring (3k segments)
  /// One frame of a k-segment hole: ring nodes, then hole nodes, and the quads between them.
  struct Frame {
    std::size_t loop = 0;    ///< index of the hole loop
    std::size_t ring = 0;    ///< ring nodes (3k; graded: k): the first of `node`
    std::vector<Vec2> node;  ///< ring (ccw), [graded: inner rings, outside in,] the hole (ccw)
    std::vector<int> hole_vertex;           ///< per node: its vertex of the hole loop, or -1
    std::vector<std::array<int, 4>> quads;  ///< the frame quads (2k; graded: k per ring), ccw
  };
  std::vector<Frame> frames;  ///< one per framed hole
};

/// Frame every hole of `sizes` segments (4 and/or 6) that has room (its ring, scaled 3, 2.2 or
/// 1.6 times about the hole's centre, on a circle or else polygonal, crosses no loop, keeps a
/// gap of 1.5 ring segments to the others where it can, and its quads are valid); holes without
/// room stay as they are.
FramedHoles frame_small_holes(const Domain2D& domain,
                              const std::vector<std::size_t>& sizes = {4, 6});

/// True when `ring` (a closed polyline around hole `l`) lies inside the outer loop, outside every
/// other hole and every ring of `rings`, crosses none of their segments and keeps a distance of
/// `gap` times its mean segment to all of them (shared by both kinds of hole frames).
bool ring_fits(const Domain2D& domain, std::size_t l, const std::vector<Vec2>& ring,
               const std::vector<std::vector<Vec2>>& rings, double gap);

/// The small holes of a domain whose boundary is much finer than what surrounds them, each
/// wrapped in graded rings of quads (an O-grid: the hole's k segments on every ring, each ring
/// 1 + 2 sin(pi/k) times the last about the hole's centroid, so that the ring quads are about
/// square) until the ring's segments reach 0.7 of the size around (the length-weighted mean of
/// the other loops' segments, weighted by distance like boundary_size_field), the next ring
/// would come within 1.5 of its segments of another loop or ring, or a ring quad would fall
/// below a scaled Jacobian of 0.5. Holes with room for no ring stay as they are. Why: the
/// front cannot grade from a hole of 0.04-long segments to a plate of 1.25 within the few
/// layers the boundary-inward order gives it (tests/data/geometry/known-failing, tinyhole).
FramedHoles grade_small_holes(const Domain2D& domain);

/// A domain with its sharp corners cut off: each vertex under 30 degrees whose neighbours are not
/// cut is moved to X on its bisector (the quad p v q X has right angles at p and q for equal
/// sides), when X lies inside, the new sides cross nothing, X keeps 0.25 of its distance to p and q
/// from every segment not at p or q and the corners left at p and q stay above 15 degrees. The
/// quads p v q X are unavoidable wherever a corner that sharp is a boundary vertex (scaled Jacobian
/// sin of its angle); the front then meets no corner it cannot take. Loop lengths and vertex order
/// are kept.
struct CutTips {
  Domain2D domain;  ///< the input with each cut vertex replaced by its X
  /// One cut corner.
  struct Tip {
    std::size_t loop = 0;    ///< loop index
    std::size_t vertex = 0;  ///< vertex index in the loop
    Vec2 tip;                ///< the corner's position (X is domain.loops[loop].points[vertex])
  };
  std::vector<Tip> tips;  ///< the corners cut, in loop order
};

/// The sharp corners of `domain` cut off (see CutTips); none when none qualifies.
CutTips cut_sharp_tips(const Domain2D& domain);

/// Put the cut corners back into an outcome of cut.domain: the tip becomes a node, its quad
/// p v q X is added, and the loop passes through the tip again.
void uncut(const CutTips& cut, Outcome& o);

/// The mapped mesh of an annulus: a domain of one outer loop and one hole with equally many
/// segments. Outer vertex i pairs with the hole vertex nearest in turn (the offset of least
/// squared distance), and round(mean gap / mean size) layers of linearly interpolated nodes
/// join the pairs. None when the domain is not such an annulus or the worst quad is below 0.7
/// (then the front does better); `quality`, when given, receives that worst scaled Jacobian.
/// Why: a ring of equal loops is mappable, and mapping it is what an engineer (and Cubit's
/// automatic scheme choice) does; the front gave a ring 5 / 4.5 at Gmsh's default 1.4 edges
/// 0.51 with 40 % irregular nodes, and cannot bridge a ring thinner than its size at all.
std::optional<Outcome> map_annulus(const Domain2D& domain, const Fields& fields,
                                   double* quality = nullptr);

/// Put the framed holes back into an outcome of framed.domain: the hole vertices become nodes,
/// the frame quads are added, and the framed loops' boundary is the original holes' again.
void unframe(const FramedHoles& framed, const Domain2D& original, Outcome& o);

/// A point where two segments of the domain's loops cross, overlap or touch (other than two
/// neighbours at their shared end), or none: the coarse boundary of a comb or a zigzag crosses
/// itself, and a front run on it makes nodes far outside the domain.
std::optional<Vec2> boundary_crossing(const Domain2D& domain);

/// Every other vertex of each loop (0, 2, 4, ...): the boundary of the coarse pass.
Domain2D coarsen(const Domain2D& domain);

/// The last-resort closure (it always finishes on a valid domain): the coarse pass (ILA on
/// coarsen(fine) at twice the size) left `coarse.leftover` open; those regions are triangulated,
/// then every quad is split 1 -> 4 and every triangle 1 -> 3 through edge midpoints and centres.
/// The midpoint of a coarse boundary segment is the skipped fine boundary vertex, so the fine
/// boundary is kept exactly (quads there may come out inverted where the boundary bends sharply;
/// the caller untangles them). Throws MeshingError when a leftover region cannot be triangulated.
Outcome subdivide_coarse(const Domain2D& fine, const Outcome& coarse);

/// After the split: a coarse boundary node v with one coarse quad (its two boundary segments in
/// that quad) gets one split quad with both of v's fine boundary segments; where the fine boundary
/// runs straight through v (a bend the coarse loop cut off at its neighbour), that quad has a
/// 180-degree corner at v, scaled Jacobian 0, and v is fixed, so no untangling can mend it. Each
/// such quad and its neighbour across an edge opposite v form a hexagon, re-split along the
/// diagonal from v: v gets an interior edge. That re-split is kept only when every corner of the
/// two new quads at a boundary node is convex (scaled Jacobian > 0.05); a flat corner left at an
/// interior node (the old centre, between two edge midpoints) is the untangling's job. When no
/// neighbour allows it (both quads at a spike of the boundary), the hexagon gets the best valid
/// close_hexagon fill (three quads around a new node). Deterministic (quad order). Returns the
/// number of re-splits. (QuadRegression.SubdivisionClosureFlatBoundaryCorner, ...AtASpike.)
std::size_t swap_flat_boundary_corners(Mesh& mesh);

}  // namespace ila::front2d
