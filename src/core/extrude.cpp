// extrude_surface: the closed quad surface of a planar quad mesh swept along +z (the input of
// `ila hex` for prismatic examples, made by the project itself).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>

#include "core/sweep_parts.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/io.hpp"

namespace ila {

PlanarBoundary planar_boundary(const Mesh& planar) {
  if (!planar.hexes.empty() || planar.quads.empty())
    throw InputError("not a planar quad mesh (needs quads and no hexes)");
  for (const Quad& q : planar.quads)
    for (Index v : q)
      if (v < 0 || std::size_t(v) >= planar.nodes.size())
        throw InputError("a quad uses a node that does not exist");
  // Orientation: counter-clockwise from +z expected; a clockwise mesh is taken reversed.
  double area = 0;
  for (const Quad& q : planar.quads)
    for (int i = 0; i < 4; ++i)
      area += cross(xy(planar.nodes[q[i]]), xy(planar.nodes[q[(i + 1) % 4]]));
  PlanarBoundary pb;
  pb.quads = planar.quads;
  if (area < 0)
    for (Quad& q : pb.quads) std::swap(q[1], q[3]);
  for (const Vec3& p : planar.nodes)
    if (std::fabs(p.z) > 1e-9 * (1 + std::fabs(p.x) + std::fabs(p.y)))
      throw InputError("not a planar mesh (nodes off z = 0)");
  // Boundary edges: directed edges whose reverse is not used.
  std::map<std::pair<Index, Index>, int> directed;
  for (const Quad& q : pb.quads)
    for (int i = 0; i < 4; ++i) ++directed[{q[i], q[(i + 1) % 4]}];
  for (const auto& [e, n] : directed) {
    if (n > 1) throw InputError("not a conforming quad mesh (an edge used twice the same way)");
    if (!directed.count({e.second, e.first})) pb.boundary.push_back(e);
  }
  return pb;
}

bool is_full_turn(const SweptSolid& s) {
  return s.revolution && std::fabs(s.angle - 2 * std::acos(-1.0)) < 1e-12;
}

std::vector<double> size_integral(double length, int samples,
                                  const std::function<double(double)>& size_at, double fallback) {
  std::vector<double> cum(1, 0.0);
  for (int i = 0; i < samples; ++i) {
    double h = size_at((i + 0.5) / samples);
    if (!(h > 0) || !std::isfinite(h)) h = fallback;
    cum.push_back(cum.back() + length / samples / h);
  }
  return cum;
}

std::vector<double> equal_integral_fractions(const std::vector<double>& cum, int parts) {
  const int samples = int(cum.size()) - 1;
  std::vector<double> f(1, 0.0);
  std::size_t i = 0;
  for (int k = 1; k < parts; ++k) {
    const double want = cum.back() * k / parts;
    while (cum[i + 1] < want) ++i;
    f.push_back((double(i) + (want - cum[i]) / (cum[i + 1] - cum[i])) / samples);
  }
  f.push_back(1.0);
  return f;
}

namespace {

/// Drop the nodes no quad uses (first use order) and set the tag names.
void compact(Mesh& s, std::map<std::pair<int, int>, std::string> names) {
  std::vector<Index> renum(s.nodes.size(), kNone);
  std::vector<Vec3> kept;
  for (Quad& q : s.quads)
    for (Index& v : q) {
      if (renum[v] == kNone) {
        renum[v] = Index(kept.size());
        kept.push_back(s.nodes[v]);
      }
      v = renum[v];
    }
  s.nodes = std::move(kept);
  s.names = std::move(names);
  s.normalise_tags();
}

/// The closed surface of a planar mesh swept through layers + 1 levels: node v of level k is
/// place(v's point, k); the bottom cap faces backwards (tag bottom), the top cap is the mesh at
/// the last level (tag top), and boundary edge (a, b) x level k is a side quad tagged side(a, b).
/// The caller's `place` must keep the orientation (the sweep leaves the plane on the +z side).
Mesh sweep_to_surface(const Mesh& planar, int layers, const std::function<Vec3(Vec3, int)>& place,
                      int bottom, int top, const std::function<int(Index, Index)>& side,
                      std::map<std::pair<int, int>, std::string> names) {
  const PlanarBoundary pb = planar_boundary(planar);
  const std::vector<Quad>& quads = pb.quads;
  // Nodes: layer k of node v is v + k * N (only boundary nodes are used in the middle layers,
  // unused ones are dropped at the end).
  const Index n = Index(planar.nodes.size());
  Mesh s;
  s.kind = MeshKind::Surface;
  for (int k = 0; k <= layers; ++k)
    for (const Vec3& p : planar.nodes) s.nodes.push_back(place(p, k));
  for (const Quad& q : quads) {
    s.quads.push_back({q[0], q[3], q[2], q[1]});  // bottom faces -z
    s.quad_tags.push_back(bottom);
  }
  for (const Quad& q : quads) {
    s.quads.push_back({q[0] + layers * n, q[1] + layers * n, q[2] + layers * n, q[3] + layers * n});
    s.quad_tags.push_back(top);
  }
  for (int k = 0; k < layers; ++k)
    for (const auto& [a, b] : pb.boundary) {
      // The domain is on the left of a -> b, so (a, b, b', a') faces outwards.
      s.quads.push_back({a + k * n, b + k * n, b + (k + 1) * n, a + (k + 1) * n});
      s.quad_tags.push_back(side(a, b));
    }
  compact(s, std::move(names));
  return s;
}

/// The closed surface of a profile revolved by a whole turn: each boundary edge (a, b) of the
/// planar mesh (domain on the left) x level k is a quad (a_k, b_k, b_k+1, a_k+1) tagged with the
/// face swept from its curve, level L being level 0 again. The rotation runs along e1 x e2, so
/// these quads face outwards as the side quads of an extrusion do.
Mesh ring_surface(const Mesh& planar, const SweptSolid& prism, const std::vector<double>& levels) {
  const PlanarBoundary pb = planar_boundary(planar);
  std::map<std::pair<Index, Index>, int> curve_of;
  for (std::size_t i = 0; i < planar.segs.size(); ++i) {
    const auto [a, b] = planar.segs[i];
    curve_of[{std::min(a, b), std::max(a, b)}] =
        i < planar.seg_tags.size() ? planar.seg_tags[i] : 0;
  }
  const Index n = Index(planar.nodes.size());
  const int layers = int(levels.size()) - 1;
  Mesh s;
  s.kind = MeshKind::Surface;
  for (int k = 0; k < layers; ++k)
    for (const Vec3& p : planar.nodes)
      s.nodes.push_back(swept_point(prism, prism.origin + p.x * prism.e1 + p.y * prism.e2,
                                    levels[std::size_t(k)]));
  for (int k = 0; k < layers; ++k) {
    const Index lo = k * n, up = ((k + 1) % layers) * n;
    for (const auto& [a, b] : pb.boundary) {
      s.quads.push_back({a + lo, b + lo, b + up, a + up});
      const auto c = curve_of.find({std::min(a, b), std::max(a, b)});
      const auto f =
          c == curve_of.end() ? prism.side_of_curve.end() : prism.side_of_curve.find(c->second);
      s.quad_tags.push_back(f == prism.side_of_curve.end() ? 0 : f->second);
    }
  }
  compact(s, prism.names);
  return s;
}

}  // namespace

Mesh extrude_surface(const Mesh& planar, double height, int layers) {
  if (!(height > 0) || !std::isfinite(height))
    throw InputError(fmt::format("--height: must be a finite number > 0, got {:g}", height));
  if (layers < 1) throw InputError(fmt::format("--layers: must be >= 1, got {}", layers));
  return sweep_to_surface(
      planar, layers,
      [&](Vec3 p, int k) {
        return Vec3{p.x, p.y, height * k / layers};
      },
      1, 2, [](Index, Index) { return 3; },
      {{{2, 1}, "bottom"}, {{2, 2}, "top"}, {{2, 3}, "side"}});
}

Mesh swept_surface(const Mesh& planar, const SweptSolid& prism, const std::vector<double>& levels) {
  if (levels.size() < 2 || levels.front() != 0 || levels.back() != 1)
    throw InputError("prism levels must run from 0 to 1");
  for (std::size_t i = 0; i + 1 < levels.size(); ++i)
    if (!(levels[i] < levels[i + 1])) throw InputError("prism levels must increase");
  if (is_full_turn(prism)) return ring_surface(planar, prism, levels);
  // Side tag of each boundary edge: the side face swept from the curve of its segment.
  std::map<std::pair<Index, Index>, int> curve_of;
  for (std::size_t i = 0; i < planar.segs.size(); ++i) {
    const auto [a, b] = planar.segs[i];
    const int tag = i < planar.seg_tags.size() ? planar.seg_tags[i] : 0;
    curve_of[{std::min(a, b), std::max(a, b)}] = tag;
  }
  auto side = [&](Index a, Index b) {
    const auto c = curve_of.find({std::min(a, b), std::max(a, b)});
    if (c == curve_of.end()) return 0;
    const auto f = prism.side_of_curve.find(c->second);
    return f == prism.side_of_curve.end() ? 0 : f->second;
  };
  return sweep_to_surface(
      planar, int(levels.size()) - 1,
      [&](Vec3 p, int k) {
        return swept_point(prism, prism.origin + p.x * prism.e1 + p.y * prism.e2, levels[k]);
      },
      prism.source_tag, prism.target_tag, side, prism.names);
}

Vec3 swept_point(const SweptSolid& s, Vec3 p, double t) {
  if (!s.revolution) return p + t * s.sweep;
  // Rodrigues' rotation of p - axis_point about the unit axis by t * angle.
  const double a = t * s.angle, c = std::cos(a), sn = std::sin(a);
  const Vec3 v = p - s.axis_point;
  return s.axis_point + c * v + sn * cross(s.axis, v) + ((1 - c) * dot(s.axis, v)) * s.axis;
}

std::vector<double> sweep_levels(const SweptSolid& prism, const std::function<double(Vec3)>& size,
                                 double default_size) {
  // ∫ dt |sweep| / h along the line from the cap's centre, sampled finely enough for fields
  // that vary along the sweep (the paper's cylinder: 1.0 below, 1.5 above).
  // A revolution follows the arc of the cap's centre.
  constexpr int kSamples = 512;
  const double length =
      prism.revolution ? prism.angle * norm(cross(prism.axis, prism.cap_center - prism.axis_point))
                       : norm(prism.sweep);
  const std::vector<double> cum = size_integral(
      length, kSamples,
      [&](double t) { return size ? size(swept_point(prism, prism.cap_center, t)) : default_size; },
      default_size);
  // A revolution turns by at most 15 degrees per layer, so that the hexes stay close to prisms
  // (a layer's hexes lean by half its angle; the sweep's column walks would follow bends up to
  // 40 degrees, front3d/sweep.cpp).
  const int fewest =
      prism.revolution ? int(std::ceil(prism.angle / (std::acos(-1.0) / 12) - 1e-9)) : 1;
  const int layers = std::max(fewest, int(std::lround(cum.back())));
  return equal_integral_fractions(cum, layers);
}

Mesh revolve_surface(const Mesh& planar, double axis_x, double angle_deg, int slices) {
  if (!std::isfinite(axis_x))
    throw InputError(fmt::format("--revolve-axis: must be a finite number, got {:g}", axis_x));
  if (!(angle_deg > 0 && angle_deg <= 360))
    throw InputError(fmt::format("--angle: must be in (0, 360] degrees, got {:g}", angle_deg));
  const bool ring = angle_deg == 360;
  if (slices < (ring ? 3 : 1))
    throw InputError(
        fmt::format("--slices: must be >= {} for this angle, got {}", ring ? 3 : 1, slices));
  const PlanarBoundary pb = planar_boundary(planar);
  // Radius x - axis_x: every node used must be strictly on one side of the axis.
  double lo = INFINITY, hi = -INFINITY, extent = 0;
  for (const Quad& q : pb.quads)
    for (Index v : q) {
      const double r = planar.nodes[v].x - axis_x;
      lo = std::min(lo, r);
      hi = std::max(hi, r);
      extent = std::max(extent, std::fabs(r));
    }
  if (!(lo > 1e-9 * extent) && !(hi < -1e-9 * extent))
    throw InputError(
        "--revolve-axis: the mesh touches or crosses the axis (every node must be "
        "on one side of it)");
  // The mesh on the side x < axis_x is mirrored so that the radius is positive (the quads then
  // run clockwise: the orientation is taken reversed).
  const double side = lo > 0 ? 1.0 : -1.0;
  std::vector<Quad> quads = pb.quads;
  auto boundary = pb.boundary;
  if (side < 0) {
    for (Quad& q : quads) std::swap(q[1], q[3]);
    for (auto& e : boundary) std::swap(e.first, e.second);
  }
  const Index n = Index(planar.nodes.size());
  const int rings = ring ? slices : slices + 1;  // node layers (360: the last is the first)
  Mesh s;
  s.kind = MeshKind::Surface;
  for (int k = 0; k < rings; ++k) {
    const double t = angle_deg * M_PI / 180 * k / slices;
    for (const Vec3& p : planar.nodes) {
      const double r = side * (p.x - axis_x);
      s.nodes.push_back({r * std::cos(t), r * std::sin(t), p.y});
    }
  }
  // The 2-D normal +z maps to -t at t = 0 ((x, y) -> (x, z), x cross z = -y), so sweeping along
  // +t is an extrusion along -z: the start cap is the mesh as given, the end cap reversed and
  // a side face (a, a', b', b).
  if (!ring) {
    for (const Quad& q : quads) {
      s.quads.push_back(q);
      s.quad_tags.push_back(1);
    }
    for (const Quad& q : quads) {
      const Index o = slices * n;
      s.quads.push_back({q[0] + o, q[3] + o, q[2] + o, q[1] + o});
      s.quad_tags.push_back(2);
    }
  }
  for (int k = 0; k < slices; ++k) {
    const Index a0 = k * n, a1 = ((k + 1) % rings) * n;
    for (const auto& [a, b] : boundary) {
      s.quads.push_back({a + a0, a + a1, b + a1, b + a0});
      s.quad_tags.push_back(3);
    }
  }
  if (ring)
    compact(s, {{{2, 3}, "surface"}});
  else
    compact(s, {{{2, 1}, "start"}, {{2, 2}, "end"}, {{2, 3}, "side"}});
  return s;
}

}  // namespace ila
