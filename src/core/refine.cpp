#include "ila/refine.hpp"

#include <algorithm>
#include <map>

#include "geometry/centres.hpp"

namespace ila {

Mesh refine(const Mesh& in) {
  Mesh out;
  out.kind = in.kind;
  out.nodes = in.nodes;
  out.names = in.names;
  geom::Centres c(out.nodes);
  Mesh src = in;
  src.normalise_tags();
  for (std::size_t s = 0; s < src.segs.size(); ++s) {
    const Seg& e = src.segs[s];
    const Index m = c.at(std::array<Index, 2>{e[0], e[1]});
    out.segs.push_back({e[0], m});
    out.segs.push_back({m, e[1]});
    out.seg_tags.insert(out.seg_tags.end(), 2, src.seg_tags[s]);
  }
  for (std::size_t q = 0; q < src.quads.size(); ++q) {
    const Quad& Q = src.quads[q];
    Index mid[4];
    for (int i = 0; i < 4; ++i) mid[i] = c.at(std::array<Index, 2>{Q[i], Q[(i + 1) % 4]});
    const Index ctr = c.at(std::array<Index, 4>{Q[0], Q[1], Q[2], Q[3]});
    for (int i = 0; i < 4; ++i) {
      // Corner i keeps the orientation of its parent.
      out.quads.push_back({Q[i], mid[i], ctr, mid[(i + 3) % 4]});
      out.quad_tags.push_back(src.quad_tags[q]);
    }
  }
  // Hex corners in the unit cube (Gmsh/VTK order) and the refined lattice 0..2 per axis.
  static constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                        {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (std::size_t h = 0; h < src.hexes.size(); ++h) {
    const Hex& H = src.hexes[h];
    // Lattice node (i, j, k) in {0,1,2}^3: the centre of the parent corners it averages.
    auto lattice = [&](int i, int j, int k) -> Index {
      std::vector<Index> ids;
      for (int v = 0; v < 8; ++v) {
        const int* p = kCorner[v];
        if ((i == 1 || p[0] * 2 == i) && (j == 1 || p[1] * 2 == j) && (k == 1 || p[2] * 2 == k))
          ids.push_back(H[std::size_t(v)]);
      }
      switch (ids.size()) {
        case 1:
          return ids[0];
        case 2:
          return c.at(std::array<Index, 2>{ids[0], ids[1]});
        case 4:
          return c.at(std::array<Index, 4>{ids[0], ids[1], ids[2], ids[3]});
        default:
          return c.at(
              std::array<Index, 8>{ids[0], ids[1], ids[2], ids[3], ids[4], ids[5], ids[6], ids[7]});
      }
    };
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int d = 0; d < 2; ++d) {
          Hex child;
          for (int v = 0; v < 8; ++v)
            child[std::size_t(v)] =
                lattice(a + kCorner[v][0], b + kCorner[v][1], d + kCorner[v][2]);
          out.hexes.push_back(child);
          out.hex_tags.push_back(src.hex_tags[h]);
        }
  }
  return out;
}

}  // namespace ila
