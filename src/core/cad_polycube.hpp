// The quad surface of a CAD solid that is a polycube: every face planar, facing along one of
// three orthogonal axes, every edge along one. Its faces are meshed on one grid - the planes
// through the solid's vertices, each interval cut at the step of Gmsh's 1-D mesh along it - so
// that the surface bounds cells of that grid and the grid fill (front3d/grid_fill.hpp) fills it
// with boxes. Used by cad_quad_surface before any face is meshed on its own.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "ila/io.hpp"
#include "ila/mesh.hpp"

namespace ila {

/// The solid's faces meshed on its grid, quads tagged by face, each face's quads turning about
/// its plane frame's normal (e1 x e2); `dims` gets the grid's cells per axis. None when the
/// solid is no polycube, its grid would exceed `max_cells` cells, or a face is not covered
/// exactly by the grid's cell faces.
std::optional<Mesh> polycube_surface(const CadSurface& cad, std::array<std::size_t, 3>* dims,
                                     std::size_t max_cells = 20'000'000);

/// polycube_surface split into one closed surface per volume (CadSurface::volumes), all on the
/// same nodes: an interface face is in both, so the volumes' hexes meet conformingly.
std::optional<std::vector<Mesh>> polycube_volumes(const CadSurface& cad,
                                                  std::array<std::size_t, 3>* dims);

}  // namespace ila
