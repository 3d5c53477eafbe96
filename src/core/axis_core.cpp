// Solids of revolution whose profile runs along the axis (shafts, spheres, cones, domes), as two
// sweeps that share a cylinder r = r0: the core, a stack of disks swept along the axis (a
// prismatic body), and the ring around it, the rest of the profile turned about the axis (a
// rotational sweep). Turning the whole profile would make wedges with an edge of length 0 on
// the axis; cutting the core out keeps every hex a sweep's. Both parts put the same nodes on
// the cylinder (one per slice and cut node), so their hex meshes join conformingly.
#include <algorithm>
#include <cmath>
#include <set>

#include "core/sweep_parts.hpp"
#include "front3d/smooth3d.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/quad.hpp"

namespace ila {

namespace {

/// A piece of the profile's outer loop off the axis: from where the loop leaves the axis (the
/// lower end of one of its segments on it) to where it meets it next (the upper end of the
/// next); pts.front() and pts.back() lie on the axis (x = 0), no other point does; tags[i] is
/// the curve of segment pts[i] -> pts[i + 1].
struct OffAxisChain {
  std::vector<Vec2> pts;  ///< lower end of one run on the axis, ..., upper end of the next
  std::vector<int> tags;  ///< curve tag per segment (pts.size() - 1)
};

/// Points within this of x = 0 are on the axis (the reader puts them at 0 exactly).
double axis_tolerance(const BoundaryLoop& l) {
  double span = 0;
  for (const Vec2& p : l.points) span = std::max({span, std::fabs(p.x), std::fabs(p.y)});
  return 1e-12 * std::max(1.0, span);
}

/// The outer loop's chains between its runs of segments on the axis, in loop order: chain j
/// leaves run j (at its lower end: counter-clockwise, a run goes down the axis) and enters run
/// j + 1 (cyclically). Core j lies between the start of chain j (below) and the end of chain
/// j - 1 (above).
std::vector<OffAxisChain> off_axis_chains(const Domain2D& d) {
  if (d.loops.empty()) throw MeshingError("the profile has no boundary");
  const BoundaryLoop& l = d.loops[0];
  const std::size_t n = l.points.size();
  const double tol = axis_tolerance(l);
  auto on = [&](std::size_t i) { return std::fabs(l.points[i % n].x) <= tol; };
  auto run = [&](std::size_t i) { return on(i) && on(i + 1); };  // segment i on the axis
  std::size_t first = n;                                         // the last segment of some run
  for (std::size_t i = 0; i < n && first == n; ++i)
    if (run(i) && !run(i + 1)) first = i;
  if (first == n) throw MeshingError("the profile does not run along the axis");
  std::vector<OffAxisChain> chains;
  std::size_t k = first + 1;  // a point where the loop leaves the axis
  while (chains.empty() || k % n != (first + 1) % n) {
    OffAxisChain c;
    for (;; ++k) {
      c.pts.push_back(l.points[k % n]);
      if (c.pts.size() > 1 && on(k)) break;
      c.tags.push_back(l.curve_tags[k % n]);
    }
    if (!run(k)) throw MeshingError("the profile touches the axis at a point");
    while (run(k)) ++k;  // along the run to where the loop leaves it again
    c.pts.front().x = 0;
    c.pts.back().x = 0;
    chains.push_back(std::move(c));
    if (chains.size() > n) throw MeshingError("the profile's runs on the axis do not close");
  }
  return chains;
}

/// Where chain c leaves the band in which its x strictly increases from its start (prefix) and
/// from its end (suffix): over them the core's boundaries are functions of x.
std::pair<std::size_t, std::size_t> bands(const OffAxisChain& c) {
  const std::size_t n = c.pts.size();
  std::size_t i = 0, j = n - 1;
  while (i + 1 < n && c.pts[i + 1].x > c.pts[i].x) ++i;
  while (j > 0 && c.pts[j - 1].x > c.pts[j].x) --j;
  return {i, j};
}

/// Height of a polyline whose x increases, at x (clamped to its ends).
double height_at(const std::vector<Vec2>& line, double x) {
  if (x <= line.front().x) return line.front().y;
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    if (x <= line[i + 1].x) {
      const double f = (x - line[i].x) / (line[i + 1].x - line[i].x);
      return line[i].y + f * (line[i + 1].y - line[i].y);
    }
  return line.back().y;
}

/// Index of the segment of `line` (x increasing) over x.
std::size_t segment_at(const std::vector<Vec2>& line, double x) {
  for (std::size_t i = 0; i + 2 < line.size(); ++i)
    if (x <= line[i + 1].x) return i;
  return line.size() - 2;
}

}  // namespace

double axis_core_limit(const Domain2D& profile) {
  double limit = INFINITY;
  for (const OffAxisChain& c : off_axis_chains(profile)) {
    const auto [i, j] = bands(c);
    // Between the bands the profile must keep beyond the cut, or the cut would cross it again.
    for (std::size_t k = std::min(i, j); k <= std::max(i, j); ++k)
      limit = std::min(limit, c.pts[k].x);
  }
  for (std::size_t h = 1; h < profile.loops.size(); ++h)
    for (const Vec2& p : profile.loops[h].points) limit = std::min(limit, p.x);
  return limit;
}

AxisCut cut_about_axis(const Domain2D& profile, double r0, double h,
                       const std::function<double(Vec2)>& size) {
  const std::vector<OffAxisChain> chains = off_axis_chains(profile);
  const std::size_t nc = chains.size();
  if (!(r0 > 0) || !(r0 < axis_core_limit(profile)))
    throw MeshingError("no core radius fits the profile");
  AxisCut cut;
  cut.r0 = r0;
  cut.cores.resize(nc);
  auto at_cut = [r0](Vec2 p, Vec2 q) {
    const double f = (r0 - p.x) / (q.x - p.x);
    return Vec2{r0, p.y + f * (q.y - p.y)};
  };
  // Per chain: k1, the last point of its prefix left of the cut, and x1 on the cut (core j's
  // lower boundary ends there); k2, the first point of its suffix left of the cut, and x2 (core
  // j + 1's upper boundary ends there).
  std::vector<std::size_t> k1(nc), k2(nc);
  std::vector<Vec2> x1(nc), x2(nc);
  for (std::size_t j = 0; j < nc; ++j) {
    const OffAxisChain& c = chains[j];
    const std::size_t n = c.pts.size();
    k1[j] = 0;
    k2[j] = n - 1;
    while (c.pts[k1[j] + 1].x < r0) ++k1[j];
    while (c.pts[k2[j] - 1].x < r0) --k2[j];
    x1[j] = at_cut(c.pts[k1[j]], c.pts[k1[j] + 1]);
    x2[j] = at_cut(c.pts[k2[j]], c.pts[k2[j] - 1]);
    AxisCore& below = cut.cores[j];
    for (std::size_t k = 0; k <= k1[j]; ++k) below.bottom.push_back(c.pts[k]);
    below.bottom.push_back(x1[j]);
    below.bottom_tags.assign(c.tags.begin(), c.tags.begin() + std::ptrdiff_t(k1[j] + 1));
    AxisCore& above = cut.cores[(j + 1) % nc];
    for (std::size_t k = n - 1; k >= k2[j]; --k) {
      above.top.push_back(c.pts[k]);
      if (k != n - 1) above.top_tags.push_back(c.tags[k]);
    }
    above.top.push_back(x2[j]);
    above.top_tags.push_back(c.tags[k2[j] - 1]);
  }
  for (AxisCore& core : cut.cores)
    if (!(core.top.back().y > core.bottom.back().y))
      throw MeshingError("the profile's cut at a core has no length");
  // The ring's profile: per chain x1, the chain beyond the cut, x2, then down the next core's
  // cut. A point of the chain that would make a sliver with x1 or x2 (closer than a third of
  // its segment, not a corner, no change of curve) is left out.
  BoundaryLoop out;
  auto add = [&out](Vec2 p, int tag) {
    if (!out.points.empty() && p.x == out.points.back().x && p.y == out.points.back().y) return;
    out.points.push_back(p);
    out.curve_tags.push_back(tag);
  };
  std::vector<std::size_t> after(nc);  // where in `out` the cut after chain j goes
  for (std::size_t j = 0; j < nc; ++j) {
    const OffAxisChain& c = chains[j];
    auto smooth_point = [&](std::size_t k) {
      const Vec2 a = c.pts[k] - c.pts[k - 1], b = c.pts[k + 1] - c.pts[k];
      return std::fabs(cross(a, b)) <= 0.2 * norm(a) * norm(b) && dot(a, b) > 0 &&
             c.tags[k - 1] == c.tags[k];
    };
    std::size_t first = k1[j] + 1, end = k2[j];  // chain points kept: [first, end)
    if (first + 1 < end && smooth_point(first) &&
        norm(c.pts[first] - x1[j]) < norm(c.pts[first] - c.pts[k1[j]]) / 3)
      ++first;
    if (first + 1 < end && smooth_point(end - 1) &&
        norm(c.pts[end - 1] - x2[j]) < norm(c.pts[end - 1] - c.pts[k2[j]]) / 3)
      --end;
    add(x1[j], c.tags[k1[j]]);
    for (std::size_t k = first; k < end; ++k) add(c.pts[k], c.tags[k]);
    if (end < k2[j]) out.curve_tags.back() = c.tags[k2[j] - 1];  // its segment now ends at x2
    add(x2[j], cut.cut_tag);
    after[j] = out.points.size();
  }
  // Each core's cut in segments of about the size (h, or `size` along it: spaced by equal
  // integrals of 1 / size); the last one more or less to make the ring even.
  std::size_t segments = out.points.size();
  constexpr int kSamples = 64;
  for (std::size_t j = 0; j < nc; ++j) {
    AxisCore& core = cut.cores[(j + 1) % nc];  // the cut after chain j
    const double z0 = core.bottom.back().y, length = core.top.back().y - z0;
    const std::vector<double> cum = size_integral(  // of dz / size from the lower end
        length, kSamples,
        [&](double t) {
          return size ? size({r0, z0 + length * t}) : h;
        },
        h);
    core.r0 = r0;
    core.layers = std::max(1, int(std::lround(cum.back())));
    if (j + 1 == nc && (segments + std::size_t(core.layers) - 1) % 2)
      core.layers += (core.layers == 1 || cum.back() > core.layers) ? 1 : -1;
    segments += std::size_t(core.layers) - 1;
    core.heights = equal_integral_fractions(cum, core.layers);
  }
  BoundaryLoop ring;
  for (std::size_t j = 0, i = 0; j < nc; ++j) {
    for (; i < after[j]; ++i) {
      ring.points.push_back(out.points[i]);
      ring.curve_tags.push_back(out.curve_tags[i]);
    }
    const AxisCore& core = cut.cores[(j + 1) % nc];  // its cut, from the top down
    const double z0 = core.bottom.back().y, length = core.top.back().y - z0;
    for (int k = core.layers - 1; k > 0; --k) {
      ring.points.push_back({r0, z0 + length * core.heights[std::size_t(k)]});
      ring.curve_tags.push_back(cut.cut_tag);
    }
  }
  out = std::move(ring);
  cut.outer.loops.push_back(std::move(out));
  for (std::size_t l = 1; l < profile.loops.size(); ++l)
    cut.outer.loops.push_back(profile.loops[l]);
  cut.outer.curve_names = profile.curve_names;
  cut.outer.source = profile.source;
  return cut;
}

Domain2D axis_core_disk(const SweptSolid& solid, double r0, const std::vector<double>& levels,
                        double h) {
  Domain2D d;
  BoundaryLoop l;
  const bool full = is_full_turn(solid);
  const double angle = solid.angle;
  // A partial turn's disk is a sector: its radii (on the solid's caps) in segments of about h.
  const int radial = full ? 0 : std::max(1, int(std::lround(r0 / h)));
  for (int i = 0; i < radial; ++i) {
    l.points.push_back({r0 * i / radial, 0});
    l.curve_tags.push_back(1);
  }
  for (std::size_t j = 0; j + (full ? 1 : 0) < levels.size(); ++j) {
    l.points.push_back({r0 * std::cos(angle * levels[j]), r0 * std::sin(angle * levels[j])});
    l.curve_tags.push_back(1);
  }
  for (int i = radial - 1; i > 0; --i) {
    l.points.push_back({r0 * i / radial * std::cos(angle), r0 * i / radial * std::sin(angle)});
    l.curve_tags.push_back(1);
  }
  d.loops.push_back(std::move(l));
  d.source = "the core's disk";
  return d;
}

Mesh axis_core_mesh(const Mesh& disk, const AxisCore& cut, const SweptSolid& s,
                    const std::vector<double>& levels) {
  const double turn = 2 * std::acos(-1.0);
  const bool full = is_full_turn(s);
  const int m = cut.layers;
  const double z1 = cut.bottom.back().y, z2 = cut.top.back().y;
  const std::size_t nv = disk.nodes.size();
  Mesh out;
  out.kind = MeshKind::Volume;
  // Node v of the disk at level k (0 = the lower boundary, m = the upper one): at the heights
  // between the boundaries in the ratio of the cut's node k (so that the rim meets the ring's
  // nodes on the cut), turned to the disk point's angle.
  // Numbered fixed first (both caps, the disk's boundary at every level: the rim, a sector's
  // radii), then the free inside nodes, which the optimiser may move.
  const PlanarBoundary pb = planar_boundary(disk);
  const std::set<std::pair<Index, Index>> boundary(pb.boundary.begin(), pb.boundary.end());
  std::vector<char> rim(nv, 0), fixed(nv, 0);
  for (std::size_t v = 0; v < nv; ++v)
    rim[v] = std::fabs(std::hypot(disk.nodes[v].x, disk.nodes[v].y) - cut.r0) <= 1e-9 * cut.r0;
  for (const auto& [a, b] : pb.boundary) fixed[std::size_t(a)] = fixed[std::size_t(b)] = 1;
  std::vector<Index> id(std::size_t(m + 1) * nv, kNone);
  std::vector<Vec3> free_nodes;
  std::vector<Index> free_slot;
  for (int k = 0; k <= m; ++k) {
    const double t = cut.heights[std::size_t(k)];
    for (std::size_t v = 0; v < nv; ++v) {
      const double x = disk.nodes[v].x, y = disk.nodes[v].y;
      // Its fraction of the turn: a sector's first radius at 0 exactly, the last at 1.
      double r = std::hypot(x, y), theta = std::atan2(y, x);
      if (theta < 0) theta += turn;
      double a = std::min(1.0, std::max(0.0, theta / s.angle));
      if (rim[v]) {  // a rim node: exactly a slice's fraction
        r = cut.r0;
        std::size_t best = 0;
        for (std::size_t j = 0; j + (full ? 1 : 0) < levels.size(); ++j) {
          const double dj = std::fabs(levels[j] - a), db = std::fabs(levels[best] - a);
          if ((full ? std::min(dj, 1 - dj) : dj) < (full ? std::min(db, 1 - db) : db)) best = j;
        }
        a = levels[best];
      }
      const double lo = r == cut.r0 ? z1 : height_at(cut.bottom, r);
      const double hi = r == cut.r0 ? z2 : height_at(cut.top, r);
      const Vec3 x3 = swept_point(s, s.origin + r * s.e1 + (lo + t * (hi - lo)) * s.e2, a);
      if (k == 0 || k == m || fixed[v]) {
        id[std::size_t(k) * nv + v] = Index(out.nodes.size());
        out.nodes.push_back(x3);
      } else {
        free_slot.push_back(Index(std::size_t(k) * nv + v));
        free_nodes.push_back(x3);
      }
    }
  }
  const Index first_free = Index(out.nodes.size());
  for (std::size_t i = 0; i < free_nodes.size(); ++i) {
    id[std::size_t(free_slot[i])] = Index(out.nodes.size());
    out.nodes.push_back(free_nodes[i]);
  }
  auto at = [&id, nv](Index v, int k) { return id[std::size_t(k) * nv + std::size_t(v)]; };
  auto face_tag = [&](int curve) {
    const auto f = s.side_of_curve.find(curve);
    return f == s.side_of_curve.end() ? 0 : f->second;
  };
  // Caps: the lower one reversed (it faces the other way in the disk's frame).
  for (const Quad& q : pb.quads) {
    double cx = 0, cy = 0;
    for (int i = 0; i < 4; ++i) {
      cx += 0.25 * disk.nodes[std::size_t(q[i])].x;
      cy += 0.25 * disk.nodes[std::size_t(q[i])].y;
    }
    const double r = std::hypot(cx, cy);
    out.quads.push_back({at(q[3], 0), at(q[2], 0), at(q[1], 0), at(q[0], 0)});
    out.quad_tags.push_back(face_tag(cut.bottom_tags[segment_at(cut.bottom, r)]));
    out.quads.push_back({at(q[0], m), at(q[1], m), at(q[2], m), at(q[3], m)});
    out.quad_tags.push_back(face_tag(cut.top_tags[segment_at(cut.top, r)]));
  }
  // The walls: each boundary edge of the disk (as its quad runs it) through the layers. On the
  // rim, tag 0: no CAD face (inside the solid, shared with the ring); a sector's radii lie on
  // the solid's caps (the first on the source, the last on the target).
  for (const Quad& q : pb.quads)
    for (int i = 0; i < 4; ++i) {
      const Index a = q[i], b = q[(i + 1) % 4];
      if (!boundary.count({a, b})) continue;
      const Vec3 xa = disk.nodes[std::size_t(a)], xb = disk.nodes[std::size_t(b)];
      const bool on_rim = rim[std::size_t(a)] && rim[std::size_t(b)];
      const bool first_radius =
          std::fabs(xa.y) + std::fabs(xb.y) <= 1e-12 * cut.r0 && xa.x + xb.x >= 0;
      const int tag = on_rim ? 0 : first_radius ? s.source_tag : s.target_tag;
      for (int k = 0; k < m; ++k) {
        out.quads.push_back({at(a, k), at(b, k), at(b, k + 1), at(a, k + 1)});
        out.quad_tags.push_back(tag);
      }
    }
  // The hexes: each disk quad (counter-clockwise) at level k below itself at level k + 1.
  for (int k = 0; k < m; ++k)
    for (const Quad& q : pb.quads) {
      out.hexes.push_back({at(q[0], k), at(q[1], k), at(q[2], k), at(q[3], k), at(q[0], k + 1),
                           at(q[1], k + 1), at(q[2], k + 1), at(q[3], k + 1)});
      out.hex_tags.push_back(1);
    }
  // Outward quads and positive hexes: the frame of the disk and levels may mirror space.
  double vol = 0;
  for (const Quad& q : out.quads) {
    const Vec3 &p0 = out.nodes[std::size_t(q[0])], &p1 = out.nodes[std::size_t(q[1])],
               &p2 = out.nodes[std::size_t(q[2])], &p3 = out.nodes[std::size_t(q[3])];
    vol += dot(p0, cross(p1, p2)) + dot(p0, cross(p2, p3));
  }
  if (vol < 0) {
    for (Quad& q : out.quads) std::swap(q[1], q[3]);
    for (Hex& x : out.hexes) {
      std::swap(x[1], x[3]);
      std::swap(x[5], x[7]);
    }
  }
  // Straight columns under a steep cap (a cone's) make skewed hexes at the top: the inside
  // nodes are raised by the general front's ascent of the worst scaled Jacobian (the caps and
  // the rim, shared with the ring, stay). Only a core whose worst hex is below 0.7: the ascent
  // costs more than the rest of the run on a fine sphere's core, whose hexes are good (measured:
  // 20 sweeps take the cone from 0.190 to 0.275, 8 to 0.218).
  if (front3d::worst_of(out.nodes, out.hexes) < 0.7) {
    front3d::OptimiseOptions oo;
    oo.sweeps = 20;
    front3d::optimise_min_jacobian(out.nodes, out.hexes, first_free, oo);
  }
  for (const auto& [key, name] : s.names)
    if (key.first == 2) out.names[key] = name;
  return out;
}

AxisSweep axis_sweep_surfaces(const SweptSolid& solid, const std::function<double(Vec3)>& size,
                              const std::function<Fields(const Domain2D&, bool)>& fields,
                              const QuadOptions& options) {
  // The profile's mean segment off the axis (the reader puts the axis at x = 0 exactly): the
  // size of the slices and of the cut.
  double h = 0;
  std::size_t segs = 0;
  for (const BoundaryLoop& l : solid.cap.loops)
    for (std::size_t i = 0; i < l.points.size(); ++i)
      if (!(l.points[i].x == 0 && l.points[(i + 1) % l.points.size()].x == 0)) {
        h += norm(l.points[(i + 1) % l.points.size()] - l.points[i]);
        ++segs;
      }
  h /= double(std::max<std::size_t>(1, segs));
  AxisSweep sw;
  sw.levels = sweep_levels(solid, size, h);
  if ((sw.levels.size() - 1) % 2) {  // the core's disk has one rim node per slice: even
    const std::size_t slices = sw.levels.size();
    sw.levels.clear();
    for (std::size_t k = 0; k < slices; ++k) sw.levels.push_back(double(k) / double(slices));
    sw.levels.push_back(1.0);
  }
  const double slices = double(sw.levels.size() - 1);
  // The disk's rim segments are about h (its arc is the angle times r0), but the cut keeps to
  // 0.6 of the radius where the profile stops being one band (a shaft's step, a sphere's
  // equator), leaving the ring room.
  const double r0 = std::min(slices * h / solid.angle, 0.6 * axis_core_limit(solid.cap));
  std::function<double(Vec2)> size2;
  if (size) size2 = [&](Vec2 q) { return size(solid.origin + q.x * solid.e1 + q.y * solid.e2); };
  sw.cut = cut_about_axis(solid.cap, r0, h, size2);
  const Domain2D disk = axis_core_disk(solid, r0, sw.levels, h);
  sw.ring_profile = mesh_quad(sw.cut.outer, fields(sw.cut.outer, false), options).mesh;
  sw.disk = mesh_quad(disk, fields(disk, true), options).mesh;
  return sw;
}

}  // namespace ila
