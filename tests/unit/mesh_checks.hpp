// Checks of finished meshes shared by the tests: a 2-D mesh covering its domain, a hex mesh
// filling its surface.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <vector>

#include "ila/domain.hpp"
#include "ila/mesh.hpp"
#include "ila/quality.hpp"

namespace ila::test_support {

/// The quality report of a mesh of d, checked (EXPECT) to be valid and to cover d's area.
inline QualityReport expect_valid_cover(const Domain2D& d, const Mesh& mesh) {
  QualityOptions qo;
  qo.expect_area = domain_area(d);
  const QualityReport rep = check_mesh(mesh, qo);
  EXPECT_TRUE(rep.valid) << d.source << ": " << (rep.problems.empty() ? "" : rep.problems.front());
  return rep;
}

/// The quality report of the hex mesh `hexes` over `nodes` filling the closed surface s (its
/// volume expected); EXPECTs that the hexes' boundary faces are exactly s's quads.
inline QualityReport check_filled(const Mesh& s, const std::vector<Vec3>& nodes,
                                  const std::vector<Hex>& hexes) {
  Mesh m;
  m.kind = MeshKind::Volume;
  m.nodes = nodes;
  m.quads = s.quads;
  m.hexes = hexes;
  m.hex_tags.assign(hexes.size(), 1);
  m.normalise_tags();
  QualityOptions qo;
  qo.expect_volume = enclosed_volume(s.nodes, s.quads);
  const QualityReport q = check_mesh(m, qo);
  std::set<std::array<Index, 4>> in, out;
  for (Quad f : s.quads) {
    std::sort(f.begin(), f.end());
    in.insert(f);
  }
  for (Quad f : boundary_faces(hexes)) {
    std::sort(f.begin(), f.end());
    out.insert(f);
  }
  EXPECT_EQ(in, out) << "boundary faces of the hexes are not the input quads";
  return q;
}

}  // namespace ila::test_support
