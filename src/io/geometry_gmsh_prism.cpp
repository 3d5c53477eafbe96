// The Gmsh SDK adapter, solids: a CAD or .geo solid that is the extrusion of one planar face
// becomes a PrismSolid (the CAD input of `ila hex`). Part of the plugin libilamesh_gmsh.so, with
// geometry_gmsh.cpp, whose session, curve meshing and loop helpers it shares (gmsh_sdk.hpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <tuple>

#include "io/gmsh_sdk.hpp"

namespace ila::geometry {

namespace {

using namespace sdk;

/// Points along curve `c` at n + 1 equally spaced parameters (both ends included).
std::vector<Vec3> sample_curve(int c, int n = 24) {
  std::vector<double> lo, hi, u, xyz;
  gmsh::model::getParametrizationBounds(1, c, lo, hi);
  std::vector<Vec3> pts;
  if (lo.size() != 1 || hi.size() != 1) return pts;
  for (int k = 0; k <= n; ++k) u.push_back(lo[0] + (hi[0] - lo[0]) * k / n);
  gmsh::model::getValue(1, c, u, xyz);
  for (std::size_t i = 0; 3 * i + 2 < xyz.size(); ++i)
    pts.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
  return pts;
}

/// Bounding box of an entity as (low corner, high corner).
std::pair<Vec3, Vec3> entity_box(int dim, int tag) {
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
  return {{x0, y0, z0}, {x1, y1, z1}};
}

/// Tags of the boundary entities of (dim, tag), unsigned, in Gmsh's order.
std::vector<int> boundary_tags(int dim, int tag) {
  gmsh::vectorpair out;
  gmsh::model::getBoundary({{dim, tag}}, out, false, false, false);
  std::vector<int> tags;
  for (const auto& [d, t] : out) tags.push_back(std::abs(t));
  return tags;
}

/// A face of the solid: its curves and, when it is planar, its unit normal.
struct FaceInfo {
  int tag = 0;              ///< CAD surface tag
  std::vector<int> curves;  ///< its boundary curves
  bool planar = false;      ///< every sample lies in one plane (within the tolerance)
  Vec3 normal;              ///< unit normal of that plane (sign arbitrary) when planar
  Vec3 point;               ///< a point of the plane (the samples' mean) when planar
  Vec3 lo, hi;              ///< bounding box
};

/// Whether face f is planar: its boundary samples and a grid of points of its parametrisation
/// all lie within `tol` of the plane through their mean, normal along the least spread.
FaceInfo face_info(int f, double tol) {
  FaceInfo fi;
  fi.tag = f;
  fi.curves = boundary_tags(2, f);
  std::tie(fi.lo, fi.hi) = entity_box(2, f);
  std::vector<Vec3> pts;
  for (const int c : fi.curves) {
    const std::vector<Vec3> s = sample_curve(c);
    pts.insert(pts.end(), s.begin(), s.end());
  }
  std::vector<double> lo, hi;
  gmsh::model::getParametrizationBounds(2, f, lo, hi);
  if (lo.size() == 2 && hi.size() == 2 && std::isfinite(lo[0] + lo[1] + hi[0] + hi[1])) {
    std::vector<double> uv, xyz;
    for (int i = 1; i < 6; ++i)
      for (int j = 1; j < 6; ++j) {
        uv.push_back(lo[0] + (hi[0] - lo[0]) * i / 6.0);
        uv.push_back(lo[1] + (hi[1] - lo[1]) * j / 6.0);
      }
    gmsh::model::getValue(2, f, uv, xyz);
    for (std::size_t i = 0; 3 * i + 2 < xyz.size(); ++i)
      pts.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
  }
  if (pts.size() < 3) return fi;
  Vec3 mean{0, 0, 0};
  for (const Vec3& p : pts) mean = mean + p;
  mean = (1.0 / double(pts.size())) * mean;
  // Normal: the largest cross product of spreads from the mean (Newell-free, order-free).
  Vec3 far = pts[0];
  for (const Vec3& p : pts)
    if (norm(p - mean) > norm(far - mean)) far = p;
  const Vec3 a = far - mean;
  Vec3 best{0, 0, 0};
  for (const Vec3& p : pts) {
    const Vec3 c = cross(a, p - mean);
    if (norm(c) > norm(best)) best = c;
  }
  if (!(norm(best) > 0)) return fi;
  const Vec3 n = (1.0 / norm(best)) * best;
  for (const Vec3& p : pts)
    if (std::fabs(dot(p - mean, n)) > tol) return fi;
  fi.planar = true;
  fi.normal = n;
  fi.point = mean;
  return fi;
}

/// Distance from p to curve c (orthogonal projection by the CAD kernel).
double distance_to_curve(int c, Vec3 p) {
  std::vector<double> closest, par;
  gmsh::model::getClosestPoint(1, c, {p.x, p.y, p.z}, closest, par);
  if (closest.size() < 3) return INFINITY;
  return norm(Vec3{closest[0], closest[1], closest[2]} - p);
}

/// Why caps a -> b (b = a moved by d) do not make the solid a prism, or "" when they do: every
/// curve of b is a curve of a moved by d; every other curve of the solid is a straight segment
/// along d from a's boundary to b's; every other face touches a.
std::string prism_mismatch(const FaceInfo& a, const FaceInfo& b, Vec3 d,
                           const std::vector<FaceInfo>& faces, double tol) {
  if (a.curves.size() != b.curves.size()) return "the caps have different numbers of curves";
  std::vector<bool> used(a.curves.size(), false);
  for (const int cb : b.curves) {
    const auto [blo, bhi] = entity_box(1, cb);
    bool found = false;
    for (std::size_t i = 0; i < a.curves.size() && !found; ++i) {
      if (used[i]) continue;
      const auto [alo, ahi] = entity_box(1, a.curves[i]);
      if (norm(blo - d - alo) > 10 * tol || norm(bhi - d - ahi) > 10 * tol) continue;
      bool on = true;
      for (const Vec3& p : sample_curve(cb, 12))
        if (distance_to_curve(a.curves[i], p - d) > tol) {
          on = false;
          break;
        }
      if (on) used[i] = found = true;
    }
    if (!found)
      return fmt::format("curve {} of the cap {} is not a curve of the cap {} moved", cb, b.tag,
                         a.tag);
  }
  const double along = dot(d, a.normal);
  for (const FaceInfo& f : faces) {
    if (f.tag == a.tag || f.tag == b.tag) continue;
    bool touches = false;
    for (const int c : f.curves) {
      if (std::find(a.curves.begin(), a.curves.end(), c) != a.curves.end()) {
        touches = true;
        continue;
      }
      if (std::find(b.curves.begin(), b.curves.end(), c) != b.curves.end()) continue;
      // A lateral curve: the points p - t d (t from p's height over the source cap) coincide.
      const std::vector<Vec3> s = sample_curve(c, 12);
      if (s.empty()) return fmt::format("curve {} has no parametrisation", c);
      auto base = [&](Vec3 p) {
        const double t = dot(p - a.point, a.normal) / along;
        return std::pair<Vec3, double>{p - t * d, t};
      };
      const Vec3 q0 = base(s.front()).first;
      for (const Vec3& p : s) {
        const auto [q, t] = base(p);
        if (norm(q - q0) > tol || t < -1e-9 || t > 1 + 1e-9)
          return fmt::format("curve {} of face {} is not a straight edge along the extrusion", c,
                             f.tag);
      }
    }
    if (!touches)
      return fmt::format(
          "side face {} does not touch the cap {} (the side is split along the "
          "extrusion)",
          f.tag, a.tag);
  }
  return "";
}

/// Unit vector.
Vec3 unit(Vec3 v) {
  return (1.0 / norm(v)) * v;
}

/// The extrusion found in the open model: caps, frame, side faces; the cap not yet discretised.
PrismSolid find_prism(const std::string& path, const SizeFunction3& size, int volume) {
  const auto [vlo, vhi] = entity_box(3, volume);
  const double diag = norm(vhi - vlo);
  const double tol = 1e-6 * diag + 1e-9;
  std::vector<FaceInfo> faces;
  for (const int f : boundary_tags(3, volume)) faces.push_back(face_info(f, tol));
  std::string why = "it has no two planar faces that are translates of each other";
  int best_curves = -1;
  PrismSolid best;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (std::size_t j = i + 1; j < faces.size(); ++j) {
      const FaceInfo &a = faces[i], &b = faces[j];
      if (!a.planar || !b.planar || std::fabs(dot(a.normal, b.normal)) < 1 - 1e-9) continue;
      if (norm((b.hi - b.lo) - (a.hi - a.lo)) > 10 * tol) continue;
      const Vec3 d = 0.5 * (b.lo + b.hi) - 0.5 * (a.lo + a.hi);
      if (std::fabs(dot(d, a.normal)) <= tol) continue;
      if (int(a.curves.size()) <= best_curves) continue;
      const std::string m = prism_mismatch(a, b, d, faces, tol);
      if (!m.empty()) {
        why = fmt::format("faces {} and {} are not the caps of an extrusion: {}", a.tag, b.tag, m);
        continue;
      }
      best_curves = int(a.curves.size());
      // The source is the cap with the smaller size (the finer cross-section); at equal sizes
      // the one the sweep leaves along the positive direction of its main axis (z up: the
      // bottom cap), so that a cap in the x-y plane keeps its x and y as plane coordinates.
      const double main = std::fabs(d.z) >= std::max(std::fabs(d.x), std::fabs(d.y)) ? d.z
                          : std::fabs(d.y) >= std::fabs(d.x)                         ? d.y
                                                                                     : d.x;
      bool flip = main < 0;
      if (size) {
        const double ha = size(0.5 * (a.lo + a.hi)), hb = size(0.5 * (b.lo + b.hi));
        if (ha != hb) flip = hb < ha;
      }
      const FaceInfo& src = flip ? b : a;
      const FaceInfo& dst = flip ? a : b;
      PrismSolid p;
      p.sweep = flip ? -1.0 * d : d;
      const Vec3 n = dot(src.normal, p.sweep) > 0 ? src.normal : -1.0 * src.normal;
      const Vec3 axis = std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      p.e1 = unit(axis - dot(axis, n) * n);
      p.e2 = cross(n, p.e1);
      p.origin = dot(src.point, n) * n;
      p.cap_center = 0.5 * (src.lo + src.hi);
      p.source_tag = src.tag;
      p.target_tag = dst.tag;
      p.volume_tag = volume;
      p.faces = faces.size();
      best = std::move(p);
    }
  if (best_curves < 0)
    throw InputError(
        fmt::format("{}: the solid is not an extrusion of a planar face ({}); ila hex "
                    "reads such CAD solids, otherwise give it the solid's closed quad "
                    "surface",
                    path, why));
  // Side faces: the other face at each source curve.
  const FaceInfo* src = nullptr;
  for (const FaceInfo& f : faces)
    if (f.tag == best.source_tag) src = &f;
  for (const int c : src->curves) {
    std::vector<int> up, down;
    gmsh::model::getAdjacencies(1, c, up, down);
    for (const int f : up)
      if (f != best.source_tag &&
          std::any_of(faces.begin(), faces.end(), [f](const FaceInfo& x) { return x.tag == f; }))
        best.side_of_curve[c] = f;
    if (!best.side_of_curve.count(c))
      throw InputError(
          fmt::format("{}: curve {} of the cap {} borders no side face", path, c, best.source_tag));
  }
  // The kernel's volume, when it has one (OpenCASCADE: the built-in kernel computes none), must
  // be the cap's area times the height: this catches side faces that bulge between straight
  // edges, which the curve checks above cannot see.
  gmsh::vectorpair occ_volumes;
  gmsh::model::occ::getEntities(occ_volumes, 3);
  if (std::find(occ_volumes.begin(), occ_volumes.end(), std::pair<int, int>{3, volume}) !=
      occ_volumes.end()) {
    double vol = 0, area = 0;
    gmsh::model::occ::getMass(3, volume, vol);
    gmsh::model::occ::getMass(2, best.source_tag, area);
    const double height = dot(best.sweep, cross(best.e1, best.e2));
    if (std::fabs(vol - area * height) > 1e-6 * std::fabs(vol))
      throw InputError(
          fmt::format("{}: the solid is not an extrusion of its face {}: its volume "
                      "{:g} is not the face's area {:g} times the height {:g}",
                      path, best.source_tag, vol, area, height));
    best.cad_volume = vol;
  }
  return best;
}

/// Everything of read_prism_solid under one session.
PrismSolid read_prism_in_session(const std::string& path, const SizeFunction3& size) {
  gmsh::open(path);
  if (const std::string e = Session::first_error(); !e.empty())
    throw InputError(path + ": " + without_path(e, path));
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  if (volumes.empty())
    throw InputError(path +
                     ": has no volume; ila hex needs a solid (or the closed quad surface of one)");
  if (volumes.size() > 1)
    throw InputError(fmt::format("{}: has {}; ila hex meshes one solid for now", path,
                                 count(volumes.size(), "volume")));
  PrismSolid p = find_prism(path, size, volumes[0].second);
  PlaneFrame frame;
  frame.origin = p.origin;
  frame.e1 = p.e1;
  frame.e2 = p.e2;
  const std::vector<int> curve_tags = boundary_tags(2, p.source_tag);
  SizeFunction size2;
  if (size) size2 = [&size, frame](Vec2 q) { return size(frame.to_space(q)); };
  if (size) check_size_budget(curve_tags, size2, path, frame);
  std::function<double(double, double, double)> h;
  if (size) h = [&size](double x, double y, double z) { return size({x, y, z}); };
  const std::vector<CurveMesh> curves = mesh_curves(path, curve_tags, h, frame, 3);
  if (curves.empty()) throw InputError(path + ": the cap has no meshed boundary curve");
  for (const int dim : {2, 3})
    for (const auto& [e, name] : physical_names(dim)) p.names.emplace(std::pair{dim, e}, name);
  PieceLoops loops = chain_loops(curves, size2, path);
  const CurveSize target = [&](Vec2 q, int) { return size2 ? size2(q) : 0.0; };
  p.cap = assemble(std::move(loops), target, {}, path);
  check_and_orient(p.cap.loops, path, "curve", true);
  return p;
}

}  // namespace

/// read_prism_solid's work, inside the plugin.
PrismSolid read_prism_sdk(const std::string& path, const SizeFunction3& size) {
  return sdk::in_session(path, [&] { return read_prism_in_session(path, size); });
}

}  // namespace ila::geometry

// The plugin's entry point for solids (the planar ones are in geometry_gmsh.cpp), with C linkage
// so that dlsym finds it by name.
// A solid that is an extrusion, for `ila hex`:
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_prism(
    const char* path, const ila::SizeFunction3* size, ila::PrismSolid* out, std::string* message) {
  return ila::geometry::sdk::guarded(message,
                                     [&] { *out = ila::geometry::read_prism_sdk(path, *size); });
}
