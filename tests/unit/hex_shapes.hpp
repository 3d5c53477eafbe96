// Closed quad surfaces made in code for the 3-D mesher tests.
#pragma once
#include <array>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "ila/mesh.hpp"

namespace ila::shapes {

/// Closed surface of the index box [0, n1] x [0, n2] x [0, n3] (structured n_a x n_b grids on
/// the faces), node (i, j, k) at map(i, j, k); quads counter-clockwise seen from outside.
template <class Map>
Mesh lattice_box(int n1, int n2, int n3, Map map) {
  Mesh m;
  m.kind = MeshKind::Surface;
  std::map<std::array<int, 3>, Index> id;
  const std::array<int, 3> n = {n1, n2, n3};
  auto node = [&](std::array<int, 3> c) {
    auto it = id.find(c);
    if (it != id.end()) return it->second;
    const Index v = m.add_node(map(c[0], c[1], c[2]));
    id[c] = v;
    return v;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side : {0, n[axis]})
      for (int a = 0; a < n[u]; ++a)
        for (int b = 0; b < n[v]; ++b) {
          auto p = [&](int da, int db) {
            std::array<int, 3> c{};
            c[axis] = side;
            c[u] = a + da;
            c[v] = b + db;
            return node(c);
          };
          Quad q = {p(0, 0), p(1, 0), p(1, 1), p(0, 1)};
          if (side == 0) std::reverse(q.begin(), q.end());
          m.quads.push_back(q);
        }
  }
  m.normalise_tags();
  return m;
}

/// Closed surface of a union of unit cubes (cells (i, j, k) with corner (i, j, k)), quads
/// counter-clockwise seen from outside. The cells must make a manifold solid.
inline Mesh voxel_surface(const std::vector<std::array<int, 3>>& cells) {
  Mesh m;
  m.kind = MeshKind::Surface;
  std::set<std::array<int, 3>> in(cells.begin(), cells.end());
  std::map<std::array<int, 3>, Index> id;
  auto node = [&](std::array<int, 3> c) {
    auto it = id.find(c);
    if (it != id.end()) return it->second;
    return id[c] = m.add_node({double(c[0]), double(c[1]), double(c[2])});
  };
  for (const auto& c : cells)
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {0, 1}) {
        std::array<int, 3> nb = c;
        nb[axis] += side ? 1 : -1;
        if (in.count(nb)) continue;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        auto p = [&](int du, int dv) {
          std::array<int, 3> q = c;
          q[axis] += side;
          q[u] += du;
          q[v] += dv;
          return node(q);
        };
        Quad f = {p(0, 0), p(1, 0), p(1, 1), p(0, 1)};  // normal +axis
        if (!side) std::reverse(f.begin(), f.end());
        m.quads.push_back(f);
      }
  m.normalise_tags();
  return m;
}

/// Schneiders' pyramid (the paper's Figure 12 "impossible" case): a square pyramid whose base is
/// 2 x 2 quads and each triangular side 3 quads (corner, edge midpoints, centroid); 16 quads,
/// outwards. Its smallest known hex fill has 36 hexes (Xiang 2018).
inline Mesh schneiders_pyramid(double height = 1) {
  Mesh s;
  s.kind = MeshKind::Surface;
  Index b[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b[i][j] = s.add_node({i - 1.0, j - 1.0, 0.0});
  const Index apex = s.add_node({0, 0, height});
  const int ci[4][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};  // base corners, counter-clockwise
  Index corner[4], mid[4], slant[4], centroid[4];
  for (int k = 0; k < 4; ++k) {
    corner[k] = b[ci[k][0]][ci[k][1]];
    const int* n = ci[(k + 1) % 4];
    mid[k] = b[(ci[k][0] + n[0]) / 2][(ci[k][1] + n[1]) / 2];
    slant[k] = s.add_node(0.5 * (s.nodes[corner[k]] + s.nodes[apex]));
  }
  for (int k = 0; k < 4; ++k)
    centroid[k] =
        s.add_node((1.0 / 3) * (s.nodes[corner[k]] + s.nodes[corner[(k + 1) % 4]] + s.nodes[apex]));
  std::vector<Quad> q;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) q.push_back({b[i][j], b[i + 1][j], b[i + 1][j + 1], b[i][j + 1]});
  for (int k = 0; k < 4; ++k) {
    const int l = (k + 1) % 4;
    q.push_back({corner[k], mid[k], centroid[k], slant[k]});
    q.push_back({mid[k], corner[l], slant[l], centroid[k]});
    q.push_back({centroid[k], slant[l], apex, slant[k]});
  }
  const Vec3 centre{0, 0, height / 4};
  for (Quad f : q) {
    const Vec3 nf = cross(s.nodes[f[2]] - s.nodes[f[0]], s.nodes[f[3]] - s.nodes[f[1]]);
    const Vec3 c = 0.25 * (s.nodes[f[0]] + s.nodes[f[1]] + s.nodes[f[2]] + s.nodes[f[3]]);
    if (dot(nf, c - centre) < 0) std::swap(f[1], f[3]);  // outwards
    s.quads.push_back(f);
  }
  s.normalise_tags();
  return s;
}

/// The rhombic dodecahedron: 12 rhombi around the origin, 8 valence-3 nodes (+-1, +-1, +-1)
/// and 6 valence-4 nodes (+-2 on the axes), outwards. No sweep fits it and it is no logical
/// cube; it is four rhombohedra around the origin.
inline Mesh rhombic_dodecahedron() {
  Mesh s;
  s.kind = MeshKind::Surface;
  const Vec3 axis[6] = {{2, 0, 0}, {-2, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 2}, {0, 0, -2}};
  for (const Vec3& p : axis) s.add_node(p);
  for (int c = 0; c < 8; ++c)
    s.add_node({c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0});
  auto cube_node = [](double x, double y, double z) {
    return Index(6 + (x > 0 ? 1 : 0) + (y > 0 ? 2 : 0) + (z > 0 ? 4 : 0));
  };
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b) {
      if (a / 2 == b / 2) continue;  // opposite axis points
      const Vec3 p = axis[a], q = axis[b];
      const Vec3 m = 0.5 * (p + q);  // the two cube corners: m +- the third axis
      const int third = 3 - a / 2 - b / 2;
      Vec3 d{};
      (third == 0 ? d.x : third == 1 ? d.y : d.z) = 1;
      const Vec3 c1 = m + d, c2 = m - d;
      Quad f = {Index(a), cube_node(c1.x, c1.y, c1.z), Index(b), cube_node(c2.x, c2.y, c2.z)};
      const Vec3 nf = cross(s.nodes[f[2]] - s.nodes[f[0]], s.nodes[f[3]] - s.nodes[f[1]]);
      if (dot(nf, m) < 0) std::swap(f[1], f[3]);  // outwards
      s.quads.push_back(f);
    }
  s.normalise_tags();
  return s;
}

}  // namespace ila::shapes
