// Exact orientation by expansion arithmetic (Shewchuk 1997): two_diff / two_product split every
// rounding error off, so the determinant is an exact sum whose sign is that of its largest term.
#include "geometry/predicates.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ila::geom {
namespace {

/// a - b = x + y exactly (x the rounded difference, y its error).
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  y = (a - av) + (bv - b);
}

/// a * b = x + y exactly (fused multiply-add gives the error term).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

/// a + b = x + y exactly.
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

/// Sign of an exact sum of terms: accumulate into a non-overlapping expansion (grow-expansion)
/// and return the sign of its most significant non-zero component.
/// The expansion has at most n components, so the buffer holds every caller's terms (orient3d:
/// at most 192).
int exact_sign(const double* terms, int n) {
  std::array<double, 192> e{};
  int m = 0;
  for (int i = 0; i < n; ++i) {
    double q = terms[i];
    int k = 0;
    for (int j = 0; j < m; ++j) {
      double s, err;
      two_sum(q, e[j], s, err);
      q = s;
      if (err != 0) e[k++] = err;
    }
    e[k++] = q;
    m = k;
  }
  for (int j = m - 1; j >= 0; --j)
    if (e[j] != 0) return e[j] > 0 ? 1 : -1;
  return 0;
}

}  // namespace

int orient2d(Vec2 a, Vec2 b, Vec2 c) {
  const double detleft = (a.x - c.x) * (b.y - c.y);
  const double detright = (a.y - c.y) * (b.x - c.x);
  const double det = detleft - detright;
  // Shewchuk's ccwerrboundA: the filter is exact whenever |det| exceeds this bound.
  const double bound = (3.0 + 16.0 * 1.1102230246251565e-16) * 1.1102230246251565e-16 *
                       (std::fabs(detleft) + std::fabs(detright));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  // Exact: (ax-cx)(by-cy) - (ay-cy)(bx-cx) with each difference split into hi + lo.
  double axh, axl, byh, byl, ayh, ayl, bxh, bxl;
  two_diff(a.x, c.x, axh, axl);
  two_diff(b.y, c.y, byh, byl);
  two_diff(a.y, c.y, ayh, ayl);
  two_diff(b.x, c.x, bxh, bxl);
  const double l[2][2] = {{axh, axl}, {byh, byl}};
  const double r[2][2] = {{ayh, ayl}, {bxh, bxl}};
  double terms[16];
  int n = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      double x, y;
      two_product(l[0][i], l[1][j], x, y);
      terms[n++] = x;
      terms[n++] = y;
      two_product(r[0][i], r[1][j], x, y);
      terms[n++] = -x;
      terms[n++] = -y;
    }
  return exact_sign(terms, n);
}

namespace {

/// Appends the exact value of sign * a * b * c as 4 terms: a * b = x + y exactly, then x * c
/// and y * c exactly (two_product each).
inline void triple_product(double a, double b, double c, double sign, double* terms, int& n) {
  double x, y, hi, lo;
  two_product(a, b, x, y);
  two_product(x, c, hi, lo);
  terms[n++] = sign * hi;
  terms[n++] = sign * lo;
  two_product(y, c, hi, lo);
  terms[n++] = sign * hi;
  terms[n++] = sign * lo;
}

}  // namespace

int orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  // Filter (Shewchuk's orient3d, o3derrboundA) on det[a - d; b - d; c - d], which is
  // -det[b - a, c - a, d - a]: the differences are rounded once, the bound covers the rest.
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
  const double adz = a.z - d.z, bdz = b.z - d.z, cdz = c.z - d.z;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
  const double bound = (7.0 + 56.0 * kEps) * kEps * permanent;
  if (det > bound) return -1;
  if (-det > bound) return 1;
  // Exact: each difference split into rounded value + error (two_diff), then det[u; v; w]
  // (u = b - a, v = c - a, w = d - a) expanded into its six triple products over the parts;
  // zero parts are skipped, so exactly representable differences (the usual case on meshes)
  // cost 24 terms, and at most 192.
  double u[3][2], v[3][2], w[3][2];
  const double pa[3] = {a.x, a.y, a.z}, pb[3] = {b.x, b.y, b.z}, pc[3] = {c.x, c.y, c.z},
               pd[3] = {d.x, d.y, d.z};
  for (int i = 0; i < 3; ++i) {
    two_diff(pb[i], pa[i], u[i][0], u[i][1]);
    two_diff(pc[i], pa[i], v[i][0], v[i][1]);
    two_diff(pd[i], pa[i], w[i][0], w[i][1]);
  }
  // (i, j, k, sign): det = sum of sign * u_i v_j w_k over the permutations of (x, y, z).
  static constexpr int kPerm[6][4] = {{0, 1, 2, 1},  {1, 2, 0, 1},  {2, 0, 1, 1},
                                      {0, 2, 1, -1}, {1, 0, 2, -1}, {2, 1, 0, -1}};
  double terms[192];
  int n = 0;
  for (const auto& p : kPerm)
    for (int x = 0; x < 2; ++x) {
      if (u[p[0]][x] == 0) continue;
      for (int y = 0; y < 2; ++y) {
        if (v[p[1]][y] == 0) continue;
        for (int z = 0; z < 2; ++z)
          if (w[p[2]][z] != 0) triple_product(u[p[0]][x], v[p[1]][y], w[p[2]][z], p[3], terms, n);
      }
    }
  return exact_sign(terms, n);
}

namespace {
/// For collinear p, q, r: r lies within the bounding box of [p, q].
bool on_segment(Vec2 p, Vec2 q, Vec2 r) {
  return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
         r.y <= std::max(p.y, q.y);
}
}  // namespace

bool segments_intersect(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  const int o1 = orient2d(p, q, r), o2 = orient2d(p, q, s);
  const int o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on_segment(p, q, r)) return true;
  if (o2 == 0 && on_segment(p, q, s)) return true;
  if (o3 == 0 && on_segment(r, s, p)) return true;
  if (o4 == 0 && on_segment(r, s, q)) return true;
  return false;
}

bool segments_conflict(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  const bool share_pr = p == r, share_ps = p == s, share_qr = q == r, share_qs = q == s;
  const int shared = int(share_pr) + int(share_ps) + int(share_qr) + int(share_qs);
  if (shared == 0) return segments_intersect(p, q, r, s);
  if (shared >= 2) return true;  // the same segment (or degenerate): overlapping
  // One shared endpoint: conflict only if they overlap collinearly beyond that point.
  const Vec2 o = share_pr || share_ps ? p : q;  // the shared point
  const Vec2 u = o == p ? q : p;                // other end of the first segment
  const Vec2 v = (o == r) ? s : r;              // other end of the second
  if (orient2d(o, u, v) != 0) return false;
  return dot(u - o, v - o) > 0;  // same direction: they overlap
}

double dist2_point_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0 ? dot(p - a, ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const Vec2 d = p - (a + t * ab);
  return dot(d, d);
}

bool strictly_inside_convex_quad(Vec2 p, Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return orient2d(a, b, p) > 0 && orient2d(b, c, p) > 0 && orient2d(c, d, p) > 0 &&
         orient2d(d, a, p) > 0;
}

}  // namespace ila::geom
