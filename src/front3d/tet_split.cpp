// Tets split into hexes, the boundary-changing last resort (see tet_split.hpp).
#include "front3d/tet_split.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "geometry/centres.hpp"
#include "geometry/tetrahedralise.hpp"

namespace ila::front3d {
namespace {

/// True when quad q is planar (its fourth node within 1e-9 of its size from the plane of the
/// others) and convex (both diagonal cuts give triangles facing its way), so either cut lies in
/// it and keeps the surface.
bool planar_convex(const std::vector<Vec3>& x, const Quad& q) {
  const Vec3 a = x[q[0]], b = x[q[1]], c = x[q[2]], d = x[q[3]];
  const Vec3 n = cross(c - a, d - b);  // the quad's mean normal (twice its vector area)
  const double size = std::max(norm(c - a), norm(d - b));
  if (!(norm(n) > 0)) return false;
  const Vec3 u = (1.0 / norm(n)) * n;
  if (std::abs(dot(d - a, cross(b - a, c - a))) > 1e-9 * size * size * size) return false;
  for (int k = 0; k < 4; ++k) {  // the triangle at each corner faces the quad's way
    const Vec3 p = x[q[std::size_t(k)]], nx = x[q[std::size_t((k + 1) % 4)]],
               pv = x[q[std::size_t((k + 3) % 4)]];
    if (dot(cross(nx - p, pv - p), u) <= 0) return false;
  }
  return true;
}

}  // namespace

TetSplitResult tet_split(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads,
                         const TetSplitOptions& o) {
  TetSplitResult r;
  r.nodes = nodes;
  // The body's nodes, numbered locally for TetGen (first use order: deterministic).
  std::vector<int> local(nodes.size(), -1);
  std::vector<Index> global;
  std::vector<Vec3> pts;
  for (const Quad& q : quads)
    for (Index v : q)
      if (local[v] < 0) {
        local[v] = int(pts.size());
        global.push_back(v);
        pts.push_back(nodes[v]);
      }
  // Two triangles per quad, in its orientation: the cut along the shorter diagonal when the
  // quad is planar and convex (better triangles), else along (0, 2).
  std::vector<std::array<Index, 3>> tris;
  std::vector<Index> tri_parent;
  for (std::size_t f = 0; f < quads.size(); ++f) {
    const Quad& q = quads[f];
    const bool other = planar_convex(nodes, q) &&
                       norm(nodes[q[1]] - nodes[q[3]]) < norm(nodes[q[0]] - nodes[q[2]]);
    const int s = other ? 1 : 0;
    tris.push_back({q[std::size_t(s)], q[std::size_t(s + 1)], q[std::size_t(s + 2)]});
    tris.push_back({q[std::size_t(s)], q[std::size_t(s + 2)], q[std::size_t((s + 3) % 4)]});
    tri_parent.push_back(Index(f));
    tri_parent.push_back(Index(f));
  }
  std::vector<std::array<int, 3>> ltris;
  for (const auto& t : tris) ltris.push_back({local[t[0]], local[t[1]], local[t[2]]});
  // Tet edges wanted at the input points: twice the hex size, but never longer than the
  // point's surface edges (the surface is fixed: a coarser interior only grades badly from it).
  std::vector<double> edge;
  if (o.size) {
    std::vector<double> longest(pts.size(), 0);
    for (const auto& t : ltris)
      for (int k = 0; k < 3; ++k) {
        const int a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
        const double l = norm(pts[std::size_t(a)] - pts[std::size_t(b)]);
        longest[std::size_t(a)] = std::max(longest[std::size_t(a)], l);
        longest[std::size_t(b)] = std::max(longest[std::size_t(b)], l);
      }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double h = o.size(pts[i]);
      edge.push_back(h > 0 && std::isfinite(h) ? std::min(2 * h, longest[i]) : 0.0);
    }
    if (std::find(edge.begin(), edge.end(), 0.0) != edge.end()) edge.clear();  // no valid field
  }
  const geom::Tetrahedralisation tg = geom::tetrahedralise(pts, ltris, o.radius_edge, edge);
  if (!tg.error.empty()) {
    r.error = tg.error;
    return r;
  }
  r.tets = tg.tets.size();

  geom::Centres sp(r.nodes);  // edge midpoints and triangle centres, shared by the tets
  auto mid = [&sp](Index a, Index b) { return sp.at(std::array<Index, 2>{a, b}); };
  auto centre = [&sp](Index a, Index b, Index c) { return sp.at(std::array<Index, 3>{a, b, c}); };
  // The new boundary first (its nodes stay on the input quads' triangles and never move): the
  // triangle (p, q, s) gives the quads (corner, next midpoint, centre, previous midpoint).
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& v = tris[t];
    for (int k = 0; k < 3; ++k) {
      const Index p = v[std::size_t(k)], nx = v[std::size_t((k + 1) % 3)],
                  pv = v[std::size_t((k + 2) % 3)];
      r.quads.push_back({p, mid(p, nx), centre(v[0], v[1], v[2]), mid(pv, p)});
      r.parent.push_back(tri_parent[t]);
    }
  }
  r.first_interior = Index(r.nodes.size());
  // TetGen's Steiner points are inside the volume (switch Y).
  for (std::size_t i = pts.size(); i < tg.points.size(); ++i) {
    global.push_back(Index(r.nodes.size()));
    r.nodes.push_back(tg.points[i]);
  }
  for (const auto& lt : tg.tets) {
    const std::array<Index, 4> t{global[std::size_t(lt[0])], global[std::size_t(lt[1])],
                                 global[std::size_t(lt[2])], global[std::size_t(lt[3])]};
    const Index c = Index(r.nodes.size());  // the tet's centre: no other tet shares it
    r.nodes.push_back(0.25 * (r.nodes[t[0]] + r.nodes[t[1]] + r.nodes[t[2]] + r.nodes[t[3]]));
    for (int i = 0; i < 4; ++i) {
      const Index a = t[std::size_t(i)], b = t[std::size_t((i + 1) % 4)],
                  d = t[std::size_t((i + 2) % 4)], e = t[std::size_t((i + 3) % 4)];
      // Bottom: the corner's quad in face (a, b, d); top: the same one step towards e.
      Hex h{a, mid(a, b),      centre(a, b, d), mid(a, d), mid(a, e), centre(a, b, e),
            c, centre(a, d, e)};
      const auto& x = r.nodes;
      if (dot(cross(x[h[1]] - x[h[0]], x[h[3]] - x[h[0]]), x[h[4]] - x[h[0]]) < 0)
        h = {h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
      r.hexes.push_back(h);
    }
  }
  if (o.optimise) {
    relax_laplacian(r.nodes, r.hexes, r.first_interior, o.optimiser.laplacian_passes,
                    std::min(o.optimiser.laplacian_floor, worst_of(r.nodes, r.hexes)));
    r.optimised = optimise_min_jacobian(r.nodes, r.hexes, r.first_interior, o.optimiser);
  }
  return r;
}

}  // namespace ila::front3d
