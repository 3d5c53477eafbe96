// The mesh data model shared by 2-D quad meshes, quad surfaces and hex meshes.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ila/geometry.hpp"

namespace ila {

/// Index of a node, element or front entity. Signed so that kNone can be a sentinel.
using Index = std::int32_t;
/// Sentinel for "no entity".
inline constexpr Index kNone = -1;

/// Segment (2 nodes), quad (4 nodes, counter-clockwise seen from the outside / from +z),
/// hex (8 nodes, Gmsh/VTK order: bottom 0-1-2-3 counter-clockwise seen from the top, top 4-5-6-7
/// above them, so that the Jacobian is positive).
using Seg = std::array<Index, 2>;
using Quad = std::array<Index, 4>;
using Hex = std::array<Index, 8>;

/// What a Mesh describes; decides which element block holds the domain elements.
enum class MeshKind {
  Planar,   ///< 2-D: quads in the z = 0 plane are the domain; segments are tagged boundary edges
  Surface,  ///< a quad surface in space (input of hex meshing); quads only
  Volume    ///< 3-D: hexes are the domain; quads are tagged boundary faces
};

/// A mesh: nodes and three element blocks, each element with an integer tag (the input curve,
/// surface or volume it lies on). Tags become physical groups in written files so that a solver
/// can apply boundary conditions; tag 0 means "untagged".
struct Mesh {
  MeshKind kind = MeshKind::Planar;  ///< which block is the domain
  std::vector<Vec3> nodes;           ///< node coordinates (z = 0 for planar meshes)
  std::vector<Seg> segs;             ///< boundary edges (planar meshes)
  std::vector<int> seg_tags;         ///< one tag per segment (same size as segs)
  std::vector<Quad> quads;           ///< domain quads (planar/surface) or boundary faces
  std::vector<int> quad_tags;        ///< one tag per quad (same size as quads)
  std::vector<Hex> hexes;            ///< domain hexes (volume meshes)
  std::vector<int> hex_tags;         ///< one tag per hex (same size as hexes)
  std::map<std::pair<int, int>, std::string> names;  ///< (dimension, tag) -> physical name

  /// Number of domain elements (quads for planar and surface meshes, hexes for volumes).
  std::size_t element_count() const {
    return kind == MeshKind::Volume ? hexes.size() : quads.size();
  }
  /// Add a node and return its index.
  Index add_node(Vec3 p) {
    nodes.push_back(p);
    return static_cast<Index>(nodes.size() - 1);
  }
  /// Fill missing tags with 0 so that every block has one tag per element.
  void normalise_tags() {
    seg_tags.resize(segs.size(), 0);
    quad_tags.resize(quads.size(), 0);
    hex_tags.resize(hexes.size(), 0);
  }
};

}  // namespace ila
