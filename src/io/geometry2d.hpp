// Internal pieces of read_geometry_2d shared by the JSON and Gmsh readers (src/io/geometry*.cpp).
#pragma once
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ila/domain.hpp"
#include "ila/io.hpp"

namespace ila::geometry {

/// A polygon read from JSON, before discretisation: ring edges are the curves.
struct PolygonInput {
  std::vector<BoundaryLoop> rings;         ///< outer ring first; edge i has tag curve_tags[i]
  std::optional<double> size;              ///< "size": default target size of every edge
  std::map<int, double> curve_sizes;       ///< "curve_sizes": target size per edge tag
  std::map<int, std::string> curve_names;  ///< "curve_names": name per edge tag
};

/// Parse a JSON polygon file (array of rings, or the object form of docs/geometry-json.md).
/// Exact repeats of consecutive points (and a closing point) are dropped before edges are
/// numbered. Throws InputError("PATH: ...").
PolygonInput read_polygon_json(const std::string& path);

/// read_planar_faces of a CAD / .geo file, through the Gmsh SDK: loads the plugin
/// libilamesh_gmsh.so (gmsh_plugin.cpp), whose geometry_gmsh*.cpp are the only users of gmsh.h.
/// read_geometry_2d takes its one face.
PlanarFaces read_planar_faces_gmsh(const std::string& path, const SizeFunction& size);

/// One curve of a loop, discretised, in the loop's direction, with a way to redo it.
struct Piece {
  int tag = 0;               ///< curve tag of every segment
  std::vector<Vec2> points;  ///< start to end, both included (closed curve: end == start)
  /// Re-discretise the curve into n segments (same end points and direction).
  std::function<std::vector<Vec2>(std::size_t n)> resplit;
  bool shared = false;  ///< the curve bounds another face too (interval matching leaves it)
};

/// Loops of pieces: loops[0] is the outer loop.
using PieceLoops = std::vector<std::vector<Piece>>;

/// Target size along curves for splitting and parity: h(p, curve tag), or none.
using CurveSize = std::function<double(Vec2, int)>;

/// ∫ ds / h along a polyline (h must be > 0 and finite; checked, naming `source`).
double size_integral(const std::vector<Vec2>& line, const std::function<double(Vec2)>& h,
                     const std::string& source);
/// Arc-length positions s_0 = 0 < ... < s_n = length splitting the polyline into n pieces of
/// equal ∫ ds / h.
std::vector<double> equal_split(const std::vector<Vec2>& line, const std::function<double(Vec2)>& h,
                                std::size_t n, const std::string& source);
/// Where an arc-length position falls on a polyline.
struct LinePosition {
  std::size_t segment = 0;  ///< index of the polyline segment holding it
  double fraction = 0;      ///< 0 at the segment's start, 1 at its end
};
/// Locate increasing arc-length positions on a polyline (one pass).
std::vector<LinePosition> locate(const std::vector<Vec2>& line, const std::vector<double>& s);

/// Make the total number of segments even: when odd, the curve holding the segment that is
/// longest relative to its target size (`h`, or the mean segment length when h is empty) is
/// re-split with one more segment. Then join the pieces into the domain's loops.
Domain2D assemble(PieceLoops loops, const CurveSize& h, std::map<int, std::string> names,
                  const std::string& source);

/// Check loops and orient them (outer counter-clockwise, holes clockwise), throwing
/// InputError("SOURCE: ...") for: non-finite points, fewer than 3 points, zero-length segments,
/// zero area, self-intersections (also touching and folding back), holes crossing the outer
/// loop or each other, holes outside the outer loop or inside another hole. `entity` names
/// what the tags count in messages ("edge" or "curve"). When `find_outer`, the loop of largest
/// area becomes loops[0]; otherwise loops[0] is taken as the outer loop.
void check_and_orient(std::vector<BoundaryLoop>& loops, const std::string& source,
                      const char* entity, bool find_outer);

/// Reverse a loop's direction, keeping each segment's curve tag.
void reverse_loop(BoundaryLoop& loop);

}  // namespace ila::geometry
