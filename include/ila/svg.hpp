// SVG pictures of planar quad meshes, each quad coloured by its scaled Jacobian.
#pragma once
#include <string>

#include "ila/mesh.hpp"

namespace ila {

/// How mesh_to_svg draws a mesh.
struct SvgOptions {
  double size = 1000;          ///< length in px of the longer side of the mesh drawing
  bool mark_irregular = true;  ///< ring the interior vertices whose valence is not 4
  bool legend = true;          ///< colour bar with ticks, element count and min / mean SJ
  int colour_levels = 32;      ///< colour steps over [0, 1]; quads are grouped by step
  std::string title;           ///< text at the top of the legend (e.g. the file name); may be empty
};

/// Colour of a scaled Jacobian as "#rrggbb": red at 0 (and below), yellow at 0.5, green at 1.
std::string sj_colour(double sj);

/// An SVG document drawing a planar quad mesh with y up and the aspect kept: quads filled by
/// sj_colour (inverted ones dark purple), thin dark edges, thicker boundary, optional legend and
/// irregular-vertex marks. One path per colour step, integer coordinates: about 30 bytes a quad.
/// Throws std::invalid_argument when the mesh is not a planar quad mesh.
std::string mesh_to_svg(const Mesh& mesh, const SvgOptions& options = {});

}  // namespace ila
