// Disks meshed as O-grids (ours): a small circular face (a drilled hole's bottom in a layered
// solid's plan) gets from 2-D ILA a closure of a few poor quads (0.434 on a disk of 16
// segments); the O-grid of a square about the centre and rings out to the circle is the mesh
// an analyst would draw (Cubit's "circle" scheme).
#include <algorithm>
#include <cmath>
#include <map>

#include "core/mapped_face.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/quad.hpp"

namespace ila {

namespace {

/// The O-grid of the disk bounded by `loop` (counter-clockwise, an even number 2(a + b) of points,
/// a = n / 4 rounded down, b = n / 2 - a): quads over the loop's nodes `ids` and new nodes
/// appended to `nodes`; none when a quad would not turn counter-clockwise.
std::optional<std::vector<Quad>> ogrid(const std::vector<Vec2>& loop, const std::vector<Index>& ids,
                                       std::vector<Vec3>& nodes) {
  const int n = int(loop.size()), a = n / 4, b = n / 2 - a;
  Vec2 c{0, 0};
  for (const Vec2& p : loop) c = c + p;
  c = (1.0 / n) * c;
  // The inner a x b rectangle's corners halfway to the loop's points 0, a, a + b, 2a + b; its
  // perimeter points in the loop's order (a, b, a, b per side).
  const int corner[5] = {0, a, a + b, 2 * a + b, n};
  std::vector<Vec2> square(static_cast<std::size_t>(n));
  for (int j = 0; j < 4; ++j) {
    const Vec2 p = c + 0.5 * (loop[std::size_t(corner[j])] - c);
    const Vec2 q = c + 0.5 * (loop[std::size_t(corner[j + 1] % n)] - c);
    const int len = corner[j + 1] - corner[j];
    for (int i = 0; i < len; ++i)
      square[std::size_t(corner[j] + i)] = p + (double(i) / len) * (q - p);
  }
  // Rings: R of them between the rectangle and the loop, sized like the loop's segments.
  const int rings = std::max(1, int(std::lround(0.08 * n)));
  std::vector<std::vector<Index>> row(std::size_t(rings) + 1, std::vector<Index>(std::size_t(n)));
  auto add = [&nodes](Vec2 p) {
    nodes.push_back({p.x, p.y, 0});
    return Index(nodes.size() - 1);
  };
  for (int t = 0; t <= rings; ++t)
    for (int i = 0; i < n; ++i) {
      const std::size_t u = std::size_t(i);
      row[std::size_t(t)][u] =
          t == rings ? ids[u] : add(square[u] + (double(t) / rings) * (loop[u] - square[u]));
    }
  // The rectangle's inside: its four sides (a, b, a, b segments) mapped (mapped_face: the
  // transfinite interpolation the CAD faces of four sides get), on the perimeter's nodes.
  auto xy = [&nodes](Index v) { return Vec2{nodes[std::size_t(v)].x, nodes[std::size_t(v)].y}; };
  Domain2D rect;
  BoundaryLoop& side = rect.loops.emplace_back();
  std::map<std::pair<double, double>, Index> perimeter;  // its points -> their nodes
  for (int i = 0; i < n; ++i) {
    const Index v = row[0][std::size_t(i)];
    side.points.push_back(xy(v));
    side.curve_tags.push_back(i < a ? 1 : i < a + b ? 2 : i < 2 * a + b ? 3 : 4);
    perimeter.emplace(std::pair{xy(v).x, xy(v).y}, v);
  }
  const std::optional<Mesh> inner = mapped_face(rect);
  if (!inner) return std::nullopt;
  std::vector<Index> id;
  for (const Vec3& p : inner->nodes) {
    const auto it = perimeter.find({p.x, p.y});
    id.push_back(it != perimeter.end() ? it->second : add({p.x, p.y}));
  }
  std::vector<Quad> quads;
  for (const Quad& q : inner->quads)
    quads.push_back({id[std::size_t(q[0])], id[std::size_t(q[1])], id[std::size_t(q[2])],
                     id[std::size_t(q[3])]});
  for (int t = 0; t < rings; ++t)
    for (int i = 0; i < n; ++i) {
      const std::size_t u = std::size_t(i), w = std::size_t((i + 1) % n);
      quads.push_back({row[std::size_t(t)][u], row[std::size_t(t) + 1][u],
                       row[std::size_t(t) + 1][w], row[std::size_t(t)][w]});
    }
  for (const Quad& q : quads) {
    const std::array<Vec2, 4> p{xy(q[0]), xy(q[1]), xy(q[2]), xy(q[3])};
    if (!(fuzzy::quad_scaled_jacobian(p) > 0)) return std::nullopt;
  }
  return quads;
}

}  // namespace

std::size_t remesh_disks_as_ogrids(Mesh& m, const std::vector<Domain2D>& faces,
                                   const std::vector<int>& tags) {
  std::size_t done = 0;
  for (std::size_t f = 0; f < faces.size() && f < tags.size(); ++f) {
    const Domain2D& d = faces[f];
    if (d.loops.size() != 1) continue;
    const BoundaryLoop& l = d.loops[0];
    const std::size_t n = l.points.size();
    if (n < 8 || n % 2 != 0) continue;
    if (std::any_of(l.curve_tags.begin(), l.curve_tags.end(),
                    [&](int t) { return t != l.curve_tags[0]; }))
      continue;
    // The loop's nodes in m, and the face's worst quad now.
    std::map<std::pair<double, double>, Index> at;
    double before = 2;
    for (std::size_t q = 0; q < m.quads.size(); ++q) {
      if (m.quad_tags[q] != tags[f]) continue;
      std::array<Vec2, 4> p;
      for (int i = 0; i < 4; ++i) {
        const Vec3 x = m.nodes[std::size_t(m.quads[q][std::size_t(i)])];
        at.emplace(std::pair{x.x, x.y}, m.quads[q][std::size_t(i)]);
        p[std::size_t(i)] = {x.x, x.y};
      }
      before = std::min(before, fuzzy::quad_scaled_jacobian(p));
    }
    std::vector<Index> ids;
    for (const Vec2& p : l.points) {
      const auto it = at.find({p.x, p.y});
      if (it == at.end()) break;
      ids.push_back(it->second);
    }
    if (ids.size() != n) continue;
    std::vector<Vec3> nodes = m.nodes;
    const std::optional<std::vector<Quad>> o = ogrid(l.points, ids, nodes);
    if (!o) continue;
    double after = 2;
    for (const Quad& q : *o) {
      std::array<Vec2, 4> p;
      for (int i = 0; i < 4; ++i)
        p[std::size_t(i)] = {nodes[std::size_t(q[std::size_t(i)])].x,
                             nodes[std::size_t(q[std::size_t(i)])].y};
      after = std::min(after, fuzzy::quad_scaled_jacobian(p));
    }
    if (!(after > before)) continue;
    // Replace the face's quads; its old inner nodes stay unused (writers and sweeps use only
    // the nodes the quads name).
    std::vector<Quad> quads;
    std::vector<int> qtags;
    for (std::size_t q = 0; q < m.quads.size(); ++q)
      if (m.quad_tags[q] != tags[f]) {
        quads.push_back(m.quads[q]);
        qtags.push_back(m.quad_tags[q]);
      }
    for (const Quad& q : *o) {
      quads.push_back(q);
      qtags.push_back(tags[f]);
    }
    m.nodes = std::move(nodes);
    m.quads = std::move(quads);
    m.quad_tags = std::move(qtags);
    ++done;
  }
  return done;
}

}  // namespace ila
