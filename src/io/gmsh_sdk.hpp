// Pieces of the Gmsh SDK adapter shared by its planar reader (geometry_gmsh.cpp) and its prism
// reader (geometry_gmsh_swept.cpp): the SDK session, curve meshes and their loops, physical names,
// and the wrappers of the plugin's entry points. Only the plugin includes it (gmsh.h comes
// with it); the library and the algorithms never do.
#pragma once
#include <fmt/format.h>
#include <gmsh.h>

#include <functional>
#include <map>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include "ila/error.hpp"
#include "io/geometry2d.hpp"

namespace ila::geometry::sdk {

/// The SDK is one process-wide instance: sessions take turns.
inline std::mutex& sdk_mutex() {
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
inline std::string without_path(std::string e, const std::string& path) {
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
inline std::string count(std::size_t n, const char* what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}

/// Mesh of curve `tag` as an ordered polyline (empty when Gmsh made no elements on it).
CurveMesh curve_mesh(int tag, const std::string& path, const PlaneFrame& frame = {});

/// Re-discretise a curve mesh into n segments, following the spacing of `size` (or, without a
/// size, the spacing of its current mesh), with points evaluated on the true curve.
std::vector<Vec2> resplit_curve(const CurveMesh& c, std::size_t n, const SizeFunction& size,
                                const std::string& path);

/// Join curve meshes end to end into closed loops of pieces (each in its loop's direction).
PieceLoops chain_loops(const std::vector<CurveMesh>& curves, const SizeFunction& size,
                       const std::string& path);

/// Refuse sizes that would need absurdly many segments, from a quick look along each curve.
void check_size_budget(const std::vector<int>& curves, const SizeFunction& size,
                       const std::string& path, const PlaneFrame& frame = {});

/// Mesh the model's curves in 1-D, with `size` (in space) when given, else the file's own sizes,
/// and return the meshes of `tags` in `frame`'s plane coordinates. A bad size names the first
/// point where it is bad (dim 2: as x, y; 3: as x, y, z).
std::vector<CurveMesh> mesh_curves(const std::string& path, const std::vector<int>& tags,
                                   const std::function<double(double, double, double)>& size,
                                   const PlaneFrame& frame, int dim);

/// The boundaries of faces that share curves, discretised once per curve in `frame`'s plane
/// coordinates (Gmsh's 1-D mesh with h in space, or the file's sizes), every face made even by a
/// T-join (a curve split once more), each face chained into loops, made even per loop,
/// interval-matched when a thin annulus, checked and oriented: one Domain2D per face, in order.
/// `size` is h seen in the plane (parity and re-splits); faces keep the `names` of their curves.
std::vector<Domain2D> discretise_faces(const std::string& path, const std::vector<int>& surfaces,
                                       const SizeFunction& size,
                                       const std::function<double(double, double, double)>& h,
                                       const PlaneFrame& frame, int dim,
                                       const std::map<int, std::string>& names);

/// The physical group of each of the model's entities of dimension `dim` that is in one: geometric
/// tag -> physical tag (of several groups, the lowest named one, else the lowest).
std::map<int, int> physical_groups(int dim);

/// Physical names of the model's entities of dimension `dim`, keyed by geometric tag: the name of
/// the group physical_groups gives.
std::map<int, std::string> physical_names(int dim);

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

}  // namespace ila::geometry::sdk
