// The 3-D front (paper section 3.1): oriented quad patches with edge adjacency, split into shells
// (outer and inner boundaries, Figure 2 (b)), with the dihedral angle at every front edge and its
// division category (section 3.3, Table 1 shared with 2-D), and the local information collected
// around a patch (section 3.2, Figure 3: sizes of surfaces and angles of adjacent surfaces).
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "front2d/categories.hpp"
#include "ila/mesh.hpp"

namespace ila::front3d {

/// Key of the undirected edge {a, b} (lower id in the high half): the same for both directions.
inline std::uint64_t undirected_edge(Index a, Index b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (std::uint64_t{lo} << 32) | hi;
}

/// The four edges of a quad: edge i joins corner i and corner (i + 1) % 4.
inline constexpr int kQuadEdges[4][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};

/// A closed, oriented front of quads with its adjacency.
struct Front {
  std::vector<Vec3> nodes;  ///< node coordinates (shared with the mesh being made)
  std::vector<Quad> faces;  ///< front faces, counter-clockwise seen from outside the domain
  /// Per face and local edge i: the face across edge i (kNone on an open edge).
  std::vector<std::array<Index, 4>> neighbour;
  /// Per face and local edge i: the local edge index of the same edge in the neighbour.
  std::vector<std::array<int, 4>> neighbour_edge;
  /// Per face and local edge i: the interior dihedral angle there in degrees (180 = flat;
  /// < 180 convex, > 180 re-entrant), measured inside the domain.
  std::vector<std::array<double, 4>> dihedral;
  std::vector<int> shell;      ///< connected component (shell) of each face
  int shells = 0;              ///< number of shells
  std::vector<double> area;    ///< area of each face (half the diagonals' cross product)
  std::vector<Vec3> normal;    ///< unit outward normal of each face
  std::vector<Vec3> centroid;  ///< mean of the corners of each face

  /// Division category (Table 1) of the dihedral angle at edge i of face f.
  Category category(Index f, int i) const { return categorise(dihedral[f][i]); }
};

/// Interior dihedral angle (degrees) between two front faces across their common edge, from
/// their unit outward normals and centroids: 180 minus the angle between the normals when the
/// second bends towards the inside (convex edge), 180 plus it when it bends outwards.
double dihedral_between(Vec3 n1, Vec3 c1, Vec3 n2, Vec3 c2);

/// Build the front of quads over nodes (adjacency through shared undirected edges).
Front build_front(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads);

/// Local information around one face (section 3.2): the faces within `rings` edge-rings, their
/// sizes, and the dihedral angles at the edges between them.
struct LocalInfo {
  Index face = kNone;                ///< the face the information is about
  std::vector<Index> faces;          ///< faces collected (the face first, then ring by ring)
  std::vector<double> sizes;         ///< sqrt(area) of each collected face
  std::vector<double> angles;        ///< dihedral angles at edges between collected faces
  std::vector<Category> categories;  ///< categories of the angles at the face's own four edges
  double smallest_angle = 360;       ///< smallest dihedral angle at the face's own edges
};

/// Collect the local information around face f within `rings` rings of edge neighbours.
LocalInfo local_info(const Front& front, Index f, int rings);

/// Faces of shell s, in increasing order.
std::vector<Index> shell_faces(const Front& front, int s);

}  // namespace ila::front3d
