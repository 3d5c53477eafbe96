// Logical-cube recognition by walking the front's quads from one valence-3 corner (three edge
// chains, then each patch completed quad by quad from two of its sides) and the transfinite
// interpolation of the interior. Everything is index based and sequential: deterministic.
#include "front3d/mapped.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <unordered_map>

#include "front3d/front.hpp"

namespace ila::front3d {

namespace {

/// Incidence of a quad front: faces per node and per undirected edge.
struct Incidence {
  std::vector<std::vector<Index>> faces_of;                     ///< faces at each node
  std::unordered_map<std::uint64_t, std::vector<Index>> edges;  ///< faces at each edge
};

Incidence incidence(const std::vector<Quad>& faces) {
  Incidence in;
  Index top = -1;
  for (const Quad& q : faces)
    for (Index v : q) top = std::max(top, v);
  in.faces_of.resize(std::size_t(top + 1));
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int i = 0; i < 4; ++i) {
      in.faces_of[faces[f][i]].push_back(Index(f));
      in.edges[undirected_edge(faces[f][i], faces[f][(i + 1) % 4])].push_back(Index(f));
    }
  return in;
}

int position(const Quad& q, Index v) {
  for (int i = 0; i < 4; ++i)
    if (q[i] == v) return i;
  return -1;
}

/// The fourth corner of the face holding p with q and r as p's two neighbours, or kNone.
Index fourth(const std::vector<Quad>& faces, const Incidence& in, Index p, Index q, Index r) {
  const auto it = in.edges.find(undirected_edge(p, q));
  if (it == in.edges.end()) return kNone;
  for (Index f : it->second) {
    const Quad& g = faces[f];
    const int i = position(g, p);
    const Index a = g[(i + 1) % 4], b = g[(i + 3) % 4];
    if ((a == q && b == r) || (a == r && b == q)) return g[(i + 2) % 4];
  }
  return kNone;
}

/// Next node of an edge chain at a valence-4 node `cur` entered from `prev`: the neighbour
/// that shares no face with the edge (prev, cur). kNone when not unique.
Index straight_on(const std::vector<Quad>& faces, const Incidence& in, Index prev, Index cur) {
  std::vector<Index> side;  // neighbours of cur in the faces of edge (prev, cur)
  const auto it = in.edges.find(undirected_edge(prev, cur));
  if (it == in.edges.end()) return kNone;
  for (Index f : it->second) {
    const Quad& g = faces[f];
    const int i = position(g, cur);
    side.push_back(g[(i + 1) % 4]);
    side.push_back(g[(i + 3) % 4]);
  }
  Index next = kNone;
  for (Index f : in.faces_of[cur]) {
    const Quad& g = faces[f];
    const int i = position(g, cur);
    for (Index w : {g[(i + 1) % 4], g[(i + 3) % 4]}) {
      if (w == prev || std::find(side.begin(), side.end(), w) != side.end()) continue;
      if (next != kNone && next != w) return kNone;
      next = w;
    }
  }
  return next;
}

}  // namespace

std::optional<LogicalCube> find_logical_cube(const std::vector<Quad>& faces, std::string* why) {
  auto no = [&](std::string reason) -> std::optional<LogicalCube> {
    if (why) *why = std::move(reason);
    return std::nullopt;
  };
  if (faces.empty()) return no("empty front");
  const Incidence in = incidence(faces);
  std::vector<Index> corners;
  std::size_t used = 0;
  for (std::size_t v = 0; v < in.faces_of.size(); ++v) {
    const std::size_t d = in.faces_of[v].size();
    if (d == 0) continue;
    ++used;
    if (d == 3)
      corners.push_back(Index(v));
    else if (d != 4)
      return no(fmt::format("node {} has {} faces (a logical cube has 3 or 4)", v, d));
  }
  if (corners.size() != 8)
    return no(fmt::format("{} valence-3 corners (a logical cube has 8)", corners.size()));
  std::vector<char> is_corner(in.faces_of.size(), 0);
  for (Index c : corners) is_corner[c] = 1;
  // Axes at the first corner: in its first face F0 = (c0, a, x, b) the hex bottom (i, j) is
  // (c0 -> b, c0 -> a), so F0 is the hex face (0, 3, 2, 1) of cell (0, 0, 0).
  const Index c0 = corners[0];
  const Quad& f0 = faces[in.faces_of[c0][0]];
  const int p0 = position(f0, c0);
  const Index a = f0[(p0 + 1) % 4], b = f0[(p0 + 3) % 4];
  Index c = kNone;
  for (Index f : in.faces_of[c0]) {
    const Quad& g = faces[f];
    const int i = position(g, c0);
    for (Index w : {g[(i + 1) % 4], g[(i + 3) % 4]})
      if (w != a && w != b) c = w;
  }
  if (c == kNone) return no("corner without a third edge");
  std::array<std::vector<Index>, 3> chain;
  const std::array<Index, 3> first = {b, a, c};
  for (int ax = 0; ax < 3; ++ax) {
    chain[ax] = {c0, first[ax]};
    while (!is_corner[chain[ax].back()]) {
      const Index nx = straight_on(faces, in, chain[ax][chain[ax].size() - 2], chain[ax].back());
      if (nx == kNone || chain[ax].size() > used)
        return no(fmt::format("edge chain from corner {} breaks at node {}", c0, chain[ax].back()));
      chain[ax].push_back(nx);
    }
  }
  LogicalCube cube;
  for (int ax = 0; ax < 3; ++ax) cube.n[ax] = int(chain[ax].size()) - 1;
  const int n1 = cube.n[0], n2 = cube.n[1], n3 = cube.n[2];
  const std::size_t expect_faces =
      2 * (std::size_t(n1) * n2 + std::size_t(n2) * n3 + std::size_t(n1) * n3);
  if (expect_faces != faces.size())
    return no(fmt::format("edge chains {}x{}x{} need {} faces, the front has {}", n1, n2, n3,
                          expect_faces, faces.size()));
  cube.grid.assign(std::size_t(n1 + 1) * (n2 + 1) * (n3 + 1), kNone);
  std::vector<std::size_t> where(in.faces_of.size(), std::size_t(-1));
  std::string conflict;
  auto set = [&](int i, int j, int k, Index v) {
    const std::size_t l = cube.lin(i, j, k);
    if (v == kNone) {
      conflict = fmt::format("no face completes the grid at ({}, {}, {})", i, j, k);
      return false;
    }
    if ((cube.grid[l] != kNone && cube.grid[l] != v) ||
        (where[v] != std::size_t(-1) && where[v] != l)) {
      conflict = fmt::format("node {} meets the grid twice (at ({}, {}, {}))", v, i, j, k);
      return false;
    }
    cube.grid[l] = v;
    where[v] = l;
    return true;
  };
  for (int t = 0; t <= n1; ++t)
    if (!set(t, 0, 0, chain[0][t])) return no(conflict);
  for (int t = 0; t <= n2; ++t)
    if (!set(0, t, 0, chain[1][t])) return no(conflict);
  for (int t = 0; t <= n3; ++t)
    if (!set(0, 0, t, chain[2][t])) return no(conflict);
  // A patch: point (s, t) of it is map(s, t); its rows t = 0 and s = 0 are known.
  using Map = std::function<std::array<int, 3>(int, int)>;
  auto patch = [&](int ns, int nt, const Map& m) {
    for (int t = 0; t < nt; ++t)
      for (int s = 0; s < ns; ++s) {
        const auto p = m(s, t), q = m(s + 1, t), r = m(s, t + 1), x = m(s + 1, t + 1);
        const Index v = fourth(faces, in, cube.at(p[0], p[1], p[2]), cube.at(q[0], q[1], q[2]),
                               cube.at(r[0], r[1], r[2]));
        if (!set(x[0], x[1], x[2], v)) return false;
      }
    return true;
  };
  const bool ok = patch(n1, n2,
                        [](int s, int t) {
                          return std::array<int, 3>{s, t, 0};
                        }) &&
                  patch(n1, n3,
                        [](int s, int t) {
                          return std::array<int, 3>{s, 0, t};
                        }) &&
                  patch(n2, n3,
                        [](int s, int t) {
                          return std::array<int, 3>{0, s, t};
                        }) &&
                  patch(n1, n2,
                        [n3](int s, int t) {
                          return std::array<int, 3>{s, t, n3};
                        }) &&
                  patch(n1, n3,
                        [n2](int s, int t) {
                          return std::array<int, 3>{s, n2, t};
                        }) &&
                  patch(n2, n3, [n1](int s, int t) {
                    return std::array<int, 3>{n1, s, t};
                  });
  if (!ok) return no(conflict);
  std::size_t assigned = 0;
  for (Index v : cube.grid) assigned += v != kNone;
  if (assigned != used)
    return no(fmt::format("the 6 patches hold {} of the front's {} nodes", assigned, used));
  // Every patch quad is a front face (found by fourth()) and nodes are one-to-one, so with the
  // face counts equal the patches are exactly the front.
  return cube;
}

std::vector<Hex> mapped_fill(std::vector<Vec3>& x, LogicalCube& cube,
                             const MappedFillOptions& options) {
  const int n1 = cube.n[0], n2 = cube.n[1], n3 = cube.n[2];
  auto P = [&](int i, int j, int k) { return x[cube.at(i, j, k)]; };
  // Arc-length fractions along the 12 edge chains: frac[axis][e][t], e = the other two
  // indices at 0 or n (e = lo-lo, hi-lo, lo-hi, hi-hi).
  std::array<std::array<std::vector<double>, 4>, 3> frac;
  for (int ax = 0; ax < 3; ++ax)
    for (int e = 0; e < 4; ++e) {
      const int n = cube.n[ax];
      auto pt = [&](int t) {
        std::array<int, 3> id{};
        const int o1 = (ax + 1) % 3, o2 = (ax + 2) % 3;
        id[ax] = t;
        id[o1] = (e & 1) ? cube.n[o1] : 0;
        id[o2] = (e & 2) ? cube.n[o2] : 0;
        return P(id[0], id[1], id[2]);
      };
      std::vector<double> s(std::size_t(n + 1), 0.0);
      for (int t = 1; t <= n; ++t) s[t] = s[t - 1] + norm(pt(t) - pt(t - 1));
      for (int t = 0; t <= n; ++t)
        s[t] = (options.arc_length && s[n] > 0) ? s[t] / s[n] : double(t) / n;
      frac[ax][e] = std::move(s);
    }
  // Parameter along axis ax at index t, blended over the four parallel edges by the uniform
  // positions (a, b) along the other two axes.
  auto param = [&](int ax, int t, double a, double b) {
    const auto& f = frac[ax];
    return (1 - a) * (1 - b) * f[0][t] + a * (1 - b) * f[1][t] + (1 - a) * b * f[2][t] +
           a * b * f[3][t];
  };
  for (int k = 1; k < n3; ++k)
    for (int j = 1; j < n2; ++j)
      for (int i = 1; i < n1; ++i) {
        const double ui = double(i) / n1, vj = double(j) / n2, wk = double(k) / n3;
        // axis 0's other axes are (1, 2); axis 1's (2, 0); axis 2's (0, 1).
        const double u = param(0, i, vj, wk), v = param(1, j, wk, ui), w = param(2, k, ui, vj);
        Vec3 p = (1 - u) * P(0, j, k) + u * P(n1, j, k) + (1 - v) * P(i, 0, k) + v * P(i, n2, k) +
                 (1 - w) * P(i, j, 0) + w * P(i, j, n3);
        p = p - ((1 - u) * (1 - v) * P(0, 0, k) + u * (1 - v) * P(n1, 0, k) +
                 (1 - u) * v * P(0, n2, k) + u * v * P(n1, n2, k));
        p = p - ((1 - v) * (1 - w) * P(i, 0, 0) + v * (1 - w) * P(i, n2, 0) +
                 (1 - v) * w * P(i, 0, n3) + v * w * P(i, n2, n3));
        p = p - ((1 - u) * (1 - w) * P(0, j, 0) + u * (1 - w) * P(n1, j, 0) +
                 (1 - u) * w * P(0, j, n3) + u * w * P(n1, j, n3));
        for (int c = 0; c < 8; ++c) {
          const int ci = (c & 1) ? n1 : 0, cj = (c & 2) ? n2 : 0, ck = (c & 4) ? n3 : 0;
          const double wt = ((c & 1) ? u : 1 - u) * ((c & 2) ? v : 1 - v) * ((c & 4) ? w : 1 - w);
          p = p + wt * P(ci, cj, ck);
        }
        cube.grid[cube.lin(i, j, k)] = Index(x.size());
        x.push_back(p);
      }
  std::vector<Hex> hexes;
  hexes.reserve(std::size_t(n1) * n2 * n3);
  for (int k = 0; k < n3; ++k)
    for (int j = 0; j < n2; ++j)
      for (int i = 0; i < n1; ++i)
        hexes.push_back({cube.at(i, j, k), cube.at(i + 1, j, k), cube.at(i + 1, j + 1, k),
                         cube.at(i, j + 1, k), cube.at(i, j, k + 1), cube.at(i + 1, j, k + 1),
                         cube.at(i + 1, j + 1, k + 1), cube.at(i, j + 1, k + 1)});
  return hexes;
}

}  // namespace ila::front3d
