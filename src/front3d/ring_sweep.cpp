// Ring sweep (see ring_sweep.hpp): recognition of a periodic quad grid by walking face strips,
// the cross-section disk by 2-D ILA on the best-fit plane of one meridian, and the transport of
// the disk around the ring by fitted similarity transforms plus blended residuals.
#include "front3d/ring_sweep.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "front3d/similarity.hpp"
#include "front3d/surface_check.hpp"
#include "ila/domain.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/quality.hpp"

namespace ila::front3d {

namespace {

/// A face with the local edge index of its "-v" side: the face's edges, counter-clockwise from
/// outside, are -v (r), +u (r + 1), +v (r + 2), -u (r + 3), and corner r is its (u, v) origin.
struct Cell {
  Index face = kNone;  ///< front face
  int r = 0;           ///< local edge of the -v side
  bool operator==(const Cell& o) const { return face == o.face && r == o.r; }
};

/// The cell across the +u side (dir 0) or the +v side (dir 1) of c, or {kNone} on an open edge.
Cell step(const Front& fr, Cell c, int dir) {
  const int e = (c.r + 1 + dir) % 4;
  const Index g = fr.neighbour[c.face][e];
  if (g == kNone) return {};
  const int k = fr.neighbour_edge[c.face][e];
  // Entering across g's -u side (k = r_g + 3) or its -v side (k = r_g).
  return {g, dir == 0 ? (k + 1) % 4 : k};
}

/// Period of the walk from c along dir (steps until c again), 0 when it does not come back to
/// c with the same orientation within `limit` steps.
int period(const Front& fr, Cell c, int dir, std::size_t limit) {
  Cell x = c;
  for (std::size_t n = 1; n <= limit; ++n) {
    x = step(fr, x, dir);
    if (x.face == kNone) return 0;
    if (x.face == c.face) return x.r == c.r ? int(n) : 0;
  }
  return 0;
}

/// Best-fit plane of points: centroid and an orthonormal basis (e1, e2) of the plane.
struct Plane {
  Vec3 origin;          ///< centroid of the points
  Vec3 e1;              ///< first in-plane axis (largest spread)
  Vec3 e2;              ///< second in-plane axis
  double flatness = 0;  ///< smallest / total variance of the points (0 = exactly planar)
  /// Coordinates of p in the plane.
  Vec2 to2d(Vec3 p) const { return {dot(p - origin, e1), dot(p - origin, e2)}; }
  /// The point of the plane with coordinates q.
  Vec3 to3d(Vec2 q) const { return origin + q.x * e1 + q.y * e2; }
};

Plane best_fit_plane(const std::vector<Vec3>& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Vec3& x : p) c += Eigen::Vector3d(x.x, x.y, x.z);
  c /= double(p.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& x : p) {
    const Eigen::Vector3d d = Eigen::Vector3d(x.x, x.y, x.z) - c;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);  // eigenvalues ascending
  const Eigen::Vector3d a = es.eigenvectors().col(2), b = es.eigenvectors().col(1);
  Plane pl;
  pl.origin = {c.x(), c.y(), c.z()};
  pl.e1 = {a.x(), a.y(), a.z()};
  pl.e2 = {b.x(), b.y(), b.z()};
  const double total = es.eigenvalues().sum();
  pl.flatness = total > 0 ? std::max(0.0, es.eigenvalues()(0)) / total : 0;
  return pl;
}

/// Mean length of the loop's edges (closed).
double mean_loop_edge(const std::vector<Vec3>& p) {
  double s = 0;
  for (std::size_t j = 0; j < p.size(); ++j) s += norm(p[(j + 1) % p.size()] - p[j]);
  return s / double(p.size());
}

}  // namespace

RingSearch find_ring_sweep(const Front& fr) {
  RingSearch out;
  const std::size_t nf = fr.faces.size();
  if (nf == 0 || fr.shells != 1) {
    out.reason = "not one shell";
    return out;
  }
  // A periodic quad grid has as many nodes as faces (Euler characteristic 0, genus 1).
  std::vector<char> used(fr.nodes.size(), 0);
  std::size_t nv = 0;
  for (const Quad& q : fr.faces)
    for (Index v : q) nv += used[v] ? 0 : (used[v] = 1);
  if (nv != nf) {
    out.reason = fmt::format("not a ring: Euler characteristic {}, a ring (torus) has 0",
                             long(nv) - long(nf));
    return out;
  }
  out.genus_one = true;
  const Cell origin{0, 0};
  const int mu = period(fr, origin, 0, nf), mv = period(fr, origin, 1, nf);
  if (mu == 0 || mv == 0 || std::size_t(mu) * std::size_t(mv) != nf) {
    out.reason =
        "not a ring of structured slices (the face strips do not close into a "
        "periodic grid)";
    return out;
  }
  // grid[b * mu + a]: the cell a steps along u and b along v from the origin.
  std::vector<Cell> grid(nf);
  std::vector<char> seen(nf, 0);
  Cell row = origin;
  for (int b = 0; b < mv; ++b) {
    Cell c = row;
    for (int a = 0; a < mu; ++a) {
      if (c.face == kNone || seen[c.face]) {
        out.reason = "not a ring of structured slices (a face strip runs into itself)";
        return out;
      }
      seen[c.face] = 1;
      grid[std::size_t(b) * mu + a] = c;
      c = step(fr, c, 0);
    }
    if (!(c == row)) {
      out.reason = "not a ring of structured slices (face strips of different lengths)";
      return out;
    }
    row = step(fr, row, 1);
  }
  auto cell = [&](int a, int b) { return grid[std::size_t((b % mv + mv) % mv) * mu + (a % mu)]; };
  auto node = [&](int a, int b) {
    const Cell c = cell(a, b);
    return fr.faces[c.face][c.r];
  };
  // Consistency: +v steps land on the next row, and the grid's corners are shared as a grid's.
  std::vector<char> node_seen(fr.nodes.size(), 0);
  for (int b = 0; b < mv; ++b)
    for (int a = 0; a < mu; ++a) {
      const Cell c = cell(a, b);
      const Quad& q = fr.faces[c.face];
      if (!(step(fr, c, 1) == cell(a, b + 1)) || q[(c.r + 1) % 4] != node(a + 1, b) ||
          q[(c.r + 3) % 4] != node(a, b + 1) || node_seen[q[c.r]]) {
        out.reason = "not a ring of structured slices (a node is not of valence 4)";
        return out;
      }
      node_seen[q[c.r]] = 1;
    }
  out.structured = true;
  // The two edge families: loops along u (fixed b) and loops along v (fixed a).
  for (int family = 0; family < 2; ++family) {
    const int n = family == 0 ? mv : mu, m = family == 0 ? mu : mv;
    RingPlan p;
    p.forward = family == 0;
    p.meridian.assign(std::size_t(n), std::vector<Index>(std::size_t(m)));
    p.face.assign(std::size_t(n), std::vector<Index>(std::size_t(m)));
    for (int s = 0; s < n; ++s)
      for (int j = 0; j < m; ++j) {
        const int a = family == 0 ? j : s, b = family == 0 ? s : j;
        p.meridian[s][j] = node(a, b);
        p.face[s][j] = cell(a, b).face;
      }
    if (n < 3 || m < 4 || m % 2 != 0) {
      if (out.reason.empty() || m % 2 == 0)
        out.reason = fmt::format(
            "a ring of {} slices whose meridians have {} edges (needs >= 3 slices and an even "
            "number >= 4 of edges per meridian)",
            n, m);
      continue;
    }
    out.plans.push_back(std::move(p));
  }
  // Likelier meridians first: the family with the shorter loops (a tube around a hole).
  auto loop_length = [&](const RingPlan& p) {
    double s = 0;
    for (const auto& loop : p.meridian) {
      std::vector<Vec3> x;
      for (Index v : loop) x.push_back(fr.nodes[v]);
      s += mean_loop_edge(x) * double(x.size());
    }
    return s / double(p.meridian.size());
  };
  if (out.plans.size() == 2 && loop_length(out.plans[1]) < loop_length(out.plans[0]))
    std::swap(out.plans[0], out.plans[1]);
  return out;
}

namespace {

/// The ring sweep with the cross-section at meridian `start` (the ring renumbered from there),
/// meshed at size_factor x the meridian's mean edge.
RingHexes sweep_from(const Front& fr, const RingPlan& given, int start, double size_factor,
                     const RingSweepOptions& o, Index first_new) {
  RingHexes out;
  const int n = int(given.meridian.size()), m = int(given.meridian[0].size());
  auto loop_at = [&](int s) {
    std::vector<Vec3> x;
    for (Index v : given.meridian[s]) x.push_back(fr.nodes[v]);
    return x;
  };
  RingPlan plan = given;
  std::rotate(plan.meridian.begin(), plan.meridian.begin() + start, plan.meridian.end());
  std::rotate(plan.face.begin(), plan.face.begin() + start, plan.face.end());
  const std::vector<Vec3> loop0 = loop_at(start);
  const Plane pl = best_fit_plane(loop0);
  std::vector<Vec2> p2(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) p2[j] = pl.to2d(loop0[j]);
  // The 2-D domain: counter-clockwise, so the loop order j is reversed when it runs clockwise.
  const bool reversed = signed_area(p2) < 0;
  Domain2D dom;
  dom.source = "ring cross-section";
  dom.loops.resize(1);
  std::vector<int> j_of(static_cast<std::size_t>(m));  // domain point -> j
  for (int i = 0; i < m; ++i) {
    j_of[i] = reversed ? m - 1 - i : i;
    dom.loops[0].points.push_back(p2[j_of[i]]);
    dom.loops[0].curve_tags.push_back(1);
  }
  Box box{{INFINITY, INFINITY, 0}, {-INFINITY, -INFINITY, 0}};
  for (const Vec2& q : p2) {
    box.lo = {std::min(box.lo.x, q.x), std::min(box.lo.y, q.y), 0};
    box.hi = {std::max(box.hi.x, q.x), std::max(box.hi.y, q.y), 0};
  }
  Mesh disk;
  try {
    disk =
        mesh_quad(dom, Fields::constant(size_factor * mean_loop_edge(loop0), box, 2), o.quad).mesh;
  } catch (const std::runtime_error& e) {
    out.why = fmt::format("the ring's cross-section cannot be meshed: {}", e.what());
    return out;
  }
  // Disk nodes: loop nodes (by their exact coordinates; the 2-D mesher never moves them) and
  // interior nodes numbered 0..ni-1.
  std::map<std::pair<double, double>, int> j_at;
  for (int j = 0; j < m; ++j) j_at[{p2[j].x, p2[j].y}] = j;
  std::vector<int> dj(disk.nodes.size(), -1), di(disk.nodes.size(), -1);
  std::vector<Vec2> inner;
  std::vector<char> hit(std::size_t(m), 0);
  std::vector<char> in_use(disk.nodes.size(), 0);
  for (const Quad& q : disk.quads)
    for (Index v : q) in_use[v] = 1;
  for (std::size_t v = 0; v < disk.nodes.size(); ++v) {
    if (!in_use[v]) continue;
    const auto it = j_at.find({disk.nodes[v].x, disk.nodes[v].y});
    if (it != j_at.end() && !hit[it->second]) {
      dj[v] = it->second;
      hit[it->second] = 1;
    } else {
      di[v] = int(inner.size());
      inner.push_back(xy(disk.nodes[v]));
    }
  }
  // ... and its boundary is exactly the loop's m edges (a 2-D closure that split a boundary
  // segment would leave a node of the side faces that is no input node).
  std::map<std::pair<Index, Index>, int> edge_use;
  for (const Quad& q : disk.quads)
    for (int i = 0; i < 4; ++i) ++edge_use[std::minmax(q[i], q[(i + 1) % 4])];
  int boundary_edges = 0;
  bool on_loop = true;
  for (const auto& [e, k] : edge_use)
    if (k == 1) {
      ++boundary_edges;
      const int a = dj[e.first], b = dj[e.second];
      on_loop = on_loop && a >= 0 && b >= 0 && ((a + 1) % m == b || (b + 1) % m == a);
    }
  if (std::count(hit.begin(), hit.end(), 1) != m || boundary_edges != m || !on_loop) {
    out.why = "the cross-section mesh does not keep the meridian's nodes as its boundary";
    return out;
  }
  // Interior node u at meridian s: T_s(X_u) + sum_j w_uj r_sj, T_s the similarity fitted from
  // the projected loop 0 to loop s and r_sj its residuals (inverse-distance weights, power 2).
  const std::size_t ni = inner.size();
  std::vector<Vec3> ref(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) ref[j] = pl.to3d(p2[j]);
  std::vector<double> w(ni * std::size_t(m));
  for (std::size_t u = 0; u < ni; ++u) {
    double sum = 0;
    for (int j = 0; j < m; ++j) {
      const Vec2 d = inner[u] - p2[j];
      sum += w[u * m + j] = 1.0 / std::max(dot(d, d), 1e-300);
    }
    for (int j = 0; j < m; ++j) w[u * m + j] /= sum;
  }
  const Index base = first_new;
  out.nodes.resize(std::size_t(n) * ni);
  for (int s = 0; s < n; ++s) {
    std::vector<Vec3> q(static_cast<std::size_t>(m));
    for (int j = 0; j < m; ++j) q[j] = fr.nodes[plan.meridian[s][j]];
    const Similarity t = fit_similarity(ref, q);
    std::vector<Vec3> res(static_cast<std::size_t>(m));
    for (int j = 0; j < m; ++j) res[j] = q[j] - t(ref[j]);
    for (std::size_t u = 0; u < ni; ++u) {
      Vec3 x = t(pl.to3d(inner[u]));
      for (int j = 0; j < m; ++j) x = x + w[u * m + j] * res[j];
      out.nodes[std::size_t(s) * ni + u] = x;
    }
  }
  auto id = [&](int s, Index v) {
    return dj[v] >= 0 ? plan.meridian[s][dj[v]] : base + Index(std::size_t(s) * ni + di[v]);
  };
  auto at = [&](int s, Index v) {
    const Index i = id(s, v);
    return i < base ? fr.nodes[i] : out.nodes[std::size_t(i - base)];
  };
  // Orientation: a disk quad's boundary edges must run with increasing j when the faces list
  // the loops forward (then the hex side (0 1 5 4) is the input face as given), else against.
  std::vector<Quad> quads = disk.quads;
  if (reversed == plan.forward)
    for (Quad& q : quads) std::swap(q[1], q[3]);
  out.disk_quads = quads.size();
  // The meridian test: the disk of a meridian lies inside the solid, that of a longitude (a loop
  // around the hole) does not.
  const std::size_t tests = std::min<std::size_t>(quads.size(), std::size_t(o.min_inside_tests));
  for (std::size_t k = 0; k < tests; ++k) {
    const Quad& q = quads[k * quads.size() / tests];
    const Vec3 c = 0.25 * (at(0, q[0]) + at(0, q[1]) + at(0, q[2]) + at(0, q[3]));
    if (!point_inside(c, fr.nodes, fr.faces)) {
      out.why = "the loops are not meridians (their disk leaves the solid)";
      out.not_meridians = true;
      return out;
    }
  }
  for (int s = 0; s < n; ++s) {
    const int t = (s + 1) % n;
    for (const Quad& q : quads) {
      RingHex rh;
      rh.slice = s;
      for (int i = 0; i < 4; ++i) {
        rh.hex[i] = id(s, q[i]);
        rh.hex[i + 4] = id(t, q[i]);
        const Index a = q[i], b = q[(i + 1) % 4];
        if (rh.face == kNone && dj[a] >= 0 && dj[b] >= 0) {
          const int ja = dj[a], jb = dj[b];
          if ((ja + 1) % m == jb) rh.face = plan.face[s][ja];
          if ((jb + 1) % m == ja) rh.face = plan.face[s][jb];
        }
      }
      out.hexes.push_back(rh);
    }
  }
  return out;
}

/// Worst and mean scaled Jacobian of the hexes of a ring sweep.
std::pair<double, double> ring_quality(const Front& fr, const RingHexes& r, Index first_new) {
  double lo = INFINITY, sum = 0;
  for (const RingHex& h : r.hexes) {
    HexCorners x;
    for (int i = 0; i < 8; ++i)
      x[i] = h.hex[i] < first_new ? fr.nodes[h.hex[i]] : r.nodes[std::size_t(h.hex[i] - first_new)];
    const double sj = hex_scaled_jacobian(x);
    lo = std::min(lo, sj);
    sum += sj;
  }
  return {lo, sum / double(std::max<std::size_t>(1, r.hexes.size()))};
}

}  // namespace

RingHexes ring_sweep_hexes(const Front& fr, const RingPlan& plan, const RingSweepOptions& o,
                           Index first_new) {
  // Where to cut: the flattest meridian (a perturbed ring's loops are not planar; the flattest
  // projects best) and cross_sections - 1 more spread around the ring, each meshed at every
  // size factor. Even on an exact solid of revolution the cuts differ: the 2-D front starts
  // from another place of the projected loop. The cross-section serves the whole ring, so it
  // is chosen by the hexes: the best worst scaled Jacobian, except that the coarsest sweep whose
  // worst is within coarser_tolerance of it is taken (then the better worst, then the better
  // mean, then the first tried).
  const int n = int(plan.meridian.size());
  std::vector<int> starts;
  double flattest = INFINITY;
  for (int s = 0; s < n; ++s) {
    std::vector<Vec3> x;
    for (Index v : plan.meridian[s]) x.push_back(fr.nodes[v]);
    const double f = best_fit_plane(x).flatness;
    if (f < flattest - 1e-12) {
      flattest = f;
      starts.assign(1, s);
    }
  }
  const int more = std::max(0, o.cross_sections - 1);
  for (int k = 0; k < more; ++k) {
    const int s = (starts[0] + (k + 1) * n / (more + 1)) % n;
    if (std::find(starts.begin(), starts.end(), s) == starts.end()) starts.push_back(s);
  }
  std::vector<RingHexes> tried;
  std::vector<std::pair<double, double>> quality;  // worst, mean scaled Jacobian
  std::string why;
  for (int s : starts)
    for (double factor : o.size_factors) {
      RingHexes r = sweep_from(fr, plan, s, factor, o, first_new);
      if (r.not_meridians) return r;
      if (!r.why.empty()) {
        if (why.empty()) why = r.why;
        continue;
      }
      quality.push_back(ring_quality(fr, r, first_new));
      tried.push_back(std::move(r));
    }
  if (tried.empty()) {
    RingHexes none;
    none.why = why;
    return none;
  }
  double top = -INFINITY;
  for (const auto& q : quality) top = std::max(top, q.first);
  std::size_t pick = tried.size();
  for (std::size_t k = 0; k < tried.size(); ++k) {
    if (quality[k].first < top - o.coarser_tolerance) continue;
    if (pick == tried.size() || tried[k].hexes.size() < tried[pick].hexes.size() ||
        (tried[k].hexes.size() == tried[pick].hexes.size() && quality[k] > quality[pick]))
      pick = k;
  }
  return std::move(tried[pick]);
}

}  // namespace ila::front3d
