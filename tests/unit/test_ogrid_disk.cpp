// remesh_disks_as_ogrids: a disk's ILA mesh replaced by an O-grid when better (the bottom of a
// drilled hole in a layered solid's plan), its loop's points kept, the disk covered exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "domains.hpp"
#include "ila/fields.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"
#include "mesh_checks.hpp"

namespace ila {
namespace {

/// The mesh of the quads of `m` tagged `tag`.
Mesh face_of(const Mesh& m, int tag) {
  Mesh d = m;
  d.quads.clear();
  d.quad_tags.clear();
  for (std::size_t i = 0; i < m.quads.size(); ++i)
    if (m.quad_tags[i] == tag) {
      d.quads.push_back(m.quads[i]);
      d.quad_tags.push_back(tag);
    }
  return d;
}

// Disks of 8 to 40 segments (4k and 4k + 2) beside an annulus sharing their circle: a disk is
// re-meshed only when the O-grid is better (never worse after), then it is an a x b rectangle
// and rings of m quads; the whole stays valid and covers both faces, every loop point kept.
TEST(OgridDisk, DisksBecomeOgridsWhenBetter) {
  int remeshed = 0;
  for (int m = 8; m <= 40; m += 2) {
    SCOPED_TRACE("segments " + std::to_string(m));
    Domain2D disk;
    disk.loops.push_back(shapes::circle_loop({0.3, -0.2}, 1.0, m, false, 7));
    Domain2D ring;
    ring.loops.push_back(shapes::circle_loop({0.3, -0.2}, 2.0, 2 * m, false, 8));
    BoundaryLoop hole = disk.loops[0];  // the same points, clockwise
    std::reverse(hole.points.begin(), hole.points.end());
    ring.loops.push_back(hole);
    const std::vector<Domain2D> faces{disk, ring};
    const std::vector<int> tags{1, 2};
    QuadResult r = mesh_quad_faces(faces, tags, Fields::from_boundary(ring, {}), QuadOptions{});
    QualityOptions qo;
    const double before = check_mesh(face_of(r.mesh, 1), qo).scaled_jacobian.min;
    const std::size_t done = remesh_disks_as_ogrids(r.mesh, faces, tags);
    remeshed += int(done);
    const Mesh d = face_of(r.mesh, 1);
    const QualityReport qd = test_support::expect_valid_cover(disk, d);
    EXPECT_GE(qd.scaled_jacobian.min, before);
    if (done) {
      const int a = m / 4, b = m / 2 - a;
      EXPECT_EQ((d.quads.size() - std::size_t(a * b)) % std::size_t(m), 0u);
    }
    Domain2D both;
    both.loops = {ring.loops[0]};
    test_support::expect_valid_cover(both, r.mesh);
    std::set<std::pair<double, double>> used;
    for (const Quad& quad : d.quads)
      for (Index v : quad) used.insert({d.nodes[std::size_t(v)].x, d.nodes[std::size_t(v)].y});
    for (const Vec2& p : disk.loops[0].points) EXPECT_TRUE(used.count({p.x, p.y}));
  }
  EXPECT_GE(remeshed, 3);
  std::printf("  %d of 17 disks re-meshed as O-grids\n", remeshed);
}

// Not disks: a square (four curves) and a disk of 6 segments keep their meshes.
TEST(OgridDisk, OtherFacesAreLeftAlone) {
  const Domain2D sq = shapes::rectangle(1, 1, 0.25);
  QuadResult r = mesh_quad_faces({sq}, {1}, Fields::from_boundary(sq, {}), QuadOptions{});
  const Mesh before = r.mesh;
  EXPECT_EQ(remesh_disks_as_ogrids(r.mesh, {sq}, {1}), 0u);
  EXPECT_EQ(r.mesh.quads, before.quads);
  Domain2D small;
  small.loops.push_back(shapes::circle_loop({0, 0}, 1.0, 6, false, 3));
  QuadResult s = mesh_quad_faces({small}, {1}, Fields::from_boundary(small, {}), QuadOptions{});
  EXPECT_EQ(remesh_disks_as_ogrids(s.mesh, {small}, {1}), 0u);
}

}  // namespace
}  // namespace ila
