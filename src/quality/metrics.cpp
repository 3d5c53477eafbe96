// Per-element Verdict metrics of quads and hexes, written to match tools/meshcheck formula by
// formula (corner order, normalisation of zero vectors, Gauss points).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

namespace ila {

using quality_detail::det3;
using quality_detail::kHexEdges;
using quality_detail::unit;

namespace {

/// The two Gauss points of [0, 1]: 2x2(x2) Gauss is exact for the bilinear and trilinear
/// integrands.
constexpr double kGauss[2] = {0.5 - 0.5 / std::numbers::sqrt3, 0.5 + 0.5 / std::numbers::sqrt3};

/// Reference coordinates of the hex corners (Gmsh/VTK order).
constexpr int kHexRef[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

/// meshcheck's HEX_CORNERS: a corner and its three neighbours, in right-handed order.
constexpr int kHexCorners[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                   {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};

}  // namespace

QuadCorners corners(const Mesh& mesh, const Quad& q) {
  return {mesh.nodes[q[0]], mesh.nodes[q[1]], mesh.nodes[q[2]], mesh.nodes[q[3]]};
}

HexCorners corners(const Mesh& mesh, const Hex& h) {
  HexCorners x;
  for (int i = 0; i < 8; ++i) x[i] = mesh.nodes[h[i]];
  return x;
}

Vec3 quad_normal(const QuadCorners& x) {
  return unit(cross(x[2] - x[0], x[3] - x[1]));
}

double quad_scaled_jacobian(const QuadCorners& x, Vec3 normal) {
  double sj = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Vec3 a = unit(x[(i + 1) % 4] - x[i]);
    const Vec3 b = unit(x[(i + 3) % 4] - x[i]);
    sj = std::min(sj, dot(cross(a, b), normal));
  }
  return sj;
}

double quad_skew(const QuadCorners& x) {
  // Verdict: |cos| between the normalised principal axes; 0 when one of them vanishes.
  const Vec3 ax1 = x[1] + x[2] - x[3] - x[0];
  const Vec3 ax2 = x[2] + x[3] - x[0] - x[1];
  const double l1 = norm(ax1), l2 = norm(ax2);
  if (l1 < std::numeric_limits<double>::min() || l2 < std::numeric_limits<double>::min()) return 0;
  return std::abs(dot(ax1, ax2)) / (l1 * l2);
}

double quad_taper(const QuadCorners& x) {
  // Verdict: length of the cross derivative over the shorter principal axis.
  const Vec3 ax1 = x[1] + x[2] - x[3] - x[0];
  const Vec3 ax2 = x[2] + x[3] - x[0] - x[1];
  const Vec3 cross_derivative = x[0] + x[2] - x[1] - x[3];
  const double l = std::min(norm(ax1), norm(ax2));
  if (l < std::numeric_limits<double>::min()) return std::numeric_limits<double>::max();
  return std::min(norm(cross_derivative) / l, std::numeric_limits<double>::max());
}

QuadMetrics quad_metrics(const QuadCorners& x, Vec3 normal) {
  QuadMetrics m;
  m.scaled_jacobian = std::numeric_limits<double>::infinity();
  m.min_angle = std::numeric_limits<double>::infinity();
  m.max_angle = -std::numeric_limits<double>::infinity();
  double lmin = std::numeric_limits<double>::infinity(), lmax = 0;
  for (int i = 0; i < 4; ++i) {
    const Vec3 e_next = x[(i + 1) % 4] - x[i];
    const Vec3 a = unit(e_next);
    const Vec3 b = unit(x[(i + 3) % 4] - x[i]);
    const double s = dot(cross(a, b), normal);
    double ang = std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * (180.0 / std::numbers::pi);
    if (s < 0) ang = 360 - ang;  // a reflex (or flipped) corner
    m.scaled_jacobian = std::min(m.scaled_jacobian, s);
    m.min_angle = std::min(m.min_angle, ang);
    m.max_angle = std::max(m.max_angle, ang);
    const double len = norm(e_next);
    lmin = std::min(lmin, len);
    lmax = std::max(lmax, len);
  }
  m.edge_ratio = lmax / lmin;  // +inf for a zero edge, NaN for a point: dropped by statistics()
  m.skew = quad_skew(x);
  m.taper = quad_taper(x);
  m.area = 0.5 * dot(cross(x[2] - x[0], x[3] - x[1]), normal);
  return m;
}

double hex_scaled_jacobian(const HexCorners& x) {
  double sj = std::numeric_limits<double>::infinity();
  for (const auto& c : kHexCorners) {
    const Vec3 o = x[c[0]];
    sj = std::min(sj, det3(unit(x[c[1]] - o), unit(x[c[2]] - o), unit(x[c[3]] - o)));
  }
  // The centre: the three principal axes (sums of the four parallel edges).
  const Vec3 ax1 = (x[1] - x[0]) + (x[2] - x[3]) + (x[5] - x[4]) + (x[6] - x[7]);
  const Vec3 ax2 = (x[3] - x[0]) + (x[2] - x[1]) + (x[7] - x[4]) + (x[6] - x[5]);
  const Vec3 ax3 = (x[4] - x[0]) + (x[5] - x[1]) + (x[6] - x[2]) + (x[7] - x[3]);
  return std::min(sj, det3(unit(ax1), unit(ax2), unit(ax3)));
}

double hex_volume(const HexCorners& x) {
  // det J of a trilinear map has degree <= 2 in each variable: 2x2x2 Gauss is exact.
  double vol = 0;
  for (double u : kGauss)
    for (double v : kGauss)
      for (double w : kGauss) {
        const double p[3] = {u, v, w};
        Vec3 grad[3];
        for (int d = 0; d < 3; ++d) {
          for (int a = 0; a < 8; ++a) {
            double g = 1;
            for (int k = 0; k < 3; ++k) {
              const double t = kHexRef[a][k];
              g *= (k == d) ? (2 * t - 1) : (t * p[k] + (1 - t) * (1 - p[k]));
            }
            grad[d] = grad[d] + g * x[a];
          }
        }
        vol += det3(grad[0], grad[1], grad[2]) / 8.0;
      }
  return vol;
}

HexMetrics hex_metrics(const HexCorners& x) {
  HexMetrics m;
  m.scaled_jacobian = hex_scaled_jacobian(x);
  m.volume = hex_volume(x);
  double lmin = std::numeric_limits<double>::infinity(), lmax = 0;
  for (const auto& e : kHexEdges) {
    const double len = norm(x[e[1]] - x[e[0]]);
    lmin = std::min(lmin, len);
    lmax = std::max(lmax, len);
  }
  m.edge_ratio = lmax / lmin;
  return m;
}

double enclosed_volume(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads) {
  // The position field's flux through a bilinear patch: pos . (du x dv) has degree <= 2 in u and
  // in v, so 2x2 Gauss is exact.
  double total = 0;
  for (const Quad& q : quads) {
    const Vec3 x0 = nodes[q[0]], x1 = nodes[q[1]], x2 = nodes[q[2]], x3 = nodes[q[3]];
    for (double u : kGauss)
      for (double v : kGauss) {
        const Vec3 pos = (1 - u) * (1 - v) * x0 + u * (1 - v) * x1 + u * v * x2 + (1 - u) * v * x3;
        const Vec3 du = (1 - v) * (x1 - x0) + v * (x2 - x3);
        const Vec3 dv = (1 - u) * (x3 - x0) + u * (x2 - x1);
        total += dot(pos, cross(du, dv)) / 4.0;
      }
  }
  return total / 3.0;
}

namespace quality_detail {

std::vector<Index> used_nodes(const Mesh& mesh, MeshKind kind) {
  std::vector<Index> used;
  if (kind == MeshKind::Volume) {
    used.reserve(mesh.hexes.size() * 8);
    for (const Hex& h : mesh.hexes) used.insert(used.end(), h.begin(), h.end());
  } else {
    used.reserve(mesh.quads.size() * 4);
    for (const Quad& q : mesh.quads) used.insert(used.end(), q.begin(), q.end());
  }
  // Indices outside the node array are left out here; check_mesh reports them.
  const auto n = static_cast<Index>(mesh.nodes.size());
  used.erase(std::remove_if(used.begin(), used.end(), [n](Index i) { return i < 0 || i >= n; }),
             used.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  return used;
}

double model_scale(const Mesh& mesh, const std::vector<Index>& used) {
  if (used.empty()) return 1.0;
  Vec3 lo = mesh.nodes[used[0]], hi = lo;
  for (Index i : used) {
    const Vec3 p = mesh.nodes[i];
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double s = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  return s > 0 ? s : 1.0;  // Python's `or 1.0`
}

double z_range(const Mesh& mesh, const std::vector<Index>& used) {
  if (used.empty()) return 0;
  double lo = mesh.nodes[used[0]].z, hi = lo;
  for (Index i : used) {
    lo = std::min(lo, mesh.nodes[i].z);
    hi = std::max(hi, mesh.nodes[i].z);
  }
  return hi - lo;
}

}  // namespace quality_detail

MeshKind checked_kind(const Mesh& mesh) {
  if (mesh.kind == MeshKind::Volume || !mesh.hexes.empty()) return MeshKind::Volume;
  if (mesh.kind == MeshKind::Surface) return MeshKind::Surface;
  const auto used = quality_detail::used_nodes(mesh, MeshKind::Planar);
  const double scale = quality_detail::model_scale(mesh, used);
  return quality_detail::z_range(mesh, used) > 1e-9 * scale ? MeshKind::Surface : MeshKind::Planar;
}

ElementQuality measure_elements(const Mesh& mesh) {
  ElementQuality e;
  e.kind = checked_kind(mesh);
  if (e.kind == MeshKind::Volume) {
    const std::size_t n = mesh.hexes.size();
    e.scaled_jacobian.resize(n);
    e.edge_ratio.resize(n);
    e.measure.resize(n);
    e.size.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const HexMetrics m = hex_metrics(corners(mesh, mesh.hexes[i]));
      e.scaled_jacobian[i] = m.scaled_jacobian;
      e.edge_ratio[i] = m.edge_ratio;
      e.measure[i] = m.volume;
      e.size[i] = std::cbrt(std::abs(m.volume));
    }
    return e;
  }
  const std::size_t n = mesh.quads.size();
  Vec3 normal{0, 0, 1};
  if (e.kind == MeshKind::Planar && n > 0) {
    // meshcheck: a mesh that is almost entirely negative w.r.t. +z is clockwise, measure with -z.
    std::size_t negative = 0;
    for (const Quad& q : mesh.quads)
      if (quad_scaled_jacobian(corners(mesh, q), normal) < 0) ++negative;
    if (static_cast<double>(negative) / static_cast<double>(n) > 0.95) {
      e.clockwise = true;
      normal = {0, 0, -1};
    }
  }
  for (auto* v : {&e.scaled_jacobian, &e.edge_ratio, &e.min_angle, &e.max_angle, &e.skew, &e.taper,
                  &e.measure, &e.size})
    v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const QuadCorners x = corners(mesh, mesh.quads[i]);
    const QuadMetrics m = quad_metrics(x, e.kind == MeshKind::Surface ? quad_normal(x) : normal);
    e.scaled_jacobian[i] = m.scaled_jacobian;
    e.edge_ratio[i] = m.edge_ratio;
    e.min_angle[i] = m.min_angle;
    e.max_angle[i] = m.max_angle;
    e.skew[i] = m.skew;
    e.taper[i] = m.taper;
    e.measure[i] = m.area;
    e.size[i] = std::sqrt(std::abs(m.area));
  }
  return e;
}

}  // namespace ila
