#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "front2d/closure.hpp"
#include "front2d/outcome.hpp"
#include "fuzzy/quad_shape.hpp"
#include "geometry/bucket_grid.hpp"
#include "geometry/predicates.hpp"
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

std::optional<Vec2> boundary_crossing(const Domain2D& d) {
  // Segments in a bucket grid at the mean segment length; each is tested against those sharing
  // a cell with it, exactly (segments_conflict: a crossing, an overlap or a touch other than the
  // shared end of two neighbours).
  struct Seg {
    Vec2 a, b;  ///< ends
  };
  std::vector<Seg> segs;
  geom::Rect box{{1e300, 1e300}, {-1e300, -1e300}};
  double total = 0;
  for (const auto& l : d.loops)
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      const Vec2 a = l.points[i], b = l.points[(i + 1) % l.points.size()];
      segs.push_back({a, b});
      box.add(a);
      total += norm(b - a);
    }
  if (segs.empty()) return std::nullopt;
  geom::BucketGrid grid(box, std::max(total / double(segs.size()), 1e-300));
  for (std::size_t k = 0; k < segs.size(); ++k)
    grid.insert(std::int32_t(k), geom::Rect::of(segs[k].a, segs[k].b));
  std::vector<std::int32_t> near;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    grid.query(geom::Rect::of(segs[k].a, segs[k].b), near);
    for (const std::int32_t m : near) {
      if (std::size_t(m) <= k) continue;
      if (geom::segments_conflict(segs[k].a, segs[k].b, segs[std::size_t(m)].a,
                                  segs[std::size_t(m)].b))
        return 0.5 * (segs[k].a + segs[k].b);
    }
  }
  return std::nullopt;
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
                         where(o.nodes[std::size_t(o.leftover[h][0])]) + " lies in no open region");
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
                         where(o.nodes[std::size_t(o.leftover[r][0])]) + " cannot be triangulated");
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
  // The centre of a split cell is the Coons-patch centre of its edges: sum(edge points) / 2 -
  // sum(corners) / 4 for a quad, sum(edge points) / 2 - sum(corners) / 6 for a triangle. It is
  // the centroid when every edge point is its edge's midpoint; a fine boundary vertex off its
  // coarse segment (a bend or a small hole's vertex that the coarse loop cut off) moves the
  // centre half as far the same way, so the split cells follow it instead of folding over it.
  auto coons_centre = [&](const Index* corner, const Index* m, int k) {
    Vec2 c{0, 0};
    for (int i = 0; i < k; ++i)
      c = c + 0.5 * out.nodes[std::size_t(m[i])] -
          (k == 4 ? 0.25 : 1.0 / 6.0) * out.nodes[std::size_t(corner[i])];
    out.nodes.push_back(c);
    return Index(out.nodes.size() - 1);
  };
  for (const Quad& q : coarse.quads) {
    const Index m[4] = {midpoint(q[0], q[1]), midpoint(q[1], q[2]), midpoint(q[2], q[3]),
                        midpoint(q[3], q[0])};
    const Index c = coons_centre(q.data(), m, 4);
    for (int i = 0; i < 4; ++i) out.quads.push_back({q[i], m[i], c, m[(i + 3) % 4]});
  }
  for (const auto& t : tris) {
    const Index m[3] = {midpoint(t[0], t[1]), midpoint(t[1], t[2]), midpoint(t[2], t[0])};
    const Index c = coons_centre(t.data(), m, 3);
    for (int i = 0; i < 3; ++i) out.quads.push_back({t[i], m[i], c, m[(i + 2) % 3]});
  }
  out.stats.subdivision_closure = true;
  out.stats.closures += tris.size();
  return out;
}

std::size_t swap_flat_boundary_corners(Mesh& mesh) {
  auto key = [](Index a, Index b) {
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
  };
  std::vector<char> on_boundary(mesh.nodes.size(), 0);
  std::unordered_set<std::uint64_t> segment;  // boundary segments, both directions
  for (const Seg& s : mesh.segs) {
    on_boundary[std::size_t(s[0])] = on_boundary[std::size_t(s[1])] = 1;
    segment.insert(key(s[0], s[1]));
    segment.insert(key(s[1], s[0]));
  }
  std::unordered_map<std::uint64_t, std::size_t> owner;  // directed quad edge -> its quad
  auto own = [&](std::size_t q) {
    for (int k = 0; k < 4; ++k)
      owner[key(mesh.quads[q][std::size_t(k)], mesh.quads[q][std::size_t((k + 1) % 4)])] = q;
  };
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) own(q);
  auto at = [&](Index n) { return xy(mesh.nodes[std::size_t(n)]); };
  // Corner w of a quad between its neighbours u and z is convex with margin (scaled Jacobian).
  auto convex = [&](Index w, Index u, Index z) {
    const Vec2 a = at(u) - at(w), b = at(z) - at(w);
    return cross(a, b) > 0.05 * norm(a) * norm(b);
  };
  auto boundary_corners_convex = [&](const Quad& x) {
    for (int k = 0; k < 4; ++k)
      if (on_boundary[std::size_t(x[std::size_t(k)])] &&
          !convex(x[std::size_t(k)], x[std::size_t((k + 1) % 4)], x[std::size_t((k + 3) % 4)]))
        return false;
    return true;
  };
  std::size_t swaps = 0;
  for (std::size_t q = 0; q < mesh.quads.size(); ++q)
    for (int i = 0; i < 4; ++i) {
      const Quad Q = mesh.quads[q];
      const Index v = Q[std::size_t(i)], n = Q[std::size_t((i + 1) % 4)],
                  o = Q[std::size_t((i + 2) % 4)], p = Q[std::size_t((i + 3) % 4)];
      if (!segment.count(key(p, v)) || !segment.count(key(v, n))) continue;
      // Nearly straight (over 168 degrees) or reflex at v; a sharp corner keeps its one quad.
      const Vec2 a = at(n) - at(v), b = at(p) - at(v);
      if (cross(a, b) > 0.2 * norm(a) * norm(b) || (dot(a, b) >= 0 && cross(a, b) >= 0)) continue;
      // The neighbour across n-o (it runs o -> n there) or across o-p (p -> o). First the
      // other diagonal from v of the hexagon the two quads make; when that leaves a boundary
      // corner flat too (both quads at a spike of the boundary, each flat at its side: the
      // random-graded domain of QuadRegression.SubdivisionClosureFlatCornersAtASpike), the
      // hexagon's template fills (close_hexagon: three quads around one new node).
      bool done = false;
      for (int attempt = 0; attempt < 2 && !done; ++attempt)
        for (const auto& [e0, e1] : {std::pair{o, n}, std::pair{p, o}}) {
          const auto it = owner.find(key(e0, e1));
          if (it == owner.end()) continue;
          const std::size_t r = it->second;
          const Quad R = mesh.quads[r];
          int j = 0;
          while (R[std::size_t(j)] != e0) ++j;
          const Index s = R[std::size_t((j + 2) % 4)], t = R[std::size_t((j + 3) % 4)];
          // Hexagon v n s t o p (R = o n s t) or v n o s t p (R = p o s t).
          const std::array<Index, 6> H = e1 == n ? std::array<Index, 6>{v, n, s, t, o, p}
                                                 : std::array<Index, 6>{v, n, o, s, t, p};
          std::vector<Quad> made;
          if (attempt == 0) {  // split from v
            made = {{H[0], H[1], H[2], H[3]}, {H[0], H[3], H[4], H[5]}};
            if (!boundary_corners_convex(made[0]) || !boundary_corners_convex(made[1])) continue;
          } else {
            std::vector<Vec2> pts;
            for (Index h : H) pts.push_back(at(h));
            const auto fill = close_hexagon(pts);
            if (!fill) continue;
            made = place_hexagon_fill(mesh, H, *fill);
            on_boundary.resize(mesh.nodes.size(), 0);
          }
          for (const Quad& old : {Q, R})
            for (int k = 0; k < 4; ++k)
              owner.erase(key(old[std::size_t(k)], old[std::size_t((k + 1) % 4)]));
          replace_quad_pair(mesh, q, r, made);
          own(q);
          own(r);
          for (std::size_t k = 2; k < made.size(); ++k) own(mesh.quads.size() - made.size() + k);
          ++swaps;
          done = true;
          break;
        }
    }
  return swaps;
}

namespace {

/// The frame of a k-segment hole (clockwise) scaled by `scale` about its centre; with `round`,
/// its outer ring on a circle. Hole vertex j (counter-clockwise) r_j gets the ring corner Q_j =
/// c + scale (r_j - c); each side Q_j Q_j+1 carries two more ring nodes at its thirds. Quads: a
/// corner quad (B_3j-1, B_3j, B_3j+1, r_j) at each hole vertex and a side quad (B_3j+1, B_3j+2,
/// r_j+1, r_j) along each hole segment (for k = 4: the 3 x 3 grid minus its centre).
FramedHoles::Frame make_frame(const std::vector<Vec2>& hole, std::size_t loop, double scale,
                              bool round) {
  const int k = int(hole.size());
  FramedHoles::Frame f;
  f.loop = loop;
  f.ring = std::size_t(3 * k);
  std::vector<Vec2> r(hole.size());
  std::vector<int> rid(hole.size());
  for (int j = 0; j < k; ++j) {
    rid[std::size_t(j)] = (k - j) % k;  // the hole counter-clockwise
    r[std::size_t(j)] = hole[std::size_t(rid[std::size_t(j)])];
  }
  Vec2 c{0, 0};
  for (const Vec2& p : r) c = c + (1.0 / k) * p;
  for (int j = 0; j < k; ++j) {
    const Vec2 q0 = c + scale * (r[std::size_t(j)] - c);
    const Vec2 q1 = c + scale * (r[std::size_t((j + 1) % k)] - c);
    for (int t = 0; t < 3; ++t) f.node.push_back(q0 + (t / 3.0) * (q1 - q0));
  }
  if (round) {
    // The ring on a circle (radial projection, at the ring's mean radius): the coarse pass
    // keeps every other ring vertex, and with 3 segments a side two of a square ring's four
    // corners are skipped; the coarse loop cuts them off and the split cells there fold. On a
    // circle a skipped vertex of the 12-ring lies 3.4 % of the radius off its coarse segment
    // (the last resort alone on 300 random domains: 11 failures with square rings, 6 with
    // round ones).
    double radius = 0;
    for (const Vec2& p : f.node) radius += norm(p - c) / double(f.ring);
    for (Vec2& p : f.node) p = c + (radius / norm(p - c)) * (p - c);
  }
  f.hole_vertex.assign(f.ring, -1);
  for (int j = 0; j < k; ++j) {
    f.node.push_back(r[std::size_t(j)]);
    f.hole_vertex.push_back(rid[std::size_t(j)]);
  }
  const int n = 3 * k;
  auto B = [n](int i) { return ((i % n) + n) % n; };
  for (int j = 0; j < k; ++j) {
    const int rj = n + j, rn = n + (j + 1) % k;
    f.quads.push_back({B(3 * j - 1), B(3 * j), B(3 * j + 1), rj});
    f.quads.push_back({B(3 * j + 1), B(3 * j + 2), rn, rj});
  }
  return f;
}

}  // namespace

/// Smallest gap between a frame's ring and the other loops and rings, in ring segments.
constexpr double kFrameGap = 1.5;

bool ring_fits(const Domain2D& domain, std::size_t l, const std::vector<Vec2>& ring,
               const std::vector<std::vector<Vec2>>& rings, double gap) {
  // The ring must lie in the region: inside the outer loop, outside every other hole and
  // ring, crossing none of their segments.
  for (const Vec2& p : ring)
    if (!point_in_polygon(domain.loops[0].points, p)) return false;
  std::vector<const std::vector<Vec2>*> others;
  for (std::size_t m = 0; m < domain.loops.size(); ++m)
    if (m != l) others.push_back(&domain.loops[m].points);
  for (const auto& r : rings) others.push_back(&r);
  double seg = 0;
  for (std::size_t j = 0; j < ring.size(); ++j)
    seg += norm(ring[(j + 1) % ring.size()] - ring[j]) / double(ring.size());
  const double gap2 = gap * gap * seg * seg;
  for (const auto* o : others) {
    if (o != &domain.loops[0].points)
      for (const Vec2& p : *o)
        if (point_in_polygon(ring, p)) return false;
    for (std::size_t i = 0; i < o->size(); ++i)
      for (std::size_t j = 0; j < ring.size(); ++j) {
        const Vec2 a = (*o)[i], b = (*o)[(i + 1) % o->size()];
        const Vec2 c = ring[j], d = ring[(j + 1) % ring.size()];
        if (geom::segments_intersect(a, b, c, d) || geom::dist2_point_segment(a, c, d) < gap2 ||
            geom::dist2_point_segment(c, a, b) < gap2)
          return false;
      }
  }
  return true;
}

FramedHoles frame_small_holes(const Domain2D& domain, const std::vector<std::size_t>& sizes) {
  FramedHoles out;
  out.domain = domain;
  std::vector<std::vector<Vec2>> rings;  // rings placed so far (closed polylines)
  for (std::size_t l = 1; l < domain.loops.size(); ++l) {
    const auto& hole = domain.loops[l].points;
    if (hole.size() != 4 && hole.size() != 6) continue;  // (make_frame's quads need k >= 4)
    if (std::find(sizes.begin(), sizes.end(), hole.size()) == sizes.end()) continue;
    if (signed_area(hole) >= 0) continue;
    // Round rings first (see make_frame), polygonal ones where a round one does not fit (an
    // elongated hole).
    // A frame without the gap comes last: a 4-segment hole without one cannot be coarsened.
    for (int t = 0; t < 12; ++t) {
      const double k = t % 6 < 2 ? 3.0 : t % 6 < 4 ? 2.2 : 1.6;
      const bool round = t % 2 == 0;
      const double gap = t < 6 ? kFrameGap : 0.0;
      const auto f = make_frame(hole, l, k, round);
      bool ok = true;
      for (const auto& q : f.quads)
        ok &= fuzzy::quad_scaled_jacobian({f.node[std::size_t(q[0])], f.node[std::size_t(q[1])],
                                           f.node[std::size_t(q[2])], f.node[std::size_t(q[3])]}) >
              0.2;
      // The ring as the domain's hole loop: clockwise (the region lies outside the frame).
      std::vector<Vec2> ring;
      for (std::size_t j = f.ring; j-- > 0;) ring.push_back(f.node[j]);
      // And keep a gap of `gap` ring segments to the other loops and frames: the coarse pass
      // meshes that gap at twice the size, and a gap narrower than its elements folds (two
      // scale-3 frames almost touching in a random domain of tests/unit/test_last_resort.cpp).
      ok = ok && ring_fits(domain, l, ring, rings, gap);
      if (!ok) continue;
      BoundaryLoop b;
      for (const Vec2& p : ring)
        b.points.push_back(p), b.curve_tags.push_back(domain.loops[l].curve_tags[0]);
      out.domain.loops[l] = std::move(b);
      out.frames.push_back(f);
      rings.push_back(std::move(ring));
      break;
    }
  }
  return out;
}

void unframe(const FramedHoles& framed, const Domain2D& original, Outcome& o) {
  for (const auto& f : framed.frames) {
    // The ring's nodes are the outcome's boundary nodes of that loop (same positions; the loop
    // may have been rotated to start elsewhere).
    std::vector<Index> id(f.node.size(), kNone);
    for (Index n : o.boundary[f.loop])
      for (std::size_t g = 0; g < f.ring; ++g)
        if (o.nodes[std::size_t(n)] == f.node[g]) id[g] = n;
    // Nodes past the ring: inner rings (hole_vertex -1, graded frames) and the hole itself.
    std::vector<Index> hole(original.loops[f.loop].points.size(), kNone);
    for (std::size_t g = f.ring; g < f.node.size(); ++g) {
      o.nodes.push_back(f.node[g]);
      id[g] = Index(o.nodes.size() - 1);
      if (f.hole_vertex[g] >= 0) hole[std::size_t(f.hole_vertex[g])] = id[g];
    }
    for (Index n : id)
      if (n == kNone) throw MeshingError(original.source + ": a hole frame lost its ring");
    for (const auto& q : f.quads)
      o.quads.push_back({id[std::size_t(q[0])], id[std::size_t(q[1])], id[std::size_t(q[2])],
                         id[std::size_t(q[3])]});
    o.boundary[f.loop] = std::move(hole);
  }
}

}  // namespace ila::front2d
