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

#include "front3d/patterns.hpp"
#include "front3d/similarity.hpp"
#include "front3d/surface_check.hpp"
#include "geometry/point_inside.hpp"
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

/// The ring search on a front of one shell (find_ring_sweep's first step).
RingSearch find_one_ring(const Front& fr) {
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
    for (int s = 0; s < n; ++s)
      for (int j = 0; j < m; ++j) {
        const int a = family == 0 ? j : s, b = family == 0 ? s : j;
        p.meridian[s][j] = node(a, b);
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

/// Largest distance of a cavity's meridian from the plane of the outer meridian it is paired
/// with, over the outer meridian's mean edge, for the pairing to hold (exact revolutions: 0).
constexpr double kHolePlaneTolerance = 0.25;

}  // namespace

RingSearch find_ring_sweep(const Front& fr) {
  if (fr.shells <= 1) return find_one_ring(fr);
  // Several shells: each must be a ring; the outer one's meridians give the slices, and each
  // cavity's meridian loops are paired with them by their planes (offset and direction around
  // the ring chosen to put every cavity meridian nearest its outer meridian's plane).
  RingSearch out;
  std::vector<RingSearch> per(std::size_t(fr.shells));
  int outer = -1;
  for (int sh = 0; sh < fr.shells; ++sh) {
    std::vector<Quad> q;
    for (Index f : shell_faces(fr, sh)) q.push_back(fr.faces[f]);
    per[std::size_t(sh)] = find_one_ring(build_front(fr.nodes, q));
    if (per[std::size_t(sh)].plans.empty()) {
      out.reason =
          fmt::format("shell {} of {}: {}", sh + 1, fr.shells, per[std::size_t(sh)].reason);
      return out;
    }
    if (enclosed_volume(fr.nodes, q) > 0) {
      if (outer >= 0) {
        out.reason = "two outer shells";
        return out;
      }
      outer = sh;
    }
  }
  if (outer < 0) {
    out.reason = "no outer shell";
    return out;
  }
  out.genus_one = true;
  out.structured = true;
  for (const RingPlan& base : per[std::size_t(outer)].plans) {
    const std::size_t n = base.meridian.size();
    std::vector<Plane> plane(n);
    std::vector<Vec3> normal(n);
    std::vector<double> edge(n);
    for (std::size_t s = 0; s < n; ++s) {
      std::vector<Vec3> x;
      for (Index v : base.meridian[s]) x.push_back(fr.nodes[v]);
      plane[s] = best_fit_plane(x);
      normal[s] = cross(plane[s].e1, plane[s].e2);
      edge[s] = mean_loop_edge(x);
    }
    // The cavity meridian paired with outer meridian s, for an offset and a direction.
    auto paired = [n](std::size_t off, int dir, std::size_t s) {
      return dir > 0 ? (off + s) % n : (off + n - s % n) % n;
    };
    RingPlan p = base;
    for (int sh = 0; sh < fr.shells && p.holes.size() + 1 < std::size_t(fr.shells); ++sh) {
      if (sh == outer) continue;
      double best = kHolePlaneTolerance;
      std::vector<std::vector<Index>> pick;
      for (const RingPlan& c : per[std::size_t(sh)].plans) {
        if (c.meridian.size() != n) continue;
        for (int dir : {1, -1})
          for (std::size_t off = 0; off < n; ++off) {
            double worst = 0;
            for (std::size_t s = 0; s < n && worst < best; ++s)
              for (Index v : c.meridian[paired(off, dir, s)])
                worst = std::max(worst,
                                 std::abs(dot(fr.nodes[v] - plane[s].origin, normal[s])) / edge[s]);
            if (worst < best) {
              best = worst;
              pick.clear();
              for (std::size_t s = 0; s < n; ++s) pick.push_back(c.meridian[paired(off, dir, s)]);
            }
          }
      }
      if (pick.empty()) break;
      p.holes.push_back(std::move(pick));
    }
    if (p.holes.size() + 1 == std::size_t(fr.shells)) out.plans.push_back(std::move(p));
  }
  if (out.plans.empty())
    out.reason = "the cavities' meridians do not lie in the planes of the outer shell's";
  return out;
}

namespace {

/// Front faces by their sorted nodes: the input face a boundary hex of the sweep lies on.
using FaceIndex = std::map<std::array<Index, 4>, Index>;

/// The ring sweep with the cross-section at meridian `start` (the ring renumbered from there),
/// meshed at size_factor x the meridian's mean edge.
RingHexes sweep_from(const Front& fr, const RingPlan& given, int start, double size_factor,
                     const RingSweepOptions& o, Index first_new, const FaceIndex& face_of) {
  RingHexes out;
  const int n = int(given.meridian.size());
  RingPlan plan = given;
  std::rotate(plan.meridian.begin(), plan.meridian.begin() + start, plan.meridian.end());
  for (auto& h : plan.holes) std::rotate(h.begin(), h.begin() + start, h.end());
  // The loops of the cross-section: the outer meridian (loop 0), then the cavities' meridians.
  // A loop node is numbered flat: off[k] + j.
  std::vector<const std::vector<std::vector<Index>>*> loops{&plan.meridian};
  for (const auto& h : plan.holes) loops.push_back(&h);
  const std::size_t nl = loops.size();
  std::vector<int> off(nl + 1, 0);
  for (std::size_t k = 0; k < nl; ++k) off[k + 1] = off[k] + int((*loops[k])[0].size());
  const int total = off[nl];
  auto loop_of = [&](int f) {  // the loop of flat loop node f
    return std::size_t(std::upper_bound(off.begin(), off.end(), f) - off.begin()) - 1;
  };
  auto loop_node = [&](int s, int f) {
    const std::size_t k = loop_of(f);
    return (*loops[k])[std::size_t(s)][std::size_t(f - off[k])];
  };
  std::vector<Vec3> all0(static_cast<std::size_t>(total));
  for (int f = 0; f < total; ++f) all0[std::size_t(f)] = fr.nodes[loop_node(0, f)];
  const Plane pl = best_fit_plane(all0);
  std::vector<Vec2> p2(static_cast<std::size_t>(total));
  for (int f = 0; f < total; ++f) p2[std::size_t(f)] = pl.to2d(all0[std::size_t(f)]);
  // The 2-D domain: the outer loop counter-clockwise, the holes clockwise, so a loop's order j
  // is reversed where it runs the other way.
  Domain2D dom;
  dom.source = "ring cross-section";
  dom.loops.resize(nl);
  bool reversed = false;  // the outer loop's
  for (std::size_t k = 0; k < nl; ++k) {
    const std::vector<Vec2> lp(p2.begin() + off[k], p2.begin() + off[k + 1]);
    const int m = int(lp.size());
    const bool rev = k == 0 ? signed_area(lp) < 0 : signed_area(lp) > 0;
    if (k == 0) reversed = rev;
    for (int i = 0; i < m; ++i) {
      dom.loops[k].points.push_back(lp[std::size_t(rev ? m - 1 - i : i)]);
      dom.loops[k].curve_tags.push_back(1);
    }
  }
  Box box{{INFINITY, INFINITY, 0}, {-INFINITY, -INFINITY, 0}};
  for (const Vec2& q : p2) {
    box.lo = {std::min(box.lo.x, q.x), std::min(box.lo.y, q.y), 0};
    box.hi = {std::max(box.hi.x, q.x), std::max(box.hi.y, q.y), 0};
  }
  const std::vector<Vec3> loop0(all0.begin(), all0.begin() + off[1]);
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
  std::map<std::pair<double, double>, int> f_at;
  for (int f = 0; f < total; ++f) f_at[{p2[std::size_t(f)].x, p2[std::size_t(f)].y}] = f;
  std::vector<int> dj(disk.nodes.size(), -1), di(disk.nodes.size(), -1);
  std::vector<Vec2> inner;
  std::vector<char> hit(std::size_t(total), 0);
  std::vector<char> in_use(disk.nodes.size(), 0);
  for (const Quad& q : disk.quads)
    for (Index v : q) in_use[v] = 1;
  for (std::size_t v = 0; v < disk.nodes.size(); ++v) {
    if (!in_use[v]) continue;
    const auto it = f_at.find({disk.nodes[v].x, disk.nodes[v].y});
    if (it != f_at.end() && !hit[std::size_t(it->second)]) {
      dj[v] = it->second;
      hit[std::size_t(it->second)] = 1;
    } else {
      di[v] = int(inner.size());
      inner.push_back(xy(disk.nodes[v]));
    }
  }
  // ... and its boundary is exactly the loops' edges (a 2-D closure that split a boundary
  // segment would leave a node of the side faces that is no input node).
  auto consecutive = [&](int a, int b) {  // flat loop nodes a, b joined by a loop edge
    if (a < 0 || b < 0) return false;
    const std::size_t k = loop_of(a);
    if (b < off[k] || b >= off[k + 1]) return false;
    const int m = off[k + 1] - off[k], ja = a - off[k], jb = b - off[k];
    return (ja + 1) % m == jb || (jb + 1) % m == ja;
  };
  std::map<std::pair<Index, Index>, int> edge_use;
  for (const Quad& q : disk.quads)
    for (int i = 0; i < 4; ++i) ++edge_use[std::minmax(q[i], q[(i + 1) % 4])];
  int boundary_edges = 0;
  bool on_loop = true;
  for (const auto& [e, k] : edge_use)
    if (k == 1) {
      ++boundary_edges;
      on_loop = on_loop && consecutive(dj[e.first], dj[e.second]);
    }
  if (std::count(hit.begin(), hit.end(), 1) != total || boundary_edges != total || !on_loop) {
    out.why = "the cross-section mesh does not keep the meridian's nodes as its boundary";
    return out;
  }
  // Interior node u at meridian s: T_s(X_u) + sum_f w_uf r_sf, T_s the similarity fitted from
  // the projected loops of slice 0 to those of slice s and r_sf its residuals
  // (inverse-distance weights, power 2).
  const std::size_t ni = inner.size();
  const std::size_t nt = std::size_t(total);
  std::vector<Vec3> ref(nt);
  for (std::size_t f = 0; f < nt; ++f) ref[f] = pl.to3d(p2[f]);
  std::vector<double> w(ni * nt);
  for (std::size_t u = 0; u < ni; ++u) {
    double sum = 0;
    for (std::size_t f = 0; f < nt; ++f) {
      const Vec2 d = inner[u] - p2[f];
      sum += w[u * nt + f] = 1.0 / std::max(dot(d, d), 1e-300);
    }
    for (std::size_t f = 0; f < nt; ++f) w[u * nt + f] /= sum;
  }
  const Index base = first_new;
  out.nodes.resize(std::size_t(n) * ni);
  for (int s = 0; s < n; ++s) {
    std::vector<Vec3> q(nt);
    for (std::size_t f = 0; f < nt; ++f) q[f] = fr.nodes[loop_node(s, int(f))];
    const Similarity t = fit_similarity(ref, q);
    std::vector<Vec3> res(nt);
    for (std::size_t f = 0; f < nt; ++f) res[f] = q[f] - t(ref[f]);
    for (std::size_t u = 0; u < ni; ++u) {
      Vec3 x = t(pl.to3d(inner[u]));
      for (std::size_t f = 0; f < nt; ++f) x = x + w[u * nt + f] * res[f];
      out.nodes[std::size_t(s) * ni + u] = x;
    }
  }
  auto id = [&](int s, Index v) {
    return dj[v] >= 0 ? loop_node(s, dj[v]) : base + Index(std::size_t(s) * ni + di[v]);
  };
  auto at = [&](int s, Index v) {
    const Index i = id(s, v);
    return i < base ? fr.nodes[i] : out.nodes[std::size_t(i - base)];
  };
  // Orientation: a disk quad's boundary edges must run with increasing j on the outer loop when
  // the faces list the loops forward (then the hex side (0 1 5 4) is the input face as given),
  // else against; the holes follow (their faces face into the cavities).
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
    if (!geom::point_inside(c, fr.nodes, fr.faces)) {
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
      }
      for (int i = 0; i < 4 && rh.face == kNone; ++i) {
        const Index a = q[i], b = q[(i + 1) % 4];
        if (!consecutive(dj[a], dj[b])) continue;
        const auto it = face_of.find(quad_key({id(s, a), id(s, b), id(t, b), id(t, a)}));
        if (it != face_of.end()) rh.face = it->second;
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
  FaceIndex face_of;
  for (std::size_t f = 0; f < fr.faces.size(); ++f)
    face_of.emplace(quad_key(fr.faces[f]), Index(f));
  std::vector<RingHexes> tried;
  std::vector<std::pair<double, double>> quality;  // worst, mean scaled Jacobian
  std::string why;
  for (int s : starts)
    for (double factor : o.size_factors) {
      RingHexes r = sweep_from(fr, plan, s, factor, o, first_new, face_of);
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
