// Constrained tetrahedralisation of a closed triangulated surface, through TetGen (Hang Si's
// constrained Delaunay tetrahedraliser, Debian's libtet1.5-dev: the field's standard for the
// job). Used only by the boundary-changing last resort of the hex mesher (front3d/tet_split):
// every input triangle is kept as a face of the tets (no Steiner point on the surface), so the
// tets fill exactly the volume the surface encloses. This file is the only one that sees TetGen.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ila/geometry.hpp"

namespace ila::geom {

/// Tets of the region bounded by a closed, outward, non-self-intersecting triangle surface.
struct Tetrahedralisation {
  std::vector<Vec3> points;  ///< the input points first (same order), then Steiner points
  std::vector<std::array<int, 4>> tets;  ///< positively oriented (det of edges from node 0 > 0)
  std::string error;                     ///< why it failed (tets empty), else empty
};

/// Tetrahedralise the inside of `triangles` over `points` (several shells: the outer ones
/// filled, the cavities left empty: a tet is kept when it is inside an odd number of shells).
/// `radius_edge`: TetGen's quality bound (radius-edge ratio, -q; 0 = no quality refinement);
/// `edge` (empty, or one per point): the tet edge length wanted at each input point, which
/// TetGen interpolates inside (-m) and refines to. Steiner points are added inside the volume
/// only. Deterministic (TetGen seeds its own generator). Never throws: a failure is reported in
/// `error`.
Tetrahedralisation tetrahedralise(const std::vector<Vec3>& points,
                                  const std::vector<std::array<int, 3>>& triangles,
                                  double radius_edge, const std::vector<double>& edge = {});

}  // namespace ila::geom
