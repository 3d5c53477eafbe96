// One inward layer of hexes on a closed quad front (section 3.5 (2c), boundary inward).
//
// Connectivity (sections 3.3-3.4): a front edge whose dihedral angle is below wrap_below (C1 or
// sharp) is wrapped: the hex of a face next to it takes the neighbouring face's node across the
// edge as its top instead of a new node, so the two faces (three at a corner of three such
// edges) end in one hex with 2 new nodes (pattern 6) or 1 (pattern 5). Technically: in every
// face, the edge leaving a node transversally to a wrapped edge at that node is contracted
// (union-find); each class of front nodes gets one new node. All other edges (C12, C2, C3, C4)
// are offset: each node has its own new node and every face is extruded (pattern 7); at C3/C4
// edges this is a single hex per face with the angle shared by two hexes (the paper's division
// into 3 or 4 is not done: it needs extra hexes along the edge).
//
// Geometry (section 3.5 (3b)): each new node starts at its node offset by aspect x size along
// the inward normal (or at the parallelogram / parallelepiped completion of a wrap); then, in
// each of three planes through it spanned by pairs of (t1, t2, n) (two tangent directions and
// the inward normal of its base front node), the faces of its hexes at it that lie roughly in
// that plane are mapped to 2-D and the existing 2-D grid search finds the point maximising the
// product of their shape memberships; each coordinate is the mean of the two planes holding
// its axis (the mean of the three results).
#include "front3d/layer3d.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "front3d/front.hpp"
#include "front3d/overlap.hpp"
#include "front3d/patterns.hpp"
#include "front3d/surface_check.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

namespace ila::front3d {

namespace {

using quality_detail::kHexFaces;

/// Union-find over node ids (path halving).
struct Classes {
  std::vector<Index> up;  ///< parent of each node
  explicit Classes(std::size_t n) : up(n) { std::iota(up.begin(), up.end(), Index(0)); }
  /// Representative of v's class.
  Index find(Index v) {
    while (up[v] != v) v = up[v] = up[up[v]];
    return v;
  }
  /// Merge the classes of a and b (the smaller id represents).
  void join(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) up[std::max(a, b)] = std::min(a, b);
  }
};

int position(const Quad& q, Index v) {
  for (int i = 0; i < 4; ++i)
    if (q[i] == v) return i;
  return -1;
}

/// The node of face g next to v other than w (g holds the edge (v, w)).
Index other_neighbour(const Quad& g, Index v, Index w) {
  const int i = position(g, v);
  if (i < 0) return kNone;
  const Index a = g[(i + 1) % 4], b = g[(i + 3) % 4];
  return a == w ? b : a;
}

double hex_sj(const std::vector<Vec3>& x, const Hex& h) {
  HexCorners c;
  for (int i = 0; i < 8; ++i) c[i] = x[h[i]];
  return hex_scaled_jacobian(c);
}

Vec3 unit3(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : Vec3{};
}

/// Local frame of a new node: two tangent directions and the inward normal.
struct Frame {
  Vec3 t1, t2, n;  ///< orthonormal, n towards the interior
  /// Axis a (0: t1, 1: t2, 2: n).
  Vec3 axis(int a) const { return a == 0 ? t1 : a == 1 ? t2 : n; }
};

}  // namespace

LayerResult inward_layer(std::vector<Vec3>& nodes, const std::vector<Quad>& faces,
                         const Fields& fields, const LayerOptions& opt) {
  LayerResult res;
  const std::size_t first_new = nodes.size();
  auto refuse = [&](std::string why) {
    nodes.resize(first_new);
    res.ok = false;
    res.reason = std::move(why);
    res.hexes.clear();
    res.front.clear();
    return res;
  };
  const Front fr = build_front(nodes, faces);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int i = 0; i < 4; ++i)
      if (fr.neighbour[f][i] == kNone)
        return refuse(fmt::format("front face {} has an open edge", f));
  // Wrapped edges (Table 1: C1 and sharp).
  std::vector<std::array<bool, 4>> wrap(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int i = 0; i < 4; ++i) {
      wrap[f][i] = fr.dihedral[f][i] < opt.wrap_below;
      if (wrap[f][i] && Index(f) < fr.neighbour[f][i]) ++res.wrapped_edges;
    }
  // Classes: contract the edge transversal to a wrapped edge at each node of each face.
  Classes cls(nodes.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Quad& q = faces[f];
    for (int c = 0; c < 4; ++c) {
      if (wrap[f][c]) cls.join(q[c], q[(c + 3) % 4]);
      if (wrap[f][(c + 3) % 4]) cls.join(q[c], q[(c + 1) % 4]);
    }
  }
  std::vector<char> on_front(nodes.size(), 0);
  for (const Quad& q : faces)
    for (Index v : q) on_front[v] = 1;
  std::vector<Index> class_node(nodes.size(), kNone);  // per representative: its new node
  std::vector<Index> base;                             // per new node: its base front node
  std::vector<int> base_wraps;                         // wrapped edges at the base so far
  std::vector<int> wraps_at(nodes.size(), 0);          // wrapped edge-sides at each node
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int i = 0; i < 4; ++i)
      if (wrap[f][i]) {
        ++wraps_at[faces[f][i]];
        ++wraps_at[faces[f][(i + 1) % 4]];
      }
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    if (!on_front[v]) continue;
    const Index r = cls.find(Index(v));
    if (class_node[r] == kNone) {
      class_node[r] = Index(first_new + base.size());
      base.push_back(Index(v));
      base_wraps.push_back(wraps_at[v]);
    } else {
      const std::size_t k = std::size_t(class_node[r]) - first_new;
      if (wraps_at[v] > base_wraps[k]) {  // the base is the class node on most wrapped edges
        base[k] = Index(v);
        base_wraps[k] = wraps_at[v];
      }
    }
  }
  // Top node above corner c of face f.
  auto top = [&](std::size_t f, int c) -> Index {
    const Quad& q = faces[f];
    const Index v = q[c];
    Index u = kNone;
    if (wrap[f][c]) u = other_neighbour(faces[fr.neighbour[f][c]], v, q[(c + 1) % 4]);
    if (wrap[f][(c + 3) % 4]) {
      const Index u2 = other_neighbour(faces[fr.neighbour[f][(c + 3) % 4]], v, q[(c + 3) % 4]);
      if (u != kNone && u2 != u) return kNone;
      u = u2;
    }
    return u != kNone ? u : class_node[cls.find(v)];
  };
  // Hexes: one per face, the faces of one wrap group giving the same hex.
  std::map<std::array<Index, 8>, std::size_t> seen;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Quad& q = faces[f];
    const std::array<int, 4> bottom = {0, 3, 2, 1};  // seen from inside: counter-clockwise
    Hex h;
    for (int i = 0; i < 4; ++i) {
      h[i] = q[bottom[i]];
      h[i + 4] = top(f, bottom[i]);
      if (h[i + 4] == kNone)
        return refuse(fmt::format("wrapped edges disagree at node {} of face {}", q[bottom[i]], f));
    }
    std::array<Index, 8> key = h;
    std::sort(key.begin(), key.end());
    if (std::adjacent_find(key.begin(), key.end()) != key.end())
      return refuse(fmt::format("the hex on face {} would be degenerate (wrap groups meet)", f));
    if (seen.emplace(key, res.hexes.size()).second) res.hexes.push_back(h);
  }
  // New front: faces (by key) met an odd number of times among the old front and the hexes.
  std::map<std::array<Index, 4>, std::pair<int, Quad>> count;
  for (const Quad& q : faces) count[quad_key(q)].first += 1;
  for (const Hex& h : res.hexes)
    for (int i = 0; i < 6; ++i) {
      auto& e = count[face_key(h, i)];
      e.first += 1;
      e.second = {h[kHexFaces[i][3]], h[kHexFaces[i][2]], h[kHexFaces[i][1]], h[kHexFaces[i][0]]};
    }
  for (const auto& [k, e] : count) {
    if (e.first > 2) return refuse("a face is shared by more than two hexes of the layer");
    if (e.first == 1) res.front.push_back(e.second);
  }
  if (res.front.empty()) return refuse("the layer would close the volume (use a closing pattern)");
  // Initial positions.
  const std::size_t made = base.size();
  nodes.resize(first_new + made);
  std::vector<Frame> frame(made);
  std::vector<double> height(made);
  std::vector<std::vector<Index>> adj(nodes.size());  // front edge neighbours
  for (const Quad& q : faces)
    for (int i = 0; i < 4; ++i) {
      adj[q[i]].push_back(q[(i + 1) % 4]);
      adj[q[(i + 1) % 4]].push_back(q[i]);
    }
  std::vector<std::vector<Index>> faces_at(first_new);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (Index v : faces[f]) faces_at[v].push_back(Index(f));
  for (std::size_t k = 0; k < made; ++k) {
    const Index v = base[k];
    Vec3 n{};
    for (Index f : faces_at[v]) n = n - fr.area[f] * fr.normal[f];
    Frame& fm = frame[k];
    fm.n = unit3(n);
    const Vec3 e = nodes[adj[v].front()] - nodes[v];
    fm.t1 = unit3(e - dot(e, fm.n) * fm.n);
    fm.t2 = cross(fm.n, fm.t1);
    const Vec3 p = nodes[v];
    // Start height: aspect x size (section 3.5 (2)), at most half the local radius of
    // curvature (a convex front offset by more folds over itself), times height_scale.
    double radius = INFINITY;
    for (Index u : adj[v]) {
      Vec3 nu{};
      for (Index f : faces_at[u]) nu = nu - fr.area[f] * fr.normal[f];
      const double angle = std::acos(std::clamp(dot(fm.n, unit3(nu)), -1.0, 1.0));
      if (angle > 1e-9) radius = std::min(radius, norm(nodes[u] - p) / angle);
    }
    height[k] = opt.height_scale * std::min(fields.aspect(p) * fields.size(p), 0.5 * radius);
    const Index r = cls.find(v);
    Vec3 x = p;
    int members = 0;
    std::vector<Index> mates;
    for (Index u : adj[v])
      if (cls.find(u) == r && std::find(mates.begin(), mates.end(), u) == mates.end())
        mates.push_back(u);
    for (Index u : mates) {
      x = x + (nodes[u] - p);
      ++members;
    }
    nodes[first_new + k] = members > 0 ? x : p + height[k] * fm.n;
  }
  // Hexes at each new node.
  std::vector<std::vector<std::size_t>> hexes_at(made);
  for (std::size_t h = 0; h < res.hexes.size(); ++h)
    for (Index v : res.hexes[h])
      if (std::size_t(v) >= first_new) hexes_at[std::size_t(v) - first_new].push_back(h);
  auto worst = [&](std::size_t k) {
    double w = 2;
    for (std::size_t h : hexes_at[k]) w = std::min(w, hex_sj(nodes, res.hexes[h]));
    return w;
  };
  // Fuzzy placement on three mapped planes, node by node (sequential: deterministic).
  for (int sweep = 0; sweep < opt.placement_sweeps; ++sweep)
    for (std::size_t k = 0; k < made; ++k) {
      const Index id = Index(first_new + k);
      const Vec3 x0 = nodes[id];
      const Frame& fm = frame[k];
      // The faces of the node's hexes at it, as quads starting at the node.
      struct Virtual {
        std::array<Index, 4> q;     ///< corners, q[0] = the new node
        int plane = 0;              ///< plane index (0: t1-n, 1: t2-n, 2: t1-t2)
        fuzzy::ShapeTarget target;  ///< what the face should look like
      };
      std::vector<Virtual> virt;
      double mean_edge = 0;
      int edges = 0;
      for (std::size_t h : hexes_at[k]) {
        const Hex& hx = res.hexes[h];
        for (int i = 0; i < 6; ++i) {
          std::array<Index, 4> q;
          for (int c = 0; c < 4; ++c) q[c] = hx[kHexFaces[i][c]];
          const int at = position(q, id);
          if (at < 0) continue;
          std::rotate(q.begin(), q.begin() + at, q.end());
          mean_edge += norm(nodes[q[1]] - x0) + norm(nodes[q[3]] - x0);
          edges += 2;
          const Vec3 nq = cross(nodes[q[2]] - nodes[q[0]], nodes[q[3]] - nodes[q[1]]);
          // The plane whose normal is closest to the face's: t2 for (t1, n), t1 for (t2, n),
          // n for (t1, t2).
          const double a0 = std::fabs(dot(nq, fm.t2)), a1 = std::fabs(dot(nq, fm.t1)),
                       a2 = std::fabs(dot(nq, fm.n));
          Virtual vq;
          vq.q = q;
          vq.plane = a2 >= a0 && a2 >= a1 ? 2 : a0 >= a1 ? 0 : 1;
          const Vec3 c = 0.25 * (nodes[q[0]] + nodes[q[1]] + nodes[q[2]] + nodes[q[3]]);
          vq.target.size = fields.size(c);
          // Side faces (across the layer): height / width from the aspect field; faces of the
          // new front (tangent plane): square, size not weighted (a curved front shrinks them).
          vq.target.aspect = vq.plane == 2 ? 1.0 : fields.aspect(c);
          vq.target.weight_size = vq.plane != 2;
          virt.push_back(vq);
        }
      }
      if (edges == 0) continue;
      mean_edge /= edges;
      std::array<double, 3> sum{}, cnt{};
      for (int plane = 0; plane < 3; ++plane) {
        const int ax1 = plane == 0 ? 0 : plane == 1 ? 1 : 0;
        const int ax2 = plane == 2 ? 1 : 2;
        const Vec3 e1 = fm.axis(ax1), e2 = fm.axis(ax2);
        std::vector<const Virtual*> here;
        for (const Virtual& vq : virt)
          if (vq.plane == plane) here.push_back(&vq);
        if (here.empty()) continue;
        auto to2 = [&](Vec3 p) { return Vec2{dot(p - x0, e1), dot(p - x0, e2)}; };
        // Mapped quads with the width side S1 on the old front when there is one, oriented
        // counter-clockwise in the plane at the start position.
        struct Mapped {
          std::array<Vec2, 4> p;             ///< 2-D corners
          int node = 0;                      ///< which corner is the new node
          const fuzzy::ShapeTarget* target;  ///< its target
        };
        std::vector<Mapped> mq;
        for (const Virtual* vq : here) {
          Mapped m;
          std::array<Index, 4> q = vq->q;
          for (int c = 0; c < 4; ++c) m.p[c] = to2(nodes[q[c]]);
          double area = 0;
          for (int c = 0; c < 4; ++c) area += cross(m.p[c], m.p[(c + 1) % 4]);
          if (area < 0) {
            std::reverse(q.begin(), q.end());
            std::reverse(m.p.begin(), m.p.end());
          }
          int start = 0;  // S1 = an edge with both ends on the old front
          for (int c = 0; c < 4; ++c)
            if (std::size_t(q[c]) < first_new && std::size_t(q[(c + 1) % 4]) < first_new) {
              start = c;
              break;
            }
          std::rotate(m.p.begin(), m.p.begin() + start, m.p.end());
          std::rotate(q.begin(), q.begin() + start, q.end());
          m.node = position(Quad{q[0], q[1], q[2], q[3]}, id);
          m.target = &vq->target;
          mq.push_back(m);
        }
        const fuzzy::LocalFrame lf{Vec2{0, 0}, Vec2{opt.search_extent * mean_edge, 0},
                                   Vec2{0, opt.search_extent * mean_edge}};
        auto score = [&](Vec2 p) {
          double s = 1;
          for (const Mapped& m : mq) {
            std::array<Vec2, 4> c = m.p;
            c[m.node] = p;
            s *= fuzzy::quad_membership(c, *m.target);
            if (s <= 0) return 0.0;
          }
          return s;
        };
        auto feasible = [&](Vec2 p) {
          const Vec3 keep = nodes[id];
          nodes[id] = x0 + p.x * e1 + p.y * e2;
          const double w = worst(k);
          nodes[id] = keep;
          return w >= opt.min_sj;
        };
        const auto best = fuzzy::grid_search(lf, opt.grid, score, feasible);
        if (!best) continue;
        sum[ax1] += best->point.x;
        cnt[ax1] += 1;
        sum[ax2] += best->point.y;
        cnt[ax2] += 1;
      }
      Vec3 x = x0;
      for (int a = 0; a < 3; ++a)
        if (cnt[a] > 0) x = x + (sum[a] / cnt[a]) * fm.axis(a);
      const double before = worst(k);
      nodes[id] = x;
      if (worst(k) < std::min(before, opt.min_sj)) nodes[id] = x0;
    }
  // Validity of the layer.
  res.min_sj = 2;
  for (const Hex& h : res.hexes) res.min_sj = std::min(res.min_sj, hex_sj(nodes, h));
  if (res.min_sj < opt.min_sj)
    return refuse(fmt::format("a hex of the layer has scaled Jacobian {:.3g} < {:.3g}", res.min_sj,
                              opt.min_sj));
  // Every hex against the front as it stands (section 4's intersection check; overlap.hpp): the
  // old front, then the hexes before it in the layer, touching only where they share nodes. The
  // checks below see the new front only, not a hex that pokes through the old front or folds
  // onto a neighbour across a shared node.
  if (opt.check_overlap) {
    FrontGuard guard(nodes, faces);
    for (std::size_t h = 0; h < res.hexes.size(); ++h) {
      if (const auto c = guard.hex_conflicts(res.hexes[h]))
        return refuse(c->kind == HexConflict::Kind::Crosses
                          ? fmt::format("hex {} of the layer crosses the front face ({})", h,
                                        fmt::join(c->face, " "))
                          : fmt::format("hex {} of the layer holds front node {}", h, c->node));
      guard.add_hex(res.hexes[h]);
    }
  }
  if (const auto hit = find_self_intersection(nodes, res.front))
    return refuse(
        fmt::format("the new front intersects itself (faces {} and {})", hit->first, hit->second));
  double hexes_volume = 0;
  for (const Hex& h : res.hexes) {
    std::vector<Quad> bf(6);
    for (int i = 0; i < 6; ++i)
      bf[i] = {h[kHexFaces[i][0]], h[kHexFaces[i][1]], h[kHexFaces[i][2]], h[kHexFaces[i][3]]};
    hexes_volume += enclosed_volume(nodes, bf);
  }
  const double outer = enclosed_volume(nodes, faces), inner = enclosed_volume(nodes, res.front);
  if (!(inner > 0) || std::fabs(hexes_volume + inner - outer) > 1e-9 * std::fabs(outer))
    return refuse(
        fmt::format("the layer overlaps itself or the core (volumes {:.6g} + {:.6g} != "
                    "{:.6g})",
                    hexes_volume, inner, outer));
  res.new_nodes = made;
  for (std::size_t k = 0; k < made; ++k)
    res.height_dir.push_back(unit3(nodes[first_new + k] - nodes[base[k]]));
  res.ok = true;
  return res;
}

}  // namespace ila::front3d
