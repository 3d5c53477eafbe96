// The Gmsh SDK adapter: .geo, STEP, IGES and BREP files become a discretised Domain2D. This is the
// only file that includes gmsh.h; the SDK's global state lives behind one RAII session at a time.
// Built as the plugin libilamesh_gmsh.so (loaded on demand by gmsh_plugin.cpp), not into the
// library, so that runs without CAD input never load libgmsh and OpenCASCADE.
#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>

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

/// One boundary curve after 1-D meshing, in the curve's own direction.
struct CurveMesh {
  int tag = 0;                     ///< geometric curve tag
  std::vector<std::size_t> nodes;  ///< node tags, start to end
  std::vector<Vec2> points;        ///< node positions
  std::vector<double> params;      ///< curve parameter per node (empty: not monotone)
};

/// "1 volume" / "3 volumes".
std::string count(std::size_t n, const char* what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}

/// Mesh of curve `tag` as an ordered polyline (empty when Gmsh made no elements on it).
CurveMesh curve_mesh(int tag, const std::string& path) {
  CurveMesh c;
  c.tag = tag;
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
    c.points.push_back({xyz[3 * it->second], xyz[3 * it->second + 1]});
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
      out.push_back({xyz[3 * i], xyz[3 * i + 1]});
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

/// Check the model is one planar surface and nothing else of higher dimension; its tag.
int the_surface(const std::string& path) {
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
  if (surfaces.size() > 1)
    throw InputError(fmt::format("{}: has {}; only one is supported for now", path,
                                 count(surfaces.size(), "surface")));
  const int tag = surfaces[0].second;
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(2, tag, x0, y0, z0, x1, y1, z1);
  const double extent = std::max(x1 - x0, y1 - y0);
  if (!(z1 - z0 <= 1e-6 * extent))
    throw InputError(
        fmt::format("{}: surface {} is not in a plane z = const (z from {:g} to "
                    "{:g}); ila quad needs a planar 2-D geometry",
                    path, tag, z0, z1));
  return tag;
}

/// Refuse sizes that would need absurdly many segments, from a quick look along each curve.
void check_size_budget(const std::vector<int>& curves, const SizeFunction& size,
                       const std::string& path) {
  double total = 0;
  for (const int c : curves) {
    std::vector<double> lo, hi, u, xyz;
    gmsh::model::getParametrizationBounds(1, c, lo, hi);
    if (lo.size() != 1 || hi.size() != 1) continue;
    for (int k = 0; k <= 64; ++k) u.push_back(lo[0] + (hi[0] - lo[0]) * k / 64.0);
    gmsh::model::getValue(1, c, u, xyz);
    std::vector<Vec2> line;
    for (std::size_t i = 0; 3 * i + 1 < xyz.size(); ++i)
      line.push_back({xyz[3 * i], xyz[3 * i + 1]});
    total += size_integral(line, size, path);
  }
  if (!(total < 1e7))
    throw InputError(path +
                     ": the size is too small: the boundary would need more than 1e+07 "
                     "segments");
}

/// Everything under one session; SDK failures surface as non-InputError exceptions.
Domain2D read_in_session(const std::string& path, const SizeFunction& size) {
  gmsh::open(path);
  if (const std::string e = Session::first_error(); !e.empty())
    throw InputError(path + ": " + without_path(e, path));
  const int surface = the_surface(path);
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{2, surface}}, boundary, false, false, false);
  std::vector<int> curve_tags;
  for (const auto& [dim, tag] : boundary) curve_tags.push_back(std::abs(tag));
  std::optional<std::string> bad_size;
  if (size) {
    check_size_budget(curve_tags, size, path);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    gmsh::model::mesh::setSizeCallback([&](int, int, double x, double y, double) {
      const double h = size({x, y});
      if (std::isfinite(h) && h > 0) return h;
      if (!bad_size)
        bad_size = fmt::format("{}: size is {:g} at ({:g}, {:g}); it must be finite and > 0", path,
                               h, x, y);
      return 1e22;
    });
  }
  gmsh::model::mesh::generate(1);
  if (bad_size) throw InputError(*bad_size);
  if (const std::string e = Session::first_error(); !e.empty())
    throw InputError(path + ": " + without_path(e, path));
  std::vector<CurveMesh> curves;
  for (const int c : curve_tags) {
    CurveMesh m = curve_mesh(c, path);
    if (m.points.size() >= 2) curves.push_back(std::move(m));
  }
  if (curves.empty()) throw InputError(path + ": the surface has no meshed boundary curve");
  // Physical names of curves, keyed by geometric curve tag (the lowest physical tag wins).
  std::map<int, std::string> names;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 1);
  for (const auto& [dim, ptag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, ptag, name);
    std::vector<int> members;
    gmsh::model::getEntitiesForPhysicalGroup(dim, ptag, members);
    if (!name.empty())
      for (const int c : members) names.emplace(c, name);
  }
  PieceLoops loops = chain_loops(curves, size, path);
  const CurveSize target = [&](Vec2 p, int) { return size ? size(p) : 0.0; };
  Domain2D d = assemble(std::move(loops), target, std::move(names), path);
  check_and_orient(d.loops, path, "curve", true);
  return d;
}

}  // namespace

/// read_geometry_gmsh's work, inside the plugin (the library's read_geometry_gmsh loads it).
Domain2D read_geometry_sdk(const std::string& path, const SizeFunction& size) {
  Session session;
  try {
    return read_in_session(path, size);
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (...) {
    // The SDK throws after logging; its message is the useful part.
    std::string e = Session::first_error();
    if (e.empty()) e = "Gmsh could not read it";
    throw InputError(path + ": " + without_path(e, path));
  }
}

}  // namespace ila::geometry

// The plugin's entry point (loaded by src/io/gmsh_plugin.cpp; see CMakeLists.txt). C linkage so
// that dlsym finds it by name; errors come back as a code and a message, never as an exception
// across the module boundary: 0 done, 2 bad input (message), 3 out of memory, 1 anything else.
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_geometry_2d(
    const char* path, const ila::SizeFunction* size, ila::Domain2D* out, std::string* message) {
  try {
    *out = ila::geometry::read_geometry_sdk(path, *size);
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
