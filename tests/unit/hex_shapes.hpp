// Closed quad surfaces made in code for the 3-D mesher tests.
#pragma once
#include <array>
#include <map>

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

}  // namespace ila::shapes
