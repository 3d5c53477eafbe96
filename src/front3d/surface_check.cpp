// Input validation of `ila hex` (see surface_check.hpp). Every failure is one InputError line.
#include "front3d/surface_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

#include "front3d/front.hpp"
#include "geometry/point_inside.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/quality.hpp"

namespace ila::front3d {

namespace {

/// Axis-aligned bounding box of some points.
struct Bounds {
  Vec3 lo{INFINITY, INFINITY, INFINITY};     ///< minimum corner
  Vec3 hi{-INFINITY, -INFINITY, -INFINITY};  ///< maximum corner
  /// Grow the box to contain p.
  void add(Vec3 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  /// Do the boxes overlap, up to eps?
  bool overlaps(const Bounds& o, double eps) const {
    return lo.x <= o.hi.x + eps && o.lo.x <= hi.x + eps && lo.y <= o.hi.y + eps &&
           o.lo.y <= hi.y + eps && lo.z <= o.hi.z + eps && o.lo.z <= hi.z + eps;
  }
};

/// The two triangles of a quad, split along the diagonal 0-2.
std::array<std::array<Vec3, 3>, 2> quad_triangles(const std::vector<Vec3>& x, const Quad& q) {
  return {{{x[q[0]], x[q[1]], x[q[2]]}, {x[q[0]], x[q[2]], x[q[3]]}}};
}

/// Does point p (in the triangle's plane) lie in triangle t, with tolerance eps (barycentric
/// coordinates through areas along the normal n)?
bool in_triangle(Vec3 p, const std::array<Vec3, 3>& t, Vec3 n, double eps) {
  const double nn = norm(n);
  for (int i = 0; i < 3; ++i) {
    const Vec3 a = t[i], b = t[(i + 1) % 3];
    // Signed distance of p from edge a-b inside the plane (positive inside).
    const double d = dot(cross(b - a, p - a), n) / (nn * std::max(norm(b - a), 1e-300));
    if (d < -eps) return false;
  }
  return true;
}

/// Do coplanar segments [p, q] and [r, s] meet (n: normal of their plane)?
bool coplanar_segments_meet(Vec3 p, Vec3 q, Vec3 r, Vec3 s, Vec3 n, double eps) {
  const double o1 = dot(cross(q - p, r - p), n), o2 = dot(cross(q - p, s - p), n);
  const double o3 = dot(cross(s - r, p - r), n), o4 = dot(cross(s - r, q - r), n);
  const double tol = eps * norm(n) * std::max(norm(q - p), norm(s - r));
  if (std::fabs(o1) <= tol && std::fabs(o2) <= tol && std::fabs(o3) <= tol &&
      std::fabs(o4) <= tol) {
    // Collinear: the segments meet when their intervals along the line overlap.
    const Vec3 d = q - p;
    const double dd = dot(d, d), t1 = dot(r - p, d) / dd, t2 = dot(s - p, d) / dd;
    const double te = eps / std::sqrt(dd);
    return std::max(t1, t2) >= -te && std::min(t1, t2) <= 1 + te;
  }
  return ((o1 <= tol && o2 >= -tol) || (o1 >= -tol && o2 <= tol)) &&
         ((o3 <= tol && o4 >= -tol) || (o3 >= -tol && o4 <= tol));
}

/// Does segment [p, q], lying in the plane of triangle t (normal n), meet t?
bool coplanar_segment_meets(Vec3 p, Vec3 q, const std::array<Vec3, 3>& t, Vec3 n, double eps) {
  if (in_triangle(p, t, n, eps) || in_triangle(q, t, n, eps)) return true;
  for (int j = 0; j < 3; ++j)
    if (coplanar_segments_meet(p, q, t[j], t[(j + 1) % 3], n, eps)) return true;
  return false;
}

/// Does segment [p, q] meet triangle t (with its normal n and plane distances dp, dq)?
bool segment_meets(Vec3 p, Vec3 q, double dp, double dq, const std::array<Vec3, 3>& t, Vec3 n,
                   double eps) {
  if ((dp > eps && dq > eps) || (dp < -eps && dq < -eps)) return false;
  // In the plane (within eps): the crossing point below would be ill-conditioned.
  if (std::fabs(dp) <= eps && std::fabs(dq) <= eps) return coplanar_segment_meets(p, q, t, n, eps);
  const double den = dp - dq;
  const Vec3 x = std::fabs(den) > 0 ? p + (dp / den) * (q - p) : p;
  return in_triangle(x, t, n, eps);
}

/// Overlap of coplanar triangles (n: normal of b; a's edges against b, then containment).
bool coplanar_overlap(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b, Vec3 n,
                      double eps) {
  for (int i = 0; i < 3; ++i)
    if (coplanar_segment_meets(a[i], a[(i + 1) % 3], b, n, eps)) return true;
  const Vec3 na = cross(a[1] - a[0], a[2] - a[0]);
  return in_triangle(b[0], a, dot(na, n) >= 0 ? n : -1.0 * n, eps);
}

}  // namespace

bool triangles_intersect(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b, double eps) {
  const Vec3 na = cross(a[1] - a[0], a[2] - a[0]);
  const Vec3 nb = cross(b[1] - b[0], b[2] - b[0]);
  const double la = norm(na), lb = norm(nb);
  if (!(la > 0) || !(lb > 0)) return false;  // degenerate triangles are reported elsewhere
  double da[3], db[3];
  for (int i = 0; i < 3; ++i) {
    da[i] = dot(nb, a[i] - b[0]) / lb;  // distance of a's corners from b's plane
    db[i] = dot(na, b[i] - a[0]) / la;
  }
  auto one_side = [eps](const double* d) {
    return (d[0] > eps && d[1] > eps && d[2] > eps) || (d[0] < -eps && d[1] < -eps && d[2] < -eps);
  };
  if (one_side(da) || one_side(db)) return false;
  if (std::fabs(da[0]) <= eps && std::fabs(da[1]) <= eps && std::fabs(da[2]) <= eps)
    return coplanar_overlap(a, b, nb, eps);
  // Not coplanar: the intersection segment ends on edges of a crossing b or edges of b
  // crossing a, so the six segment-triangle tests find every intersection.
  for (int i = 0; i < 3; ++i) {
    if (segment_meets(a[i], a[(i + 1) % 3], da[i], da[(i + 1) % 3], b, nb, eps)) return true;
    if (segment_meets(b[i], b[(i + 1) % 3], db[i], db[(i + 1) % 3], a, na, eps)) return true;
  }
  return false;
}

std::optional<std::pair<Index, Index>> find_self_intersection(const std::vector<Vec3>& nodes,
                                                              const std::vector<Quad>& quads) {
  if (quads.size() < 2) return std::nullopt;
  Bounds all;
  std::vector<Bounds> box(quads.size());
  double edge_sum = 0;
  for (std::size_t f = 0; f < quads.size(); ++f) {
    for (int i = 0; i < 4; ++i) {
      box[f].add(nodes[quads[f][i]]);
      edge_sum += norm(nodes[quads[f][(i + 1) % 4]] - nodes[quads[f][i]]);
    }
    all.add(box[f].lo);
    all.add(box[f].hi);
  }
  const Vec3 ext = all.hi - all.lo;
  const double scale = std::max({ext.x, ext.y, ext.z, 1e-300});
  const double eps = 1e-10 * scale;
  // Bucket grid: cells about twice the mean edge, at most 256 per axis.
  const double cell = std::max(2 * edge_sum / double(4 * quads.size()), scale / 256);
  auto cell_of = [&](double v, double lo) {
    return static_cast<std::int64_t>(std::floor((v - lo) / cell));
  };
  std::unordered_map<std::uint64_t, std::vector<Index>> grid;
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (std::uint64_t(i) << 42) ^ (std::uint64_t(j) << 21) ^ std::uint64_t(k);
  };
  for (std::size_t f = 0; f < quads.size(); ++f)
    for (auto i = cell_of(box[f].lo.x - eps, all.lo.x); i <= cell_of(box[f].hi.x + eps, all.lo.x);
         ++i)
      for (auto j = cell_of(box[f].lo.y - eps, all.lo.y); j <= cell_of(box[f].hi.y + eps, all.lo.y);
           ++j)
        for (auto k = cell_of(box[f].lo.z - eps, all.lo.z);
             k <= cell_of(box[f].hi.z + eps, all.lo.z); ++k)
          grid[key(i, j, k)].push_back(Index(f));
  std::vector<std::pair<Index, Index>> candidates;
  for (const auto& [k, list] : grid)
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b)
        if (box[list[a]].overlaps(box[list[b]], eps))
          candidates.emplace_back(std::min(list[a], list[b]), std::max(list[a], list[b]));
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  // Triangles (0,1,2) and (0,2,3) of each quad. Quads sharing nodes are tested only on the
  // triangle pairs that share no node (this still sees a quad folded onto its neighbour).
  static constexpr int kTri[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& [f, g] : candidates) {
    const auto tf = quad_triangles(nodes, quads[f]), tg = quad_triangles(nodes, quads[g]);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        bool shared = false;
        for (int i : kTri[a])
          for (int j : kTri[b]) shared = shared || quads[f][i] == quads[g][j];
        if (!shared && triangles_intersect(tf[a], tg[b], eps)) return std::make_pair(f, g);
      }
  }
  return std::nullopt;
}

Index find_degenerate_quad(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads,
                           double scale) {
  for (std::size_t f = 0; f < quads.size(); ++f) {
    const Quad& q = quads[f];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (q[i] == q[j]) return Index(f);
    for (int i = 0; i < 4; ++i)
      if (!(norm(nodes[q[(i + 1) % 4]] - nodes[q[i]]) > 1e-12 * scale)) return Index(f);
    const double area = 0.5 * norm(cross(nodes[q[2]] - nodes[q[0]], nodes[q[3]] - nodes[q[1]]));
    if (!(area > 1e-12 * scale * scale)) return Index(f);
  }
  return kNone;
}

std::size_t make_coherent(std::vector<Quad>& quads) {
  // Each undirected edge with the (at most two, the surface is manifold here) faces using it and
  // the direction each runs it in.
  struct Use {
    Index face;
    bool forward;  ///< runs the edge from its lower to its higher node
  };
  std::map<std::pair<Index, Index>, std::vector<Use>> edges;
  for (std::size_t f = 0; f < quads.size(); ++f)
    for (int i = 0; i < 4; ++i) {
      const Index a = quads[f][i], b = quads[f][(i + 1) % 4];
      edges[{std::min(a, b), std::max(a, b)}].push_back({Index(f), a < b});
    }
  std::vector<std::vector<std::pair<Index, bool>>> next(quads.size());  // (face, same direction)
  for (const auto& [e, uses] : edges)
    if (uses.size() == 2) {
      const bool same = uses[0].forward == uses[1].forward;
      next[uses[0].face].push_back({uses[1].face, same});
      next[uses[1].face].push_back({uses[0].face, same});
    }
  // Breadth-first over each sheet: a neighbour running a shared edge the same way must be
  // flipped relative to its parent.
  std::vector<int> flip(quads.size(), -1);
  std::size_t flipped = 0;
  for (std::size_t root = 0; root < quads.size(); ++root) {
    if (flip[root] >= 0) continue;
    flip[root] = 0;
    std::vector<Index> queue{Index(root)};
    std::size_t against = 0;  // quads of the sheet disagreeing with the root
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const Index f = queue[k];
      for (const auto& [g, same] : next[f]) {
        const int want = flip[f] ^ int(same);
        if (flip[g] < 0) {
          flip[g] = want;
          against += std::size_t(want);
          queue.push_back(g);
        } else if (flip[g] != want) {
          throw InputError(fmt::format(
              "surface is not orientable: quads {} and {} cannot be oriented consistently", f, g));
        }
      }
    }
    // The majority's orientation wins (fewest quads changed; a tie keeps the root's).
    if (2 * against > queue.size())
      for (Index f : queue) flip[f] ^= 1;
  }
  for (std::size_t f = 0; f < quads.size(); ++f)
    if (flip[f] == 1) {
      std::swap(quads[f][1], quads[f][3]);
      ++flipped;
    }
  return flipped;
}

}  // namespace ila::front3d

namespace ila {

std::size_t prepare_hex_surface(Mesh& s, const std::function<void(const std::string&)>& warn) {
  using namespace front3d;
  if (!s.hexes.empty()) throw InputError("is a hex mesh, not a closed quad surface");
  if (s.quads.empty()) throw InputError("has no quads: a closed all-quad surface is needed");
  for (const Quad& q : s.quads)
    for (Index v : q)
      if (v < 0 || std::size_t(v) >= s.nodes.size())
        throw InputError(fmt::format("a quad uses node {} of {}", v, s.nodes.size()));
  s.normalise_tags();
  Bounds all;
  for (const Quad& q : s.quads)
    for (Index v : q) all.add(s.nodes[v]);
  const Vec3 ext = all.hi - all.lo;
  const double scale = std::max({ext.x, ext.y, ext.z});
  if (!(scale > 0) || !std::isfinite(scale))
    throw InputError("surface has no extent (all nodes coincide or are not finite)");
  if (const Index d = find_degenerate_quad(s.nodes, s.quads, scale); d != kNone)
    throw InputError(
        fmt::format("quad {} is degenerate (repeated node, zero edge or zero area)", d));
  const SurfaceTopology t = surface_topology(s.nodes, s.quads);
  if (t.open_edges > 0)
    throw InputError(
        fmt::format("surface is not closed: {} edges are used by one quad only", t.open_edges));
  if (t.nonmanifold_edges > 0)
    throw InputError(fmt::format(
        "surface is not manifold: {} edges are used by more than two quads", t.nonmanifold_edges));
  if (t.nonmanifold_vertices > 0)
    throw InputError(fmt::format("surface is not manifold: {} vertices where separate sheets touch",
                                 t.nonmanifold_vertices));
  std::size_t flipped = 0;
  if (t.misoriented_edges > 0) {
    // Surfaces assembled from patches meshed one by one (Gmsh orients each surface by its own
    // normal) run some edges twice the same way: make every connected sheet coherent with its
    // majority; the outward step below then fixes the sign of each shell.
    flipped = make_coherent(s.quads);
    if (warn)
      warn(fmt::format("surface orientation made consistent: {} of {} quads flipped", flipped,
                       s.quads.size()));
  }
  if (!t.even())
    throw InputError(fmt::format(
        "surface has an odd number of quads ({}); a closed quad surface bounds an all-hex mesh "
        "only with an even number",
        t.faces));
  if (const auto hit = find_self_intersection(s.nodes, s.quads))
    throw InputError(
        fmt::format("surface intersects itself: quads {} and {} cross", hit->first, hit->second));
  // Orientation: a shell inside an odd number of other shells bounds a cavity and must enclose
  // a negative volume; the others a positive one. Wrong shells are flipped.
  const Front fr = build_front(s.nodes, s.quads);
  std::vector<std::vector<Quad>> shells(std::size_t(fr.shells));
  for (std::size_t f = 0; f < s.quads.size(); ++f) shells[fr.shell[f]].push_back(s.quads[f]);
  std::size_t outward = 0;
  const std::vector<int> depth = geom::nesting_depths(s.nodes, shells);
  for (int a = 0; a < fr.shells; ++a) {
    const double vol = enclosed_volume(s.nodes, shells[a]);
    if ((vol > 0) == (depth[a] % 2 == 0)) continue;
    for (std::size_t f = 0; f < s.quads.size(); ++f)
      if (fr.shell[f] == a) {
        std::swap(s.quads[f][1], s.quads[f][3]);
        ++outward;
      }
  }
  if (outward > 0 && warn)
    warn(fmt::format("surface faces inwards: {} of {} quads flipped to face outwards", outward,
                     s.quads.size()));
  return flipped + outward;
}

}  // namespace ila
