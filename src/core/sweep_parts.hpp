// Pieces the sweeps of core/ share (extrude.cpp: the swept surfaces; axis_core.cpp: the core of a
// solid of revolution): the boundary of a planar quad mesh, the test for a whole turn, and the
// spacing of nodes along a path by a size field.
#pragma once
#include <functional>
#include <utility>
#include <vector>

#include "ila/io.hpp"
#include "ila/mesh.hpp"

namespace ila {

/// A planar quad mesh checked for sweeping: its quads counter-clockwise from +z and its boundary
/// edges (a, b) with the domain on the left of a -> b.
struct PlanarBoundary {
  std::vector<Quad> quads;                        ///< the quads, counter-clockwise from +z
  std::vector<std::pair<Index, Index>> boundary;  ///< boundary edges, domain on the left
};

/// The quads (a clockwise mesh taken reversed) and boundary edges of a planar quad mesh at
/// z = 0. Throws InputError for one with hexes, no quads, nodes off z = 0 or an edge used twice
/// the same way.
PlanarBoundary planar_boundary(const Mesh& planar);

/// A revolution by a whole turn (no caps: the profile's boundary swept round and closed).
bool is_full_turn(const SweptSolid& s);

/// The integral of 1 / size along a path of `length`, sampled at the midpoints of `samples`
/// equal pieces: cum[i] up to fraction i / samples (samples + 1 values). A size that is not a
/// positive finite number counts as `fallback`.
std::vector<double> size_integral(double length, int samples,
                                  const std::function<double(double)>& size_at, double fallback);
/// Fractions 0 = f_0 < ... < f_parts = 1 of the path that cut the integral `cum` (size_integral)
/// into `parts` equal pieces, linear within a sample: nodes spaced by the size.
std::vector<double> equal_integral_fractions(const std::vector<double>& cum, int parts);

}  // namespace ila
