// Inward layer advance of the 3-D front (paper section 3.5 (2c): creation priority "from the
// outer to the inner", boundary inward): every front face makes one hex towards the interior,
// hexes across front edges share their new nodes, and at sharp convex edges (Table 1's C1 and
// below, dihedral < 105 degrees) one hex wraps the edge (Figure 6's patterns 6 and 5: two or
// three front faces per hex, no new node on the edge's bisector for each face separately).
// New nodes are placed by fuzzy evaluation on three mapped planes (section 3.5 (3b)).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "fuzzy/grid_search.hpp"
#include "ila/fields.hpp"
#include "ila/mesh.hpp"

namespace ila::front3d {

/// Parameters of one inward layer.
struct LayerOptions {
  double wrap_below = 105;     ///< dihedral (degrees) below which an edge is wrapped (C1, sharp)
  fuzzy::GridOptions grid;     ///< resolution of the 2-D fuzzy search in each mapped plane
  int placement_sweeps = 2;    ///< passes of the fuzzy placement over the layer's new nodes
  double min_sj = 0.05;        ///< a layer hex below this scaled Jacobian refuses the layer
  double search_extent = 0.6;  ///< half-size of the search grid / the node's mean hex edge
  double height_scale = 1;     ///< factor on the start heights (retries of a refused layer)
  /// Check every hex against the front as it stands (front3d/overlap.hpp) and refuse the layer
  /// on a conflict; off only to show what the guard catches (tests).
  bool check_overlap = true;
};

/// One layer made (or why not).
struct LayerResult {
  bool ok = false;                ///< the layer is valid and was appended
  std::string reason;             ///< why not (when !ok)
  std::vector<Hex> hexes;         ///< the layer's hexes (VTK order), one per wrap group
  std::vector<Quad> front;        ///< the new front, counter-clockwise seen from outside
  std::size_t new_nodes = 0;      ///< nodes appended to the node array
  std::vector<Vec3> height_dir;   ///< per new node: unit direction from its base front node
  std::size_t wrapped_edges = 0;  ///< front edges wrapped (dihedral < wrap_below)
  double min_sj = 0;              ///< smallest scaled Jacobian of the layer's hexes
};

/// Make one inward layer on the closed front `faces` over `nodes`. On success the new nodes are
/// appended to `nodes`; on failure `nodes` is left as it was. The layer is refused when a hex
/// would be degenerate or inverted (scaled Jacobian < min_sj), when a hex conflicts with the
/// front as it stands (the old front and the layer's hexes before it: a crossing or a front node
/// inside, exact predicates; check_overlap), when the new front intersects itself (bucket grid +
/// triangle tests), or when the hexes and the new front do not add up to
/// the old front's enclosed volume (an overlap).
LayerResult inward_layer(std::vector<Vec3>& nodes, const std::vector<Quad>& faces,
                         const Fields& fields, const LayerOptions& options);

}  // namespace ila::front3d
