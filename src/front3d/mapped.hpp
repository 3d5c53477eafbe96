// Closing the core of the 3-D front with a mapped (structured) fill: recognise a front that is a
// logical cube (6 structured patches n1 x n2, n2 x n3, n1 x n3 meeting at 8 valence-3 corners
// along 12 edge chains, as Cubit's "map" volume scheme) and fill it with a transfinite-
// interpolated n1 x n2 x n3 hex grid that keeps every front node. The paper (section 4) stops
// at "impossible" last voids; a structured core is the cure used here when the front is a cube.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ila/mesh.hpp"

namespace ila::front3d {

/// A front recognised as the boundary of an n1 x n2 x n3 index box.
struct LogicalCube {
  std::array<int, 3> n{};   ///< cells along i, j, k (each >= 1)
  std::vector<Index> grid;  ///< node id per index point, i fastest; kNone inside the box
  /// Linear index of point (i, j, k).
  std::size_t lin(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(n[0] + 1) * (std::size_t(j) + std::size_t(n[1] + 1) * k);
  }
  /// Node at (i, j, k) (kNone for an interior point not yet made).
  Index at(int i, int j, int k) const { return grid[lin(i, j, k)]; }
};

/// Recognise `faces` (a closed front, counter-clockwise seen from outside the volume) as a
/// logical cube. The axes are chosen so that hexes (i, j, k) in VTK order have their boundary
/// faces equal to the front faces with the same orientation. On failure `why` (when given) says
/// what broke the structure (e.g. "node 12 has 5 faces").
std::optional<LogicalCube> find_logical_cube(const std::vector<Quad>& faces,
                                             std::string* why = nullptr);

/// Parameters of the mapped fill.
struct MappedFillOptions {
  /// Interior parameters from the boundary's arc lengths (true) or uniform i/n (false).
  bool arc_length = true;
};

/// Fill a recognised cube: interior nodes by transfinite interpolation (Boolean sum of the six
/// faces, minus the twelve edges, plus the eight corners) appended to `nodes`, and the
/// n1 x n2 x n3 hexes (VTK order) returned. `cube.grid` gets the new node ids.
std::vector<Hex> mapped_fill(std::vector<Vec3>& nodes, LogicalCube& cube,
                             const MappedFillOptions& options = {});

}  // namespace ila::front3d
