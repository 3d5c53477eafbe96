// The grid fill: a closed quad surface that is the boundary of a union of cells of the tensor
// grid of its own node coordinates (in one orthonormal frame) - a polycube, a box with box
// cavities, the skin of a voxel model - is filled with exactly those cells. Every hex is a
// box (scaled Jacobian 1); every input quad is one face of one hex. Cubit's submapping gives
// the same meshes on such blocks; here no sweep or front is needed, and the result does not
// depend on where the blocks are (an off-centre box cavity is as good as a centred one).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ila/mesh.hpp"

namespace ila::front3d {

/// An orthonormal, right-handed frame whose axes every face normal of a polycube lies along.
using AxisFrame = std::array<Vec3, 3>;

/// The frame of unit normals `normals` when each is within `tol` (of a unit vector) of one of
/// three orthogonal axes: the first normal's axis, then the first normal across it, then their
/// cross product. None otherwise (or when there are no two directions).
std::optional<AxisFrame> axis_frame(const std::vector<Vec3>& normals, double tol = 1e-7);

/// Sorted distinct values of `v`, values within `tol` of the previous one merged into it.
std::vector<double> distinct_values(std::vector<double> v, double tol);

/// Index of the value of `axis` (distinct_values) within `tol` of x, or -1.
int grid_index(const std::vector<double>& axis, double x, double tol);

/// What the grid fill made, or why it does not apply.
struct GridFillResult {
  bool ok = false;                    ///< the surface is a grid's boundary and was filled
  std::string reason;                 ///< why not
  bool aligned = false;               ///< every quad faces along one of three orthogonal axes
  std::vector<Vec3> nodes;            ///< the input nodes first, then the grid's interior nodes
  std::vector<Hex> hexes;             ///< one box per inside cell, in cell order
  std::array<std::size_t, 3> dims{};  ///< cells of the grid along each axis
};

/// Fill the closed surface `quads` over `nodes` (one body: a shell and its cavities) with the
/// cells of its grid when every quad is one cell face, at most `max_cells` cells. Deterministic.
GridFillResult grid_fill(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads,
                         std::size_t max_cells = 20'000'000);

}  // namespace ila::front3d
