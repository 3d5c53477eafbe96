// Loads the Gmsh SDK adapter (libilamesh_gmsh.so, built from geometry_gmsh.cpp) on the first CAD
// or .geo input. libgmsh brings ~100 libraries (OpenCASCADE, image and mesh formats) whose
// loading and relocation took ~0.2 s at every start of `ila`, also for runs that read only JSON
// polygons or meshes; now only runs that need the SDK pay it.
#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "ila/error.hpp"
#include "io/geometry2d.hpp"

namespace ila::geometry {

namespace {

/// The adapter's entry points (at the ends of geometry_gmsh.cpp and geometry_gmsh_swept.cpp).
using ReadSweptFn = int (*)(const char*, const SizeFunction3*, std::vector<SweptSolid>*,
                            std::string*);
using ReadFacesFn = int (*)(const char*, const SizeFunction*, PlanarFaces*, std::string*);
using ReadSurfaceFn = int (*)(const char*, const SizingForBox*, CadSurface*, std::string*);
using ReadLayeredFn = int (*)(const char*, const SizeFunction3*, LayeredSolid*, std::string*);

/// Where the plugin may be: $ILA_GMSH_PLUGIN, the build tree, the install libdir.
std::vector<std::string> plugin_candidates() {
  std::vector<std::string> c;
  if (const char* env = std::getenv("ILA_GMSH_PLUGIN"); env && *env) c.emplace_back(env);
#ifdef ILA_GMSH_PLUGIN_BUILD
  c.emplace_back(ILA_GMSH_PLUGIN_BUILD);
#endif
#ifdef ILA_GMSH_PLUGIN_INSTALL
  c.emplace_back(ILA_GMSH_PLUGIN_INSTALL);
#endif
  return c;
}

/// The entry point `symbol` of the first candidate that loads. The library stays loaded for the
/// rest of the process (dlopen counts references; the SDK is not made to be unloaded).
void* load(const std::string& path, const char* symbol) {
  std::string tried, last_error;
  for (const std::string& file : plugin_candidates()) {
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = dlerror();
      last_error = e ? e : "?";
      tried += (tried.empty() ? "" : ", ") + file;
      continue;
    }
    if (void* f = dlsym(handle, symbol)) return f;
    tried += (tried.empty() ? "" : ", ") + file;
    last_error = file + " has no entry point " + symbol;
  }
  throw InputError(path +
                   ": reading CAD and .geo files needs the Gmsh plugin libilamesh_gmsh.so, "
                   "which did not load (tried " +
                   tried + "; " + last_error + "); set ILA_GMSH_PLUGIN to its path");
}

/// Turn an entry point's return code into the result or the matching exception.
void check_code(int code, const std::string& path, const std::string& message) {
  switch (code) {
    case 0:
      return;
    case 2:
      throw InputError(message);
    case 3:
      throw std::bad_alloc();
    default:
      throw std::runtime_error(path + ": " + message);
  }
}

}  // namespace

PlanarFaces read_planar_faces_gmsh(const std::string& path, const SizeFunction& size) {
  const auto read = reinterpret_cast<ReadFacesFn>(load(path, "ila_gmsh_read_planar_faces"));
  PlanarFaces f;
  std::string message;
  check_code(read(path.c_str(), &size, &f, &message), path, message);
  return f;
}

}  // namespace ila::geometry

namespace ila {

std::vector<SweptSolid> read_swept_solids(const std::string& path, const SizeFunction3& size) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot open (no such file)");
  const auto read =
      reinterpret_cast<geometry::ReadSweptFn>(geometry::load(path, "ila_gmsh_read_swept"));
  std::vector<SweptSolid> p;
  std::string message;
  geometry::check_code(read(path.c_str(), &size, &p, &message), path, message);
  return p;
}

CadSurface read_cad_surface(const std::string& path, const SizingForBox& sizing) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot open (no such file)");
  const auto read =
      reinterpret_cast<geometry::ReadSurfaceFn>(geometry::load(path, "ila_gmsh_read_cad_surface"));
  CadSurface s;
  std::string message;
  geometry::check_code(read(path.c_str(), &sizing, &s, &message), path, message);
  return s;
}

LayeredSolid read_layered_solid(const std::string& path, const SizeFunction3& size) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot open (no such file)");
  const auto read =
      reinterpret_cast<geometry::ReadLayeredFn>(geometry::load(path, "ila_gmsh_read_layered"));
  LayeredSolid s;
  std::string message;
  geometry::check_code(read(path.c_str(), &size, &s, &message), path, message);
  return s;
}

SweptSolid read_swept_solid(const std::string& path, const SizeFunction3& size) {
  std::vector<SweptSolid> all = read_swept_solids(path, size);
  if (all.size() != 1)
    throw InputError(fmt::format("{}: has {} volumes; one solid is needed here", path, all.size()));
  return std::move(all[0]);
}

}  // namespace ila

// GCC says __SANITIZE_ADDRESS__; clang (the fuzz build) says __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define ILA_ASAN_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ILA_ASAN_BUILD 1
#endif
#endif
#if defined(ILA_ASAN_BUILD)
// Gmsh and OpenCASCADE keep a few one-time tables alive past finalize (STEP reader drivers,
// Malloc'd option tables). They are not ours and not per call: tell LeakSanitizer, so that
// sanitizer runs of everything reading CAD stay meaningful. (Here, in the program, not in the
// plugin: LeakSanitizer looks the hook up in the executable.)
extern "C" __attribute__((used, visibility("default"))) const char* __lsan_default_suppressions() {
  return "leak:libgmsh.so\nleak:libTKernel.so\nleak:libTKVCAF.so\nleak:libTKXSBase.so\n"
         "leak:libTKSTEP\nleak:libTKIGES\n";
}
#endif
