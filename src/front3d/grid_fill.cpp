#include "front3d/grid_fill.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <unordered_set>

namespace ila::front3d {

std::optional<AxisFrame> axis_frame(const std::vector<Vec3>& normals, double tol) {
  if (normals.empty()) return std::nullopt;
  AxisFrame f;
  f[0] = normals[0];
  bool second = false;
  for (const Vec3& n : normals)
    if (std::fabs(dot(n, f[0])) <= tol) {
      f[1] = n;
      second = true;
      break;
    }
  if (!second) return std::nullopt;
  f[2] = cross(f[0], f[1]);
  for (const Vec3& n : normals) {
    bool along = false;
    for (const Vec3& e : f) along = along || std::fabs(std::fabs(dot(n, e)) - 1) <= tol;
    if (!along) return std::nullopt;
  }
  return f;
}

std::vector<double> distinct_values(std::vector<double> v, double tol) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  return out;
}

int grid_index(const std::vector<double>& axis, double x, double tol) {
  const auto it = std::lower_bound(axis.begin(), axis.end(), x - tol);
  if (it == axis.end() || *it > x + tol) return -1;
  return int(it - axis.begin());
}

GridFillResult grid_fill(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads,
                         std::size_t max_cells) {
  GridFillResult out;
  auto fail = [&out](std::string why) {
    out.reason = std::move(why);
    return out;
  };
  if (quads.empty()) return fail("no quads");
  std::vector<Vec3> normals;
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const Quad& q : quads) {
    const Vec3 n = cross(nodes[q[2]] - nodes[q[0]], nodes[q[3]] - nodes[q[1]]);
    if (!(norm(n) > 0)) return fail("a degenerate quad");
    normals.push_back((1 / norm(n)) * n);
    for (Index v : q) {
      const Vec3 p = nodes[v];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  const std::optional<AxisFrame> frame = axis_frame(normals);
  if (!frame) return fail("its quads do not face along three orthogonal axes");
  out.aligned = true;
  const double tol = 1e-7 * norm(hi - lo);
  // Grid coordinates of the surface's nodes along each axis.
  std::array<std::vector<double>, 3> axis;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> u;
    for (const Quad& q : quads)
      for (Index v : q) u.push_back(dot(nodes[v], (*frame)[a]));
    axis[a] = distinct_values(std::move(u), tol);
  }
  std::array<std::size_t, 3> n{};  // cells along each axis
  double cells = 1;
  for (int a = 0; a < 3; ++a) {
    if (axis[a].size() < 2) return fail("it is flat");
    n[a] = axis[a].size() - 1;
    cells *= double(n[a]);
  }
  if (cells > double(max_cells))
    return fail(fmt::format("its grid would have {:.3g} cells (more than {})", cells, max_cells));
  // Grid points: (i, j, k) -> key; each surface node at one grid point of its own.
  const std::uint64_t P0 = n[0] + 1, P1 = n[1] + 1;
  auto key = [&](std::array<int, 3> g) {
    return std::uint64_t(g[0]) + P0 * (std::uint64_t(g[1]) + P1 * std::uint64_t(g[2]));
  };
  std::unordered_map<Index, std::array<int, 3>> at;  // surface node -> grid point
  std::unordered_map<std::uint64_t, Index> node_at;  // grid point -> node
  for (const Quad& q : quads)
    for (Index v : q) {
      if (at.count(v)) continue;
      std::array<int, 3> g{};
      for (int a = 0; a < 3; ++a) g[a] = grid_index(axis[a], dot(nodes[v], (*frame)[a]), tol);
      if (!node_at.emplace(key(g), v).second) return fail("two nodes at one grid point");
      at.emplace(v, g);
    }
  // Each quad must be one cell face: constant along one axis, two neighbouring grid lines along
  // each other. Its face key: (axis, plane, lower cell indices along the other two axes).
  auto face_key = [&](int a, int plane, int i, int j) {
    return ((std::uint64_t(plane) * (n[0] + n[1] + n[2] + 3) + std::uint64_t(i)) *
                (n[0] + n[1] + n[2] + 3) +
            std::uint64_t(j)) *
               3 +
           std::uint64_t(a);
  };
  std::unordered_set<std::uint64_t> blocked;
  struct QuadFace {
    int a, plane, i, j;  ///< normal axis, grid plane along it, lower cell indices on the others
    bool up;             ///< the quad faces +axis: the cell above the plane is outside
  };
  std::vector<QuadFace> faces;
  for (const Quad& q : quads) {
    int a = -1;
    for (int k = 0; k < 3; ++k) {
      bool flat = true;
      for (int c = 1; c < 4; ++c) flat = flat && at[q[c]][k] == at[q[0]][k];
      if (flat) a = a < 0 ? k : 3;
    }
    if (a < 0 || a > 2) return fail("a quad is not one face of a grid cell");
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    int bi = INT32_MAX, ci = INT32_MAX, bmax = -1, cmax = -1;
    for (Index v : q) {
      bi = std::min(bi, at[v][b]);
      ci = std::min(ci, at[v][c]);
      bmax = std::max(bmax, at[v][b]);
      cmax = std::max(cmax, at[v][c]);
    }
    if (bmax != bi + 1 || cmax != ci + 1) return fail("a quad is not one face of a grid cell");
    if (!blocked.insert(face_key(a, at[q[0]][a], bi, ci)).second)
      return fail("two quads on one cell face");
    faces.push_back({a, at[q[0]][a], bi, ci, dot(normals[&q - quads.data()], (*frame)[a]) > 0});
  }
  // Flood the cells outside from a padding layer of cells and from the cell each quad faces
  // (the surface is outward: a cavity's quads face into it); the quads stop it. Padded cell p
  // along an axis is cell p - 1, between planes p - 1 and p.
  const std::array<std::size_t, 3> N{n[0] + 2, n[1] + 2, n[2] + 2};
  std::vector<char> outside(N[0] * N[1] * N[2], 0);
  auto lin = [&](std::array<int, 3> p) {
    return std::size_t(p[0]) + N[0] * (std::size_t(p[1]) + N[1] * std::size_t(p[2]));
  };
  // The cells below and above quad face f (unpadded indices).
  auto sides = [](const QuadFace& f) {
    std::array<int, 3> below{}, above{};
    below[f.a] = f.plane - 1;
    above[f.a] = f.plane;
    below[(f.a + 1) % 3] = above[(f.a + 1) % 3] = f.i;
    below[(f.a + 2) % 3] = above[(f.a + 2) % 3] = f.j;
    return std::pair{below, above};
  };
  std::deque<std::array<int, 3>> queue{{0, 0, 0}};
  outside[0] = 1;
  for (const QuadFace& f : faces) {
    const auto [below, above] = sides(f);
    const std::array<int, 3> c = f.up ? above : below;
    const std::array<int, 3> p{c[0] + 1, c[1] + 1, c[2] + 1};
    if (!outside[lin(p)]) {
      outside[lin(p)] = 1;
      queue.push_back(p);
    }
  }
  while (!queue.empty()) {
    const std::array<int, 3> p = queue.front();
    queue.pop_front();
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        std::array<int, 3> r = p;
        r[a] += s;
        if (r[a] < 0 || r[a] >= int(N[a]) || outside[lin(r)]) continue;
        // The face between p and r along a lies on plane max(p, r)[a] - 1 (unpadded), at cell
        // (p[b] - 1, p[c] - 1) along the other axes.
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const int plane = std::max(p[a], r[a]) - 1;
        if (p[b] >= 1 && p[c] >= 1 && plane >= 0 &&
            blocked.count(face_key(a, plane, p[b] - 1, p[c] - 1)))
          continue;
        outside[lin(r)] = 1;
        queue.push_back(r);
      }
  }
  auto inside = [&](std::array<int, 3> c) {  // unpadded cell
    for (int a = 0; a < 3; ++a)
      if (c[a] < 0 || c[a] >= int(n[a])) return false;
    return !outside[lin({c[0] + 1, c[1] + 1, c[2] + 1})];
  };
  // Every quad has the solid behind it and faces a cell outside.
  for (const QuadFace& f : faces) {
    const auto [below, above] = sides(f);
    if (!inside(f.up ? below : above) || inside(f.up ? above : below))
      return fail("a quad does not face from a cell of the solid to one outside it");
  }
  out.nodes = nodes;
  auto node = [&](std::array<int, 3> g) {
    const auto [it, fresh] = node_at.emplace(key(g), Index(out.nodes.size()));
    if (fresh)
      out.nodes.push_back(axis[0][std::size_t(g[0])] * (*frame)[0] +
                          axis[1][std::size_t(g[1])] * (*frame)[1] +
                          axis[2][std::size_t(g[2])] * (*frame)[2]);
    return it->second;
  };
  for (int k = 0; k < int(n[2]); ++k)
    for (int j = 0; j < int(n[1]); ++j)
      for (int i = 0; i < int(n[0]); ++i) {
        if (!inside({i, j, k})) continue;
        // VTK order: the bottom (k) counter-clockwise about e3 = e1 x e2, then the top.
        out.hexes.push_back({node({i, j, k}), node({i + 1, j, k}), node({i + 1, j + 1, k}),
                             node({i, j + 1, k}), node({i, j, k + 1}), node({i + 1, j, k + 1}),
                             node({i + 1, j + 1, k + 1}), node({i, j + 1, k + 1})});
      }
  if (out.hexes.empty()) return fail("no cell inside");
  out.dims = n;
  out.ok = true;
  return out;
}

}  // namespace ila::front3d
