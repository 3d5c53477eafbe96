// The Gmsh SDK adapter, rings: a CAD solid revolved by a full turn (no cap face) becomes a
// SweptSolid whose cap is its profile, rebuilt in the meridian half-plane. Part of the plugin
// libilamesh_gmsh.so; read_swept_in_session (geometry_gmsh_swept.cpp) tries it when no cap pair
// is found.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "io/gmsh_solid.hpp"

namespace ila::geometry::solid {

using namespace sdk;

namespace {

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

}  // namespace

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
  std::map<int, Vec3> poles;  // degenerate curves (OpenCASCADE's at a sphere's or cone's apex)
  for (std::size_t i = 0; i < faces.size(); ++i) {
    gmsh::vectorpair b;
    gmsh::model::getBoundary({{2, faces[i].tag}}, b, false, false, false);
    for (const auto& [d, c] : b) ++uses[i][std::abs(c)];
    for (const auto& [c, n] : uses[i]) {
      if (round.count(c) || poles.count(c)) continue;
      const std::vector<Vec3> s = sample_curve(c, 4);
      if (degenerate(s, tol))
        poles.emplace(c, s[0]);
      else if (const std::optional<CircleInfo> ci = closed_circle(c, tol))
        round.emplace(c, *ci);
    }
  }
  // Candidate axes: each circle's; without circles (a sphere), the line through the ends of a
  // seam (a meridian from pole to pole).
  std::vector<std::pair<Vec3, Vec3>> axes;  // (unit direction, point)
  for (const auto& [t, ci] : round) axes.emplace_back(ci.normal, ci.centre);
  if (round.empty())
    for (std::size_t i = 0; i < faces.size(); ++i)
      for (const auto& [c, n] : uses[i]) {
        if (n != 2 || poles.count(c)) continue;
        const std::vector<Vec3> s = sample_curve(c, 2);
        if (norm(s[2] - s[0]) > tol) axes.emplace_back(unit(s[2] - s[0]), s[0]);
      }
  if (axes.empty()) {
    why = "it has no circles about an axis";
    return std::nullopt;
  }
  std::map<int, CircleInfo> circles;        // the parallels about the axis found
  std::vector<std::pair<int, int>> seams;   // (meridian curve, face)
  std::vector<std::pair<int, int>> annuli;  // (circle a, circle b) of a face without a seam
  std::vector<int> annulus_face;
  std::vector<std::pair<int, int>> disks;  // (circle, face): a plane face across the axis
  bool on_axis = false;                    // some face reaches the axis
  Vec3 u, a;
  std::string first_why;
  bool found = false;
  for (const auto& [u0, a0] : axes) {
    u = u0;
    a = a0;
    circles.clear();
    seams.clear();
    annuli.clear();
    annulus_face.clear();
    disks.clear();
    on_axis = false;
    auto near_axis = [&](Vec3 p) {
      const Vec3 q = p - a;
      return norm(q - dot(q, u) * u) <= tol;
    };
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
        if (const auto pole = poles.find(c); pole != poles.end()) {
          if (!near_axis(pole->second))
            bad = fmt::format("face {} has a degenerate curve {} off the axis", faces[i].tag, c);
          continue;
        }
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
      // A face with fewer than two circles reaches the axis: a plane disk (one circle), or a
      // curved face whose seam runs to the axis (a cone, a dome: one circle; a sphere: none).
      const bool disk = par.size() == 1 && seam == 0 && faces[i].planar &&
                        std::fabs(std::fabs(dot(faces[i].normal, u)) - 1) <= 1e-6;
      if (par.size() < 2 && (disk || (seam != 0 && seam_uses == 2))) on_axis = true;
      if (par.size() > 2 || (par.size() < 2 && !disk && !(seam != 0 && seam_uses == 2)))
        bad = fmt::format(
            "face {} has {} about the axis (a face of revolution runs between two, "
            "or reaches the axis as a plane disk or from its seam)",
            faces[i].tag, count(par.size(), "circle"));
      else if (disk)
        disks.emplace_back(par[0], faces[i].tag);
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
  // The meridian half-plane: that of the circles' vertices (the seams lie in it too); without
  // circles (a sphere), that of the seam's middle.
  std::vector<double> xyz;
  Vec3 v0;
  if (!circles.empty()) {
    gmsh::model::getValue(0, circles.begin()->second.point, {}, xyz);
    if (xyz.size() < 3) {
      why = "a circle has no vertex";
      return std::nullopt;
    }
    v0 = {xyz[0], xyz[1], xyz[2]};
  } else if (!seams.empty()) {
    v0 = sample_curve(seams[0].first, 2)[1];
  }
  if (!(norm((v0 - a) - dot(v0 - a, u) * u) > tol)) {
    why = "its profile has no point off the axis";
    return std::nullopt;
  }
  const Vec3 radial = unit((v0 - a) - dot(v0 - a, u) * u);
  PlaneFrame frame;
  frame.origin = a;
  frame.e1 = radial;
  frame.e2 = u;
  auto on_meridian = [&](Vec3 p) {
    const Vec3 q = p - a;
    return std::fabs(dot(q, cross(u, radial))) <= tol && dot(q, radial) > -tol;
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
  std::vector<std::size_t> tags;
  std::vector<double> nx, np;
  auto vertex_node = [&](int point) {
    gmsh::model::mesh::getNodes(tags, nx, np, 0, point, false, false);
    return tags.empty() ? std::size_t(0) : tags[0];
  };
  // A straight piece of the profile from node na at pa to node nb at pb, at the size (a curve of
  // the profile no CAD curve is: tag `tag`).
  auto straight = [&](int tag, std::size_t na, Vec2 pa, std::size_t nb, Vec2 pb) {
    CurveMesh m;
    m.tag = tag;
    m.frame = frame;
    const double target = size2 ? size2(0.5 * (pa + pb)) : mean;
    const std::size_t n =
        std::max<std::size_t>(1, std::size_t(std::lround(norm(pb - pa) / target)));
    m.nodes.push_back(na);
    for (std::size_t k = 1; k < n; ++k) m.nodes.push_back(fake_node++);
    m.nodes.push_back(nb);
    for (std::size_t k = 0; k <= n; ++k)
      m.points.push_back(pa + (double(k) / double(n)) * (pb - pa));
    return m;
  };
  auto vertex_of = [&](const CircleInfo& ci) {
    const Vec3 x = ci.centre + ci.radius * radial;
    return frame.to_plane(x.x, x.y, x.z);
  };
  for (std::size_t i = 0; i < annuli.size(); ++i) {
    const CircleInfo &ca = circles.at(annuli[i].first), &cb = circles.at(annuli[i].second);
    const std::size_t na = vertex_node(ca.point), nb = vertex_node(cb.point);
    if (na == 0 || nb == 0) {
      why = "a circle's vertex has no mesh node";
      return std::nullopt;
    }
    CurveMesh m = straight(max_curve + annulus_face[i], na, vertex_of(ca), nb, vertex_of(cb));
    p.side_of_curve[m.tag] = annulus_face[i];
    curves.push_back(std::move(m));
  }
  // A plane disk across the axis: the segment from its circle's vertex to its centre.
  for (const auto& [c, f] : disks) {
    const CircleInfo& ci = circles.at(c);
    const std::size_t na = vertex_node(ci.point);
    if (na == 0) {
      why = "a circle's vertex has no mesh node";
      return std::nullopt;
    }
    const Vec2 centre{0, dot(ci.centre - a, u)};
    CurveMesh m = straight(max_curve + f, na, vertex_of(ci), fake_node++, centre);
    p.side_of_curve[m.tag] = f;
    curves.push_back(std::move(m));
  }
  if (on_axis) {
    // The profile runs along the axis between the ends of its pieces that lie on it (no face:
    // such a piece is inside the solid).
    std::vector<std::pair<std::size_t, Vec2>> ends;
    for (CurveMesh& m : curves)
      for (const std::size_t k : {std::size_t(0), m.points.size() - 1}) {
        if (std::fabs(m.points[k].x) > tol) continue;
        m.points[k].x = 0;  // exactly on the axis
        if (std::none_of(ends.begin(), ends.end(),
                         [&](const auto& e) { return e.first == m.nodes[k]; }))
          ends.emplace_back(m.nodes[k], m.points[k]);
      }
    // Along the axis the solid is the intervals between alternate ends (a hollow sphere: two).
    if (ends.size() < 2 || ends.size() % 2) {
      why = fmt::format("its profile meets the axis at {}, not at the ends of segments",
                        count(ends.size(), "point"));
      return std::nullopt;
    }
    std::sort(ends.begin(), ends.end(),
              [](const auto& x, const auto& y) { return x.second.y < y.second.y; });
    int fresh = max_curve;
    for (const FaceInfo& f : faces) fresh = std::max(fresh, max_curve + f.tag);
    for (std::size_t k = 0; k < ends.size(); k += 2)
      curves.push_back(straight(fresh + 1, ends[k].first, ends[k].second, ends[k + 1].first,
                                ends[k + 1].second));
    p.axis_curve = fresh + 1;
  }
  for (const auto& [c, f] : seams) p.side_of_curve[c] = f;
  PieceLoops loops = chain_loops(curves, size2, path);
  const CurveSize target = [&](Vec2 q, int) { return size2 ? size2(q) : 0.0; };
  p.cap = assemble(std::move(loops), target, {}, path);
  check_and_orient(p.cap.loops, path, "curve", true);
  // A profile with holes is a ring with ring-shaped cavities: the ring sweep carries the
  // cross-section with its holes round (front3d/ring_sweep.hpp).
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
  auto check_face = [&](int face, const std::vector<Vec2>& line) {
    for (const Vec3& x : face_samples(face))
      if (off_polyline(meridian_of(x), line) > slack) return false;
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

}  // namespace ila::geometry::solid
