// libFuzzer target: one mesh reader (chosen at build time by ILA_FUZZ_FORMAT) on arbitrary
// bytes. Property: a clean InputError, or a mesh whose indices are in range, whose coordinates
// are finite, and which the writer of the same format accepts and reads back with the same
// element counts.
#include <cstdint>
#include <string_view>

#include "fuzz_common.hpp"
#include "ila/error.hpp"
#include "io/format_detail.hpp"

namespace {

using namespace ila;

#if ILA_FUZZ_FORMAT == 1
constexpr const char* kPath = "fuzz.msh";
Mesh read(std::string_view t) {
  return io::read_msh(t, kPath);
}
std::string write(const Mesh& m) {
  return io::write_msh(m, 41);
}
#elif ILA_FUZZ_FORMAT == 2
constexpr const char* kPath = "fuzz.vtk";
Mesh read(std::string_view t) {
  return io::read_vtk(t, kPath);
}
std::string write(const Mesh& m) {
  return io::write_vtk(m);
}
#elif ILA_FUZZ_FORMAT == 3
constexpr const char* kPath = "fuzz.vtu";
Mesh read(std::string_view t) {
  return io::read_vtu(t, kPath);
}
std::string write(const Mesh& m) {
  return io::write_vtu(m);
}
#elif ILA_FUZZ_FORMAT == 4
constexpr const char* kPath = "fuzz.obj";
Mesh read(std::string_view t) {
  return io::read_obj(t, kPath);
}
std::string write(const Mesh& m) {
  return io::write_obj(m, kPath);
}
#elif ILA_FUZZ_FORMAT == 5
constexpr const char* kPath = "fuzz.off";
Mesh read(std::string_view t) {
  return io::read_off(t, kPath);
}
std::string write(const Mesh& m) {
  return io::write_off(m, kPath);
}
#else
#error "ILA_FUZZ_FORMAT must be 1 (msh) .. 5 (off)"
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Mesh mesh;
  try {
    mesh = read(text);
  } catch (const InputError&) {
    return 0;  // the expected outcome for nearly every input
  }
  try {
    io::check_for_write(mesh, kPath);  // indices in range, tags sized, finite coordinates
  } catch (const InputError& e) {
    fuzz::broken(std::string("read a mesh the writer refuses: ") + e.what());
  }
  // Round trip through the same format. OFF and OBJ cannot hold every mesh (e.g. hexes): the
  // writer may refuse with InputError; what it writes must read back with the same counts.
  std::string again;
  try {
    again = write(io::oriented(mesh));
  } catch (const InputError&) {
    return 0;
  }
  Mesh back;
  try {
    back = read(again);
  } catch (const InputError& e) {
    fuzz::broken(std::string("written mesh does not read back: ") + e.what());
  }
  if (back.quads.size() != mesh.quads.size() || back.hexes.size() != mesh.hexes.size() ||
      back.nodes.size() > mesh.nodes.size())
    fuzz::broken("round trip changed the element counts");
  return 0;
}
