// The Gmsh SDK adapter, solids: a CAD or .geo solid that is the extrusion or the revolution of one
// planar face becomes a SweptSolid (the CAD input of `ila hex`). Part of the plugin
// libilamesh_gmsh.so, with geometry_gmsh.cpp, whose session, curve meshing and loop helpers it
// shares (gmsh_sdk.hpp).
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

/// Unit vector.
Vec3 unit(Vec3 v) {
  return (1.0 / norm(v)) * v;
}

/// A candidate motion taking cap a onto cap b: a translation by d, or a rotation about the axis
/// through ap along the unit u by angle (right-handed, 0 < angle < 2 pi).
struct Motion {
  bool rotation = false;  ///< false: translation by d
  Vec3 d;                 ///< translation
  Vec3 ap;                ///< a point of the axis (rotation)
  Vec3 u;                 ///< unit axis (rotation)
  double angle = 0;       ///< rotation angle, radians
  /// p rotated about the axis by t (radians).
  Vec3 rotate(Vec3 p, double t) const {
    const double c = std::cos(t), sn = std::sin(t);
    const Vec3 v = p - ap;
    return ap + c * v + sn * cross(u, v) + ((1 - c) * dot(u, v)) * u;
  }
  /// A point of the target side moved back to the source side.
  Vec3 back(Vec3 p) const { return rotation ? rotate(p, -angle) : p - d; }
};

/// Angle of p about the motion's axis from the half-plane of cap a (the axis lies in a's plane;
/// `ref` is the unit direction in that plane from the axis towards a), in [-1e-7, 2 pi - 1e-7)
/// so that points of a are near 0 whatever side of 0 rounding puts them, and angles up to
/// almost a full turn are kept (a revolution by 278 degrees was missed while the range was
/// [-pi/2, 3 pi/2)).
double angle_about(const Motion& m, Vec3 ref, Vec3 p) {
  const Vec3 w = p - m.ap;
  double phi = std::atan2(dot(cross(m.u, ref), w), dot(ref, w));
  if (phi < -1e-7) phi += 2 * std::acos(-1.0);
  return phi;
}

/// Why caps a -> b (b = a moved by m) do not make the solid a sweep, or "" when they do: every
/// curve of b is a curve of a moved; every other curve of the solid is a straight segment along
/// d (translation) or an arc about the axis (rotation) from a's boundary to b's; every other face
/// touches a.
std::string sweep_mismatch(const FaceInfo& a, const FaceInfo& b, const Motion& m,
                           const std::vector<FaceInfo>& faces, double tol) {
  if (a.curves.size() != b.curves.size()) return "the caps have different numbers of curves";
  std::vector<bool> used(a.curves.size(), false);
  for (const int cb : b.curves) {
    const auto [blo, bhi] = entity_box(1, cb);
    const std::vector<Vec3> s = sample_curve(cb, 12);
    bool found = false;
    for (std::size_t i = 0; i < a.curves.size() && !found; ++i) {
      if (used[i]) continue;
      if (!m.rotation) {
        const auto [alo, ahi] = entity_box(1, a.curves[i]);
        if (norm(blo - m.d - alo) > 10 * tol || norm(bhi - m.d - ahi) > 10 * tol) continue;
      }
      bool on = true;
      for (const Vec3& p : s)
        if (distance_to_curve(a.curves[i], m.back(p)) > tol) {
          on = false;
          break;
        }
      if (on) used[i] = found = true;
    }
    if (!found)
      return fmt::format("curve {} of the cap {} is not a curve of the cap {} moved", cb, b.tag,
                         a.tag);
  }
  const double along = dot(m.d, a.normal);
  const Vec3 ref = m.rotation ? unit(cross(a.normal, m.u)) : Vec3{};
  const Vec3 toward = m.rotation && dot(a.point - m.ap, ref) < 0 ? -1.0 * ref : ref;
  for (const FaceInfo& f : faces) {
    if (f.tag == a.tag || f.tag == b.tag) continue;
    bool touches = false;
    for (const int c : f.curves) {
      if (std::find(a.curves.begin(), a.curves.end(), c) != a.curves.end()) {
        touches = true;
        continue;
      }
      if (std::find(b.curves.begin(), b.curves.end(), c) != b.curves.end()) continue;
      const std::vector<Vec3> s = sample_curve(c, 12);
      if (s.empty()) return fmt::format("curve {} has no parametrisation", c);
      if (m.rotation) {
        // A lateral arc: constant radius and height about the axis, angles within the sweep.
        const Vec3 q0 = s.front() - m.ap;
        const double z0 = dot(q0, m.u), r0 = norm(q0 - z0 * m.u);
        for (const Vec3& p : s) {
          const Vec3 q = p - m.ap;
          const double z = dot(q, m.u), r = norm(q - z * m.u);
          const double phi = angle_about(m, toward, p);
          if (std::fabs(z - z0) > tol || std::fabs(r - r0) > tol || phi < -1e-7 ||
              phi > m.angle + 1e-7)
            return fmt::format("curve {} of face {} is not an arc about the revolution axis", c,
                               f.tag);
        }
        continue;
      }
      // A lateral curve: the points p - t d (t from p's height over the source cap) coincide.
      auto base = [&](Vec3 p) {
        const double t = dot(p - a.point, a.normal) / along;
        return std::pair<Vec3, double>{p - t * m.d, t};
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
          "sweep)",
          f.tag, a.tag);
  }
  return "";
}

/// The rotation taking cap a onto cap b, read off a lateral curve of a side face touching a (an
/// arc through three of its points; its end on a fixes the sense), or nothing when that curve
/// is straight or the axis is not in a's plane (a revolved profile has its axis in its plane).
std::optional<Motion> rotation_candidate(const FaceInfo& a, const FaceInfo& b,
                                         const std::vector<FaceInfo>& faces, double tol) {
  for (const FaceInfo& f : faces) {
    if (f.tag == a.tag || f.tag == b.tag) continue;
    const bool touches = std::any_of(f.curves.begin(), f.curves.end(), [&](int c) {
      return std::find(a.curves.begin(), a.curves.end(), c) != a.curves.end();
    });
    if (!touches) continue;
    for (const int c : f.curves) {
      if (std::find(a.curves.begin(), a.curves.end(), c) != a.curves.end() ||
          std::find(b.curves.begin(), b.curves.end(), c) != b.curves.end())
        continue;
      std::vector<Vec3> s = sample_curve(c, 2);
      if (s.size() != 3) return std::nullopt;
      double da = INFINITY, db = INFINITY;
      for (const int x : a.curves) da = std::min(da, distance_to_curve(x, s.front()));
      for (const int x : b.curves) db = std::min(db, distance_to_curve(x, s.front()));
      if (db < da) std::reverse(s.begin(), s.end());  // from a to b
      const Vec3 n = cross(s[1] - s[0], s[2] - s[1]);
      const double span = norm(s[2] - s[0]) + norm(s[1] - s[0]);
      if (!(norm(n) > 1e-6 * span * span)) return std::nullopt;  // straight: not a rotation
      // Centre of the circle through the three points.
      const Vec3 p = s[0] - s[2], q = s[1] - s[2];
      const Vec3 pq = cross(p, q);
      const Vec3 centre =
          s[2] + (1.0 / (2 * dot(pq, pq))) * cross(dot(p, p) * q - dot(q, q) * p, pq);
      Motion m;
      m.rotation = true;
      m.ap = centre;
      m.u = unit(n);
      if (std::fabs(dot(m.u, a.normal)) > 1e-6 || std::fabs(dot(centre - a.point, a.normal)) > tol)
        return std::nullopt;
      Vec3 ref = unit(cross(a.normal, m.u));
      if (dot(a.point - m.ap, ref) < 0) ref = -1.0 * ref;
      m.angle = angle_about(m, ref, s[2]);
      if (!(m.angle > 1e-6) || !(m.angle < 2 * std::acos(-1.0) - 1e-6)) return std::nullopt;
      return m;
    }
  }
  return std::nullopt;
}

/// The sweep found in the open model: caps, frame, side faces; the cap not yet discretised.
std::optional<SweptSolid> find_sweep(const std::string& path, const SizeFunction3& size, int volume,
                                     std::string& why) {
  const auto [vlo, vhi] = entity_box(3, volume);
  const double diag = norm(vhi - vlo);
  const double tol = 1e-6 * diag + 1e-9;
  std::vector<FaceInfo> faces;
  for (const int f : boundary_tags(3, volume)) faces.push_back(face_info(f, tol));
  why = "it has no two planar faces that are translates or rotations of each other";
  int best_curves = -1;
  SweptSolid best;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (std::size_t j = i + 1; j < faces.size(); ++j) {
      const FaceInfo &a = faces[i], &b = faces[j];
      if (!a.planar || !b.planar || a.curves.size() != b.curves.size()) continue;
      if (int(a.curves.size()) <= best_curves) continue;
      Motion m;
      const bool parallel = std::fabs(dot(a.normal, b.normal)) >= 1 - 1e-9;
      const Vec3 d = 0.5 * (b.lo + b.hi) - 0.5 * (a.lo + a.hi);
      if (parallel && norm((b.hi - b.lo) - (a.hi - a.lo)) <= 10 * tol &&
          std::fabs(dot(d, a.normal)) > tol) {
        m.d = d;
      } else if (const std::optional<Motion> r = rotation_candidate(a, b, faces, tol)) {
        m = *r;
      } else {
        continue;
      }
      const std::string mis = sweep_mismatch(a, b, m, faces, tol);
      if (!mis.empty()) {
        why = fmt::format("faces {} and {} are not the caps of {}: {}", a.tag, b.tag,
                          m.rotation ? "a revolution" : "an extrusion", mis);
        continue;
      }
      best_curves = int(a.curves.size());
      // The source is the cap with the smaller size (the finer cross-section); at equal sizes,
      // for an extrusion the one the sweep leaves along the positive direction of its main
      // axis (z up: the bottom cap), so that a cap in the x-y plane keeps its x and y as plane
      // coordinates; for a revolution the one it leaves turning right-handed about its axis.
      const double main = std::fabs(d.z) >= std::max(std::fabs(d.x), std::fabs(d.y)) ? d.z
                          : std::fabs(d.y) >= std::fabs(d.x)                         ? d.y
                                                                                     : d.x;
      bool flip = !m.rotation && main < 0;
      if (size) {
        const double ha = size(0.5 * (a.lo + a.hi)), hb = size(0.5 * (b.lo + b.hi));
        if (ha != hb) flip = hb < ha;
      }
      const FaceInfo& src = flip ? b : a;
      const FaceInfo& dst = flip ? a : b;
      SweptSolid p;
      p.revolution = m.rotation;
      Vec3 motion;  // direction the source cap leaves in
      if (m.rotation) {
        p.axis_point = m.ap;
        p.axis = flip ? -1.0 * m.u : m.u;
        p.angle = m.angle;
        motion = cross(p.axis, src.point - p.axis_point);
      } else {
        p.sweep = flip ? -1.0 * d : d;
        motion = p.sweep;
      }
      const Vec3 n = dot(src.normal, motion) > 0 ? src.normal : -1.0 * src.normal;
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
  if (best_curves < 0) return std::nullopt;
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
  // A revolved cap must keep off the axis: where it touches it, the sweep's hexes would be
  // degenerate (wedges with an edge of length 0).
  if (best.revolution)
    for (const int c : src->curves)
      for (const Vec3& p : sample_curve(c, 24)) {
        const Vec3 q = p - best.axis_point;
        if (norm(q - dot(q, best.axis) * best.axis) <= tol)
          throw InputError(fmt::format(
              "{}: the cap {} touches the revolution axis (at {:g} {:g} {:g}): a swept hex mesh "
              "would be degenerate there; mesh the solid's surface another way",
              path, best.source_tag, p.x, p.y, p.z));
      }
  // The kernel's volume, when it has one (OpenCASCADE: the built-in kernel computes none), must
  // be what the sweep encloses: the cap's area times the height (extrusion) or times the path
  // of its centroid (revolution, Pappus). This catches side faces that bulge between their
  // edges, which the curve checks above cannot see.
  gmsh::vectorpair occ_volumes;
  gmsh::model::occ::getEntities(occ_volumes, 3);
  if (std::find(occ_volumes.begin(), occ_volumes.end(), std::pair<int, int>{3, volume}) !=
      occ_volumes.end()) {
    double vol = 0, area = 0;
    gmsh::model::occ::getMass(3, volume, vol);
    gmsh::model::occ::getMass(2, best.source_tag, area);
    double length = dot(best.sweep, cross(best.e1, best.e2));
    if (best.revolution) {
      double cx = 0, cy = 0, cz = 0;
      gmsh::model::occ::getCenterOfMass(2, best.source_tag, cx, cy, cz);
      const Vec3 q = Vec3{cx, cy, cz} - best.axis_point;
      length = best.angle * norm(q - dot(q, best.axis) * best.axis);
    }
    if (std::fabs(vol - area * length) > 1e-6 * std::fabs(vol))
      throw InputError(fmt::format(
          "{}: the solid is not {} of its face {}: its volume {:g} is not the face's area {:g} "
          "times {} {:g}",
          path, best.revolution ? "a revolution" : "an extrusion", best.source_tag, vol, area,
          best.revolution ? "the path of its centroid" : "the height", length));
    best.cad_volume = vol;
  }
  return best;
}

/// Everything of read_swept_solid under one session.
/// A closed curve of the solid that is a circle: its centre, unit normal and radius.
struct CircleInfo {
  int tag = 0;        ///< CAD curve tag
  int point = 0;      ///< its one vertex (where the profile's vertex was)
  Vec3 centre;        ///< centre (on the revolution axis)
  Vec3 normal;        ///< unit normal of its plane (the axis, up to sign)
  double radius = 0;  ///< radius
};

/// The circle through curve c's samples, when c is closed (one vertex) and round.
std::optional<CircleInfo> closed_circle(int c, double tol) {
  gmsh::vectorpair ends;
  gmsh::model::getBoundary({{1, c}}, ends, false, false, false);
  if (ends.size() > 2 || (ends.size() == 2 && ends[0].second != ends[1].second))
    return std::nullopt;
  const std::vector<Vec3> s = sample_curve(c, 12);
  if (s.size() != 13) return std::nullopt;
  const Vec3 a = s[0], b = s[4], d = s[8];
  const Vec3 n = cross(b - a, d - b);
  if (!(norm(n) > 0)) return std::nullopt;
  const Vec3 p = a - d, q = b - d, pq = cross(p, q);
  CircleInfo ci;
  ci.tag = c;
  ci.point = ends.empty() ? 0 : std::abs(ends[0].second);
  ci.centre = d + (1.0 / (2 * dot(pq, pq))) * cross(dot(p, p) * q - dot(q, q) * p, pq);
  ci.normal = unit(n);
  ci.radius = norm(a - ci.centre);
  for (const Vec3& x : s)
    if (std::fabs(norm(x - ci.centre) - ci.radius) > tol ||
        std::fabs(dot(x - ci.centre, ci.normal)) > tol)
      return std::nullopt;
  return ci;
}

/// A solid of full revolution (a ring: flanges, grooved tubes, tori), or why not. Every face is
/// a surface of revolution about one axis: bounded by circles about it (its parallels) and, for
/// a curved face, its seam (a meridian, twice in its boundary). The profile in the seams'
/// half-plane is made of the seams (meshed by Gmsh) and, for each plane face (an annulus between
/// two circles), the straight segment joining the circles' vertices. The profile must keep off
/// the axis. It is returned as the cap (plane coordinates: radius, height along the axis), with
/// revolution = true, angle = 2 pi and no cap faces (source and target tags 0).
std::optional<SweptSolid> full_revolution(const std::string& path, const SizeFunction3& size,
                                          int volume, const std::vector<FaceInfo>& faces,
                                          double tol, std::string& why) {
  // Every closed round curve may give the axis (a torus's parallel and meridian are both seams
  // and both circles): the first axis that every face agrees with is taken.
  std::vector<std::map<int, int>> uses(faces.size());  // per face: curve -> times in its boundary
  std::map<int, CircleInfo> round;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    gmsh::vectorpair b;
    gmsh::model::getBoundary({{2, faces[i].tag}}, b, false, false, false);
    for (const auto& [d, c] : b) ++uses[i][std::abs(c)];
    for (const auto& [c, n] : uses[i])
      if (!round.count(c))
        if (const std::optional<CircleInfo> ci = closed_circle(c, tol)) round.emplace(c, *ci);
  }
  if (round.empty()) {
    why = "it has no circles about an axis";
    return std::nullopt;
  }
  std::map<int, CircleInfo> circles;        // the parallels about the axis found
  std::vector<std::pair<int, int>> seams;   // (meridian curve, face)
  std::vector<std::pair<int, int>> annuli;  // (circle a, circle b) of a face without a seam
  std::vector<int> annulus_face;
  Vec3 u, a;
  std::string first_why;
  bool found = false;
  for (const auto& [t0, c0] : round) {
    u = c0.normal;
    a = c0.centre;
    circles.clear();
    seams.clear();
    annuli.clear();
    annulus_face.clear();
    auto parallel = [&](int c) {
      const auto r = round.find(c);
      if (r == round.end()) return false;
      const Vec3 off = r->second.centre - a;
      return std::fabs(std::fabs(dot(r->second.normal, u)) - 1) <= 1e-6 &&
             norm(off - dot(off, u) * u) <= tol;
    };
    std::string bad;
    for (std::size_t i = 0; i < faces.size() && bad.empty(); ++i) {
      std::vector<int> par;  // parallels, by use
      int seam = 0, seam_uses = 0;
      for (const auto& [c, n] : uses[i]) {
        if (parallel(c)) {
          circles.emplace(c, round.at(c));
          for (int k = 0; k < n; ++k) par.push_back(c);
        } else if (n == 2 && seam == 0) {
          seam = c;
          seam_uses = n;
        } else {
          bad = fmt::format("curve {} of face {} is neither a circle about the axis nor its seam",
                            c, faces[i].tag);
        }
      }
      if (!bad.empty()) break;
      if (par.size() != 2)
        bad = fmt::format(
            "face {} has {} about the axis (a ring's faces run between two; one that reaches the "
            "axis would make degenerate hexes)",
            faces[i].tag, count(par.size(), "circle"));
      else if (seam != 0 && seam_uses == 2)
        seams.emplace_back(seam, faces[i].tag);
      else if (par[0] != par[1]) {
        annuli.emplace_back(par[0], par[1]);
        annulus_face.push_back(faces[i].tag);
      } else {
        bad = fmt::format("face {} is bounded by circle {} alone", faces[i].tag, par[0]);
      }
    }
    for (const auto& [t, ci] : circles)
      if (bad.empty() && ci.radius <= tol) bad = fmt::format("circle {} lies on the axis", t);
    if (bad.empty()) {
      found = true;
      break;
    }
    if (first_why.empty()) first_why = bad;
  }
  if (!found) {
    why = first_why;
    return std::nullopt;
  }
  const CircleInfo& c0 = circles.begin()->second;
  // The meridian half-plane: that of the circles' vertices (the seams lie in it too).
  std::vector<double> xyz;
  gmsh::model::getValue(0, c0.point, {}, xyz);
  if (xyz.size() < 3) {
    why = "a circle has no vertex";
    return std::nullopt;
  }
  const Vec3 v0{xyz[0], xyz[1], xyz[2]};
  const Vec3 radial = unit((v0 - a) - dot(v0 - a, u) * u);
  PlaneFrame frame;
  frame.origin = a;
  frame.e1 = radial;
  frame.e2 = u;
  auto on_meridian = [&](Vec3 p) {
    const Vec3 q = p - a;
    return std::fabs(dot(q, cross(u, radial))) <= tol && dot(q, radial) > 0;
  };
  for (const auto& [t, ci] : circles) {
    gmsh::model::getValue(0, ci.point, {}, xyz);
    if (xyz.size() < 3 || !on_meridian({xyz[0], xyz[1], xyz[2]})) {
      why = fmt::format("the vertex of circle {} is not in the half-plane of the others", t);
      return std::nullopt;
    }
  }
  for (const auto& [c, f] : seams)
    for (const Vec3& p : sample_curve(c, 12))
      if (!on_meridian(p)) {
        why = fmt::format("the seam {} of face {} is not in the meridian half-plane", c, f);
        return std::nullopt;
      }
  // Discretise: the seams by Gmsh, the annuli's segments here at the size (or the seams' mean
  // segment / the circles' vertex spacing when none is given).
  SizeFunction size2;
  if (size) size2 = [&size, frame](Vec2 q) { return size(frame.to_space(q)); };
  std::vector<int> seam_tags;
  for (const auto& [c, f] : seams) seam_tags.push_back(c);
  std::function<double(double, double, double)> h;
  if (size) h = [&size](double x, double y, double z) { return size({x, y, z}); };
  if (size && !seam_tags.empty()) check_size_budget(seam_tags, size2, path, frame);
  std::vector<CurveMesh> curves = mesh_curves(path, seam_tags, h, frame, 3);
  double mean = 0;
  std::size_t segments = 0;
  for (const CurveMesh& c : curves)
    for (std::size_t i = 0; i + 1 < c.points.size(); ++i, ++segments)
      mean += norm(c.points[i + 1] - c.points[i]);
  if (segments == 0) {  // only plane faces: the circles' own spacing
    for (const auto& [t, ci] : circles) {
      const CurveMesh m = curve_mesh(t, path, frame);
      for (std::size_t i = 0; i + 1 < m.points.size(); ++i, ++segments)
        mean += 2 * ci.radius * std::sin(std::acos(-1.0) / double(m.points.size() - 1));
    }
  }
  mean = segments ? mean / double(segments) : 1.0;
  int max_curve = 0;
  {
    gmsh::vectorpair all;
    gmsh::model::getEntities(all, 1);
    for (const auto& [d, t] : all) max_curve = std::max(max_curve, t);
  }
  std::size_t fake_node = std::size_t(1) << 60;
  SweptSolid p;
  for (std::size_t i = 0; i < annuli.size(); ++i) {
    const CircleInfo &ca = circles.at(annuli[i].first), &cb = circles.at(annuli[i].second);
    std::vector<std::size_t> tags;
    std::vector<double> nx, np;
    CurveMesh m;
    m.tag = max_curve + annulus_face[i];  // a curve of the profile no CAD curve is
    m.frame = frame;
    const Vec3 xa = ca.centre + ca.radius * radial, xb = cb.centre + cb.radius * radial;
    const Vec2 pa = frame.to_plane(xa.x, xa.y, xa.z), pb = frame.to_plane(xb.x, xb.y, xb.z);
    const double target = size2 ? size2(0.5 * (pa + pb)) : mean;
    const std::size_t n =
        std::max<std::size_t>(1, std::size_t(std::lround(norm(pb - pa) / target)));
    auto vertex_node = [&](int point) {
      gmsh::model::mesh::getNodes(tags, nx, np, 0, point, false, false);
      return tags.empty() ? std::size_t(0) : tags[0];
    };
    m.nodes.push_back(vertex_node(ca.point));
    for (std::size_t k = 1; k < n; ++k) m.nodes.push_back(fake_node++);
    m.nodes.push_back(vertex_node(cb.point));
    if (m.nodes.front() == 0 || m.nodes.back() == 0) {
      why = "a circle's vertex has no mesh node";
      return std::nullopt;
    }
    for (std::size_t k = 0; k <= n; ++k)
      m.points.push_back(pa + (double(k) / double(n)) * (pb - pa));
    p.side_of_curve[m.tag] = annulus_face[i];
    curves.push_back(std::move(m));
  }
  for (const auto& [c, f] : seams) p.side_of_curve[c] = f;
  PieceLoops loops = chain_loops(curves, size2, path);
  const CurveSize target = [&](Vec2 q, int) { return size2 ? size2(q) : 0.0; };
  p.cap = assemble(std::move(loops), target, {}, path);
  check_and_orient(p.cap.loops, path, "curve", true);
  if (p.cap.loops.size() > 1) {
    why =
        "its profile has a hole (a ring with a ring-shaped cavity), which the ring sweep "
        "cannot fill yet";
    return std::nullopt;
  }
  // The rotation runs along e1 x e2 (into the solid from the profile): about -u.
  p.revolution = true;
  p.axis_point = a;
  p.axis = -1.0 * u;
  p.angle = 2 * std::acos(-1.0);
  p.origin = a;
  p.e1 = radial;
  p.e2 = u;
  Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  for (const BoundaryLoop& l : p.cap.loops)
    for (const Vec2 q : l.points) {
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    }
  p.cap_center = frame.to_space(0.5 * (lo + hi));
  p.volume_tag = volume;
  p.faces = faces.size();
  // Every face must be its meridian revolved: points of its parametrisation, brought into the
  // meridian half-plane (radius, height), lie on the seam (64 samples) or on the annulus's
  // segment, within the 64-sample polyline's chord error. This catches faces bounded by circles
  // about the axis that are not surfaces of revolution (a bulge between two parallels).
  const auto [blo, bhi] = entity_box(3, volume);
  const double slack = 2e-3 * norm(bhi - blo) + tol;
  auto meridian_of = [&](const Vec3& x) {
    const Vec3 q = x - a;
    const double z = dot(q, u);
    return Vec2{norm(q - z * u), z};
  };
  auto off_polyline = [](Vec2 x, const std::vector<Vec2>& line) {
    double best = INFINITY;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Vec2 d = line[i + 1] - line[i];
      const double len2 = dot(d, d);
      const double t = len2 > 0 ? std::clamp(dot(x - line[i], d) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, norm(x - (line[i] + t * d)));
    }
    return best;
  };
  auto check_face = [&](int face, const std::vector<Vec2>& line) -> bool {
    std::vector<double> ulo, uhi, uv, pts;
    gmsh::model::getParametrizationBounds(2, face, ulo, uhi);
    if (ulo.size() != 2 || uhi.size() != 2) return true;
    for (int i = 1; i < 6; ++i)
      for (int j = 1; j < 6; ++j) {
        uv.push_back(ulo[0] + (uhi[0] - ulo[0]) * i / 6.0);
        uv.push_back(ulo[1] + (uhi[1] - ulo[1]) * j / 6.0);
      }
    gmsh::model::getValue(2, face, uv, pts);
    for (std::size_t i = 0; 3 * i + 2 < pts.size(); ++i)
      if (off_polyline(meridian_of({pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]}), line) > slack)
        return false;
    return true;
  };
  for (const auto& [c, f] : seams) {
    std::vector<Vec2> line;
    for (const Vec3& x : sample_curve(c, 64)) line.push_back(meridian_of(x));
    if (!check_face(f, line)) {
      why = fmt::format("face {} is not its seam {} revolved about the axis", f, c);
      return std::nullopt;
    }
  }
  // A face without a seam between two circles must be the plane annulus they bound (a plane's
  // parametrisation spans its bounding rectangle, so its points are not checked on the segment).
  for (std::size_t i = 0; i < annuli.size(); ++i) {
    const auto f = std::find_if(faces.begin(), faces.end(),
                                [&](const FaceInfo& x) { return x.tag == annulus_face[i]; });
    const CircleInfo &ca = circles.at(annuli[i].first), &cb = circles.at(annuli[i].second);
    if (!f->planar || std::fabs(std::fabs(dot(f->normal, u)) - 1) > 1e-6 ||
        std::fabs(dot(ca.centre - cb.centre, u)) > tol) {
      why = fmt::format("face {} between circles {} and {} is not a plane across the axis",
                        annulus_face[i], ca.tag, cb.tag);
      return std::nullopt;
    }
  }
  gmsh::vectorpair occ_volumes;
  gmsh::model::occ::getEntities(occ_volumes, 3);
  if (std::find(occ_volumes.begin(), occ_volumes.end(), std::pair<int, int>{3, volume}) !=
      occ_volumes.end())
    gmsh::model::occ::getMass(3, volume, p.cad_volume);
  return p;
}

SweptSolid read_swept_in_session(const std::string& path, const SizeFunction3& size) {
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
  const int volume = volumes[0].second;
  std::string why;
  std::optional<SweptSolid> found = find_sweep(path, size, volume, why);
  if (!found) {
    const auto [vlo, vhi] = entity_box(3, volume);
    const double tol = 1e-6 * norm(vhi - vlo) + 1e-9;
    std::vector<FaceInfo> faces;
    for (const int f : boundary_tags(3, volume)) faces.push_back(face_info(f, tol));
    std::string ring_why;
    std::optional<SweptSolid> ring = full_revolution(path, size, volume, faces, tol, ring_why);
    if (!ring)
      throw InputError(
          fmt::format("{}: the solid is not an extrusion or a revolution of a planar face ({}; "
                      "as a full revolution: {}); ila hex reads such CAD solids, otherwise give "
                      "it the solid's closed quad surface",
                      path, why, ring_why));
    SweptSolid& r = *ring;
    for (const int dim : {2, 3})
      for (const auto& [e, name] : physical_names(dim)) r.names.emplace(std::pair{dim, e}, name);
    for (const int dim : {2, 3})
      for (const auto& [e, ptag] : physical_groups(dim)) r.groups[{dim, e}] = ptag;
    return r;
  }
  SweptSolid p = std::move(*found);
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
  for (const int dim : {2, 3})
    for (const auto& [e, ptag] : physical_groups(dim)) p.groups[{dim, e}] = ptag;
  PieceLoops loops = chain_loops(curves, size2, path);
  const CurveSize target = [&](Vec2 q, int) { return size2 ? size2(q) : 0.0; };
  p.cap = assemble(std::move(loops), target, {}, path);
  check_and_orient(p.cap.loops, path, "curve", true);
  return p;
}

}  // namespace

/// read_swept_solid's work, inside the plugin.
SweptSolid read_swept_sdk(const std::string& path, const SizeFunction3& size) {
  return sdk::in_session(path, [&] { return read_swept_in_session(path, size); });
}

}  // namespace ila::geometry

// The plugin's entry point for solids (the planar ones are in geometry_gmsh.cpp), with C linkage
// so that dlsym finds it by name.
// A solid that is an extrusion or a revolution, for `ila hex`:
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_swept(
    const char* path, const ila::SizeFunction3* size, ila::SweptSolid* out, std::string* message) {
  return ila::geometry::sdk::guarded(message,
                                     [&] { *out = ila::geometry::read_swept_sdk(path, *size); });
}
