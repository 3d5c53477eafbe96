// Fuzzy node placement on three mapped planes (section 3.5 (3b)); see place3d.hpp.
#include "front3d/place3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "fuzzy/quad_shape.hpp"
#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

namespace ila::front3d {

using quality_detail::kHexFaces;

double hex_sj(const std::vector<Vec3>& x, const Hex& h) {
  HexCorners c;
  for (int i = 0; i < 8; ++i) c[i] = x[h[i]];
  return hex_scaled_jacobian(c);
}

double worst_sj(const std::vector<Vec3>& x, const std::vector<const Hex*>& hexes) {
  double w = 2;
  for (const Hex* h : hexes) w = std::min(w, hex_sj(x, *h));
  return w;
}

namespace {

int position(const std::array<Index, 4>& q, Index v) {
  for (int i = 0; i < 4; ++i)
    if (q[i] == v) return i;
  return -1;
}

}  // namespace

void place_on_planes(std::vector<Vec3>& nodes, Index id, const NodeFrame& fm,
                     const std::vector<const Hex*>& hexes, const Fields& fields,
                     std::size_t first_new, const PlaneSearch& opt) {
  const Vec3 x0 = nodes[id];
  // The faces of the node's hexes at it, as quads starting at the node.
  struct Virtual {
    std::array<Index, 4> q;     ///< corners, q[0] = the new node
    int plane = 0;              ///< plane index (0: t1-n, 1: t2-n, 2: t1-t2)
    fuzzy::ShapeTarget target;  ///< what the face should look like
  };
  std::vector<Virtual> virt;
  double mean_edge = 0;
  int edges = 0;
  for (const Hex* hp : hexes) {
    const Hex& hx = *hp;
    for (int i = 0; i < 6; ++i) {
      std::array<Index, 4> q;
      for (int c = 0; c < 4; ++c) q[c] = hx[kHexFaces[i][c]];
      const int at = position(q, id);
      if (at < 0) continue;
      std::rotate(q.begin(), q.begin() + at, q.end());
      mean_edge += norm(nodes[q[1]] - x0) + norm(nodes[q[3]] - x0);
      edges += 2;
      const Vec3 nq = cross(nodes[q[2]] - nodes[q[0]], nodes[q[3]] - nodes[q[1]]);
      // The plane whose normal is closest to the face's: t2 for (t1, n), t1 for (t2, n),
      // n for (t1, t2).
      const double a0 = std::fabs(dot(nq, fm.t2)), a1 = std::fabs(dot(nq, fm.t1)),
                   a2 = std::fabs(dot(nq, fm.n));
      Virtual vq;
      vq.q = q;
      vq.plane = a2 >= a0 && a2 >= a1 ? 2 : a0 >= a1 ? 0 : 1;
      const Vec3 c = 0.25 * (nodes[q[0]] + nodes[q[1]] + nodes[q[2]] + nodes[q[3]]);
      vq.target.size = fields.size(c);
      // Side faces (across the layer): height / width from the aspect field; faces of the
      // new front (tangent plane): square, size not weighted (a curved front shrinks them).
      vq.target.aspect = vq.plane == 2 ? 1.0 : fields.aspect(c);
      vq.target.weight_size = vq.plane != 2;
      virt.push_back(vq);
    }
  }
  if (edges == 0) return;
  mean_edge /= edges;
  std::array<double, 3> sum{}, cnt{};
  for (int plane = 0; plane < 3; ++plane) {
    const int ax1 = plane == 0 ? 0 : plane == 1 ? 1 : 0;
    const int ax2 = plane == 2 ? 1 : 2;
    const Vec3 e1 = fm.axis(ax1), e2 = fm.axis(ax2);
    std::vector<const Virtual*> here;
    for (const Virtual& vq : virt)
      if (vq.plane == plane) here.push_back(&vq);
    if (here.empty()) continue;
    auto to2 = [&](Vec3 p) { return Vec2{dot(p - x0, e1), dot(p - x0, e2)}; };
    // Mapped quads with the width side S1 on the old front when there is one, oriented
    // counter-clockwise in the plane at the start position.
    struct Mapped {
      std::array<Vec2, 4> p;             ///< 2-D corners
      int node = 0;                      ///< which corner is the new node
      const fuzzy::ShapeTarget* target;  ///< its target
    };
    std::vector<Mapped> mq;
    for (const Virtual* vq : here) {
      Mapped m;
      std::array<Index, 4> q = vq->q;
      for (int c = 0; c < 4; ++c) m.p[c] = to2(nodes[q[c]]);
      double area = 0;
      for (int c = 0; c < 4; ++c) area += cross(m.p[c], m.p[(c + 1) % 4]);
      if (area < 0) {
        std::reverse(q.begin(), q.end());
        std::reverse(m.p.begin(), m.p.end());
      }
      int start = 0;  // S1 = an edge with both ends on the old front
      for (int c = 0; c < 4; ++c)
        if (std::size_t(q[c]) < first_new && std::size_t(q[(c + 1) % 4]) < first_new) {
          start = c;
          break;
        }
      std::rotate(m.p.begin(), m.p.begin() + start, m.p.end());
      std::rotate(q.begin(), q.begin() + start, q.end());
      m.node = position(q, id);
      m.target = &vq->target;
      mq.push_back(m);
    }
    const fuzzy::LocalFrame lf{Vec2{0, 0}, Vec2{opt.search_extent * mean_edge, 0},
                               Vec2{0, opt.search_extent * mean_edge}};
    auto score = [&](Vec2 p) {
      double s = 1;
      for (const Mapped& m : mq) {
        std::array<Vec2, 4> c = m.p;
        c[m.node] = p;
        s *= fuzzy::quad_membership(c, *m.target);
        if (s <= 0) return 0.0;
      }
      return s;
    };
    auto feasible = [&](Vec2 p) {
      const Vec3 keep = nodes[id];
      nodes[id] = x0 + p.x * e1 + p.y * e2;
      const double w = worst_sj(nodes, hexes);
      nodes[id] = keep;
      return w >= opt.min_sj;
    };
    const auto best = fuzzy::grid_search(lf, opt.grid, score, feasible);
    if (!best) continue;
    sum[ax1] += best->point.x;
    cnt[ax1] += 1;
    sum[ax2] += best->point.y;
    cnt[ax2] += 1;
  }
  Vec3 x = x0;
  for (int a = 0; a < 3; ++a)
    if (cnt[a] > 0) x = x + (sum[a] / cnt[a]) * fm.axis(a);
  const double before = worst_sj(nodes, hexes);
  nodes[id] = x;
  if (worst_sj(nodes, hexes) < std::min(before, opt.min_sj)) nodes[id] = x0;
}

}  // namespace ila::front3d
