// Re-meshing of patches around flat boundary corners: a quad that holds two consecutive boundary
// segments at a nearly straight boundary node has a corner there of the boundary's own angle
// (sin 162 deg = 0.31 on a 20-gon), which no node move can mend and no re-fill of a quad pair can
// remove (the pair's hexagon holds three boundary segments, one of its quads takes two of them
// again). The patch of every quad around the bad quad's nodes is meshed afresh with the mesher
// itself (2-D ILA on the patch's loop, its segments kept) and swapped in when its worst quad is
// clearly better: the front starts from the patch's loop, so the boundary node gets its own edge.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <unordered_map>

#include "front2d/cleanup.hpp"
#include "front2d/rebuild.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/quad.hpp"

namespace ila {

namespace {

/// sin(150 deg): a quad corner at a boundary node holding both its boundary segments is "flat"
/// above 150 degrees.
constexpr double kFlatSine = 0.5;

std::uint64_t edge_key(Index a, Index b) {
  return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
}

double quad_sj(const Mesh& m, const Quad& q) {
  auto at = [&](Index n) { return xy(m.nodes[std::size_t(n)]); };
  return fuzzy::quad_scaled_jacobian({at(q[0]), at(q[1]), at(q[2]), at(q[3])});
}

/// The patch's boundary as one counter-clockwise loop of node ids, or empty when it is not a
/// single simple loop (a pinch, a hole inside the patch).
std::vector<Index> patch_loop(const Mesh& m, const std::vector<std::size_t>& patch) {
  // The region a patch's removal would leave is bounded by its quads' edges without a twin.
  std::vector<Quad> quads;
  for (std::size_t q : patch) quads.push_back(m.quads[q]);
  std::map<Index, Index> next;
  for (const auto& [a, b] : front2d::grown_region_edges({}, quads)) {
    if (next.count(a)) return {};  // a node twice on the boundary
    next[a] = b;
  }
  if (next.empty()) return {};
  std::vector<Index> loop{next.begin()->first};
  while (loop.size() <= next.size()) {
    const auto it = next.find(loop.back());
    if (it == next.end()) return {};
    if (it->second == loop.front()) break;
    loop.push_back(it->second);
  }
  if (loop.size() != next.size()) return {};  // more than one loop
  return loop;
}

}  // namespace

std::size_t remesh_flat_boundary_corners(Mesh& mesh, const Fields& fields,
                                         const QuadOptions& options) {
  std::size_t done = 0;
  for (int round = 0; round < 8; ++round) {
    std::unordered_map<std::uint64_t, int> boundary;  // boundary edge -> seg index
    for (std::size_t i = 0; i < mesh.segs.size(); ++i)
      boundary[edge_key(mesh.segs[i][0], mesh.segs[i][1])] = int(i);
    // Flat corners, worst first.
    std::vector<std::pair<double, std::size_t>> bad;
    for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
      const Quad& Q = mesh.quads[q];
      for (int k = 0; k < 4; ++k) {
        const Index p = Q[std::size_t((k + 3) % 4)], v = Q[std::size_t(k)],
                    n = Q[std::size_t((k + 1) % 4)];
        if (!boundary.count(edge_key(p, v)) || !boundary.count(edge_key(v, n))) continue;
        const Vec2 a = xy(mesh.nodes[std::size_t(n)]) - xy(mesh.nodes[std::size_t(v)]);
        const Vec2 b = xy(mesh.nodes[std::size_t(p)]) - xy(mesh.nodes[std::size_t(v)]);
        const double s = cross(a, b) / (norm(a) * norm(b));
        if (dot(a, b) < 0 && s < kFlatSine) bad.push_back({quad_sj(mesh, Q), q});
      }
    }
    if (bad.empty()) break;
    std::sort(bad.begin(), bad.end());
    std::vector<std::vector<std::size_t>> node_quads(mesh.nodes.size());
    for (std::size_t q = 0; q < mesh.quads.size(); ++q)
      for (Index v : mesh.quads[q]) node_quads[std::size_t(v)].push_back(q);
    std::vector<char> gone(mesh.quads.size(), 0);
    std::vector<Quad> added;
    std::size_t changed = 0;
    for (const auto& [sj0, q0] : bad) {
      if (gone[q0]) continue;
      // The patch: quads around the bad quad's nodes, grown by one more ring if that fails.
      std::set<std::size_t> patch{q0};
      bool replaced = false;
      for (int rings = 1; rings <= 3 && !replaced; ++rings) {
        std::set<Index> nodes;
        for (std::size_t q : patch)
          for (Index v : mesh.quads[q]) nodes.insert(v);
        for (Index v : nodes)
          for (std::size_t q : node_quads[std::size_t(v)]) patch.insert(q);
        std::vector<std::size_t> list(patch.begin(), patch.end());
        if (std::any_of(list.begin(), list.end(), [&](std::size_t q) { return gone[q] != 0; }))
          break;
        const std::vector<Index> loop = patch_loop(mesh, list);
        if (loop.size() < 6) continue;
        double old_min = 1;
        for (std::size_t q : list) old_min = std::min(old_min, quad_sj(mesh, mesh.quads[q]));
        Domain2D d;
        d.source = "patch";
        BoundaryLoop bl;
        for (Index v : loop) {
          bl.points.push_back(xy(mesh.nodes[std::size_t(v)]));
          bl.curve_tags.push_back(0);
        }
        d.loops.push_back(std::move(bl));
        QuadOptions o = options;
        o.remesh_flat_corners = false;  // no patches inside a patch
        o.boundary_fields = nullptr;    // the patch's sizes are given below
        o.trace = nullptr;
        o.progress = nullptr;
        o.on_failure = nullptr;
        o.smooth_iterations = 0;
        o.validate = false;
        // Sizes: the run's, then finer than the loop's mean segment. The patch's boundary row needs
        // a quad per boundary segment, which a full-size fill of a coarse curved boundary does not
        // give.
        double mean = 0;
        for (std::size_t i = 0; i < loop.size(); ++i)
          mean += norm(d.loops[0].points[(i + 1) % loop.size()] - d.loops[0].points[i]);
        mean /= double(loop.size());
        const Box box = bounding_box(d);
        // The coarsest fill within 0.05 of the best minimum: finer ones raise it a little more
        // but leave undersized quads (size conformity) and more irregular nodes.
        std::vector<std::pair<double, QuadResult>> fills;
        for (const double f : {0.0, 0.8, 0.65}) {  // 0: the run's own fields
          try {
            QuadResult t = f > 0 ? mesh_quad(d, Fields::constant(f * mean, box, 2), o)
                                 : mesh_quad(d, fields, o);
            double w = 1;
            for (const Quad& q : t.mesh.quads) w = std::min(w, quad_sj(t.mesh, q));
            fills.emplace_back(w, std::move(t));
          } catch (const MeshingError&) {
          } catch (const InputError&) {  // NOLINT(bugprone-empty-catch): the next size may do
          }
        }
        double best = -1;
        for (const auto& fl : fills) best = std::max(best, fl.first);
        QuadResult r;
        for (auto& fl : fills)
          if (fl.first >= best - 0.05) {
            r = std::move(fl.second);
            break;
          }
        if (best < 0) continue;
        double new_min = 1;
        for (const Quad& q : r.mesh.quads) new_min = std::min(new_min, quad_sj(r.mesh, q));
        if (!(new_min > old_min + 0.05) || !(new_min > sj0 + 0.05)) continue;
        // Map the patch mesh's nodes: its loop vertices are the patch's (same positions).
        std::map<std::pair<double, double>, Index> at;
        for (Index v : loop) at[{mesh.nodes[std::size_t(v)].x, mesh.nodes[std::size_t(v)].y}] = v;
        std::vector<Index> map(r.mesh.nodes.size(), kNone);
        std::size_t matched = 0;
        for (std::size_t i = 0; i < r.mesh.nodes.size(); ++i) {
          const auto it = at.find({r.mesh.nodes[i].x, r.mesh.nodes[i].y});
          if (it != at.end()) {
            map[i] = it->second;
            ++matched;
          }
        }
        if (matched != loop.size()) continue;
        for (std::size_t i = 0; i < r.mesh.nodes.size(); ++i)
          if (map[i] == kNone) map[i] = mesh.add_node(r.mesh.nodes[i]);
        for (std::size_t q : list) gone[q] = 1;
        for (const Quad& q : r.mesh.quads)
          added.push_back({map[std::size_t(q[0])], map[std::size_t(q[1])], map[std::size_t(q[2])],
                           map[std::size_t(q[3])]});
        replaced = true;
        ++changed;
      }
    }
    if (changed == 0) break;
    done += changed;
    const int tag = mesh.quad_tags.empty() ? 0 : mesh.quad_tags[0];
    std::vector<Quad> quads;
    std::vector<int> tags;
    for (std::size_t q = 0; q < mesh.quads.size(); ++q)
      if (!gone[q]) {
        quads.push_back(mesh.quads[q]);
        tags.push_back(q < mesh.quad_tags.size() ? mesh.quad_tags[q] : 0);
      }
    for (const Quad& q : added) {
      quads.push_back(q);
      tags.push_back(tag);
    }
    mesh.quads = std::move(quads);
    mesh.quad_tags = std::move(tags);
    front2d::drop_unused_nodes(mesh);
  }
  return done;
}

}  // namespace ila
