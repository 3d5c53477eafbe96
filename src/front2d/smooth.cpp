// Optional quality-guarded smoothing (issue part 10): the paper never smooths; we offer it, off by
// default, and never let it lower the minimum scaled Jacobian around a node. Each pass is a
// guarded area-weighted Laplacian, then a grid-search optimisation of the nodes next to poor quads
// (maximise the worst scaled Jacobian of the incident quads). The repair of poor quads (on by
// default, part of the cleanup) runs only that optimisation, only around quads below a threshold.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "front2d/closure.hpp"
#include "front2d/free_edges.hpp"
#include "fuzzy/grid_search.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/quad.hpp"

namespace ila {
namespace {

/// The interior nodes of a planar quad mesh, the quads around each, and the guarded moves that
/// smoothing and the repair of poor quads share.
struct NodeMover {
  Mesh& mesh;                              ///< the mesh whose nodes move
  std::vector<char> fixed;                 ///< 1: boundary node (never moves)
  std::vector<std::vector<Index>> around;  ///< quads around each node

  explicit NodeMover(Mesh& m) : mesh(m), fixed(m.nodes.size(), 0), around(m.nodes.size()) {
    front2d::mark_fixed_nodes(mesh, fixed);  // boundary segments and free quad edges
    for (std::size_t q = 0; q < mesh.quads.size(); ++q)
      for (Index v : mesh.quads[q]) around[std::size_t(v)].push_back(Index(q));
  }
  bool movable(std::size_t v) const { return !fixed[v] && !around[v].empty(); }
  std::array<Vec2, 4> corners(Index q) const {
    const Quad& Q = mesh.quads[std::size_t(q)];
    std::array<Vec2, 4> p;
    for (int i = 0; i < 4; ++i) p[i] = xy(mesh.nodes[std::size_t(Q[i])]);
    return p;
  }
  double sj(Index q) const { return fuzzy::quad_scaled_jacobian(corners(q)); }
  /// Worst scaled Jacobian of the quads around node v.
  double worst(std::size_t v) const {
    double w = 1;
    for (Index q : around[v]) w = std::min(w, sj(q));
    return w;
  }
  /// Guarded Laplacian: area-weighted mean of the centroids of the surrounding quads (does not
  /// pull nodes across concave neighbourhoods as edge averaging can), kept when the worst quad
  /// around the node does not get worse.
  bool laplace(std::size_t v) {
    Vec2 c{0, 0};
    double wsum = 0;
    for (Index q : around[v]) {
      const auto p = corners(q);
      const double a = std::max(1e-300, 0.5 * cross(p[2] - p[0], p[3] - p[1]));
      c = c + a * (0.25 * (p[0] + p[1] + p[2] + p[3]));
      wsum += a;
    }
    c = (1.0 / wsum) * c;
    const Vec3 old = mesh.nodes[v];
    const double before = worst(v);
    mesh.nodes[v] = {c.x, c.y, old.z};
    if (worst(v) >= before) return true;
    mesh.nodes[v] = old;
    return false;
  }
  /// Optimisation of node v: the point of a local grid (the fuzzy placement's grid search) that
  /// maximises the worst scaled Jacobian around the node (the mean breaks ties). Monotone: the
  /// worst around the node never drops. True when the node moved.
  bool optimise(std::size_t v) {
    const double w0 = worst(v);
    const Vec3 old = mesh.nodes[v];
    // Frame from the farthest node around (not the axes): rotation-equivariant, exactly.
    Vec2 far{0, 0};
    for (Index q : around[v])
      for (Index u : mesh.quads[std::size_t(q)]) {
        const Vec2 d = xy(mesh.nodes[std::size_t(u)] - old);
        if (norm(d) > norm(far)) far = d;
      }
    const Vec2 e1 = 0.35 * far;
    // Bounded score (fuzzy::Floor): the mean is at most 1, so once 3 + worst-so-far + 1e-3 is
    // below the floor the point cannot win and the remaining quads are skipped. Otherwise the
    // value is the one of 3 + worst(v) + 1e-3 * mean(v), bit for bit (same sum, same order).
    auto score = [&](Vec2 p, const fuzzy::Floor& floor) {
      mesh.nodes[v] = {p.x, p.y, old.z};
      double w = 1, m = 0;
      for (Index q : around[v]) {
        const double s = sj(q);
        w = std::min(w, s);
        if (3.0 + w + 1e-3 < floor.value) return 0.0;
        m += s;
      }
      return 3.0 + w + 1e-3 * (m / double(around[v].size()));
    };
    const double s0 = score(xy(old), fuzzy::Floor{});
    fuzzy::LocalFrame frame{xy(old), e1, perp(e1)};
    fuzzy::GridOptions go;
    go.points = 7;
    go.refinements = 3;
    go.grain = std::size_t(1) << 30;  // serial: the same for any thread count
    auto best = fuzzy::grid_search(frame, go, score);
    mesh.nodes[v] = old;
    if (!best || !(best->score > s0 + 1e-12)) return false;
    mesh.nodes[v] = {best->point.x, best->point.y, old.z};
    if (worst(v) >= w0) return true;
    mesh.nodes[v] = old;
    return false;
  }
  /// One smoothing pass over the movable nodes with want[v] (every node when want is empty): the
  /// guarded Laplacian, then the optimisation of the nodes next to a poor quad. Accepted moves.
  std::size_t smooth_pass(const std::vector<char>& want) {
    const std::size_t n = mesh.nodes.size();
    auto wanted = [&](std::size_t v) { return (want.empty() || want[v]) && movable(v); };
    std::size_t moves = 0;
    for (std::size_t v = 0; v < n; ++v)
      if (wanted(v) && laplace(v)) ++moves;
    for (std::size_t v = 0; v < n; ++v)
      if (wanted(v) && worst(v) < 0.95 && optimise(v)) ++moves;
    return moves;
  }
  /// The nodes of the quads whose scaled Jacobian is below `below`, grown by `rings` rings of
  /// quads; empty when there is no such quad.
  std::vector<char> near_poor(double below, int rings) const {
    const std::size_t n = mesh.nodes.size();
    std::vector<char> want(n, 0);
    bool any = false;
    for (std::size_t q = 0; q < mesh.quads.size(); ++q)
      if (sj(Index(q)) < below) {
        any = true;
        for (Index v : mesh.quads[q]) want[std::size_t(v)] = 1;
      }
    if (!any) return {};
    for (int ring = 0; ring < rings; ++ring) {
      std::vector<char> grown = want;
      for (std::size_t v = 0; v < n; ++v)
        if (want[v])
          for (Index r : around[v])
            for (Index w : mesh.quads[std::size_t(r)]) grown[std::size_t(w)] = 1;
      want.swap(grown);
    }
    return want;
  }
};

}  // namespace

std::size_t smooth_quads(Mesh& mesh, int iterations) {
  NodeMover m(mesh);
  std::size_t moves = 0;
  for (int it = 0; it < iterations; ++it) moves += m.smooth_pass({});
  return moves;
}

std::size_t repair_quads(Mesh& mesh, double below, int passes) {
  NodeMover m(mesh);
  const std::size_t n = mesh.nodes.size();
  std::size_t moves = 0;
  // Thresholds rising by 0.1 from 0.5 to `below`: the worst quads first, with their whole
  // neighbourhood free to make room. Started at 0.8 directly, the band smoothing below would run
  // over most of the mesh and spread its passes there instead of lifting the band (plate with a
  // hole, --size 0.05592: 0.191 in one stage, 0.509 in four).
  // Stage k's threshold is 0.5 + 0.1 k (counted, not accumulated: 0.5 + 0.1 + 0.1 + 0.1 is
  // 0.7999..., which made a fifth stage at 0.8 repeat the fourth's work).
  const int stages = below > 0.5 ? int(std::ceil((below - 0.5) / 0.1 - 1e-9)) + 1 : 1;
  for (int k = 0; k < stages; ++k) {
    const double t = k + 1 == stages ? below : 0.5 + 0.1 * k;
    for (int pass = 0; pass < passes; ++pass) {
      // The free nodes of the quads below the threshold; from the second pass on, also the
      // nodes of the quads around them (a poor quad whose own nodes are on the boundary or
      // stuck needs its neighbours to make room).
      const std::vector<char> want = m.near_poor(t, pass >= 1 ? 1 : 0);
      if (want.empty()) break;
      std::size_t moved = 0;
      for (std::size_t v = 0; v < n; ++v)
        if (want[v] && m.movable(v) && m.optimise(v)) ++moved;
      moves += moved;
      if (moved == 0) break;
    }
    // Poor quads left are part of a sheared band (a row where two fronts met with an offset):
    // single nodes cannot straighten it, guarded smoothing passes over the neighbourhood (three
    // rings around the poor quads) can, until a pass moves nothing (at most 40: 8 left the
    // plate at --size 0.05592 at 0.200, 40 reach 0.500 there).
    const std::vector<char> want = m.near_poor(t, 3);
    for (int it = 0; it < 40 && !want.empty(); ++it) {
      const std::size_t moved = m.smooth_pass(want);
      moves += moved;
      if (moved == 0) break;
    }
  }
  return moves;
}

std::size_t refill_poor_quads(Mesh& mesh, double below, double min_gain) {
  auto key = [](Index a, Index b) {
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
  };
  auto at = [&](Index n) { return xy(mesh.nodes[std::size_t(n)]); };
  auto sj = [&](const Quad& q) {
    return fuzzy::quad_scaled_jacobian({at(q[0]), at(q[1]), at(q[2]), at(q[3])});
  };
  std::size_t made = 0;
  for (int pass = 0; pass < 3; ++pass) {
    std::unordered_map<std::uint64_t, std::size_t> owner;  // directed quad edge -> its quad
    auto own = [&](std::size_t q, bool add) {
      for (int k = 0; k < 4; ++k) {
        const std::uint64_t e =
            key(mesh.quads[q][std::size_t(k)], mesh.quads[q][std::size_t((k + 1) % 4)]);
        if (add)
          owner[e] = q;
        else
          owner.erase(e);
      }
    };
    // Only the quads around the poor ones' nodes are entered: their neighbours across an edge
    // and every edge a template's diagonal could repeat (from a poor quad's corner) are among
    // them. A map of every edge held 4 entries per quad (+22 MB at 513k quads).
    std::vector<char> seed(mesh.nodes.size(), 0);
    bool any = false;
    for (const Quad& Q : mesh.quads)
      if (sj(Q) < below) {
        any = true;
        for (Index v : Q) seed[std::size_t(v)] = 1;
      }
    if (!any) break;
    for (std::size_t q = 0; q < mesh.quads.size(); ++q)
      for (Index v : mesh.quads[q])
        if (seed[std::size_t(v)]) {
          own(q, true);
          break;
        }
    std::vector<char> touched(mesh.quads.size(), 0);
    std::size_t changed = 0;
    const std::size_t nq = mesh.quads.size();
    for (std::size_t q = 0; q < nq; ++q) {
      if (touched[q]) continue;
      const double sq = sj(mesh.quads[q]);
      if (!(sq < below)) continue;
      // The best hexagon of q and a neighbour across one of its edges: q = (a b c d) and
      // r = (b a e f) share a -> b, their union is b c d a e f (counter-clockwise).
      double best_gain = min_gain;
      std::size_t best_r = 0;
      std::array<Index, 6> best_h{};
      std::optional<front2d::Fill> best_fill;
      for (int i = 0; i < 4; ++i) {
        const Quad& Q = mesh.quads[q];
        const Index a = Q[std::size_t(i)], b = Q[std::size_t((i + 1) % 4)],
                    c = Q[std::size_t((i + 2) % 4)], d = Q[std::size_t((i + 3) % 4)];
        const auto it = owner.find(key(b, a));
        if (it == owner.end() || touched[it->second]) continue;
        const std::size_t r = it->second;
        const Quad& R = mesh.quads[r];
        int j = 0;
        while (R[std::size_t(j)] != b) ++j;
        const Index e = R[std::size_t((j + 2) % 4)], f = R[std::size_t((j + 3) % 4)];
        const std::array<Index, 6> h = {b, c, d, a, e, f};
        bool distinct = true;
        for (int u = 0; u < 6; ++u)
          for (int v = u + 1; v < 6; ++v) distinct &= h[std::size_t(u)] != h[std::size_t(v)];
        if (!distinct) continue;
        std::vector<Vec2> pts;
        for (Index n : h) pts.push_back(at(n));
        auto fill = front2d::close_hexagon(pts);
        if (!fill) continue;
        // A two-quad fill's diagonal must be a new edge (else two quads would share two edges).
        bool fresh = true;
        for (const auto& fq : fill->quads)
          for (int k = 0; k < 4; ++k) {
            const int u = fq[std::size_t(k)], v = fq[std::size_t((k + 1) % 4)];
            if (u < 6 && v < 6 && (v - u + 6) % 6 != 1 && (u - v + 6) % 6 != 1)
              fresh &= !owner.count(key(h[std::size_t(u)], h[std::size_t(v)])) &&
                       !owner.count(key(h[std::size_t(v)], h[std::size_t(u)]));
          }
        if (!fresh) continue;
        const double gain = fill->min_sj - std::min(sq, sj(R));
        if (gain > best_gain) {
          best_gain = gain;
          best_r = r;
          best_h = h;
          best_fill = std::move(fill);
        }
      }
      if (!best_fill) continue;
      own(q, false);
      own(best_r, false);
      const std::size_t before = mesh.quads.size();
      front2d::replace_quad_pair(mesh, q, best_r,
                                 front2d::place_hexagon_fill(mesh, best_h, *best_fill));
      own(q, true);
      own(best_r, true);
      touched[q] = touched[best_r] = 1;
      for (std::size_t k = before; k < mesh.quads.size(); ++k) {
        own(k, true);
        touched.push_back(1);
      }
      ++changed;
    }
    made += changed;
    if (changed == 0) break;
  }
  return made;
}

}  // namespace ila

#include "fuzzy/grid_search.hpp"

namespace ila {

std::size_t untangle_quads(Mesh& mesh, int passes) {
  const std::size_t n = mesh.nodes.size();
  std::vector<char> fixed(n, 0);
  for (const Seg& s : mesh.segs) fixed[std::size_t(s[0])] = fixed[std::size_t(s[1])] = 1;
  std::vector<std::vector<Index>> around(n);
  for (std::size_t q = 0; q < mesh.quads.size(); ++q)
    for (Index v : mesh.quads[q]) around[std::size_t(v)].push_back(Index(q));
  auto sj = [&](Index q) {
    const Quad& Q = mesh.quads[std::size_t(q)];
    return fuzzy::quad_scaled_jacobian(
        {xy(mesh.nodes[std::size_t(Q[0])]), xy(mesh.nodes[std::size_t(Q[1])]),
         xy(mesh.nodes[std::size_t(Q[2])]), xy(mesh.nodes[std::size_t(Q[3])])});
  };
  std::size_t moves = 0;
  for (int pass = 0; pass < passes; ++pass) {
    // Free nodes of inverted quads, then (after the first passes) their neighbours too.
    std::vector<char> want(n, 0);
    bool any = false;
    for (std::size_t q = 0; q < mesh.quads.size(); ++q)
      if (sj(Index(q)) <= 0.05) {
        any = true;
        for (Index v : mesh.quads[q]) {
          want[std::size_t(v)] = 1;
          if (pass >= 2)
            for (Index r : around[std::size_t(v)])
              for (Index w : mesh.quads[std::size_t(r)]) want[std::size_t(w)] = 1;
        }
      }
    if (!any) break;
    for (std::size_t v = 0; v < n; ++v) {
      if (!want[v] || fixed[v] || around[v].empty()) continue;
      // Sum of the clipped scaled Jacobians around the node: rewards fixing any of several bad
      // quads, so node-by-node moves climb out of tangles (the worst alone is flat there). A
      // move may never lower the worst quad around the node, or untangling one place would
      // tangle its neighbour (seen on httr-block).
      auto local = [&] {
        double sum = 0;
        for (Index q : around[v]) sum += std::min(sj(q), 0.5);
        return sum;
      };
      auto worst = [&] {
        double w = 1;
        for (Index q : around[v]) w = std::min(w, sj(q));
        return w;
      };
      const double worst_before = worst();
      double ext = 0;
      for (Index q : around[v])
        for (Index w : mesh.quads[std::size_t(q)])
          ext = std::max(ext, norm(mesh.nodes[std::size_t(w)] - mesh.nodes[v]));
      const Vec3 old = mesh.nodes[v];
      const double before = local();
      fuzzy::LocalFrame frame{xy(old), {ext, 0}, {0, ext}};
      fuzzy::GridOptions go;
      go.grain = std::size_t(1) << 20;
      auto best = fuzzy::grid_search(frame, go, [&](Vec2 p) {
        mesh.nodes[v] = {p.x, p.y, old.z};
        const double w = local(), lo = worst();
        mesh.nodes[v] = old;
        if (lo < worst_before) return 1e-3;  // below every allowed point
        return 100.0 + w;                    // > 0 everywhere: the argmax is the best sum
      });
      if (best && best->score - 100.0 > before + 1e-12) {
        mesh.nodes[v] = {best->point.x, best->point.y, old.z};
        ++moves;
      }
    }
  }
  return moves;
}

}  // namespace ila
