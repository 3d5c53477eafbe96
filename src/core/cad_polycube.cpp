#include "core/cad_polycube.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "front3d/grid_fill.hpp"
#include "ila/domain.hpp"

namespace ila {

std::optional<Mesh> polycube_surface(const CadSurface& cad, std::array<std::size_t, 3>* dims,
                                     std::size_t max_cells) {
  if (cad.planar.empty() || cad.planar.size() != cad.faces) return std::nullopt;
  std::vector<Vec3> normals;
  for (const CadPlanarFace& pf : cad.planar) normals.push_back(cross(pf.e1, pf.e2));
  const std::optional<front3d::AxisFrame> frame = front3d::axis_frame(normals);
  if (!frame) return std::nullopt;
  const front3d::AxisFrame& e = *frame;
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const Vec3& p : cad.surface.nodes) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double tol = 1e-7 * norm(hi - lo);
  auto space = [](const CadPlanarFace& pf, Vec2 p) {
    return pf.origin + p.x * pf.e1 + p.y * pf.e2;
  };
  // The loops' segments: each must run along one axis. Corners (where a loop turns) give the
  // grid's planes; the segments' lengths give the step along each axis.
  struct Run {
    double from, to, length;  ///< extent along its axis, and its length
  };
  std::array<std::vector<double>, 3> corner;
  std::array<std::vector<Run>, 3> runs;
  for (const CadPlanarFace& pf : cad.planar)
    for (const BoundaryLoop& l : pf.boundary.loops) {
      const std::size_t n = l.points.size();
      std::vector<int> along(n, -1);
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3 d = space(pf, l.points[(k + 1) % n]) - space(pf, l.points[k]);
        const double len = norm(d);
        for (int a = 0; a < 3; ++a)
          if (std::fabs(std::fabs(dot(d, e[a])) - len) <= 1e-7 * len) along[k] = a;
        if (along[k] < 0 || !(len > 0)) return std::nullopt;
        const double u = dot(space(pf, l.points[k]), e[along[k]]);
        const double w = dot(space(pf, l.points[(k + 1) % n]), e[along[k]]);
        runs[along[k]].push_back({std::min(u, w), std::max(u, w), len});
      }
      for (std::size_t k = 0; k < n; ++k)
        if (along[k] != along[(k + n - 1) % n]) {
          const Vec3 p = space(pf, l.points[k]);
          for (int a = 0; a < 3; ++a) corner[a].push_back(dot(p, e[a]));
        }
    }
  // Grid lines: the planes, each interval cut at the shortest segment crossing it.
  std::array<std::vector<double>, 3> axis;
  double cells = 1;
  for (int a = 0; a < 3; ++a) {
    const std::vector<double> planes = front3d::distinct_values(corner[a], tol);
    if (planes.size() < 2) return std::nullopt;
    std::vector<double> all;
    for (const Run& r : runs[a]) all.push_back(r.length);
    std::sort(all.begin(), all.end());
    const double typical = all.empty() ? (planes.back() - planes.front()) : all[all.size() / 2];
    axis[a].push_back(planes[0]);
    for (std::size_t i = 0; i + 1 < planes.size(); ++i) {
      const double x0 = planes[i], x1 = planes[i + 1];
      double step = INFINITY;
      for (const Run& r : runs[a])
        if (std::min(r.to, x1) - std::max(r.from, x0) > tol) step = std::min(step, r.length);
      if (!std::isfinite(step)) step = typical;
      const long m = std::max(1L, std::lround((x1 - x0) / step));
      for (long k = 1; k < m; ++k) axis[a].push_back(x0 + (x1 - x0) * double(k) / double(m));
      axis[a].push_back(x1);
    }
    cells *= double(axis[a].size() - 1);
  }
  if (cells > double(max_cells)) return std::nullopt;
  // Each face: the cell faces of its plane whose centres lie in it.
  Mesh out;
  out.kind = MeshKind::Surface;
  out.names = cad.surface.names;
  std::map<std::array<int, 3>, Index> id;
  auto node = [&](std::array<int, 3> g) {
    const auto [it, fresh] = id.emplace(g, Index(out.nodes.size()));
    if (fresh)
      out.nodes.push_back(axis[0][std::size_t(g[0])] * e[0] + axis[1][std::size_t(g[1])] * e[1] +
                          axis[2][std::size_t(g[2])] * e[2]);
    return it->second;
  };
  for (const CadPlanarFace& pf : cad.planar) {
    const Vec3 normal = cross(pf.e1, pf.e2);
    int a = 0;
    for (int k = 1; k < 3; ++k)
      if (std::fabs(dot(normal, e[k])) > std::fabs(dot(normal, e[a]))) a = k;
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const int plane = front3d::grid_index(axis[a], dot(pf.origin, e[a]), tol);
    if (plane < 0) return std::nullopt;
    // The face's extent in grid indices along b and c.
    double bl = INFINITY, bh = -INFINITY, cl = INFINITY, ch = -INFINITY;
    for (const BoundaryLoop& l : pf.boundary.loops)
      for (const Vec2& p : l.points) {
        const Vec3 x = space(pf, p);
        bl = std::min(bl, dot(x, e[b]));
        bh = std::max(bh, dot(x, e[b]));
        cl = std::min(cl, dot(x, e[c]));
        ch = std::max(ch, dot(x, e[c]));
      }
    const int i0 = front3d::grid_index(axis[b], bl, tol),
              i1 = front3d::grid_index(axis[b], bh, tol);
    const int j0 = front3d::grid_index(axis[c], cl, tol),
              j1 = front3d::grid_index(axis[c], ch, tol);
    if (i0 < 0 || i1 < 0 || j0 < 0 || j1 < 0) return std::nullopt;
    const bool flip = dot(cross(e[b], e[c]), normal) < 0;  // the quads turn about `normal`
    double area = 0;
    for (int i = i0; i < i1; ++i)
      for (int j = j0; j < j1; ++j) {
        const double ub = 0.5 * (axis[b][std::size_t(i)] + axis[b][std::size_t(i) + 1]);
        const double uc = 0.5 * (axis[c][std::size_t(j)] + axis[c][std::size_t(j) + 1]);
        const Vec3 centre = axis[a][std::size_t(plane)] * e[a] + ub * e[b] + uc * e[c];
        const Vec2 in{dot(centre - pf.origin, pf.e1), dot(centre - pf.origin, pf.e2)};
        if (!point_in_domain(pf.boundary, in)) continue;
        std::array<std::array<int, 3>, 4> g{};
        for (auto& x : g) x[a] = plane;
        g[0][b] = i, g[0][c] = j;
        g[1][b] = i + 1, g[1][c] = j;
        g[2][b] = i + 1, g[2][c] = j + 1;
        g[3][b] = i, g[3][c] = j + 1;
        Quad q{node(g[0]), node(g[1]), node(g[2]), node(g[3])};
        if (flip) q = {q[0], q[3], q[2], q[1]};
        out.quads.push_back(q);
        out.quad_tags.push_back(pf.tag);
        area += (axis[b][std::size_t(i) + 1] - axis[b][std::size_t(i)]) *
                (axis[c][std::size_t(j) + 1] - axis[c][std::size_t(j)]);
      }
    // The cells cover the face exactly (its edges lie on grid lines).
    const double want = domain_area(pf.boundary);
    if (!(std::fabs(area - want) <= 1e-9 * want)) return std::nullopt;
  }
  if (dims)
    for (int a = 0; a < 3; ++a) (*dims)[std::size_t(a)] = axis[a].size() - 1;
  return out;
}

std::optional<std::vector<Mesh>> polycube_volumes(const CadSurface& cad,
                                                  std::array<std::size_t, 3>* dims) {
  std::optional<Mesh> all = polycube_surface(cad, dims);
  if (!all) return std::nullopt;
  std::vector<Mesh> out;
  for (const auto& [volume, faces] : cad.volumes) {
    Mesh m;
    m.kind = MeshKind::Surface;
    m.names = all->names;
    m.nodes = all->nodes;
    for (std::size_t q = 0; q < all->quads.size(); ++q)
      if (std::find(faces.begin(), faces.end(), all->quad_tags[q]) != faces.end()) {
        m.quads.push_back(all->quads[q]);
        m.quad_tags.push_back(all->quad_tags[q]);
      }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace ila
