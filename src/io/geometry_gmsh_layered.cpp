// The Gmsh SDK adapter, solids made of prisms along one axis (2.5-D: blocks with blind holes,
// pockets, bosses, steps): the axis and the levels, the plan (the overlay of the level faces'
// outlines, made by OpenCASCADE's fragments of their copies moved to the lowest level), which
// plan face is inside the solid between which levels, and the CAD faces the prisms' faces lie
// on. The prisms are meshed by the library (the plan by 2-D ILA, swept level by level). Part of
// the plugin libilamesh_gmsh.so (see geometry_gmsh.cpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "io/gmsh_solid.hpp"

namespace ila::geometry {

namespace {

using namespace sdk;
using namespace solid;

/// Unit normals of face f at its 5 x 5 parameter grid (face_samples' points).
std::vector<Vec3> face_normals(int f) {
  std::vector<Vec3> out;
  std::vector<double> lo, hi;
  gmsh::model::getParametrizationBounds(2, f, lo, hi);
  if (lo.size() != 2 || hi.size() != 2 || !std::isfinite(lo[0] + lo[1] + hi[0] + hi[1])) return out;
  std::vector<double> uv, n;
  for (int i = 1; i < 6; ++i)
    for (int j = 1; j < 6; ++j) {
      uv.push_back(lo[0] + (hi[0] - lo[0]) * i / 6.0);
      uv.push_back(lo[1] + (hi[1] - lo[1]) * j / 6.0);
    }
  gmsh::model::getNormal(f, uv, n);
  for (std::size_t i = 0; 3 * i + 2 < n.size(); ++i)
    out.push_back({n[3 * i], n[3 * i + 1], n[3 * i + 2]});
  return out;
}

/// The kinds of the faces of a solid seen along axis d: levels (planar across d, with their
/// height) and walls (every sampled normal across d).
struct Kinds {
  std::map<int, double> level;  ///< face -> its height along d
  std::vector<int> walls;       ///< faces along d
};

std::optional<Kinds> kinds_along(const std::vector<FaceInfo>& faces, Vec3 d) {
  Kinds k;
  for (const FaceInfo& fi : faces) {
    if (fi.planar && std::fabs(std::fabs(dot(fi.normal, d)) - 1) < 1e-9) {
      k.level[fi.tag] = dot(fi.point, d);
      continue;
    }
    if (fi.planar && std::fabs(dot(fi.normal, d)) < 1e-9) {
      k.walls.push_back(fi.tag);
      continue;
    }
    const std::vector<Vec3> n = face_normals(fi.tag);
    if (n.empty()) return std::nullopt;
    for (const Vec3& v : n)
      if (!(std::fabs(dot(v, d)) < 1e-6 * std::max(1.0, norm(v)))) return std::nullopt;
    k.walls.push_back(fi.tag);
  }
  return k;
}

LayeredSolid read_layered_in_session(const std::string& path, const SizeFunction3& size) {
  const gmsh::vectorpair volumes = open_volumes(path);
  if (volumes.size() != 1)
    throw InputError(fmt::format("{}: has {}; a layered solid is one volume", path,
                                 count(volumes.size(), "volume")));
  const int volume = volumes[0].second;
  const std::vector<int> face_tags = boundary_tags(3, volume);
  const auto [mlo, mhi] = entity_box(-1, -1);
  const double tol = 1e-6 * norm(mhi - mlo) + 1e-9;
  if (polycube(face_tags, tol))
    throw InputError(path +
                     ": a polycube (every face planar along three axes) is meshed on one "
                     "grid instead");
  std::vector<FaceInfo> faces;
  for (const int f : face_tags) faces.push_back(face_info(f, tol));
  // Candidate axes: the planar faces' normals, the largest faces first.
  std::vector<std::pair<double, Vec3>> axes;
  for (const FaceInfo& fi : faces) {
    if (!fi.planar) continue;
    double area = 0;
    gmsh::model::occ::getMass(2, fi.tag, area);
    bool known = false;
    for (auto& [a, v] : axes)
      if (std::fabs(std::fabs(dot(v, fi.normal)) - 1) < 1e-9) {
        a += area;
        known = true;
      }
    if (!known) axes.emplace_back(area, fi.normal);
  }
  std::stable_sort(axes.begin(), axes.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::optional<Kinds> kinds;
  Vec3 d{};
  for (const auto& [area, v] : axes) {
    kinds = kinds_along(faces, v);
    if (kinds) {
      d = v;
      break;
    }
  }
  if (!kinds)
    throw InputError(path + ": its faces are not levels across one axis and walls along it");
  // Rounding off the axis (a face normal of OpenCASCADE's: 1e-15 components), then its largest
  // component positive (levels rise along +z rather than -z).
  for (double* c : {&d.x, &d.y, &d.z})
    if (std::fabs(*c) < 1e-12) *c = 0.0;
  d = unit(d);
  const double big = std::fabs(d.x) >= std::max(std::fabs(d.y), std::fabs(d.z)) ? d.x
                     : std::fabs(d.y) >= std::fabs(d.z)                         ? d.y
                                                                                : d.z;
  if (big < 0) {
    d = -1.0 * d;
    kinds = kinds_along(faces, d);  // the heights along the new sense
  }
  std::vector<double> heights;
  for (const auto& [f, h] : kinds->level) heights.push_back(h);
  std::sort(heights.begin(), heights.end());
  std::vector<double> levels;
  for (double h : heights)
    if (levels.empty() || h - levels.back() > tol) levels.push_back(h);
  if (levels.size() < 3)
    throw InputError(fmt::format("{}: has {} levels along its axis; a layered solid has 3 or more",
                                 path, levels.size()));
  auto level_of = [&](double h) {
    for (std::size_t k = 0; k < levels.size(); ++k)
      if (std::fabs(h - levels[k]) <= tol) return int(k);
    return -1;
  };
  // The plan frame: e1 x e2 = d, its origin on the lowest level.
  const Vec3 any = std::fabs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  PlaneFrame frame;
  frame.e1 = unit(cross(d, any));
  frame.e2 = cross(d, frame.e1);
  frame.origin = levels[0] * d;
  // The plan: every level face copied onto the lowest level, the copies fragmented together.
  gmsh::vectorpair copies;
  std::vector<int> copied_from;
  for (const auto& [f, h] : kinds->level) {
    gmsh::vectorpair c;
    gmsh::model::occ::copy({{2, f}}, c);
    gmsh::model::occ::translate(c, -(h - levels[0]) * d.x, -(h - levels[0]) * d.y,
                                -(h - levels[0]) * d.z);
    for (const auto& dt : c)
      if (dt.first == 2) {
        copies.push_back(dt);
        copied_from.push_back(f);
      }
  }
  gmsh::vectorpair plan_faces;
  std::vector<gmsh::vectorpair> from;
  gmsh::model::occ::fragment(copies, {}, plan_faces, from);
  gmsh::model::occ::synchronize();
  if (const std::string e = Session::first_error(); !e.empty())
    throw InputError(path + ": its plan could not be made: " + without_path(e, path));
  std::vector<int> plan;
  for (const auto& [dim, t] : plan_faces)
    if (dim == 2 && std::find(plan.begin(), plan.end(), t) == plan.end()) plan.push_back(t);
  // Which level faces cover each plan face.
  std::map<int, std::vector<int>> cover;  // plan face -> level faces over it
  for (std::size_t i = 0; i < from.size() && i < copied_from.size(); ++i)
    for (const auto& [dim, t] : from[i])
      if (dim == 2) cover[t].push_back(copied_from[i]);
  // Sizes: the given field, else the step of the file's own 1-D mesh on the solid's curves.
  SizeFunction3 h3 = size;
  if (!h3) {
    gmsh::model::mesh::generate(1);
    std::set<int> curves;
    for (const int f : face_tags)
      for (const int c : boundary_tags(2, f)) curves.insert(c);
    const double step = mesh_step(std::vector<int>(curves.begin(), curves.end()));
    gmsh::model::mesh::clear();
    if (!(step > 0)) throw InputError(path + ": its curves have no 1-D mesh to take sizes from");
    h3 = [step](Vec3) { return step; };
  }
  SizeFunction size2 = [&h3, frame](Vec2 q) { return h3(frame.to_space(q)); };
  std::function<double(double, double, double)> h = [&h3](double x, double y, double z) {
    return h3({x, y, z});
  };
  LayeredSolid out;
  out.plan = discretise_faces(path, plan, size2, h, frame, 3, {});
  out.plan_tags = plan;
  out.origin = frame.origin;
  out.e1 = frame.e1;
  out.e2 = frame.e2;
  for (double l : levels) out.heights.push_back(l - levels[0]);
  const std::size_t intervals = levels.size() - 1;
  // Inside: a ray up from a plan face's point between two levels crosses the level faces over
  // it above that point; an odd number of them means inside.
  out.inside.assign(plan.size(), std::vector<char>(intervals, 0));
  out.bottom.assign(plan.size(), std::vector<int>(intervals, 0));
  out.top.assign(plan.size(), std::vector<int>(intervals, 0));
  double prisms = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    std::vector<std::pair<int, int>> over;  // (level index, level face) over plan face i
    for (const int f : cover[plan[i]]) over.emplace_back(level_of(kinds->level.at(f)), f);
    double area = 0;
    gmsh::model::occ::getMass(2, plan[i], area);
    for (std::size_t j = 0; j < intervals; ++j) {
      int above = 0;
      for (const auto& [k, f] : over) above += k > int(j);
      out.inside[i][j] = above % 2 == 1;
      if (out.inside[i][j]) prisms += area * (levels[j + 1] - levels[j]);
    }
    for (std::size_t j = 0; j < intervals; ++j) {
      if (!out.inside[i][j]) continue;
      for (const auto& [k, f] : over) {
        if (k == int(j) && (j == 0 || !out.inside[i][j - 1])) out.bottom[i][j] = f;
        if (k == int(j) + 1 && (j + 1 == intervals || !out.inside[i][j + 1])) out.top[i][j] = f;
      }
      if ((j == 0 || !out.inside[i][j - 1]) && out.bottom[i][j] == 0)
        throw InputError(path + ": a prism of its plan has no level face under it");
      if ((j + 1 == intervals || !out.inside[i][j + 1]) && out.top[i][j] == 0)
        throw InputError(path + ": a prism of its plan has no level face over it");
    }
  }
  // Walls: each plan curve between a prism inside and one outside (or the plan's edge), at
  // each interval: the wall face its lifted midpoint lies on.
  std::map<int, std::vector<std::size_t>> faces_of_curve;
  for (std::size_t i = 0; i < out.plan.size(); ++i)
    for (const BoundaryLoop& l : out.plan[i].loops)
      for (const int c : l.curve_tags) {
        auto& v = faces_of_curve[c];
        if (std::find(v.begin(), v.end(), i) == v.end()) v.push_back(i);
      }
  for (const auto& [c, fs] : faces_of_curve) {
    // The point at the middle of the plan curve's parameter range (on the lowest level); the
    // discretisation's points would not do: a chord's midpoint is off a circle.
    std::vector<double> tlo, thi, xyz;
    gmsh::model::getParametrizationBounds(1, c, tlo, thi);
    if (tlo.size() != 1 || thi.size() != 1) continue;
    gmsh::model::getValue(1, c, {0.5 * (tlo[0] + thi[0])}, xyz);
    if (xyz.size() != 3) continue;
    const Vec3 on_curve{xyz[0], xyz[1], xyz[2]};
    for (std::size_t j = 0; j < intervals; ++j) {
      int in = 0;
      for (const std::size_t i : fs) in += out.inside[i][j];
      if (in == 0 || (in == 2 && fs.size() == 2)) continue;  // no wall here
      const Vec3 p = on_curve + (0.5 * (levels[j] + levels[j + 1]) - levels[0]) * d;
      int wall = 0;
      for (const int f : kinds->walls) {
        const auto [lo, hi] = entity_box(2, f);
        if (p.x < lo.x - tol || p.y < lo.y - tol || p.z < lo.z - tol || p.x > hi.x + tol ||
            p.y > hi.y + tol || p.z > hi.z + tol)
          continue;
        std::vector<double> closest, par;
        gmsh::model::getClosestPoint(2, f, {p.x, p.y, p.z}, closest, par);
        if (closest.size() == 3 &&
            norm(Vec3{closest[0], closest[1], closest[2]} - p) <= 100 * tol) {
          wall = f;
          break;
        }
      }
      if (wall == 0)
        throw InputError(
            fmt::format("{}: no wall of the solid along its plan's curve at ({:g}, {:g}, {:g})",
                        path, p.x, p.y, p.z));
      out.wall[{c, int(j)}] = wall;
    }
  }
  gmsh::model::occ::getMass(3, volume, out.cad_volume);
  if (!(std::fabs(prisms - out.cad_volume) <= 1e-6 * out.cad_volume))
    throw InputError(fmt::format(
        "{}: its prisms' volume ({:.9g}) is not the solid's ({:.9g}): not layered along its axis",
        path, prisms, out.cad_volume));
  out.volume_tag = volume;
  out.faces = face_tags.size();
  for (const int dim : {2, 3}) {
    for (const auto& [e, name] : physical_names(dim)) out.names.emplace(std::pair{dim, e}, name);
    for (const auto& [e, ptag] : physical_groups(dim)) out.groups[{dim, e}] = ptag;
  }
  return out;
}

}  // namespace

}  // namespace ila::geometry

// The plugin's entry point for layered solids, with C linkage so that dlsym finds it by name.
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_layered(
    const char* path, const ila::SizeFunction3* size, ila::LayeredSolid* out,
    std::string* message) {
  return ila::geometry::sdk::guarded(message, [&] {
    *out = ila::geometry::sdk::in_session(
        path, [&] { return ila::geometry::read_layered_in_session(path, *size); });
  });
}
