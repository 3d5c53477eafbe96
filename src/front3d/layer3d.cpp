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
#include "front3d/place3d.hpp"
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

Vec3 unit3(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : Vec3{};
}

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
  std::vector<NodeFrame> frame(made);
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
    NodeFrame& fm = frame[k];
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
  std::vector<std::vector<const Hex*>> hexes_at(made);
  for (const Hex& h : res.hexes)
    for (Index v : h)
      if (std::size_t(v) >= first_new) hexes_at[std::size_t(v) - first_new].push_back(&h);
  // Fuzzy placement on three mapped planes, node by node (sequential: deterministic).
  const PlaneSearch search{opt.grid, opt.search_extent, opt.min_sj};
  for (int sweep = 0; sweep < opt.placement_sweeps; ++sweep)
    for (std::size_t k = 0; k < made; ++k)
      place_on_planes(nodes, Index(first_new + k), frame[k], hexes_at[k], fields, first_new,
                      search);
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
