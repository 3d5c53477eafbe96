// Placeholder until the Gmsh adapter lands.
#include "ila/error.hpp"
#include "io/geometry2d.hpp"
namespace ila::geometry {
Domain2D read_geometry_gmsh(const std::string& path, const SizeFunction&) {
  throw InputError(path + ": CAD input not implemented yet");
}
}  // namespace ila::geometry
