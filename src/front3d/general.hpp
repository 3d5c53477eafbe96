// The general 3-D front for surfaces no sweep handles (issue 4): inward ILA layers (section
// 3.5 (2c), boundary-inward priority; layer3d.hpp) and a mapped core closing the front once it
// is a logical cube (mapped.hpp). Each number of layers 0..max_layers that ends in a logical cube
// is tried; the one with the best worst scaled Jacobian wins (ties: fewer layers).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "front3d/advance3d.hpp"
#include "front3d/layer3d.hpp"
#include "front3d/mapped.hpp"
#include "front3d/smooth3d.hpp"
#include "ila/fields.hpp"
#include "ila/mesh.hpp"

namespace ila::front3d {

/// Parameters of the general front.
struct GeneralOptions {
  int max_layers = 2;        ///< inward layers tried before the core (0..max_layers)
  LayerOptions layer;        ///< one layer
  int layer_retries = 2;     ///< retries of a refused layer, each with halved start heights
  MappedFillOptions mapped;  ///< the core
  bool optimise = true;      ///< relax, then run the worst-scaled-Jacobian ascent, on new nodes
  /// Nodes of the first layer (on the input surface) move only across their height direction
  /// while optimised, so its heights stay those of the size and aspect fields (section 3.5
  /// (2b): "priority is given to this information near the boundary"); inner layers relax.
  bool keep_layer_heights = true;
  OptimiseOptions optimiser;  ///< its parameters
  /// When no number of layers gives a logical cube, run the element-by-element front
  /// (advance3d.hpp) on what the layers left, then on the input.
  bool element_front = true;
  AdvanceOptions advance;  ///< its parameters
};

/// What the general front made (or why it could not finish).
struct GeneralResult {
  bool ok = false;             ///< a complete hex mesh of the front's volume was made
  std::string reason;          ///< why not: the input and what was left
  std::vector<Vec3> nodes;     ///< input nodes first, then the new ones
  std::vector<Hex> hexes;      ///< layer hexes in layer order, then the core's
  std::vector<int> hex_layer;  ///< layer of each hex (the core: its layer count)
  int layers = 0;              ///< inward layers made
  std::array<int, 3> core{};   ///< n1 x n2 x n3 of the mapped core
  std::size_t optimised = 0;   ///< node moves accepted by the optimiser
  double min_sj = 0;           ///< worst scaled Jacobian of the result
  std::string strategy;        ///< e.g. "2 inward ILA layers + mapped core 4x4x4"
  std::vector<Quad> left;      ///< on failure: the front that was left (after the layers)
};

/// Mesh the volume inside the closed front `faces` (one shell, counter-clockwise seen from
/// outside) over `nodes`. Sequential apart from the grid search's scores: the result does not
/// depend on the thread count.
GeneralResult general_front(const std::vector<Vec3>& nodes, const std::vector<Quad>& faces,
                            const Fields& fields, const GeneralOptions& options);

}  // namespace ila::front3d
