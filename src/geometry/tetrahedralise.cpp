// TetGen adapter (see tetrahedralise.hpp). TetGen runs in a child process (run_isolated: its
// error exit crashes the process it runs in), and its tets are sorted into the body and its
// cavities here.
#include "geometry/tetrahedralise.hpp"

#define TETLIBRARY
#include <fmt/format.h>
#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>

#include "geometry/predicates.hpp"

namespace ila::geom {
namespace {

/// TetGen's exit codes (terminatetetgen) as words.
std::string tetgen_error(int code) {
  switch (code) {
    case 1:
      return "TetGen ran out of memory";
    case 2:
      return "TetGen met an internal error";
    case 3:
      return "TetGen found a self-intersection of the surface";
    case 4:
      return "TetGen found an input feature too small for its tolerance";
    case 5:
      return "TetGen found two very close surface facets";
    case 10:
      return "TetGen found an input error";
    default:
      return fmt::format("TetGen failed with code {}", code);
  }
}

/// Sorted node triple of a triangle: the key that matches a tet face to a surface triangle.
std::array<int, 3> key_of(int a, int b, int c) {
  std::array<int, 3> k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

/// What TetGen made: its points, tets and tet neighbours (face k of a tet is opposite node k).
struct RawTets {
  std::vector<double> xyz;      ///< 3 per point
  std::vector<int> tets;        ///< 4 per tet
  std::vector<int> neighbours;  ///< 4 per tet, -1 on the hull
};

/// Run TetGen in this process (the child of run_isolated). Throws TetGen's int on an error.
RawTets run_tetgen(const std::vector<Vec3>& points,
                   const std::vector<std::array<int, 3>>& triangles, double radius_edge,
                   const std::vector<double>& edge) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(points.size());
  in.pointlist = new REAL[3 * points.size()];
  for (std::size_t i = 0; i < points.size(); ++i) {
    in.pointlist[3 * i] = points[i].x;
    in.pointlist[3 * i + 1] = points[i].y;
    in.pointlist[3 * i + 2] = points[i].z;
  }
  if (!edge.empty()) {
    in.numberofpointmtrs = 1;
    in.pointmtrlist = new REAL[points.size()];
    for (std::size_t i = 0; i < points.size(); ++i) in.pointmtrlist[i] = edge[i];
  }
  in.numberoffacets = int(triangles.size());
  in.facetlist = new tetgenio::facet[triangles.size()];
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3]{triangles[t][0], triangles[t][1], triangles[t][2]};
  }
  // p: a piecewise linear complex; Y: no Steiner point on the surface (its triangles are kept);
  // n: tet neighbours (the regions below); Q: quiet; q: radius-edge bound (Steiner points inside);
  // m: the sizes at the points.
  const std::string sw =
      fmt::format("pYnQ{}{}", radius_edge > 0 ? fmt::format("q{:g}", radius_edge) : "",
                  edge.empty() ? "" : "m");
  std::vector<char> switches(sw.begin(), sw.end());
  switches.push_back('\0');
  tetrahedralize(switches.data(), &in, &out);
  RawTets r;
  if (out.numberoftetrahedra <= 0 || out.numberofcorners != 4 || !out.neighborlist) return r;
  r.xyz.assign(out.pointlist, out.pointlist + 3 * std::size_t(out.numberofpoints));
  const std::size_t n = 4 * std::size_t(out.numberoftetrahedra);
  r.tets.assign(out.tetrahedronlist, out.tetrahedronlist + n);
  r.neighbours.assign(out.neighborlist, out.neighborlist + n);
  return r;
}

/// Write all of `bytes` to fd (false on an error).
bool write_all(int fd, const char* bytes, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, bytes, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    bytes += w;
    n -= std::size_t(w);
  }
  return true;
}

/// Append the n values at p to a byte buffer, preceded by their count.
template <class T>
void put(std::vector<char>& buf, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  const char* c = reinterpret_cast<const char*>(&n);
  buf.insert(buf.end(), c, c + sizeof n);
  const char* d = reinterpret_cast<const char*>(v.data());
  buf.insert(buf.end(), d, d + v.size() * sizeof(T));
}

/// Read a vector written by put from buf at offset `at` (false when the buffer is short).
template <class T>
bool get(const std::vector<char>& buf, std::size_t& at, std::vector<T>& v) {
  std::uint64_t n = 0;
  if (buf.size() - at < sizeof n) return false;
  std::memcpy(&n, buf.data() + at, sizeof n);
  at += sizeof n;
  if ((buf.size() - at) / sizeof(T) < n) return false;
  v.resize(std::size_t(n));
  std::memcpy(v.data(), buf.data() + at, std::size_t(n) * sizeof(T));
  at += std::size_t(n) * sizeof(T);
  return true;
}

/// TetGen in a child process, its output sent back through a pipe. Why: TetGen 1.5's error exit
/// (terminatetetgen) frees its memory and throws, and the unwinding frees it again, so any error
/// would crash the caller; a child that dies costs only its result. Returns the error text, or
/// empty with `out` filled.
std::string run_isolated(const std::vector<Vec3>& points,
                         const std::vector<std::array<int, 3>>& triangles, double radius_edge,
                         const std::vector<double>& edge, RawTets& out) {
  int fds[2];
  if (::pipe(fds) != 0) return "TetGen could not be started (no pipe)";
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return "TetGen could not be started (no process)";
  }
  if (pid == 0) {  // the child: run, send, leave without running the parent's exit handlers
    ::close(fds[0]);
    int status = 0;
    std::vector<char> buf;
    try {
      const RawTets r = run_tetgen(points, triangles, radius_edge, edge);
      buf.assign(sizeof status, 0);
      put(buf, r.xyz);
      put(buf, r.tets);
      put(buf, r.neighbours);
    } catch (int code) {  // reached only when TetGen's unwinding survives its double free
      status = code;
      buf.assign(sizeof status, 0);
    } catch (...) {
      status = 2;
      buf.assign(sizeof status, 0);
    }
    std::memcpy(buf.data(), &status, sizeof status);
    const bool ok = write_all(fds[1], buf.data(), buf.size());
    ::close(fds[1]);
    ::_exit(ok ? 0 : 1);
  }
  ::close(fds[1]);
  std::vector<char> buf;
  char chunk[65536];
  for (;;) {
    const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    buf.insert(buf.end(), chunk, chunk + n);
  }
  ::close(fds[0]);
  int ws = 0;
  while (::waitpid(pid, &ws, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(ws))
    return fmt::format("TetGen failed on this surface (its process died of signal {})",
                       WTERMSIG(ws));
  int status = 0;
  std::size_t at = sizeof status;
  if (!WIFEXITED(ws) || WEXITSTATUS(ws) != 0 || buf.size() < sizeof status)
    return "TetGen failed on this surface (its process gave no result)";
  std::memcpy(&status, buf.data(), sizeof status);
  if (status != 0) return tetgen_error(status);
  if (!get(buf, at, out.xyz) || !get(buf, at, out.tets) || !get(buf, at, out.neighbours) ||
      out.tets.size() != out.neighbours.size() || out.tets.size() % 4 != 0 || out.xyz.size() % 3)
    return "TetGen's result was cut short";
  return {};
}

}  // namespace

Tetrahedralisation tetrahedralise(const std::vector<Vec3>& points,
                                  const std::vector<std::array<int, 3>>& triangles,
                                  double radius_edge, const std::vector<double>& edge) {
  Tetrahedralisation r;
  RawTets raw;
  r.error = run_isolated(points, triangles, radius_edge, edge, raw);
  if (!r.error.empty()) return r;
  if (raw.tets.empty()) {
    r.error = "TetGen made no tets";
    return r;
  }
  const int np = int(raw.xyz.size() / 3);
  for (int v : raw.tets)
    if (v < 0 || v >= np) {
      r.error = "TetGen gave a tet of an unknown point";
      return r;
    }
  r.points.resize(std::size_t(np));
  for (std::size_t i = 0; i < r.points.size(); ++i)
    r.points[i] = {raw.xyz[3 * i], raw.xyz[3 * i + 1], raw.xyz[3 * i + 2]};
  const std::size_t n = raw.tets.size() / 4;
  std::vector<std::array<int, 4>> tets(n);
  for (std::size_t t = 0; t < n; ++t)
    for (std::size_t k = 0; k < 4; ++k) tets[t][k] = raw.tets[4 * t + k];

  // Regions: tets joined across faces that are not surface triangles. A region is inside the
  // body when it lies behind a surface triangle it touches (the surface faces outwards, a
  // cavity's shell into the cavity), decided by the exact orientation of the tet's fourth node.
  std::map<std::array<int, 3>, std::size_t> surface;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    surface.emplace(key_of(triangles[t][0], triangles[t][1], triangles[t][2]), t);
  std::vector<int> region(n, -1), inside;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (region[seed] >= 0) continue;
    const int id = int(inside.size());
    inside.push_back(-1);
    std::vector<std::size_t> stack{seed};
    region[seed] = id;
    while (!stack.empty()) {
      const std::size_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 4; ++k) {  // face k is opposite node k
        const auto& v = tets[t];
        const int a = v[std::size_t((k + 1) % 4)], b = v[std::size_t((k + 2) % 4)],
                  c = v[std::size_t((k + 3) % 4)];
        const auto s = surface.find(key_of(a, b, c));
        if (s != surface.end()) {
          if (inside[std::size_t(id)] < 0) {
            const auto& tri = triangles[s->second];
            const int side =
                orient3d(r.points[std::size_t(tri[0])], r.points[std::size_t(tri[1])],
                         r.points[std::size_t(tri[2])], r.points[std::size_t(v[std::size_t(k)])]);
            inside[std::size_t(id)] = side < 0 ? 1 : 0;
          }
          continue;
        }
        const int nb = raw.neighbours[4 * t + std::size_t(k)];
        if (nb >= 0 && std::size_t(nb) < n && region[std::size_t(nb)] < 0) {
          region[std::size_t(nb)] = id;
          stack.push_back(std::size_t(nb));
        }
      }
    }
  }
  for (std::size_t t = 0; t < n; ++t) {
    if (inside[std::size_t(region[t])] != 1) continue;
    std::array<int, 4> v = tets[t];
    const auto& x = r.points;
    if (orient3d(x[std::size_t(v[0])], x[std::size_t(v[1])], x[std::size_t(v[2])],
                 x[std::size_t(v[3])]) < 0)
      std::swap(v[2], v[3]);
    r.tets.push_back(v);
  }
  if (r.tets.empty()) r.error = "TetGen made no tets inside the surface";
  return r;
}

}  // namespace ila::geom
