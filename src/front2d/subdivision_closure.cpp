#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "front2d/closure.hpp"
#include "front2d/outcome.hpp"
#include "fuzzy/quad_shape.hpp"
#include "geometry/triangulate.hpp"
#include "ila/error.hpp"

namespace ila::front2d {

Domain2D align_for_coarsening(const Domain2D& d) {
  Domain2D a = d;
  for (auto& l : a.loops) {
    const std::size_t n = l.points.size();
    // Deviation of vertex i from the midpoint of its neighbours, relative to their distance.
    auto bend = [&](std::size_t i) {
      const Vec2 p = l.points[(i + n - 1) % n], q = l.points[(i + 1) % n];
      return norm(l.points[i] - 0.5 * (p + q)) / std::max(norm(q - p), 1e-300);
    };
    double worst[2] = {0, 0};
    for (std::size_t i = 0; i < n; ++i) worst[(i + 1) % 2] = std::max(worst[(i + 1) % 2], bend(i));
    // worst[o]: the sharpest skipped vertex when the loop starts at offset o.
    if (worst[1] < worst[0]) {
      std::rotate(l.points.begin(), l.points.begin() + 1, l.points.end());
      std::rotate(l.curve_tags.begin(), l.curve_tags.begin() + 1, l.curve_tags.end());
    }
  }
  return a;
}

Domain2D coarsen(const Domain2D& d) {
  Domain2D c;
  c.source = d.source;
  c.curve_names = d.curve_names;
  for (const auto& l : d.loops) {
    BoundaryLoop b;
    for (std::size_t i = 0; i < l.points.size(); i += 2) {
      b.points.push_back(l.points[i]);
      b.curve_tags.push_back(l.curve_tags[i]);
    }
    c.loops.push_back(std::move(b));
  }
  return c;
}

namespace {

std::string at(Vec2 p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

/// Triangles filling the leftover loops: positive loops are region boundaries, negative ones
/// holes of the smallest positive loop around them.
std::vector<std::array<Index, 3>> triangulate_leftover(const Outcome& o, const std::string& src) {
  auto pts_of = [&](const std::vector<Index>& loop) {
    std::vector<Vec2> p;
    for (Index n : loop) p.push_back(o.nodes[std::size_t(n)]);
    return p;
  };
  std::vector<std::vector<Vec2>> pts;
  std::vector<double> area;
  for (const auto& l : o.leftover) {
    pts.push_back(pts_of(l));
    area.push_back(signed_area(pts.back()));
  }
  if (std::getenv("ILA_DEBUG"))
    for (std::size_t i = 0; i < o.leftover.size(); ++i)
      std::fprintf(stderr, "leftover %zu: %zu segs area %g\n", i, o.leftover[i].size(), area[i]);
  const auto owner = enclosing_regions(pts);
  std::vector<std::vector<std::size_t>> holes_of(o.leftover.size());
  for (std::size_t h = 0; h < o.leftover.size(); ++h) {
    if (area[h] >= 0) continue;
    if (owner[h] == o.leftover.size())
      throw MeshingError(src + ": an open hole loop near " +
                         at(o.nodes[std::size_t(o.leftover[h][0])]) + " lies in no open region");
    holes_of[owner[h]].push_back(h);
  }
  std::vector<std::array<Index, 3>> tris;
  for (std::size_t r = 0; r < o.leftover.size(); ++r) {
    if (area[r] <= 0) continue;
    std::vector<Index> ids = o.leftover[r];
    std::vector<std::vector<Vec2>> holes;
    for (std::size_t h : holes_of[r]) {
      holes.push_back(pts[h]);
      ids.insert(ids.end(), o.leftover[h].begin(), o.leftover[h].end());
    }
    auto t = geom::triangulate(pts[r], holes);
    if (!t)
      throw MeshingError(src + ": the open region near " +
                         at(o.nodes[std::size_t(o.leftover[r][0])]) + " cannot be triangulated");
    for (const auto& tri : *t)
      tris.push_back(
          {ids[std::size_t(tri[0])], ids[std::size_t(tri[1])], ids[std::size_t(tri[2])]});
  }
  return tris;
}

}  // namespace

Outcome subdivide_coarse(const Domain2D& fine, const Outcome& coarse) {
  const auto tris = triangulate_leftover(coarse, fine.source);
  Outcome out;
  out.stats = coarse.stats;
  out.nodes = coarse.nodes;
  // Coarse boundary node of fine loop l vertex 2i is coarse.boundary[l][i]; the fine vertices
  // at odd places become the midpoints of the coarse boundary segments.
  std::map<std::pair<Index, Index>, Index> mid;
  for (std::size_t l = 0; l < fine.loops.size(); ++l) {
    const auto& fl = fine.loops[l].points;
    const auto& cb = coarse.boundary[l];
    std::vector<Index> fb;
    for (std::size_t i = 0; i < fl.size(); ++i) {
      if (i % 2 == 0) {
        fb.push_back(cb[i / 2]);
      } else {
        out.nodes.push_back(fl[i]);
        fb.push_back(Index(out.nodes.size() - 1));
        const Index a = cb[i / 2], b = cb[(i / 2 + 1) % cb.size()];
        mid[std::minmax(a, b)] = fb.back();
      }
    }
    // An odd fine loop cannot be coarsened exactly (its last coarse segment spans one fine one).
    if (fl.size() % 2) throw MeshingError(fine.source + ": odd boundary loop");
    out.boundary.push_back(std::move(fb));
  }
  auto midpoint = [&](Index a, Index b) {
    auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    out.nodes.push_back(0.5 * (out.nodes[std::size_t(a)] + out.nodes[std::size_t(b)]));
    const Index id = Index(out.nodes.size() - 1);
    mid[key] = id;
    return id;
  };
  auto centre = [&](std::initializer_list<Index> ids) {
    Vec2 c{0, 0};
    for (Index i : ids) c = c + (1.0 / double(ids.size())) * out.nodes[std::size_t(i)];
    out.nodes.push_back(c);
    return Index(out.nodes.size() - 1);
  };
  for (const Quad& q : coarse.quads) {
    const Index m[4] = {midpoint(q[0], q[1]), midpoint(q[1], q[2]), midpoint(q[2], q[3]),
                        midpoint(q[3], q[0])};
    const Index c = centre({q[0], q[1], q[2], q[3]});
    for (int i = 0; i < 4; ++i) out.quads.push_back({q[i], m[i], c, m[(i + 3) % 4]});
  }
  for (const auto& t : tris) {
    const Index m[3] = {midpoint(t[0], t[1]), midpoint(t[1], t[2]), midpoint(t[2], t[0])};
    const Index c = centre({t[0], t[1], t[2]});
    for (int i = 0; i < 3; ++i) out.quads.push_back({t[i], m[i], c, m[(i + 2) % 3]});
  }
  out.stats.subdivision_closure = true;
  out.stats.closures += tris.size();
  return out;
}

}  // namespace ila::front2d
