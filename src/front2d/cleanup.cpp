// Topological cleanup after the front (docs/algorithm.md "Cleanup"). Three local operations, each
// tried on a copy-on-write patch (undo log) and kept only when
//   - it lowers the valence deviation sum (Σ |valence - ideal|; ideal 4 inside, boundary angle /
//     90 degrees on the boundary), doublets excepted: they are always removed when valid;
//   - the quads around the patch's nodes keep a minimum scaled Jacobian at least as high as before
//     (after the patch's free nodes are re-placed by a grid search on their worst quad).
// Boundary nodes never move or vanish, so segments and tags survive unchanged.
#include "front2d/cleanup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "front2d/free_edges.hpp"
#include "front2d/node_quads.hpp"
#include "fuzzy/grid_search.hpp"
#include "fuzzy/quad_shape.hpp"

namespace ila {
namespace front2d {

int ideal_valence(double boundary_angle_rad) {
  return std::max(1, int(std::lround(boundary_angle_rad / (0.5 * M_PI))));
}

void drop_unused_nodes(Mesh& m) {
  std::vector<char> used(m.nodes.size(), 0);
  for (const Seg& s : m.segs) used[std::size_t(s[0])] = used[std::size_t(s[1])] = 1;
  for (const Quad& q : m.quads)
    for (Index n : q) used[std::size_t(n)] = 1;
  std::vector<Index> map(m.nodes.size(), kNone);
  std::size_t k = 0;
  for (std::size_t v = 0; v < m.nodes.size(); ++v)
    if (used[v]) {
      map[v] = Index(k);
      m.nodes[k++] = m.nodes[v];
    }
  m.nodes.resize(k);
  for (Quad& q : m.quads)
    for (Index& n : q) n = map[std::size_t(n)];
  for (Seg& s : m.segs)
    for (Index& n : s) n = map[std::size_t(n)];
}

}  // namespace front2d

namespace {

/// Interior angle at `at` of a counter-clockwise polygon ... prev -> at -> next ...
double corner_angle(Vec2 prev, Vec2 at, Vec2 next) {
  const Vec2 u = next - at, w = prev - at;
  double a = std::atan2(cross(u, w), dot(u, w));
  if (a < 0) a += 2 * M_PI;
  return a;
}

class Cleaner {
 public:
  explicit Cleaner(Mesh& m) : m_(m) {
    const std::size_t n = m.nodes.size();
    // Room for the nodes and quads the splits add (a few per cent), so that the first of them
    // does not double the mesh's arrays.
    m.nodes.reserve(n + n / 32 + 64);
    m.quads.reserve(m.quads.size() + m.quads.size() / 16 + 64);
    m.quad_tags.reserve(m.quads.capacity());
    fixed_.assign(n, 0);
    // Boundary segments and free quad edges (their key list is freed before the quad lists
    // are made).
    front2d::mark_fixed_nodes(m, fixed_);
    alive_.reserve(m.quads.capacity());
    alive_.assign(m.quads.size(), 1);
    around_.assign(n);
    for (std::size_t q = 0; q < m.quads.size(); ++q) attach(Index(q));
    ideal_.assign(n, 4);
    angle_.assign(n, 2 * M_PI);
    for (std::size_t v = 0; v < n; ++v) {
      if (!fixed_[v] || around_[v].empty()) continue;
      angle_[v] = fan_angle(Index(v));
      ideal_[v] = front2d::ideal_valence(angle_[v]);
    }
  }

  std::size_t deviation() const {
    std::size_t d = 0;
    for (std::size_t v = 0; v < around_.size(); ++v)
      if (!around_[v].empty()) d += std::size_t(std::abs(int(around_[v].size()) - ideal_[v]));
    return d;
  }

  CleanupStats run(int max_passes) {
    CleanupStats st;
    st.deviation_before = deviation();
    want_.clear();
    next_.assign(m_.nodes.size(), 0);
    // After the first pass an operation is tried only near a change (kDependRings rings of a
    // node changed since its last try, in this pass or the one before): anything farther is as
    // it was when it failed, so it fails again (every test reads at most a few rings: lookahead
    // swaps, the re-placed patch and its ring, the quads around them). Outputs are the same as
    // trying everything; the passes after the first cost a third of the cleanup before (plate
    // at 102k quads: 0.36 of 0.67 s for 23 changes).
    for (int pass = 0; pass < max_passes; ++pass) {
      std::size_t changed = 0;
      for (std::size_t v = 0; v < around_.size(); ++v)
        if (near(Index(v)) && try_doublet(Index(v))) ++st.doublets, ++changed;
      for (std::size_t q = 0; q < m_.quads.size(); ++q)
        if (alive_[q] && quad_near(q) && try_collapse(Index(q))) ++st.collapses, ++changed;
      for (std::size_t v = 0; v < around_.size(); ++v)
        if (near(Index(v)) && try_split(Index(v))) ++st.splits, ++changed;
      for (std::size_t q = 0; q < m_.quads.size(); ++q)
        for (int e = 0; e < 4 && alive_[q] && quad_near(q); ++e)
          if (try_swap(Index(q), e)) ++st.swaps, ++changed;
      if (!changed) break;
      want_.swap(next_);
      next_.assign(m_.nodes.size(), 0);
    }
    st.deviation_after = deviation();
    // The per-node state is done with: freed before compacting (the peak of a large run).
    around_ = front2d::NodeQuads();
    std::vector<char>().swap(fixed_);
    std::vector<int>().swap(ideal_);
    std::vector<double>().swap(angle_);
    std::vector<Rec>().swap(log_);
    std::vector<char>().swap(want_);
    std::vector<char>().swap(next_);
    compact();
    return st;
  }

 private:
  struct Rec {
    enum Kind { Set, Kill, Move, Add } kind;
    Index i;
    Quad q;
    Vec3 p;
  };

  Vec2 P(Index v) const { return xy(m_.nodes[std::size_t(v)]); }
  int val(Index v) const { return int(around_[std::size_t(v)].size()); }
  int dev(Index v, int valence) const { return std::abs(valence - ideal_[std::size_t(v)]); }
  /// Smallest valence a node may be left with.
  int least(Index v) const { return fixed_[std::size_t(v)] ? 1 : 3; }

  double sj(Index q) const {
    const Quad& Q = m_.quads[std::size_t(q)];
    return fuzzy::quad_scaled_jacobian({P(Q[0]), P(Q[1]), P(Q[2]), P(Q[3])});
  }

  void attach(Index q) {
    for (Index n : m_.quads[std::size_t(q)]) around_.push_back(std::size_t(n), q);
  }
  void detach(Index q) {
    for (Index n : m_.quads[std::size_t(q)]) around_.erase(std::size_t(n), q);
  }
  void set_quad(Index q, const Quad& nq) {
    log_.push_back({Rec::Set, q, m_.quads[std::size_t(q)], {}});
    detach(q);
    m_.quads[std::size_t(q)] = nq;
    attach(q);
  }
  /// A new quad (undone by killing it; the slot stays dead).
  void add_quad(const Quad& nq, int tag) {
    m_.quads.push_back(nq);
    if (m_.quad_tags.size() + 1 == m_.quads.size()) m_.quad_tags.push_back(tag);
    alive_.push_back(1);
    const Index q = Index(m_.quads.size() - 1);
    attach(q);
    log_.push_back({Rec::Add, q, {}, {}});
  }
  /// A new inside node (left unused, then dropped by compact(), when its operation is undone).
  Index add_node(Vec2 p) {
    m_.nodes.push_back(lift(p));
    around_.add_node();
    fixed_.push_back(0);
    ideal_.push_back(4);
    angle_.push_back(2 * M_PI);
    return Index(m_.nodes.size() - 1);
  }
  void kill(Index q) {
    log_.push_back({Rec::Kill, q, {}, {}});
    detach(q);
    alive_[std::size_t(q)] = 0;
  }
  void move(Index v, Vec2 p) {
    log_.push_back({Rec::Move, v, {}, m_.nodes[std::size_t(v)]});
    m_.nodes[std::size_t(v)] = lift(p, m_.nodes[std::size_t(v)].z);
  }
  void undo(std::size_t mark) {
    while (log_.size() > mark) {
      const Rec r = log_.back();
      log_.pop_back();
      switch (r.kind) {
        case Rec::Set:
          detach(r.i);
          m_.quads[std::size_t(r.i)] = r.q;
          attach(r.i);
          break;
        case Rec::Kill:
          alive_[std::size_t(r.i)] = 1;
          attach(r.i);
          break;
        case Rec::Add:
          detach(r.i);
          alive_[std::size_t(r.i)] = 0;
          break;
        case Rec::Move:
          m_.nodes[std::size_t(r.i)] = r.p;
          break;
      }
    }
  }
  /// Keep the changes since the last mark; the nodes they touched, grown by kDependRings rings,
  /// are tried again (in this pass after them, and in the next pass).
  void commit() {
    std::vector<Index> seeds;
    for (const Rec& r : log_) {
      if (r.kind == Rec::Move) {
        seeds.push_back(r.i);
        continue;
      }
      if (r.kind == Rec::Set) seeds.insert(seeds.end(), r.q.begin(), r.q.end());
      const Quad& now = m_.quads[std::size_t(r.i)];
      seeds.insert(seeds.end(), now.begin(), now.end());
    }
    log_.clear();
    if (next_.size() < m_.nodes.size()) next_.resize(m_.nodes.size(), 0);
    if (!want_.empty() && want_.size() < m_.nodes.size()) want_.resize(m_.nodes.size(), 1);
    std::vector<Index> ring = seeds, grown;
    for (Index v : seeds) mark(v);
    for (int k = 0; k < kDependRings && !ring.empty(); ++k) {
      grown.clear();
      for (Index v : ring)
        for (Index q : around_[std::size_t(v)])
          for (Index w : m_.quads[std::size_t(q)])
            if (!next_[std::size_t(w)]) {
              mark(w);
              grown.push_back(w);
            }
      ring.swap(grown);
    }
  }
  /// Node v is to be tried again (this pass, if still ahead, and the next).
  void mark(Index v) {
    next_[std::size_t(v)] = 1;
    if (!want_.empty()) want_[std::size_t(v)] = 1;
  }
  /// Node v is to be tried in this pass (every node in the first).
  bool near(Index v) const {
    return want_.empty() || std::size_t(v) >= want_.size() || want_[std::size_t(v)];
  }
  /// Some node of quad q is to be tried.
  bool quad_near(std::size_t q) const {
    for (Index v : m_.quads[q])
      if (near(v)) return true;
    return false;
  }

  /// Sum of the corner angles at v of the quads around it.
  double fan_angle(Index v) const {
    double angle = 0;
    for (Index q : around_[std::size_t(v)]) {
      const Quad& Q = m_.quads[std::size_t(q)];
      for (int i = 0; i < 4; ++i)
        if (Q[i] == v) angle += corner_angle(P(Q[(i + 3) % 4]), P(Q[i]), P(Q[(i + 1) % 4]));
    }
    return angle;
  }

  double worst(Index v) const {
    double w = 1;
    for (Index q : around_[std::size_t(v)]) w = std::min(w, sj(q));
    return w;
  }
  /// Minimum scaled Jacobian of the quads around `nodes`.
  double patch_min(const std::vector<Index>& nodes) const {
    double w = 1;
    for (Index v : nodes) w = std::min(w, worst(v));
    return w;
  }
  /// `nodes` (first, in order) and, with a ring, their edge neighbours (each once).
  std::vector<Index> expand(const std::vector<Index>& nodes) const {
    std::vector<Index> out;
    auto add = [&](Index v) {
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    };
    for (Index v : nodes) add(v);
    if (ring_)
      for (Index v : nodes)
        for (Index w : neighbours(v)) add(w);
    return out;
  }
  /// Nodes adjacent to v by a quad edge.
  std::vector<Index> neighbours(Index v) const {
    std::vector<Index> out;
    for (Index q : around_[std::size_t(v)]) {
      const Quad& Q = m_.quads[std::size_t(q)];
      for (int i = 0; i < 4; ++i)
        if (Q[i] == v) {
          out.push_back(Q[(i + 1) % 4]);
          out.push_back(Q[(i + 3) % 4]);
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  /// Some live quad holds both a and b.
  bool share_quad(Index a, Index b) const {
    for (Index q : around_[std::size_t(a)]) {
      const Quad& Q = m_.quads[std::size_t(q)];
      if (std::find(Q.begin(), Q.end(), b) != Q.end()) return true;
    }
    return false;
  }

  /// Re-place the free nodes of a changed patch: each goes to the grid point maximising the worst
  /// scaled Jacobian around it (then the mean, to break ties), two Gauss-Seidel sweeps.
  void relocate(const std::vector<Index>& nodes) {
    for (int sweep = 0; sweep < 2; ++sweep)
      for (Index v : nodes) {
        if (fixed_[std::size_t(v)] || around_[std::size_t(v)].empty()) continue;
        const Vec2 old = P(v);
        // Frame from the farthest node of the patch (not the axes), so that a rotated mesh is
        // searched on the rotated grid, exactly.
        Vec2 far{0, 0};
        for (Index q : around_[std::size_t(v)])
          for (Index w : m_.quads[std::size_t(q)])
            if (norm(P(w) - old) > norm(far)) far = P(w) - old;
        const Vec2 e1 = 0.5 * far;
        // Bounded (fuzzy::Floor): the mean is at most 1, so a point whose worst-so-far plus
        // 3 + 1e-3 is below the floor cannot win; the value is otherwise the same bit for bit.
        auto score = [&](Vec2 p, const fuzzy::Floor& floor) {
          m_.nodes[std::size_t(v)].x = p.x;
          m_.nodes[std::size_t(v)].y = p.y;
          double w = 1, mean = 0;
          for (Index q : around_[std::size_t(v)]) {
            const double s = sj(q);
            w = std::min(w, s);
            if (3.0 + w + 1e-3 < floor.value) return 0.0;
            mean += s;
          }
          return 3.0 + w + 1e-3 * mean / double(around_[std::size_t(v)].size());
        };
        const double before = score(old, fuzzy::Floor{});
        fuzzy::LocalFrame frame{old, e1, perp(e1)};
        fuzzy::GridOptions go;
        go.points = 9;
        go.refinements = 3;
        go.grain = std::size_t(1) << 30;  // serial: cheap, and the same for any thread count
        auto best = fuzzy::grid_search(frame, go, score);
        m_.nodes[std::size_t(v)].x = old.x;
        m_.nodes[std::size_t(v)].y = old.y;
        if (best && best->score > before + 1e-12) move(v, best->point);
      }
  }

  /// Keep the operation when the patch stays valid and its worst quad does not get worse.
  bool settle(std::size_t mark, const std::vector<Index>& nodes, double before) {
    std::vector<Index> live;
    for (Index v : expand(nodes))
      if (!around_[std::size_t(v)].empty()) live.push_back(v);
    relocate(live);
    const double after = patch_min(live);
    // Every fan closes: the corners at a node add up to 360 degrees inside, to the boundary angle
    // on the boundary (positive quads alone would allow a fan that wraps around twice).
    bool fans = true;
    for (Index v : live) fans = fans && std::fabs(fan_angle(v) - angle_[std::size_t(v)]) < 1e-6;
    if (fans && after > 0 && after >= before - 1e-12) {
      commit();
      return true;
    }
    undo(mark);
    return false;
  }

  /// An interior node in exactly two quads (v,a,b,c) and (v,c,d,a): merge them into (a,b,c,d).
  bool try_doublet(Index v) {
    if (fixed_[std::size_t(v)] || val(v) != 2) return false;
    const Index q1 = around_[std::size_t(v)][0], q2 = around_[std::size_t(v)][1];
    auto from = [&](Index q) {
      Quad Q = m_.quads[std::size_t(q)];
      while (Q[0] != v) std::rotate(Q.begin(), Q.begin() + 1, Q.end());
      return Q;
    };
    const Quad A = from(q1), B = from(q2);
    if (B[1] != A[3] || B[3] != A[1] || A[2] == B[2]) return false;
    const Index a = A[1], b = A[2], c = A[3], d = B[2];
    const double before = patch_min(expand({v, a, b, c, d}));
    const std::size_t mark = log_.size();
    kill(q2);
    set_quad(q1, {a, b, c, d});
    // The two angles at v sum to 360 degrees, so one doublet quad is never better than flat
    // (scaled Jacobian <= 0): any valid merge raises the patch minimum.
    return settle(mark, {a, c, b, d}, before);
  }

  /// Quad (x,p,y,r) with x and y inside: merge x and y (valence vx + vy - 2), removing the quad.
  bool try_collapse(Index q) {
    const Quad Q = m_.quads[std::size_t(q)];
    for (int i = 0; i < 2; ++i) {
      Index x = Q[i], y = Q[i + 2];
      const Index p = Q[i + 1], r = Q[(i + 3) % 4];
      // A boundary node may absorb an inside one (and stays where it is); two may not merge.
      if (fixed_[std::size_t(x)] && fixed_[std::size_t(y)]) continue;
      if (fixed_[std::size_t(y)]) std::swap(x, y);
      const int vx = val(x), vy = val(y), vp = val(p), vr = val(r);
      if (vp - 1 < least(p) || vr - 1 < least(r)) continue;
      const int delta = dev(x, vx + vy - 2) - dev(x, vx) - dev(y, vy) + dev(p, vp - 1) -
                        dev(p, vp) + dev(r, vr - 1) - dev(r, vr);
      if (delta >= 0) continue;
      // x and y may only meet through this quad, and share no neighbour but p and r (else two
      // edges would become one and the mesh would stop being a surface).
      int common = 0;
      for (Index qq : around_[std::size_t(x)]) {
        const Quad& R = m_.quads[std::size_t(qq)];
        common += std::find(R.begin(), R.end(), y) != R.end();
      }
      if (common != 1) continue;
      const auto nx = neighbours(x), ny = neighbours(y);
      bool clash = false;
      for (Index w : nx)
        if (w != p && w != r && std::binary_search(ny.begin(), ny.end(), w)) clash = true;
      if (clash) continue;
      const double before = patch_min(expand({x, y, p, r}));
      const std::size_t mark = log_.size();
      const Vec2 mid = fixed_[std::size_t(x)] ? P(x) : 0.5 * (P(x) + P(y));
      kill(q);
      const std::vector<Index> qy = around_[std::size_t(y)];
      for (Index qq : qy) {
        Quad R = m_.quads[std::size_t(qq)];
        for (Index& n : R)
          if (n == y) n = x;
        set_quad(qq, R);
      }
      if (!fixed_[std::size_t(x)]) move(x, mid);
      if (settle(mark, {x, p, r}, before)) return true;
    }
    return false;
  }

  /// Split an inside node v of valence k >= 5 in two along spokes p and r: the quads on one side
  /// of p-v-r keep v (a quads), the others get a new node (k - a), and the diamond (p, v, r, new)
  /// fills the gap: v and the new node get valence a + 1 and k - a + 1, p and r one more. The
  /// inverse of the diamond collapse; kept when it lowers the deviation (a 5 or 6 between 3s).
  bool try_split(Index v) {
    const int k = val(v);
    if (fixed_[std::size_t(v)] || k < 5) return false;
    // The fan in counter-clockwise order: quad i spans spokes s[i] -> s[i + 1].
    std::vector<Index> fan, spoke;
    auto rotated = [&](Index q) {
      Quad Q = m_.quads[std::size_t(q)];
      while (Q[0] != v) std::rotate(Q.begin(), Q.begin() + 1, Q.end());
      return Q;
    };
    fan.push_back(around_[std::size_t(v)][0]);
    spoke.push_back(rotated(fan[0])[1]);
    while (int(fan.size()) < k) {
      const Index next_spoke = rotated(fan.back())[3];
      Index next = kNone;
      for (Index q : around_[std::size_t(v)])
        if (rotated(q)[1] == next_spoke) next = q;
      if (next == kNone || next == fan[0]) return false;  // not a closed fan
      fan.push_back(next);
      spoke.push_back(next_spoke);
    }
    if (rotated(fan.back())[3] != spoke[0]) return false;
    struct Option {
      int i, j, delta;
    };
    std::vector<Option> options;
    // Each unordered pair of spokes i < j once: quads i .. j-1 keep v, at least two each side.
    for (int i = 0; i < k; ++i)
      for (int j = i + 2; j <= k - 2 + i && j < k; ++j) {
        const int a = j - i;
        const Index p = spoke[std::size_t(i)], r = spoke[std::size_t(j)];
        if (p == r || share_quad_opposite(p, r)) continue;
        const int delta = dev(v, a + 1) + dev(v, k - a + 1) - dev(v, k) + dev(p, val(p) + 1) -
                          dev(p, val(p)) + dev(r, val(r) + 1) - dev(r, val(r));
        if (delta < 0) options.push_back({i, j, delta});
      }
    std::stable_sort(options.begin(), options.end(),
                     [](const Option& x, const Option& y) { return x.delta < y.delta; });
    for (const Option& o : options) {
      const Index p = spoke[std::size_t(o.i)], r = spoke[std::size_t(o.j)];
      std::vector<Index> keep, give;  // quads i .. j-1 keep v, the rest go to the new node
      for (int t = 0; t < k; ++t) {
        const bool in = t >= o.i && t < o.j;
        (in ? keep : give).push_back(fan[std::size_t(t)]);
      }
      std::vector<Index> nodes{v, p, r};
      for (Index w : neighbours(v)) nodes.push_back(w);
      const double before = patch_min(expand(nodes));
      const std::size_t mark = log_.size();
      const Vec2 c = P(v);
      auto pull = [&](const std::vector<Index>& side) {
        Vec2 m{0, 0};
        for (Index q : side)
          m = m + 0.25 * (P(rotated(q)[1]) + P(rotated(q)[2]) + P(rotated(q)[3]) + c);
        return c + 0.3 * ((1.0 / double(side.size())) * m - c);
      };
      const Vec2 cx = pull(keep), cy = pull(give);
      const Index y = add_node(cy);
      for (Index q : give) {
        Quad R = m_.quads[std::size_t(q)];
        for (Index& n : R)
          if (n == v) n = y;
        set_quad(q, R);
      }
      move(v, cx);
      // keep spans p -> ... -> r counter-clockwise around v, so v lies left of r -> p.
      add_quad({r, y, p, v}, m_.quad_tags.empty() ? 0 : m_.quad_tags[std::size_t(fan[0])]);
      nodes.push_back(y);
      if (settle(mark, nodes, before)) return true;
    }
    return false;
  }

  /// p and r are opposite corners of some live quad.
  bool share_quad_opposite(Index p, Index r) const {
    for (Index q : around_[std::size_t(p)]) {
      const Quad& Q = m_.quads[std::size_t(q)];
      for (int i = 0; i < 4; ++i)
        if (Q[i] == p && Q[(i + 2) % 4] == r) return true;
    }
    return false;
  }

  /// A possible swap: quads q, q2 sharing an edge, their hexagon h (the edge is h0-h3), and the
  /// re-splits along h[k]-h[k+3] (k = 1, 2) with their change of the valence deviation.
  struct SwapPlan {
    Index q = kNone, q2 = kNone;
    std::array<Index, 6> h{};
    int k[2] = {0, 0};
    int delta[2] = {0, 0};
    int count = 0;  ///< options (sorted by delta)
  };

  /// The swap plan of edge e of quad q (count 0 when there is none; each edge is planned from
  /// its lower quad only when `once`).
  SwapPlan plan_swap(Index q, int e, bool once) const {
    SwapPlan sp;
    const Quad Q1 = m_.quads[std::size_t(q)];
    const Index u = Q1[e], w = Q1[(e + 1) % 4];
    Index q2 = kNone;
    for (Index r : around_[std::size_t(u)]) {
      if (r == q) continue;
      const Quad& R = m_.quads[std::size_t(r)];
      for (int i = 0; i < 4; ++i)
        if (R[i] == w && R[(i + 1) % 4] == u) q2 = r;
    }
    if (q2 == kNone || (once && q2 < q)) return sp;  // boundary edge, or seen from the other quad
    const Index a = Q1[(e + 2) % 4], b = Q1[(e + 3) % 4];
    Quad R = m_.quads[std::size_t(q2)];
    while (R[0] != w) std::rotate(R.begin(), R.begin() + 1, R.end());
    const Index c = R[2], d = R[3];
    const std::array<Index, 6> h{w, a, b, u, c, d};
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (h[std::size_t(i)] == h[std::size_t(j)]) return sp;
    if (val(u) - 1 < least(u) || val(w) - 1 < least(w)) return sp;
    const int lose = dev(u, val(u) - 1) - dev(u, val(u)) + dev(w, val(w) - 1) - dev(w, val(w));
    sp.q = q;
    sp.q2 = q2;
    sp.h = h;
    for (int k : {1, 2}) {
      const Index s = h[std::size_t(k)], t = h[std::size_t(k + 3)];
      if (share_quad(s, t)) continue;
      sp.k[sp.count] = k;
      sp.delta[sp.count] =
          lose + dev(s, val(s) + 1) - dev(s, val(s)) + dev(t, val(t) + 1) - dev(t, val(t));
      ++sp.count;
    }
    if (sp.count == 2 && sp.delta[1] < sp.delta[0]) {
      std::swap(sp.k[0], sp.k[1]);
      std::swap(sp.delta[0], sp.delta[1]);
    }
    return sp;
  }

  void apply_swap(const SwapPlan& sp, int option) {
    const int k = sp.k[option];
    const auto H = [&](int i) { return sp.h[std::size_t((i + k) % 6)]; };
    set_quad(sp.q, {H(0), H(1), H(2), H(3)});
    set_quad(sp.q2, {H(3), H(4), H(5), H(0)});
  }

  static std::vector<Index> nodes_of(const SwapPlan& sp) { return {sp.h.begin(), sp.h.end()}; }

  /// Rotate edge e of quad q: the two quads sharing it form a hexagon h0..h5 (the edge is h0-h3);
  /// re-split it along h1-h4 or h2-h5 when that lowers the valence deviation. A re-split that
  /// leaves the deviation unchanged is tried with a second swap next to it that lowers it (moves
  /// a valence-3/5 pair next to another defect and cancels both).
  bool try_swap(Index q, int e) {
    const SwapPlan sp = plan_swap(q, e, true);
    for (int o = 0; o < sp.count; ++o) {
      if (sp.delta[o] >= 0) continue;
      const double before = patch_min(expand(nodes_of(sp)));
      const std::size_t mark = log_.size();
      apply_swap(sp, o);
      if (settle(mark, nodes_of(sp), before)) return true;
    }
    if (lookahead_ < 0) return false;
    for (int o = 0; o < sp.count; ++o) {
      if (sp.delta[o] != 0) continue;
      const std::size_t mark = log_.size();
      std::vector<std::pair<SwapPlan, int>> seq{{sp, o}};
      apply_swap(sp, o);
      const bool found = find_gain(nodes_of(sp), lookahead_, seq);
      undo(mark);
      if (!found) continue;
      std::vector<Index> nodes;
      for (const auto& [t, to] : seq)
        for (Index v : t.h)
          if (std::find(nodes.begin(), nodes.end(), v) == nodes.end()) nodes.push_back(v);
      const double before = patch_min(expand(nodes));
      for (const auto& [t, to] : seq) apply_swap(t, to);
      if (settle(mark, nodes, before)) return true;
    }
    return false;
  }

  /// After zero-gain swaps (seq), look around `active` for a swap that lowers the deviation,
  /// else (depth > 0) for another zero-gain swap to go on from. On success seq holds the whole
  /// sequence; the mesh is always left as it was.
  bool find_gain(const std::vector<Index>& active, int depth,
                 std::vector<std::pair<SwapPlan, int>>& seq) {
    std::vector<std::pair<SwapPlan, int>> zero;
    // Quads around the active nodes, each once (in order of first appearance: planning a quad's
    // edges twice gives the same plans, so skipping repeats changes nothing but the cost).
    std::vector<Index> qs;
    for (Index v : active)
      for (Index r : around_[std::size_t(v)])
        if (std::find(qs.begin(), qs.end(), r) == qs.end()) qs.push_back(r);
    for (Index r : qs)
      for (int e2 = 0; e2 < 4; ++e2) {
        const SwapPlan t = plan_swap(r, e2, false);
        for (int o2 = 0; o2 < t.count; ++o2) {
          if (t.delta[o2] < 0) {
            seq.push_back({t, o2});
            return true;
          }
          if (t.delta[o2] == 0 && depth > 0) zero.push_back({t, o2});
        }
      }
    for (const auto& [t, o2] : zero) {
      const std::size_t mark = log_.size();
      seq.push_back({t, o2});
      apply_swap(t, o2);
      const bool found = find_gain(nodes_of(t), depth - 1, seq);
      undo(mark);
      if (found) return true;
      seq.pop_back();
    }
    return false;
  }

  /// Drop dead quads, then unused nodes (front2d::drop_unused_nodes), in place: the arrays of
  /// a large mesh are not built a second time.
  void compact() {
    m_.quad_tags.resize(m_.quads.size(), 0);
    std::size_t k = 0;
    for (std::size_t q = 0; q < m_.quads.size(); ++q) {
      if (!alive_[q]) continue;
      m_.quads[k] = m_.quads[q];
      m_.quad_tags[k++] = m_.quad_tags[q];
    }
    m_.quads.resize(k);
    m_.quad_tags.resize(k);
    front2d::drop_unused_nodes(m_);
  }

  Mesh& m_;
  std::vector<char> alive_;    ///< per quad
  front2d::NodeQuads around_;  ///< live quads around each node
  std::vector<char> fixed_;    ///< boundary node: never moves, never goes
  std::vector<int> ideal_;     ///< ideal valence per node
  std::vector<double> angle_;  ///< angle of the node's fan (2 pi inside)
  std::vector<Rec> log_;       ///< undo log of the operation being tried
  bool ring_ = true;           ///< re-place the patch's neighbours too
  /// Rings around a changed node within which an operation's outcome may differ.
  static constexpr int kDependRings = 8;
  std::vector<char> want_;  ///< nodes to try in this pass (empty: all, the first pass)
  std::vector<char> next_;  ///< nodes to try in the next pass
  int lookahead_ = 2;  ///< zero-gain swaps before a gaining one (2: measured best for its cost)
};

}  // namespace

std::size_t front2d::valence_deviation(const Mesh& mesh) {
  Mesh copy = mesh;
  return Cleaner(copy).deviation();
}

CleanupStats cleanup_quads(Mesh& mesh, int max_passes) {
  if (mesh.quads.empty()) return {};
  return Cleaner(mesh).run(max_passes);
}

}  // namespace ila
