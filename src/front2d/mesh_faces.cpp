// mesh_quad_faces: a planar geometry of several faces (read_planar_faces) meshed face by face
// and joined into one conforming mesh.
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "ila/error.hpp"
#include "ila/quad.hpp"

namespace ila {

namespace {

/// Add the counts of one face's run to the totals.
void add_stats(QuadStats& a, const QuadStats& b) {
  a.steps += b.steps;
  for (int k = 0; k < 4; ++k) a.pattern[k] += b.pattern[k];
  a.collapses += b.collapses;
  a.seams += b.seams;
  a.closures += b.closures;
  a.regenerations += b.regenerations;
  a.removed += b.removed;
  a.smoothed_nodes += b.smoothed_nodes;
  a.repaired_nodes += b.repaired_nodes;
  a.min_sj_before_repair = std::min(a.min_sj_before_repair, b.min_sj_before_repair);
  a.refilled_pairs += b.refilled_pairs;
  a.remeshed_patches += b.remeshed_patches;
  a.graded_holes += b.graded_holes;
  a.graded_rings += b.graded_rings;
  a.mapped_layers += b.mapped_layers;
  a.cut_tips += b.cut_tips;
  a.cleanup_doublets += b.cleanup_doublets;
  a.cleanup_collapses += b.cleanup_collapses;
  a.cleanup_swaps += b.cleanup_swaps;
  a.cleanup_splits += b.cleanup_splits;
  a.subdivision_closure = a.subdivision_closure || b.subdivision_closure;
  a.flat_corner_swaps += b.flat_corner_swaps;
  a.last_resort_attempts = std::max(a.last_resort_attempts, b.last_resort_attempts);
}

}  // namespace

QuadResult mesh_quad_faces(const std::vector<Domain2D>& faces, const std::vector<int>& tags,
                           const Fields& fields, const QuadOptions& options) {
  if (faces.size() != tags.size() || faces.empty())
    throw InputError("mesh_quad_faces: one tag per face, at least one face");
  if (faces.size() == 1) {
    QuadResult r = mesh_quad(faces[0], fields, options);
    for (int& t : r.mesh.quad_tags) t = tags[0];
    return r;
  }
  // Faces must not overlap: up to 8 vertices (spread along its outer loop) of each face that
  // are no vertex of another face must not lie inside that face (faces made by
  // BooleanFragments share curves instead). Only faces whose boxes overlap are compared.
  std::vector<std::set<std::pair<double, double>>> vertices(faces.size());
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    boxes.push_back(bounding_box(faces[i]));
    for (const auto& l : faces[i].loops)
      for (const Vec2& p : l.points) vertices[i].insert({p.x, p.y});
  }
  auto overlap = [](const Box& a, const Box& b) {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y;
  };
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (std::size_t j = 0; j < faces.size(); ++j) {
      if (i == j || !overlap(boxes[i], boxes[j])) continue;
      const auto& outer = faces[j].loops[0].points;
      const std::size_t step = std::max<std::size_t>(1, outer.size() / 8);
      for (std::size_t k = 0; k < outer.size(); k += step) {
        const Vec2 p = outer[k];
        if (!vertices[i].count({p.x, p.y}) && point_in_domain(faces[i], p))
          throw InputError(faces[j].source + ": surface " + std::to_string(tags[j]) +
                           " overlaps surface " + std::to_string(tags[i]) +
                           " (a point of its boundary lies inside it); the surfaces of a "
                           "2-D geometry must only share curves");
      }
    }
  QuadResult out;
  out.mesh.kind = MeshKind::Planar;
  // Nodes on a curve shared by two faces are the same points in both (one discretisation of
  // the curve): merged by exact position. Boundary nodes never move, so they still coincide.
  std::map<std::pair<double, double>, Index> node_at;
  /// A segment by its two node ids (smaller first): how often faces hold it, its curve tag.
  struct Edge {
    int count = 0;               ///< faces holding it (2: between two faces, an interior edge)
    int tag = 0;                 ///< curve tag
    Index a = kNone, b = kNone;  ///< as the first face holding it ran it
  };
  std::map<std::pair<Index, Index>, std::size_t> seg_index;
  std::vector<Edge> segs;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    QuadResult r;
    try {
      r = mesh_quad(faces[f], fields, options);
    } catch (const MeshingError& e) {
      throw MeshingError(std::string(e.what()) + " (surface " + std::to_string(tags[f]) + ")");
    }
    add_stats(out.stats, r.stats);
    const Mesh& m = r.mesh;
    std::vector<Index> id(m.nodes.size(), kNone);
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
      const auto key = std::make_pair(m.nodes[n].x, m.nodes[n].y);
      const auto it = node_at.find(key);
      id[n] = it != node_at.end() ? it->second : (node_at[key] = out.mesh.add_node(m.nodes[n]));
    }
    for (const Quad& q : m.quads) {
      out.mesh.quads.push_back({id[std::size_t(q[0])], id[std::size_t(q[1])], id[std::size_t(q[2])],
                                id[std::size_t(q[3])]});
      out.mesh.quad_tags.push_back(tags[f]);
    }
    for (std::size_t s = 0; s < m.segs.size(); ++s) {
      const Index a = id[std::size_t(m.segs[s][0])], b = id[std::size_t(m.segs[s][1])];
      const auto key = std::minmax(a, b);
      const auto it = seg_index.find(key);
      if (it == seg_index.end()) {
        seg_index.emplace(key, segs.size());
        segs.push_back({1, m.seg_tags[s], a, b});
      } else {
        ++segs[it->second].count;
      }
    }
    for (const auto& [key, name] : m.names) out.mesh.names.emplace(key, name);
  }
  // The boundary of the whole (segments held by one face), then the interfaces (held by two),
  // each once and in the order met: interface segments stay line elements of their curves, so
  // that a material interface keeps its nodes where they are (smoothing fixes the nodes of
  // segments) and a solver sees the interface curves.
  for (int count : {1, 2})
    for (const Edge& s : segs)
      if (s.count == count) {
        out.mesh.segs.push_back({s.a, s.b});
        out.mesh.seg_tags.push_back(s.tag);
        out.stats.interface_segments += count == 2;
      }
  return out;
}

}  // namespace ila
