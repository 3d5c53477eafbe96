// Point in a closed quad surface (see point_inside.hpp).
#include "geometry/point_inside.hpp"

#include <array>
#include <cmath>

namespace ila::geom {

bool point_inside(Vec3 p, const std::vector<Vec3>& nodes, const std::vector<Quad>& quads) {
  // A fixed, "irrational" direction makes hits on edges and vertices unlikely.
  const Vec3 d{0.5773502691896258, 0.6123724356957945, 0.5400617248673217};
  int crossings = 0;
  for (const Quad& q : quads)
    for (const auto& t : {std::array<Vec3, 3>{nodes[q[0]], nodes[q[1]], nodes[q[2]]},
                          std::array<Vec3, 3>{nodes[q[0]], nodes[q[2]], nodes[q[3]]}}) {
      // Moeller-Trumbore.
      const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
      const Vec3 h = cross(d, e2);
      const double det = dot(e1, h);
      if (std::fabs(det) < 1e-300) continue;
      const Vec3 s = p - t[0];
      const double u = dot(s, h) / det;
      if (u < 0 || u > 1) continue;
      const Vec3 qv = cross(s, e1);
      const double v = dot(d, qv) / det;
      if (v < 0 || u + v > 1) continue;
      if (dot(e2, qv) / det > 0) ++crossings;
    }
  return crossings % 2 == 1;
}

std::vector<int> nesting_depths(const std::vector<Vec3>& nodes,
                                const std::vector<std::vector<Quad>>& shells) {
  std::vector<int> depth(shells.size(), 0);
  for (std::size_t a = 0; a < shells.size(); ++a)
    for (std::size_t b = 0; b < shells.size(); ++b)
      if (b != a && point_inside(nodes[shells[a][0][0]], nodes, shells[b])) ++depth[a];
  return depth;
}

}  // namespace ila::geom
