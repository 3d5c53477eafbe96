// The Gmsh SDK adapter, solids: a CAD or .geo solid that is the extrusion or the revolution of one
// planar face becomes a SweptSolid (the CAD input of `ila hex`). Part of the plugin
// libilamesh_gmsh.so, with geometry_gmsh.cpp, whose session, curve meshing and loop helpers it
// shares (gmsh_sdk.hpp), and geometry_gmsh_ring.cpp (full turns), which shares the solid helpers
// defined here (gmsh_solid.hpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <tuple>

#include "io/gmsh_solid.hpp"

namespace ila::geometry {

namespace solid {

using namespace sdk;

/// Points along curve `c` at n + 1 equally spaced parameters (both ends included).
std::vector<Vec3> sample_curve(int c, int n) {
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

bool degenerate(const std::vector<Vec3>& samples, double tol) {
  return !samples.empty() && std::all_of(samples.begin(), samples.end(), [&](const Vec3& p) {
    return norm(p - samples.front()) <= tol;
  });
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

/// Points of face f at a 5 x 5 grid inside its parametrisation's box (none when it has no
/// finite one; a plane's box may reach outside the face).
std::vector<Vec3> face_samples(int f) {
  std::vector<Vec3> pts;
  std::vector<double> lo, hi;
  gmsh::model::getParametrizationBounds(2, f, lo, hi);
  if (lo.size() != 2 || hi.size() != 2 || !std::isfinite(lo[0] + lo[1] + hi[0] + hi[1])) return pts;
  std::vector<double> uv, xyz;
  for (int i = 1; i < 6; ++i)
    for (int j = 1; j < 6; ++j) {
      uv.push_back(lo[0] + (hi[0] - lo[0]) * i / 6.0);
      uv.push_back(lo[1] + (hi[1] - lo[1]) * j / 6.0);
    }
  gmsh::model::getValue(2, f, uv, xyz);
  for (std::size_t i = 0; 3 * i + 2 < xyz.size(); ++i)
    pts.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
  return pts;
}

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
  const std::vector<Vec3> inner = face_samples(f);
  pts.insert(pts.end(), inner.begin(), inner.end());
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

/// Unit vector.
Vec3 unit(Vec3 v) {
  return (1.0 / norm(v)) * v;
}

double mesh_step(const std::vector<int>& curves) {
  double length = 0;
  std::size_t segments = 0;
  for (const int c : curves) {
    const std::vector<Vec3> s = sample_curve(c, 64);
    for (std::size_t i = 1; i < s.size(); ++i) length += norm(s[i] - s[i - 1]);
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elems, nodes;
    gmsh::model::mesh::getElements(types, elems, nodes, 1, c);
    for (std::size_t k = 0; k < types.size(); ++k)
      if (types[k] == 1) segments += elems[k].size();
  }
  return segments > 0 ? length / double(segments) : 0;
}

/// Whether every face is planar and faces along one of three orthogonal axes.
bool polycube(const std::vector<int>& faces, double tol) {
  std::vector<Vec3> normals;
  for (const int f : faces) {
    const FaceInfo fi = face_info(f, tol);
    if (!fi.planar) return false;
    normals.push_back(fi.normal);
  }
  std::vector<Vec3> axes;
  for (const Vec3& n : normals) {
    bool known = false;
    for (const Vec3& a : axes) known = known || std::fabs(std::fabs(dot(n, a)) - 1) < 1e-7;
    if (known) continue;
    for (const Vec3& a : axes)
      if (std::fabs(dot(n, a)) > 1e-7) return false;
    axes.push_back(n);
  }
  return axes.size() == 3;
}

gmsh::vectorpair open_volumes(const std::string& path) {
  gmsh::open(path);
  if (const std::string e = sdk::Session::first_error(); !e.empty())
    throw InputError(path + ": " + sdk::without_path(e, path));
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  if (volumes.empty())
    throw InputError(path +
                     ": has no volume; ila hex needs a solid (or the closed quad surface of one)");
  return volumes;
}

}  // namespace solid

namespace {

using namespace sdk;
using namespace solid;

/// Distance from p to curve c (orthogonal projection by the CAD kernel).
double distance_to_curve(int c, Vec3 p) {
  std::vector<double> closest, par;
  gmsh::model::getClosestPoint(1, c, {p.x, p.y, p.z}, closest, par);
  if (closest.size() < 3) return INFINITY;
  return norm(Vec3{closest[0], closest[1], closest[2]} - p);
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
/// Why cap b is not cap a moved by m curve by curve, or "": every curve of b, sampled, lies on
/// a curve of a once moved back. `pairs` (when given) receives b's curve -> a's curve.
std::string curves_moved(const FaceInfo& a, const FaceInfo& b, const Motion& m, double tol,
                         std::map<int, int>* pairs = nullptr) {
  if (a.curves.size() != b.curves.size()) return "the caps have different numbers of curves";
  // Candidates by their end points, then sample by sample on the true curve.
  std::vector<std::pair<Vec3, Vec3>> ends(a.curves.size());
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    const std::vector<Vec3> e = sample_curve(a.curves[i], 1);
    if (e.size() == 2) ends[i] = {e[0], e[1]};
  }
  std::vector<bool> used(a.curves.size(), false);
  for (const int cb : b.curves) {
    const std::vector<Vec3> s = sample_curve(cb, 12);
    if (s.empty()) return fmt::format("curve {} has no parametrisation", cb);
    const Vec3 p = m.back(s.front()), q = m.back(s.back());
    bool found = false;
    for (std::size_t i = 0; i < a.curves.size() && !found; ++i) {
      if (used[i]) continue;
      const auto [e0, e1] = ends[i];
      const bool same = norm(p - e0) <= 10 * tol && norm(q - e1) <= 10 * tol;
      const bool reversed = norm(p - e1) <= 10 * tol && norm(q - e0) <= 10 * tol;
      if (!same && !reversed) continue;
      // The interior samples only: the ends are matched above, and the kernel's projection of
      // an end of a trimmed circle whose range ends at 2 pi can wrap to the other end (a
      // fragment's arc was "2.6 away" from its own end point).
      bool on = true;
      for (std::size_t k = 1; k + 1 < s.size() && on; ++k)
        on = distance_to_curve(a.curves[i], m.back(s[k])) <= tol;
      if (on) {
        used[i] = found = true;
        if (pairs) (*pairs)[cb] = a.curves[i];
      }
    }
    if (!found)
      return fmt::format("curve {} of the cap {} is not a curve of the cap {} moved", cb, b.tag,
                         a.tag);
  }
  return "";
}

std::string sweep_mismatch(const FaceInfo& a, const FaceInfo& b, const Motion& m,
                           const std::vector<FaceInfo>& faces, double tol) {
  if (std::string why = curves_moved(a, b, m, tol); !why.empty()) return why;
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
        // A lateral arc: constant radius and height about the axis, angles within the sweep
        // (or a degenerate curve on the axis: the apex of a cone turned about it).
        const Vec3 q0 = s.front() - m.ap;
        const double z0 = dot(q0, m.u), r0 = norm(q0 - z0 * m.u);
        if (r0 <= tol && degenerate(s, tol)) continue;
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
      // A degenerate curve (OpenCASCADE's at the apex of a cone turned about the axis) says
      // nothing of the rotation.
      if (degenerate(s, tol)) continue;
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
  // Caps that share a straight curve: a sector of a solid of revolution whose profile runs
  // along the axis (a wedge of a sphere, whose only lateral curves are its degenerate poles).
  // That curve is the axis; of its two senses, the one that turns a onto b through the side
  // faces (the mean of a side face's samples between them).
  for (const int c : a.curves) {
    if (std::find(b.curves.begin(), b.curves.end(), c) == b.curves.end()) continue;
    const std::vector<Vec3> s = sample_curve(c, 2);
    if (s.size() != 3 || !(norm(s[2] - s[0]) > tol) ||
        norm(cross(s[1] - s[0], s[2] - s[0])) > tol * norm(s[2] - s[0]))
      continue;
    std::optional<Vec3> side;
    for (const FaceInfo& f : faces) {
      if (f.tag == a.tag || f.tag == b.tag) continue;
      const std::vector<Vec3> pts = face_samples(f.tag);
      if (pts.empty()) continue;
      Vec3 mean{0, 0, 0};
      for (const Vec3& p : pts) mean = mean + (1.0 / double(pts.size())) * p;
      side = mean;
      break;
    }
    if (!side) continue;
    for (const double sense : {1.0, -1.0}) {
      Motion m;
      m.rotation = true;
      m.ap = s[0];
      m.u = sense * unit(s[2] - s[0]);
      Vec3 ref = unit(cross(a.normal, m.u));
      if (dot(a.point - m.ap, ref) < 0) ref = -1.0 * ref;
      m.angle = angle_about(m, ref, b.point);
      const double phi = angle_about(m, ref, *side);
      if (m.angle > 1e-6 && m.angle < 2 * std::acos(-1.0) - 1e-6 && phi > 1e-6 && phi < m.angle)
        return m;
    }
  }
  return std::nullopt;
}

/// The sweep found in the open model: caps, frame, side faces; the cap not yet discretised.
std::optional<SweptSolid> find_sweep(const std::string& path, const SizeFunction3& size, int volume,
                                     std::string& why, const SweptSolid* like = nullptr,
                                     bool stacked = false) {
  const auto [vlo, vhi] = entity_box(3, volume);
  const double diag = norm(vhi - vlo);
  const double tol = 1e-6 * diag + 1e-9;
  std::vector<FaceInfo> faces;
  for (const int f : boundary_tags(3, volume)) faces.push_back(face_info(f, tol));
  why = "it has no two planar faces that are translates or rotations of each other";
  int best_curves = -1;
  std::map<int, int> best_to_like;  // stacked: source cap curve -> like's cap curve
  SweptSolid best;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (std::size_t j = i + 1; j < faces.size(); ++j) {
      const FaceInfo &a = faces[i], &b = faces[j];
      if (!a.planar || !b.planar || a.curves.size() != b.curves.size()) continue;
      if (int(a.curves.size()) <= best_curves) continue;
      Motion m;
      const bool parallel = std::fabs(dot(a.normal, b.normal)) >= 1 - 1e-9;
      const Vec3 d = 0.5 * (b.lo + b.hi) - 0.5 * (a.lo + a.hi);
      // Another volume of the same section (`like`): only its translation, from its plane.
      int sense = 0;  // like: +1 when a -> b runs along like's sweep, -1 against it
      // Stacked on it (`stacked`): along its sweep's direction, from a translate of its cap.
      std::map<int, int> to_like;  // stacked: this volume's cap curve -> like's cap curve
      Vec3 lift;                   // stacked: translation from like's source cap to ours
      if (like && !stacked) {
        if (norm(d - like->sweep) <= 10 * tol) sense = 1;
        if (norm(d + like->sweep) <= 10 * tol) sense = -1;
        const Vec3 n = cross(like->e1, like->e2);
        const FaceInfo& from = sense > 0 ? a : b;
        if (sense == 0 || std::fabs(dot(from.point - like->origin, n)) > 10 * tol) continue;
      } else if (like) {
        const Vec3 n = cross(like->e1, like->e2);
        const double along = dot(d, n);
        if (norm(d - along * n) > 10 * tol || std::fabs(along) <= tol) continue;
        sense = along > 0 ? 1 : -1;
        const FaceInfo& from = sense > 0 ? a : b;
        const FaceInfo base = face_info(like->source_tag, tol);
        lift = 0.5 * (from.lo + from.hi) - 0.5 * (base.lo + base.hi);
        Motion up;
        up.d = lift;
        if (norm(lift - dot(lift, n) * n) > 10 * tol ||
            !curves_moved(base, from, up, tol, &to_like).empty())
          continue;
      }
      if (parallel && norm((b.hi - b.lo) - (a.hi - a.lo)) <= 10 * tol &&
          std::fabs(dot(d, a.normal)) > tol) {
        m.d = d;
      } else if (like) {
        continue;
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
      if (like) flip = sense < 0;
      const FaceInfo& src = flip ? b : a;
      const FaceInfo& dst = flip ? a : b;
      SweptSolid p;
      if (like && stacked) {
        p.stacked = true;
        best_to_like = to_like;
      }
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
      if (like && stacked) {  // like's frame, lifted: the caps share plane coordinates
        p.e1 = like->e1;
        p.e2 = like->e2;
        p.origin = like->origin + dot(lift, n) * n;
      }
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
  // Stacked: the cap is meshed as like's, whose curve tags the segments carry.
  if (best.stacked) {
    std::map<int, int> by_like;
    for (const auto& [c, f] : best.side_of_curve) by_like[best_to_like.at(c)] = f;
    best.side_of_curve = std::move(by_like);
  }
  // A revolved cap that runs along the axis (a sector of a shaft or a sphere) is a solid of
  // revolution: its core about the axis is built apart (core/axis_core.cpp), so the cap is
  // expressed in the meridian frame (x = radius, y along the axis) with the curve on the axis
  // marked. One that only touches it at a point would make degenerate hexes: refused.
  if (best.revolution) {
    auto on_axis = [&](const Vec3& p) {
      const Vec3 q = p - best.axis_point;
      return norm(q - dot(q, best.axis) * best.axis) <= tol;
    };
    std::optional<Vec3> touch;
    for (const int c : src->curves) {
      const std::vector<Vec3> samples = sample_curve(c, 24);
      if (std::all_of(samples.begin(), samples.end(), on_axis)) {
        best.axis_curve = c;
        continue;
      }
      for (const Vec3& p : samples)
        if (!touch && on_axis(p)) touch = p;
    }
    if (best.axis_curve == 0 && touch)
      throw InputError(fmt::format(
          "{}: the cap {} touches the revolution axis at a point ({:g} {:g} {:g}): a swept hex "
          "mesh would be degenerate there",
          path, best.source_tag, touch->x, touch->y, touch->z));
    if (best.axis_curve != 0) {
      const Vec3 q = src->point - best.axis_point;
      best.e1 = unit(q - dot(q, best.axis) * best.axis);
      best.e2 = -1.0 * best.axis;  // e1 x e2 = axis x e1: the direction the cap turns in
      best.origin = best.axis_point;
    }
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
    // The kernel integrates a revolved solid's volume numerically (a relative 2.5e-6 off was
    // seen on a random profile revolved by 300 degrees): 1e-4 there, 1e-6 for extrusions.
    const double within = best.revolution ? 1e-4 : 1e-6;
    if (std::fabs(vol - area * length) > within * std::fabs(vol))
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
/// The boundaries of source caps discretised together in the plane frame of `s` (the size in
/// space seen in that plane, or the file's own sizes): a curve two caps share is split once.
std::vector<Domain2D> discretise_caps(const std::string& path, const SizeFunction3& size,
                                      const SweptSolid& s, const std::vector<int>& caps) {
  PlaneFrame frame;
  frame.origin = s.origin;
  frame.e1 = s.e1;
  frame.e2 = s.e2;
  SizeFunction size2;
  if (size) size2 = [&size, frame](Vec2 q) { return size(frame.to_space(q)); };
  std::function<double(double, double, double)> h;
  if (size) h = [&size](double x, double y, double z) { return size({x, y, z}); };
  return discretise_faces(path, caps, size2, h, frame, 3, {});
}

/// The file's physical names and groups of surfaces and volumes, onto s.
void add_physical(SweptSolid& s) {
  for (const int dim : {2, 3}) {
    for (const auto& [e, name] : physical_names(dim)) s.names.emplace(std::pair{dim, e}, name);
    for (const auto& [e, ptag] : physical_groups(dim)) s.groups[{dim, e}] = ptag;
  }
}

/// Volumes stacked along one sweep direction, each an extrusion of the same section (layers of a
/// laminate): the reference's cap is discretised once and every volume takes it, in its own
/// lifted frame, so that the caps between layers are the same quads. Their extents along the
/// sweep must not overlap.
std::vector<SweptSolid> stacked_volumes(const std::string& path, const SizeFunction3& size,
                                        std::vector<SweptSolid> solids, std::size_t ref,
                                        double tol) {
  SweptSolid& r = solids[ref];
  r.stacked = true;
  const Vec3 n = cross(r.e1, r.e2);
  std::vector<std::pair<double, double>> spans;
  for (const SweptSolid& s : solids) {
    const double t = dot(s.origin - r.origin, n);
    spans.emplace_back(t, t + dot(s.sweep, n));
  }
  std::sort(spans.begin(), spans.end());
  for (std::size_t i = 0; i + 1 < spans.size(); ++i)
    if (spans[i].second > spans[i + 1].first + 10 * tol)
      throw InputError(fmt::format("{}: stacked volumes overlap along the sweep", path));
  const Domain2D cap = discretise_caps(path, size, r, {r.source_tag})[0];
  for (SweptSolid& s : solids) {
    s.cap = cap;
    add_physical(s);
  }
  return solids;
}

/// Several volumes, each an extrusion by one translation with its source cap in one plane
/// (multi-material extruded parts, blocks side by side): their caps are discretised together, so
/// that a curve two caps share is split once and the side faces between volumes match.
std::vector<SweptSolid> extruded_volumes(const std::string& path, const SizeFunction3& size,
                                         const gmsh::vectorpair& volumes) {
  // Each volume's own sweep first; the one whose cap has the most curves (the least symmetric:
  // a box has three) sets the translation and the plane the others must share.
  std::vector<SweptSolid> solids;
  std::size_t ref = 0, most = 0;
  for (const auto& [d, v] : volumes) {
    std::string why;
    std::optional<SweptSolid> s = find_sweep(path, size, v, why);
    if (!s || s->revolution)
      throw InputError(fmt::format(
          "{}: has {}; ila hex meshes several when each is an extrusion of one planar section "
          "by one translation, and volume {} is not ({})",
          path, count(volumes.size(), "volume"), v, s ? "it is a revolution" : why));
    const std::size_t curves = boundary_tags(2, s->source_tag).size();
    if (curves > most) most = curves, ref = solids.size();
    solids.push_back(std::move(*s));
  }
  const SweptSolid reference = solids[ref];
  int stacked = -1;  // 0: side by side, 1: stacked along the sweep (each volume the same)
  for (std::size_t i = 0; i < solids.size(); ++i) {
    if (i == ref) continue;
    std::string why;
    std::optional<SweptSolid> s;
    if (stacked != 1) s = find_sweep(path, size, solids[i].volume_tag, why, &reference);
    if (!s && stacked != 0) s = find_sweep(path, size, solids[i].volume_tag, why, &reference, true);
    if (s) {
      const int mode = s->stacked ? 1 : 0;
      if (stacked >= 0 && mode != stacked)
        throw InputError(fmt::format(
            "{}: volumes side by side and stacked along the sweep in one file (volume {}); ila "
            "hex meshes one of the two arrangements",
            path, solids[i].volume_tag));
      stacked = mode;
    }
    if (!s)
      throw InputError(fmt::format(
          "{}: volumes {} and {} are not extruded by one translation from one plane (volume {} "
          "has no caps moved by ({:g}, {:g}, {:g}), nor its section moved along it); ila hex "
          "meshes several volumes as one planar section extruded once, or as layers of one "
          "section stacked along one direction",
          path, reference.volume_tag, solids[i].volume_tag, solids[i].volume_tag, reference.sweep.x,
          reference.sweep.y, reference.sweep.z));
    solids[i] = std::move(*s);
  }
  const auto [mlo, mhi] = entity_box(-1, -1);
  const double tol = 1e-6 * norm(mhi - mlo) + 1e-9;
  if (stacked == 1) return stacked_volumes(path, size, std::move(solids), ref, tol);
  const SweptSolid& s0 = solids[ref];
  for (const SweptSolid& s : solids)
    if (norm(s.sweep - s0.sweep) > 10 * tol || norm(s.origin - s0.origin) > 10 * tol ||
        norm(s.e1 - s0.e1) > 1e-9 || norm(s.e2 - s0.e2) > 1e-9)
      throw InputError(fmt::format(
          "{}: volumes {} and {} are not extruded by one translation from one plane (sweeps "
          "({:g}, {:g}, {:g}) and ({:g}, {:g}, {:g})); ila hex meshes several volumes only as "
          "one planar section extruded once",
          path, s0.volume_tag, s.volume_tag, s0.sweep.x, s0.sweep.y, s0.sweep.z, s.sweep.x,
          s.sweep.y, s.sweep.z));
  std::vector<int> caps;
  for (const SweptSolid& s : solids) caps.push_back(s.source_tag);
  std::vector<Domain2D> sections = discretise_caps(path, size, s0, caps);
  for (std::size_t i = 0; i < solids.size(); ++i) {
    solids[i].cap = std::move(sections[i]);
    add_physical(solids[i]);
  }
  return solids;
}

std::vector<SweptSolid> read_swept_in_session(const std::string& path, const SizeFunction3& size) {
  const gmsh::vectorpair volumes = open_volumes(path);
  if (volumes.size() > 1) return extruded_volumes(path, size, volumes);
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
                      "as a full revolution: {})",
                      path, why, ring_why));
    add_physical(*ring);
    return {std::move(*ring)};
  }
  SweptSolid p = std::move(*found);
  p.cap = std::move(discretise_caps(path, size, p, {p.source_tag})[0]);
  if (p.axis_curve != 0) {  // the points on the axis at x = 0 exactly (the cut finds them so)
    double span = 0;
    for (const BoundaryLoop& l : p.cap.loops)
      for (const Vec2& q : l.points) span = std::max({span, std::fabs(q.x), std::fabs(q.y)});
    for (BoundaryLoop& l : p.cap.loops)
      for (Vec2& q : l.points)
        if (std::fabs(q.x) <= 1e-9 * span) q.x = 0;
  }
  add_physical(p);
  return {std::move(p)};
}

}  // namespace

/// read_swept_solid's work, inside the plugin.
std::vector<SweptSolid> read_swept_sdk(const std::string& path, const SizeFunction3& size) {
  return sdk::in_session(path, [&] { return read_swept_in_session(path, size); });
}

}  // namespace ila::geometry

// The plugin's entry point for solids (the planar ones are in geometry_gmsh.cpp), with C linkage
// so that dlsym finds it by name.
// Solids that are extrusions or revolutions, for `ila hex`:
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_swept(
    const char* path, const ila::SizeFunction3* size, std::vector<ila::SweptSolid>* out,
    std::string* message) {
  return ila::geometry::sdk::guarded(message,
                                     [&] { *out = ila::geometry::read_swept_sdk(path, *size); });
}
