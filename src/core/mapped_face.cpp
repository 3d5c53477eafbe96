#include "core/mapped_face.hpp"

#include <vector>

namespace ila {

std::optional<Mesh> mapped_face(const Domain2D& d) {
  if (d.loops.size() != 1) return std::nullopt;
  const BoundaryLoop& l = d.loops[0];
  const std::size_t n = l.points.size();
  std::vector<std::size_t> corner;  // points where a new curve starts
  for (std::size_t k = 0; k < n; ++k)
    if (l.curve_tags[k] != l.curve_tags[(k + n - 1) % n]) corner.push_back(k);
  if (corner.size() != 4) return std::nullopt;
  const std::size_t c0 = corner[0];
  const int n1 = int(corner[1] - corner[0]), n2 = int(corner[2] - corner[1]);
  if (int(corner[3] - corner[2]) != n1 || int(n - corner[3] + corner[0]) != n2) return std::nullopt;
  auto at = [&](std::ptrdiff_t k) {
    return l.points[std::size_t((k % std::ptrdiff_t(n) + std::ptrdiff_t(n)) % std::ptrdiff_t(n))];
  };
  const std::ptrdiff_t p0 = std::ptrdiff_t(c0), p1 = p0 + n1, p2 = p1 + n2, p3 = p2 + n1;
  // Sides as functions of their index: bottom p0 -> p1, right p1 -> p2, top p3 -> p2, left
  // p0 -> p3 (i along bottom and top, j along left and right).
  auto bottom = [&](int i) { return at(p0 + i); };
  auto right = [&](int j) { return at(p1 + j); };
  auto top = [&](int i) { return at(p3 - i); };
  auto left = [&](int j) { return at(p0 - j); };
  auto params = [](int m, const auto& side) {
    std::vector<double> u(std::size_t(m) + 1, 0.0);
    for (int k = 1; k <= m; ++k)
      u[std::size_t(k)] = u[std::size_t(k) - 1] + norm(side(k) - side(k - 1));
    for (double& x : u) x /= u.back() > 0 ? u.back() : 1;
    return u;
  };
  const std::vector<double> ub = params(n1, bottom), ut = params(n1, top), vl = params(n2, left),
                            vr = params(n2, right);
  Mesh m;
  m.kind = MeshKind::Planar;
  std::vector<Index> id(std::size_t(n1 + 1) * std::size_t(n2 + 1));
  auto lin = [n1](int i, int j) { return std::size_t(i) + std::size_t(n1 + 1) * std::size_t(j); };
  const Vec2 a00 = bottom(0), a10 = bottom(n1), a01 = top(0), a11 = top(n1);
  for (int j = 0; j <= n2; ++j)
    for (int i = 0; i <= n1; ++i) {
      Vec2 x;
      if (j == 0)
        x = bottom(i);
      else if (j == n2)
        x = top(i);
      else if (i == 0)
        x = left(j);
      else if (i == n1)
        x = right(j);
      else {
        // (s, t): where the lines of constant i and j cross in parameter space.
        double sp = ub[std::size_t(i)], tp = vl[std::size_t(j)];
        for (int it = 0; it < 4; ++it) {
          tp = (1 - sp) * vl[std::size_t(j)] + sp * vr[std::size_t(j)];
          sp = (1 - tp) * ub[std::size_t(i)] + tp * ut[std::size_t(i)];
        }
        x = (1 - sp) * left(j) + sp * right(j) + (1 - tp) * bottom(i) + tp * top(i) -
            ((1 - sp) * (1 - tp) * a00 + sp * (1 - tp) * a10 + (1 - sp) * tp * a01 + sp * tp * a11);
      }
      id[lin(i, j)] = Index(m.nodes.size());
      m.nodes.push_back({x.x, x.y, 0});
    }
  for (int j = 0; j < n2; ++j)
    for (int i = 0; i < n1; ++i) {
      const Quad q{id[lin(i, j)], id[lin(i + 1, j)], id[lin(i + 1, j + 1)], id[lin(i, j + 1)]};
      for (int k = 0; k < 4; ++k) {
        const Vec3 a = m.nodes[q[k]], b = m.nodes[q[(k + 1) % 4]], c = m.nodes[q[(k + 3) % 4]];
        if (!((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0)) return std::nullopt;
      }
      m.quads.push_back(q);
      m.quad_tags.push_back(0);
    }
  return m;
}

}  // namespace ila
