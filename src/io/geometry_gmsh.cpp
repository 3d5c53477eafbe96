// The Gmsh SDK adapter, planar geometries: .geo, STEP, IGES and BREP files become discretised
// Domain2Ds (one per planar face, sharing their curves). With geometry_gmsh_swept.cpp (solids for
// `ila hex`) these are the only files that include gmsh.h (through gmsh_sdk.hpp); the SDK's
// global state lives behind one RAII session at a time. Built as the plugin libilamesh_gmsh.so
// (loaded on demand by gmsh_plugin.cpp), not into the library, so that runs without CAD input
// never load libgmsh and OpenCASCADE.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "io/gmsh_sdk.hpp"

namespace ila::geometry {

namespace sdk {

/// Mesh of curve `tag` as an ordered polyline (empty when Gmsh made no elements on it).
CurveMesh curve_mesh(int tag, const std::string& path, const PlaneFrame& frame) {
  CurveMesh c;
  c.tag = tag;
  c.frame = frame;
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, node_tags;
  gmsh::model::mesh::getElements(types, element_tags, node_tags, 1, tag);
  const auto line = std::find(types.begin(), types.end(), 1);  // 2-node lines
  if (line == types.end()) return c;
  const auto& nt = node_tags[static_cast<std::size_t>(line - types.begin())];
  for (std::size_t e = 0; e + 1 < nt.size(); e += 2) {
    if (c.nodes.empty()) c.nodes.push_back(nt[e]);
    if (c.nodes.back() != nt[e])
      throw InputError(
          fmt::format("{}: curve {}: its mesh is not one chain of segments", path, tag));
    c.nodes.push_back(nt[e + 1]);
  }
  std::vector<std::size_t> tags;
  std::vector<double> xyz, par;
  gmsh::model::mesh::getNodes(tags, xyz, par, 1, tag, true, true);
  std::map<std::size_t, std::size_t> index;
  for (std::size_t i = 0; i < tags.size(); ++i) index[tags[i]] = i;
  const bool have_params = par.size() == tags.size();
  for (const std::size_t n : c.nodes) {
    const auto it = index.find(n);
    if (it == index.end())
      throw InputError(fmt::format("{}: curve {}: node {} has no coordinates", path, tag, n));
    c.points.push_back(
        frame.to_plane(xyz[3 * it->second], xyz[3 * it->second + 1], xyz[3 * it->second + 2]));
    if (have_params) c.params.push_back(par[it->second]);
  }
  // End nodes sit on the curve's ends: use the parameter bounds (a closed curve's single end
  // node has one parameter for two places). Keep the parameters only if they then increase.
  std::vector<double> lo, hi;
  gmsh::model::getParametrizationBounds(1, tag, lo, hi);
  if (have_params && lo.size() == 1 && hi.size() == 1 && c.params.size() >= 2) {
    c.params.front() = lo[0];
    c.params.back() = hi[0];
    for (std::size_t i = 0; i + 1 < c.params.size(); ++i)
      if (!(c.params[i] < c.params[i + 1])) c.params.clear();
  } else {
    c.params.clear();
  }
  return c;
}

/// Re-discretise a curve mesh into n segments, following the spacing of `size` (or, without a
/// size, the spacing of its current mesh), with points evaluated on the true curve.
std::vector<Vec2> resplit_curve(const CurveMesh& c, std::size_t n, const SizeFunction& size,
                                const std::string& path) {
  std::vector<double> s;
  if (size) {
    s = equal_split(c.points, size, n, path);
  } else {
    // Density one segment per current segment, so n' segments keep the grading of the old n.
    const std::size_t old = c.points.size() - 1;
    std::vector<double> cum(1, 0.0);
    for (std::size_t i = 0; i < old; ++i)
      cum.push_back(cum.back() + norm(c.points[i + 1] - c.points[i]));
    for (std::size_t j = 0; j <= n; ++j) {
      const double t = static_cast<double>(j) * static_cast<double>(old) / static_cast<double>(n);
      const std::size_t i = std::min(static_cast<std::size_t>(t), old - 1);
      s.push_back(cum[i] + (t - static_cast<double>(i)) * (cum[i + 1] - cum[i]));
    }
  }
  const std::vector<LinePosition> at = locate(c.points, s);
  std::vector<Vec2> out;
  if (!c.params.empty()) {
    std::vector<double> u;
    for (const auto& p : at)
      u.push_back(c.params[p.segment] +
                  p.fraction * (c.params[p.segment + 1] - c.params[p.segment]));
    std::vector<double> xyz;
    gmsh::model::getValue(1, c.tag, u, xyz);
    for (std::size_t i = 0; 3 * i + 2 < xyz.size(); ++i)
      out.push_back(c.frame.to_plane(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]));
  }
  if (out.size() != at.size()) {  // no parametrisation: stay on the current polyline
    out.clear();
    for (const auto& p : at)
      out.push_back(c.points[p.segment] +
                    p.fraction * (c.points[p.segment + 1] - c.points[p.segment]));
  }
  out.front() = c.points.front();
  out.back() = c.points.back();
  return out;
}

/// Join curve meshes end to end into closed loops of pieces (each in its loop's direction).
PieceLoops chain_loops(const std::vector<CurveMesh>& curves, const SizeFunction& size,
                       const std::string& path) {
  std::map<std::size_t, std::vector<std::size_t>> at_node;  // end node -> curves ending there
  for (std::size_t i = 0; i < curves.size(); ++i) {
    at_node[curves[i].nodes.front()].push_back(i);
    at_node[curves[i].nodes.back()].push_back(i);
  }
  for (const auto& [node, list] : at_node)
    if (list.size() != 2) {
      const CurveMesh& c = curves[list[0]];
      const Vec2 p = c.nodes.front() == node ? c.points.front() : c.points.back();
      throw InputError(
          fmt::format("{}: the surface boundary is not a set of closed loops: {} "
                      "curve ends meet at ({:g}, {:g})",
                      path, list.size(), p.x, p.y));
    }
  auto make_piece = [&](std::size_t i, bool reversed) {
    Piece p;
    p.tag = curves[i].tag;
    p.points = curves[i].points;
    if (reversed) std::reverse(p.points.begin(), p.points.end());
    p.resplit = [&curves, i, reversed, &size, &path](std::size_t n) {
      std::vector<Vec2> pts = resplit_curve(curves[i], n, size, path);
      if (reversed) std::reverse(pts.begin(), pts.end());
      return pts;
    };
    return p;
  };
  PieceLoops loops;
  std::vector<bool> used(curves.size(), false);
  for (std::size_t first = 0; first < curves.size(); ++first) {
    if (used[first]) continue;
    std::vector<Piece>& loop = loops.emplace_back();
    const std::size_t start = curves[first].nodes.front();
    std::size_t cur = first, end = curves[first].nodes.back();
    bool reversed = false;
    for (;;) {
      used[cur] = true;
      loop.push_back(make_piece(cur, reversed));
      if (end == start) break;
      const auto& list = at_node[end];
      const std::size_t next = list[0] == cur ? list[1] : list[0];
      if (used[next]) break;  // cannot happen when every end node joins exactly two ends
      reversed = curves[next].nodes.back() == end;
      end = reversed ? curves[next].nodes.front() : curves[next].nodes.back();
      cur = next;
    }
  }
  return loops;
}

/// Refuse sizes that would need absurdly many segments, from a quick look along each curve.
void check_size_budget(const std::vector<int>& curves, const SizeFunction& size,
                       const std::string& path, const PlaneFrame& frame) {
  double total = 0;
  for (const int c : curves) {
    std::vector<double> lo, hi, u, xyz;
    gmsh::model::getParametrizationBounds(1, c, lo, hi);
    if (lo.size() != 1 || hi.size() != 1) continue;
    for (int k = 0; k <= 64; ++k) u.push_back(lo[0] + (hi[0] - lo[0]) * k / 64.0);
    gmsh::model::getValue(1, c, u, xyz);
    std::vector<Vec2> line;
    for (std::size_t i = 0; 3 * i + 2 < xyz.size(); ++i)
      line.push_back(frame.to_plane(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]));
    total += size_integral(line, size, path);
  }
  if (!(total < 1e7))
    throw InputError(path +
                     ": the size is too small: the boundary would need more than 1e+07 "
                     "segments");
}

/// Mesh the model's curves in 1-D, with `size` (in space) when given, else the file's own sizes,
/// and return the meshes of `tags` in `frame`'s plane coordinates. A bad size names the first
/// point where it is bad (dim 2: as x, y; 3: as x, y, z).
std::vector<CurveMesh> mesh_curves(const std::string& path, const std::vector<int>& tags,
                                   const std::function<double(double, double, double)>& size,
                                   const PlaneFrame& frame, int dim) {
  std::optional<std::string> bad_size;
  if (size) {
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    gmsh::model::mesh::setSizeCallback([&](int, int, double x, double y, double z) {
      const double h = size(x, y, z);
      if (std::isfinite(h) && h > 0) return h;
      if (!bad_size)
        bad_size = dim == 2 ? fmt::format(
                                  "{}: size is {:g} at ({:g}, {:g}); it must be finite "
                                  "and > 0",
                                  path, h, x, y)
                            : fmt::format(
                                  "{}: size is {:g} at ({:g}, {:g}, {:g}); it must be "
                                  "finite and > 0",
                                  path, h, x, y, z);
      return 1e22;
    });
  }
  gmsh::model::mesh::generate(1);
  if (bad_size) throw InputError(*bad_size);
  if (const std::string e = Session::first_error(); !e.empty())
    throw InputError(path + ": " + without_path(e, path));
  std::vector<CurveMesh> curves;
  for (const int c : tags) {
    CurveMesh m = curve_mesh(c, path, frame);
    if (m.points.size() >= 2) curves.push_back(std::move(m));
  }
  return curves;
}

/// Physical names of the model's entities of dimension `dim`, keyed by geometric tag (the lowest
/// physical tag wins).
std::map<int, int> physical_groups(int dim) {
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, dim);
  std::sort(groups.begin(), groups.end());
  std::map<int, int> named, any;
  for (const auto& [d, ptag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(d, ptag, name);
    std::vector<int> members;
    gmsh::model::getEntitiesForPhysicalGroup(d, ptag, members);
    for (const int c : members) {
      if (!name.empty()) named.emplace(c, ptag);
      any.emplace(c, ptag);
    }
  }
  for (const auto& [c, ptag] : any) named.emplace(c, ptag);
  return named;
}

std::map<int, std::string> physical_names(int dim) {
  std::map<int, std::string> names;
  for (const auto& [c, ptag] : physical_groups(dim)) {
    std::string name;
    gmsh::model::getPhysicalName(dim, ptag, name);
    if (!name.empty()) names.emplace(c, name);
  }
  return names;
}

/// Give every face an even number of boundary segments by adding one segment to some curves
/// (a T-join on the tree of faces grown from the outside: a face next to the outside hangs off a
/// curve it alone bounds, the others off a curve shared with their parent). A curve shared by
/// two faces changes both, so the odd faces are fixed from the leaves up, each through the curve
/// to its parent, and the outside takes whatever parity is left.
void make_faces_even(std::vector<CurveMesh>& curves, const std::vector<std::vector<int>>& faces,
                     const SizeFunction& size, const std::string& path,
                     const std::vector<int>& face_tags) {
  std::map<int, std::size_t> index;
  for (std::size_t i = 0; i < curves.size(); ++i) index[curves[i].tag] = i;
  std::map<int, std::vector<std::size_t>> bounds;  // curve tag -> faces it bounds
  std::vector<int> parity(faces.size(), 0);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (const int c : faces[f]) {
      const auto it = index.find(c);
      if (it == index.end()) continue;
      bounds[c].push_back(f);
      parity[f] ^= int((curves[it->second].points.size() - 1) % 2);
    }
  for (const auto& [c, list] : bounds)
    if (list.size() > 2)
      throw InputError(fmt::format("{}: curve {} bounds {} surfaces; the surfaces overlap", path, c,
                                   list.size()));
  constexpr long kOutside = -1, kNone = -2;
  std::vector<long> parent(faces.size(), kNone);
  std::vector<int> via(faces.size(), 0);
  std::vector<std::size_t> order;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (const int c : faces[f])
      if (bounds.count(c) && bounds[c].size() == 1 && parent[f] == kNone) {
        parent[f] = kOutside;
        via[f] = c;
        order.push_back(f);
      }
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t f = order[k];
    for (const int c : faces[f]) {
      if (!bounds.count(c)) continue;
      for (const std::size_t g : bounds[c])
        if (g != f && parent[g] == kNone) {
          parent[g] = long(f);
          via[g] = c;
          order.push_back(g);
        }
    }
  }
  if (order.empty())
    throw InputError(path +
                     ": no curve bounds only one surface; the surfaces overlap (e.g. a "
                     "BooleanUnion that kept its pieces)");
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (parent[f] == kNone && parity[f])
      throw InputError(fmt::format(
          "{}: surface {} has an odd number of boundary segments and no curve whose split "
          "could make it even",
          path, face_tags[f]));
  for (std::size_t k = order.size(); k-- > 0;) {
    const std::size_t f = order[k];
    if (!parity[f]) continue;
    CurveMesh& c = curves[index[via[f]]];
    const std::size_t front = c.nodes.front(), back = c.nodes.back();
    c.points = resplit_curve(c, c.points.size(), size, path);  // one segment more
    c.nodes.assign(c.points.size(), 0);
    c.nodes.front() = front;
    c.nodes.back() = back;
    c.params.clear();
    parity[f] = 0;
    if (parent[f] >= 0) parity[std::size_t(parent[f])] ^= 1;
  }
}

/// Every planar face of the model under one session, sharing the curve discretisations.
std::vector<Domain2D> discretise_faces(const std::string& path, const std::vector<int>& surfaces,
                                       const SizeFunction& size,
                                       const std::function<double(double, double, double)>& h,
                                       const PlaneFrame& frame, int dim,
                                       const std::map<int, std::string>& names) {
  // Curves in the order the faces' boundaries give them (first appearance): one face reads as it
  // always did, its loops starting where they always started.
  std::vector<std::vector<int>> face_curves;
  std::vector<int> curve_tags;
  std::set<int> seen;
  for (const int s : surfaces) {
    gmsh::vectorpair boundary;
    gmsh::model::getBoundary({{2, s}}, boundary, false, false, false);
    auto& fc = face_curves.emplace_back();
    for (const auto& [d, tag] : boundary) {
      fc.push_back(std::abs(tag));
      if (seen.insert(std::abs(tag)).second) curve_tags.push_back(std::abs(tag));
    }
  }
  if (size) check_size_budget(curve_tags, size, path, frame);
  std::vector<CurveMesh> curves = mesh_curves(path, curve_tags, h, frame, dim);
  if (curves.empty()) throw InputError(path + ": the surface has no meshed boundary curve");
  if (surfaces.size() > 1) make_faces_even(curves, face_curves, size, path, surfaces);
  std::vector<Domain2D> out;
  for (std::size_t f = 0; f < surfaces.size(); ++f) {
    std::vector<CurveMesh> mine;  // in the face's boundary order
    for (const int t : face_curves[f])
      for (const CurveMesh& c : curves)
        if (c.tag == t) mine.push_back(c);
    if (mine.empty())
      throw InputError(
          fmt::format("{}: surface {} has no meshed boundary curve", path, surfaces[f]));
    PieceLoops loops = chain_loops(mine, size, path);
    for (auto& loop : loops)
      for (Piece& p : loop)
        p.shared = std::count_if(face_curves.begin(), face_curves.end(), [&](const auto& fc) {
                     return std::find(fc.begin(), fc.end(), p.tag) != fc.end();
                   }) > 1;
    const CurveSize target = [&](Vec2 p, int) { return size ? size(p) : 0.0; };
    // A face keeps the names of its own curves (one face: every curve name, as always).
    std::map<int, std::string> own = surfaces.size() == 1 ? names : std::map<int, std::string>{};
    if (surfaces.size() > 1)
      for (const CurveMesh& c : mine)
        if (const auto it = names.find(c.tag); it != names.end()) own.insert(*it);
    Domain2D d = assemble(std::move(loops), target, std::move(own), path);
    check_and_orient(d.loops, path, "curve", true);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace sdk

namespace {

using namespace sdk;

/// Check the model is planar surfaces and nothing of higher dimension; their tags, ascending.
std::vector<int> planar_surfaces(const std::string& path) {
  gmsh::vectorpair volumes, surfaces;
  gmsh::model::getEntities(volumes, 3);
  if (!volumes.empty())
    throw InputError(fmt::format("{}: has {}; ila quad needs a planar 2-D geometry", path,
                                 count(volumes.size(), "volume")));
  gmsh::model::getEntities(surfaces, 2);
  if (surfaces.empty())
    throw InputError(path +
                     ": has no surface; ila quad needs one planar surface (e.g. a Plane "
                     "Surface)");
  // Planar within 1e-6 of the model's size (not the face's: OpenCASCADE pads every box by its
  // 1e-7 tolerance, which a small fragment of a large model exceeds relative to itself).
  double mx0, my0, mz0, mx1, my1, mz1;
  gmsh::model::getBoundingBox(-1, -1, mx0, my0, mz0, mx1, my1, mz1);
  const double model = std::max(mx1 - mx0, my1 - my0);
  std::vector<int> tags;
  for (const auto& [dim, tag] : surfaces) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(2, tag, x0, y0, z0, x1, y1, z1);
    const double extent = std::max({x1 - x0, y1 - y0, model});
    if (!(z1 - z0 <= 1e-6 * extent))
      throw InputError(
          fmt::format("{}: surface {} is not in a plane z = const (z from {:g} to "
                      "{:g}); ila quad needs a planar 2-D geometry",
                      path, tag, z0, z1));
    tags.push_back(tag);
  }
  std::sort(tags.begin(), tags.end());
  return tags;
}

PlanarFaces read_faces_in_session(const std::string& path, const SizeFunction& size) {
  gmsh::open(path);
  if (const std::string e = Session::first_error(); !e.empty())
    throw InputError(path + ": " + without_path(e, path));
  const std::vector<int> surfaces = planar_surfaces(path);
  std::function<double(double, double, double)> h;
  if (size) h = [&size](double x, double y, double) { return size({x, y}); };
  PlanarFaces out;
  out.faces = discretise_faces(path, surfaces, size, h, {}, 2, physical_names(1));
  out.tags = surfaces;
  out.face_names = physical_names(2);
  for (const int dim : {1, 2})
    for (const auto& [e, ptag] : physical_groups(dim)) out.groups[{dim, e}] = ptag;
  return out;
}

}  // namespace

/// read_planar_faces' work, inside the plugin.
PlanarFaces read_faces_sdk(const std::string& path, const SizeFunction& size) {
  return sdk::in_session(path, [&] { return read_faces_in_session(path, size); });
}

}  // namespace ila::geometry

// The plugin's planar entry point (loaded by src/io/gmsh_plugin.cpp; see CMakeLists.txt), with C
// linkage so that dlsym finds it by name; the prism solid's is in geometry_gmsh_swept.cpp.
// Every planar face of a geometry, sharing curves, for `ila quad` (read_geometry_2d takes one):
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_planar_faces(
    const char* path, const ila::SizeFunction* size, ila::PlanarFaces* out, std::string* message) {
  return ila::geometry::sdk::guarded(message,
                                     [&] { *out = ila::geometry::read_faces_sdk(path, *size); });
}
