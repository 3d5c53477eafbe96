// Directional creation priority in 3-D ("as water fills a vase", paper section 3.5 (2)): find a
// sweep of the front through the volume, layer by layer. Two kinds are recognised:
//  - prismatic: a source cap, a target cap and side faces that form structured columns of the
//    same number of layers between the caps' boundaries;
//  - two-shell: an outer shell and an inner shell (cavity) with the same quad topology.
// Both end as a source face set, a one-to-one node map onto the target faces (the last layer's
// nodes) and, for the prismatic kind, the side nodes of every layer.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "front3d/front.hpp"

namespace ila::front3d {

/// A sweep found on a front: what the layers are built from.
struct SweepPlan {
  bool two_shell = false;     ///< true: inner shell -> outer shell; false: prismatic caps
  std::vector<Index> source;  ///< source faces (front indices), in increasing order
  std::vector<Index> target;  ///< target faces, in increasing order
  int layers = 0;             ///< hex layers between source and target (prismatic: fixed)
  /// Per node: its image on the target (kNone for nodes off the source).
  std::vector<Index> image;
  /// Per node: the existing side nodes of layers 0..layers above a source boundary node (empty
  /// for interior source nodes and for two-shell sweeps).
  std::vector<std::vector<Index>> column;
  Vec3 direction;            ///< mean unit direction from source to target nodes
  double mean_distance = 0;  ///< mean distance between a source node and its image
};

/// Outcome of a search: a plan, or the reason none was found.
struct SweepSearch {
  std::optional<SweepPlan> plan;        ///< the sweep, when found
  std::vector<SweepPlan> alternatives;  ///< further sweeps found (tried when `plan` folds)
  std::string reason;                   ///< why not (the most specific failure seen)
  bool mismatch = false;                ///< columns were fine but the target cap did not match
};

/// Planar-ish patches: faces joined across edges whose dihedral category is C2 (nearly flat).
/// Returns the patch index of every face.
std::vector<int> flat_patches(const Front& front, int* count);

/// Look for a prismatic sweep on a one-shell front: try the flat patches, largest first, as the
/// source cap (at most `max_tries`); the patch of face `first` (kNone: none) before them.
SweepSearch find_prismatic_sweep(const Front& front, int max_tries = 16, Index first = kNone);

/// Look for a two-shell sweep: exactly two shells, the inner one (`inner`) a cavity, with the
/// same quad topology as the outer one. `layers` (>= 1) is set in the plan by the caller.
SweepSearch find_two_shell_sweep(const Front& front, int inner);

/// Short name of a direction: "+z", "-x", ... when within 1 degree of an axis, else "(x, y, z)".
std::string direction_name(Vec3 d);

}  // namespace ila::front3d
