// The Gmsh SDK adapter: .geo, STEP, IGES and BREP files become a discretised Domain2D. This is the
// only file that includes gmsh.h; the SDK's global state lives behind one RAII session at a time.
// Built as the plugin libilamesh_gmsh.so (loaded on demand by gmsh_plugin.cpp), not into the
// library, so that runs without CAD input never load libgmsh and OpenCASCADE.
#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <tuple>

#include "ila/error.hpp"
#include "io/geometry2d.hpp"

namespace ila::geometry {

namespace {

/// The SDK is one process-wide instance: sessions take turns.
std::mutex& sdk_mutex() {
  static std::mutex m;
  return m;
}

/// One initialize/finalize bracket with a silent terminal and captured log. Finalizes on every
/// exit path, errors included.
class Session {
 public:
  Session() : lock_(sdk_mutex()) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::logger::start();
  }
  ~Session() {
    try {
      gmsh::logger::stop();
    } catch (...) {  // NOLINT(bugprone-empty-catch): nothing useful to do in a destructor
    }
    try {
      gmsh::finalize();
    } catch (...) {  // NOLINT(bugprone-empty-catch)
    }
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// First error logged so far without its "Error: " prefix, or the SDK's last error, or "".
  static std::string first_error() {
    std::vector<std::string> log;
    try {
      gmsh::logger::get(log);
    } catch (...) {
      log.clear();
    }
    for (const auto& line : log)
      if (line.rfind("Error", 0) == 0) {
        const auto colon = line.find(": ");
        return colon == std::string::npos ? line : line.substr(colon + 2);
      }
    std::string last;
    try {
      gmsh::logger::getLastError(last);
    } catch (...) {
      last.clear();
    }
    return last;
  }

 private:
  std::lock_guard<std::mutex> lock_;  ///< held for the session's lifetime
};

/// A Gmsh message for `path` without a leading "'PATH', " (the caller names the file itself).
std::string without_path(std::string e, const std::string& path) {
  const std::string prefix = "'" + path + "', ";
  if (e.rfind(prefix, 0) == 0) e.erase(0, prefix.size());
  const auto newline = e.find('\n');
  if (newline != std::string::npos) e.erase(newline);
  return e;
}

/// Plane coordinates of points in space: (x, y) = ((p - origin) . e1, (p - origin) . e2). The
/// default is the x-y plane itself (planar .geo input); a prism's cap has its own frame.
struct PlaneFrame {
  Vec3 origin{0, 0, 0};  ///< point of the plane mapped to (0, 0)
  Vec3 e1{1, 0, 0};      ///< unit vector of the plane's x axis
  Vec3 e2{0, 1, 0};      ///< unit vector of the plane's y axis
  /// Plane coordinates of the point (x, y, z).
  Vec2 to_plane(double x, double y, double z) const {
    const Vec3 p = Vec3{x, y, z} - origin;
    return {dot(p, e1), dot(p, e2)};
  }
  /// The point in space of plane coordinates q.
  Vec3 to_space(Vec2 q) const { return origin + q.x * e1 + q.y * e2; }
};

/// One boundary curve after 1-D meshing, in the curve's own direction.
struct CurveMesh {
  int tag = 0;                     ///< geometric curve tag
  PlaneFrame frame;                ///< how its points were mapped to the plane
  std::vector<std::size_t> nodes;  ///< node tags, start to end
  std::vector<Vec2> points;        ///< node positions
  std::vector<double> params;      ///< curve parameter per node (empty: not monotone)
};

/// "1 volume" / "3 volumes".
std::string count(std::size_t n, const char* what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}

/// Mesh of curve `tag` as an ordered polyline (empty when Gmsh made no elements on it).
CurveMesh curve_mesh(int tag, const std::string& path, const PlaneFrame& frame = {}) {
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

/// Refuse sizes that would need absurdly many segments, from a quick look along each curve.
void check_size_budget(const std::vector<int>& curves, const SizeFunction& size,
                       const std::string& path, const PlaneFrame& frame = {}) {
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
std::map<int, std::string> physical_names(int dim) {
  std::map<int, std::string> names;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, dim);
  for (const auto& [d, ptag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(d, ptag, name);
    std::vector<int> members;
    gmsh::model::getEntitiesForPhysicalGroup(d, ptag, members);
    if (!name.empty())
      for (const int c : members) names.emplace(c, name);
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
PlanarFaces read_faces_in_session(const std::string& path, const SizeFunction& size) {
  gmsh::open(path);
  if (const std::string e = Session::first_error(); !e.empty())
    throw InputError(path + ": " + without_path(e, path));
  const std::vector<int> surfaces = planar_surfaces(path);
  // Curves in the order the faces' boundaries give them (first appearance): one face reads as it
  // always did, its loops starting where they always started.
  std::vector<std::vector<int>> face_curves;
  std::vector<int> curve_tags;
  std::set<int> seen;
  for (const int s : surfaces) {
    gmsh::vectorpair boundary;
    gmsh::model::getBoundary({{2, s}}, boundary, false, false, false);
    auto& fc = face_curves.emplace_back();
    for (const auto& [dim, tag] : boundary) {
      fc.push_back(std::abs(tag));
      if (seen.insert(std::abs(tag)).second) curve_tags.push_back(std::abs(tag));
    }
  }
  if (size) check_size_budget(curve_tags, size, path);
  std::function<double(double, double, double)> h;
  if (size) h = [&size](double x, double y, double) { return size({x, y}); };
  std::vector<CurveMesh> curves = mesh_curves(path, curve_tags, h, {}, 2);
  if (curves.empty()) throw InputError(path + ": the surface has no meshed boundary curve");
  if (surfaces.size() > 1) make_faces_even(curves, face_curves, size, path, surfaces);
  const std::map<int, std::string> names = physical_names(1);
  PlanarFaces out;
  out.face_names = physical_names(2);
  for (std::size_t f = 0; f < surfaces.size(); ++f) {
    std::vector<CurveMesh> mine;  // in the face's boundary order
    for (const int t : face_curves[f])
      for (const CurveMesh& c : curves)
        if (c.tag == t) mine.push_back(c);
    if (mine.empty())
      throw InputError(
          fmt::format("{}: surface {} has no meshed boundary curve", path, surfaces[f]));
    PieceLoops loops = chain_loops(mine, size, path);
    const CurveSize target = [&](Vec2 p, int) { return size ? size(p) : 0.0; };
    // A face keeps the names of its own curves (one face: every curve name, as always).
    std::map<int, std::string> own = surfaces.size() == 1 ? names : std::map<int, std::string>{};
    if (surfaces.size() > 1)
      for (const CurveMesh& c : mine)
        if (const auto it = names.find(c.tag); it != names.end()) own.insert(*it);
    Domain2D d = assemble(std::move(loops), target, std::move(own), path);
    check_and_orient(d.loops, path, "curve", true);
    out.faces.push_back(std::move(d));
    out.tags.push_back(surfaces[f]);
  }
  return out;
}

/// One planar face (read_geometry_2d's Gmsh half): a model of several faces is refused here.
Domain2D read_in_session(const std::string& path, const SizeFunction& size) {
  PlanarFaces faces = read_faces_in_session(path, size);
  if (faces.faces.size() > 1)
    throw InputError(fmt::format("{}: has {}; only one is supported here", path,
                                 count(faces.faces.size(), "surface")));
  return std::move(faces.faces.front());
}

// ---- Solids that are extrusions of one planar face (the CAD input of `ila hex`) ----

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
  for (const int dim : {2, 3}) {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, dim);
    for (const auto& [gd, ptag] : groups) {
      std::string name;
      gmsh::model::getPhysicalName(gd, ptag, name);
      std::vector<int> members;
      gmsh::model::getEntitiesForPhysicalGroup(gd, ptag, members);
      if (!name.empty())
        for (const int e : members) p.names.emplace(std::pair<int, int>{gd, e}, name);
    }
  }
  PieceLoops loops = chain_loops(curves, size2, path);
  const CurveSize target = [&](Vec2 q, int) { return size2 ? size2(q) : 0.0; };
  p.cap = assemble(std::move(loops), target, {}, path);
  check_and_orient(p.cap.loops, path, "curve", true);
  return p;
}

}  // namespace

/// Run `work` in one SDK session; SDK failures (thrown after logging) become one-line
/// InputErrors with the logged message.
template <class Work>
auto in_session(const std::string& path, Work&& work) {
  Session session;
  try {
    return work();
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (...) {
    std::string e = Session::first_error();
    if (e.empty()) e = "Gmsh could not read it";
    throw InputError(path + ": " + without_path(e, path));
  }
}

/// read_geometry_gmsh's work, inside the plugin (the library's read_geometry_gmsh loads it).
Domain2D read_geometry_sdk(const std::string& path, const SizeFunction& size) {
  return in_session(path, [&] { return read_in_session(path, size); });
}

/// read_planar_faces' work, inside the plugin.
PlanarFaces read_faces_sdk(const std::string& path, const SizeFunction& size) {
  return in_session(path, [&] { return read_faces_in_session(path, size); });
}

/// read_prism_solid's work, inside the plugin.
PrismSolid read_prism_sdk(const std::string& path, const SizeFunction3& size) {
  return in_session(path, [&] { return read_prism_in_session(path, size); });
}

}  // namespace ila::geometry

namespace {

/// An entry point's body: `read` fills the result; errors come back as a code and a message,
/// never as an exception across the module boundary: 0 done, 2 bad input (message), 3 out of
/// memory, 1 anything else.
template <class Read>
int guarded(std::string* message, Read&& read) {
  try {
    read();
    return 0;
  } catch (const ila::InputError& e) {
    *message = e.what();
    return 2;
  } catch (const std::bad_alloc&) {
    return 3;
  } catch (const std::exception& e) {
    *message = e.what();
    return 1;
  } catch (...) {
    *message = "unknown error in the Gmsh adapter";
    return 1;
  }
}

}  // namespace

// The plugin's entry points (loaded by src/io/gmsh_plugin.cpp; see CMakeLists.txt), with C
// linkage so that dlsym finds them by name. A planar geometry for `ila quad`:
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_geometry_2d(
    const char* path, const ila::SizeFunction* size, ila::Domain2D* out, std::string* message) {
  return guarded(message, [&] { *out = ila::geometry::read_geometry_sdk(path, *size); });
}

// Every planar face of a geometry, sharing curves, for `ila quad` of several faces:
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_planar_faces(
    const char* path, const ila::SizeFunction* size, ila::PlanarFaces* out, std::string* message) {
  return guarded(message, [&] { *out = ila::geometry::read_faces_sdk(path, *size); });
}

// A solid that is an extrusion, for `ila hex`:
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_prism(
    const char* path, const ila::SizeFunction3* size, ila::PrismSolid* out, std::string* message) {
  return guarded(message, [&] { *out = ila::geometry::read_prism_sdk(path, *size); });
}
