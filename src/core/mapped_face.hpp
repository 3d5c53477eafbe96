// The mapped (structured) mesh of a four-sided planar face, shared by the CAD faces of
// cad_surface.cpp and the inner block of the O-grid disks (ogrid_disk.cpp).
#pragma once
#include <optional>

#include "ila/domain.hpp"
#include "ila/mesh.hpp"

namespace ila {

/// A structured (mapped) mesh of a face bounded by one loop of four curves whose opposite sides
/// have equal segment counts, as Cubit's "map" face scheme: the nodes inside by transfinite
/// interpolation of the four sides at their arc-length parameters (Coons patch). Nothing when the
/// face is not such, or when a quad would not turn counter-clockwise (a face too concave).
std::optional<Mesh> mapped_face(const Domain2D& d);

}  // namespace ila
