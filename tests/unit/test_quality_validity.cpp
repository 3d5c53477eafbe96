// Validity checks of check_mesh on hand-made good and broken meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "ila/quality.hpp"

using namespace ila;

namespace {

/// An nx x ny grid of unit squares in the plane, counter-clockwise.
Mesh grid(int nx, int ny) {
  Mesh m;
  m.kind = MeshKind::Planar;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.add_node({double(i), double(j), 0});
  auto id = [nx](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  m.normalise_tags();
  return m;
}

/// An n x n x n grid of unit cubes.
Mesh hex_grid(int n) {
  Mesh m;
  m.kind = MeshKind::Volume;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.add_node({double(i), double(j), double(k)});
  auto id = [n](int i, int j, int k) {
    return static_cast<Index>((k * (n + 1) + j) * (n + 1) + i);
  };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                           id(i, j + 1, k + 1)});
  m.normalise_tags();
  return m;
}

/// The surface of the unit cube, 6 outward quads.
Mesh cube_surface() {
  Mesh m;
  m.kind = MeshKind::Surface;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
             {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.quads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  m.normalise_tags();
  return m;
}

/// A torus of n x n quads (major radius 2, minor 1), outward.
Mesh torus(int n) {
  Mesh m;
  m.kind = MeshKind::Surface;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / n;
      m.add_node({(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  auto id = [n](int i, int j) { return static_cast<Index>((i % n) * n + (j % n)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  m.normalise_tags();
  return m;
}

/// True when some problem mentions `what`.
bool has_problem(const QualityReport& r, const std::string& what) {
  return std::any_of(r.problems.begin(), r.problems.end(),
                     [&](const std::string& p) { return p.find(what) != std::string::npos; });
}

}  // namespace

TEST(QualityPlanar, GridIsValid) {
  const QualityReport r = check_mesh(grid(3, 2));
  EXPECT_TRUE(r.valid) << to_text(r);
  EXPECT_EQ(r.kind, MeshKind::Planar);
  EXPECT_EQ(r.elements, 6u);
  EXPECT_EQ(r.nodes, 12u);
  EXPECT_EQ(r.boundary_edges, 10u);
  EXPECT_EQ(r.interior_vertices, 2u);
  EXPECT_EQ(r.irregular_vertices, 0u);
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.min, 1.0);
  EXPECT_DOUBLE_EQ(r.measure, 6.0);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_EQ(r.sj_histogram.counts[9], 6u);
}

TEST(QualityPlanar, FlippedElementIsInverted) {
  Mesh m = grid(3, 3);
  std::swap(m.quads[4][1], m.quads[4][3]);
  const QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.inverted, 1u);
  EXPECT_TRUE(has_problem(r, "1 inverted or degenerate elements"));
  EXPECT_TRUE(has_problem(r, "orientation not consistent"));
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.min, -1.0);
}

TEST(QualityPlanar, ClockwiseMeshIsMeasuredWithMinusZ) {
  Mesh m = grid(2, 2);
  for (auto& q : m.quads) std::swap(q[1], q[3]);
  const QualityReport r = check_mesh(m);
  EXPECT_TRUE(r.valid);  // as meshcheck: a wholly clockwise mesh is fine
  EXPECT_TRUE(r.clockwise);
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.min, 1.0);
  EXPECT_DOUBLE_EQ(r.measure, 4.0);
}

TEST(QualityPlanar, DuplicateNodeIsACrack) {
  Mesh m = grid(2, 2);
  m.quads[0][2] = m.add_node(m.nodes[m.quads[0][2]]);  // centre node copied for one quad
  const QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.duplicate_nodes, 1u);
  EXPECT_TRUE(has_problem(r, "1 coincident distinct nodes (cracks)"));
}

TEST(QualityPlanar, NearlyCoincidentNodesWithinTolerance) {
  Mesh m = grid(2, 2);
  m.quads[0][2] = m.add_node(m.nodes[m.quads[0][2]] + Vec3{1e-12, 0, 0});
  EXPECT_EQ(check_mesh(m).duplicate_nodes, 1u);
  Mesh far = grid(2, 2);
  far.quads[0][2] = far.add_node(far.nodes[far.quads[0][2]] + Vec3{1e-6, 0, 0});
  EXPECT_EQ(check_mesh(far).duplicate_nodes, 0u);
}

TEST(QualityPlanar, EdgeSharedByThreeQuads) {
  Mesh m = grid(2, 1);  // quads 0-1-4-3 and 1-2-5-4 share edge 1-4
  const Index c = m.add_node({1.5, 0.5, 0}), d = m.add_node({1.5, 0.8, 0});
  m.quads.push_back({1, c, d, 4});  // a third quad on edge 1-4
  m.normalise_tags();
  const QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(has_problem(r, "1 edges shared by more than two quads"));
}

TEST(QualityPlanar, QuadsTouchingAtAVertexAreNotSimpleLoops) {
  Mesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}};
  m.quads = {{0, 1, 2, 3}, {2, 4, 5, 6}};
  const QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(has_problem(r, "boundary is not a set of closed simple loops"));
}

TEST(QualityPlanar, IrregularVertexCounted) {
  // Three quads around a centre vertex (a hexagon split in three): valence 3.
  Mesh m;
  m.nodes = {{0, 0, 0}};
  for (int k = 0; k < 6; ++k) m.add_node({std::cos(M_PI * k / 3), std::sin(M_PI * k / 3), 0});
  m.quads = {{0, 1, 2, 3}, {0, 3, 4, 5}, {0, 5, 6, 1}};
  const QualityReport r = check_mesh(m);
  EXPECT_TRUE(r.valid) << to_text(r);
  EXPECT_EQ(r.interior_vertices, 1u);
  EXPECT_EQ(r.irregular_vertices, 1u);
  EXPECT_DOUBLE_EQ(r.irregular_fraction, 1.0);
  EXPECT_EQ(irregular_vertices(m), std::vector<Index>{0});
  EXPECT_NEAR(r.scaled_jacobian.min, std::sin(M_PI / 3), 1e-12);
}

TEST(QualityPlanar, ExpectAreaAndMinSj) {
  QualityOptions opt;
  opt.expect_area = 6.5;
  EXPECT_TRUE(has_problem(check_mesh(grid(3, 2), opt), "area 6 != expected 6.5"));
  opt.expect_area = 6.0;
  EXPECT_TRUE(check_mesh(grid(3, 2), opt).valid);
  Mesh m = grid(2, 2);
  m.nodes[4] = {1.3, 1.2, 0};  // skew the centre
  opt = {};
  opt.min_sj = 0.99;
  const QualityReport r = check_mesh(m, opt);
  EXPECT_TRUE(has_problem(r, "< required 0.99"));
}

TEST(QualityPlanar, EmptyAndBrokenInputs) {
  EXPECT_TRUE(has_problem(check_mesh(Mesh{}), "no quad/hex elements"));
  Mesh m = grid(1, 1);
  m.nodes[2].x = NAN;
  EXPECT_TRUE(has_problem(check_mesh(m), "non-finite node coordinates"));
  QualityOptions opt;
  opt.other_elements = {{"triangle", 2}};
  EXPECT_TRUE(has_problem(check_mesh(grid(1, 1), opt), "not all-quad: {'triangle': 2}"));
  Mesh bad = grid(1, 1);
  bad.quads[0][0] = 99;
  EXPECT_FALSE(check_mesh(bad).valid);
}

TEST(QualityPlanar, SizeConformity) {
  const SizeConformity a = size_conformity(grid(2, 2), [](Vec3) { return 1.0; });
  EXPECT_DOUBLE_EQ(a.within, 1.0);
  EXPECT_DOUBLE_EQ(a.ratio.mean, 1.0);
  const SizeConformity b = size_conformity(grid(2, 2), [](Vec3 p) { return p.x < 1 ? 1.0 : 0.5; });
  EXPECT_DOUBLE_EQ(b.within, 0.5);
  EXPECT_DOUBLE_EQ(b.ratio.max, 2.0);
}

TEST(QualityVolume, CubeGridIsValid) {
  const QualityReport r = check_mesh(hex_grid(3));
  EXPECT_TRUE(r.valid) << to_text(r);
  EXPECT_EQ(r.kind, MeshKind::Volume);
  EXPECT_EQ(r.elements, 27u);
  EXPECT_EQ(r.boundary_quads, 54u);
  EXPECT_DOUBLE_EQ(r.measure, 27.0);
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.min, 1.0);
  // Interior edges of a 3x3x3 grid: 3 axes x 3 segments x 2 x 2 interior lines = 36, all regular.
  EXPECT_EQ(r.interior_edges, 36u);
  EXPECT_EQ(r.irregular_edges, 0u);
  ASSERT_TRUE(r.surface);
  EXPECT_TRUE(r.surface->closed() && r.surface->manifold() && r.surface->outward());
  EXPECT_EQ(r.surface->genus, 0);
}

TEST(QualityVolume, FlippedHexAndSharedFace) {
  Mesh m = hex_grid(2);
  Hex& h = m.hexes[3];
  std::rotate(h.begin(), h.begin() + 4, h.end());  // top and bottom swapped
  QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(has_problem(r, "1 inverted or degenerate elements"));
  Mesh dup = hex_grid(2);
  dup.hexes.push_back(dup.hexes[0]);
  r = check_mesh(dup);
  EXPECT_TRUE(has_problem(r, "faces shared by more than two hexes"));
  QualityOptions opt;
  opt.expect_volume = 9;
  EXPECT_TRUE(has_problem(check_mesh(hex_grid(2), opt), "volume 8 != expected 9"));
}

TEST(QualityVolume, HexesTouchingAtAVertexHaveANonManifoldBoundary) {
  Mesh m = hex_grid(2);
  m.hexes = {m.hexes[0], m.hexes[7]};  // opposite corners of the 2x2x2 block share node 13
  const QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(has_problem(r, "boundary surface has 1 non-manifold vertices"));
}

TEST(QualitySurface, CubeSurfaceIsValid) {
  const QualityReport r = check_mesh(cube_surface());
  EXPECT_TRUE(r.valid) << to_text(r);
  ASSERT_TRUE(r.surface);
  const SurfaceTopology& t = *r.surface;
  EXPECT_TRUE(t.closed() && t.manifold() && t.oriented() && t.outward() && t.even());
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.genus, 0);
  EXPECT_NEAR(t.enclosed_volume, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.min, 1.0);
}

TEST(QualitySurface, TorusHasGenusOne) {
  const QualityReport r = check_mesh(torus(8));
  EXPECT_TRUE(r.valid) << to_text(r);
  EXPECT_EQ(r.surface->euler_characteristic, 0);
  EXPECT_EQ(r.surface->genus, 1);
  EXPECT_GT(r.surface->enclosed_volume, 0);
}

TEST(QualitySurface, OpenSurface) {
  Mesh m = cube_surface();
  m.quads.pop_back();
  m.normalise_tags();
  const QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(has_problem(r, "not closed and manifold: 4 open edges, 0 non-manifold edges"));
  EXPECT_TRUE(has_problem(r, "odd number of quads (5)"));
  EXPECT_FALSE(r.surface->genus);
}

TEST(QualitySurface, OddClosedSurface) {
  // Split the top face 4-5-6-7 into two quads through a doublet vertex: closed, 7 quads.
  Mesh m = cube_surface();
  const Index p = m.add_node({0.6, 0.4, 1.05});
  m.quads[1] = {4, 5, 6, p};
  m.quads.push_back({4, p, 6, 7});
  m.normalise_tags();
  const QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.surface->closed());
  EXPECT_TRUE(r.surface->manifold());
  EXPECT_TRUE(has_problem(r, "odd number of quads (7): no all-hex mesh can have this boundary"));
  EXPECT_EQ(r.problems.size(), 1u) << to_text(r);
}

TEST(QualitySurface, InconsistentOrientation) {
  Mesh m = cube_surface();
  std::swap(m.quads[2][1], m.quads[2][3]);
  const QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(has_problem(r, "orientation not consistent"));
  EXPECT_EQ(r.surface->misoriented_edges, 4u);
}

TEST(QualitySurface, InwardSurface) {
  Mesh m = cube_surface();
  for (auto& q : m.quads) std::swap(q[1], q[3]);
  const QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(has_problem(r, "normals point inwards (enclosed volume <= 0)"));
  EXPECT_NEAR(r.surface->enclosed_volume, -1.0, 1e-15);
  EXPECT_TRUE(r.surface->oriented());
}

TEST(QualitySurface, NonManifoldVertexAndEdge) {
  // Two cubes touching at one vertex (node 6 of the first is node 0 of the second).
  Mesh m = cube_surface();
  Mesh c = cube_surface();
  const auto off = static_cast<Index>(m.nodes.size());
  for (std::size_t i = 1; i < c.nodes.size(); ++i) m.add_node(c.nodes[i] + Vec3{1, 1, 1});
  for (Quad q : c.quads) {
    for (Index& v : q) v = v == 0 ? 6 : v - 1 + off;
    m.quads.push_back(q);
  }
  m.normalise_tags();
  QualityReport r = check_mesh(m);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.surface->nonmanifold_vertices, 1u);
  EXPECT_TRUE(r.surface->closed());
  EXPECT_TRUE(has_problem(r, "1 non-manifold vertices"));
  // A fin: a third quad on an edge of the cube.
  Mesh f = cube_surface();
  const Index a = f.add_node({0.5, -1, 0}), b = f.add_node({0.5, -1, 1});
  f.quads.push_back({0, 4, b, a});
  f.quads.push_back({a, b, 4, 0});  // the fin's other side keeps every other edge closed
  f.normalise_tags();
  r = check_mesh(f);
  EXPECT_EQ(r.surface->nonmanifold_edges, 1u);
  EXPECT_TRUE(has_problem(r, "0 open edges, 1 non-manifold edges"));
}

TEST(QualityReport, JsonHasMeshcheckKeys) {
  const nlohmann::json j = to_json(check_mesh(grid(2, 2)));
  EXPECT_EQ(j.at("valid"), true);
  EXPECT_EQ(j.at("elements"), 4);
  EXPECT_EQ(j.at("dim"), 2);
  EXPECT_DOUBLE_EQ(j.at("scaled_jacobian").at("min").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j.at("scaled_jacobian").at("mean").get<double>(), 1.0);
  EXPECT_TRUE(j.at("problems").is_array());
  for (const char* k : {"nodes", "duplicate_nodes", "orientation", "boundary_edges",
                        "irregular_interior_vertices", "min_angle", "max_angle", "area", "sj_below",
                        "inverted", "edge_ratio", "skew", "taper", "sj_histogram"})
    EXPECT_TRUE(j.contains(k)) << k;
  const nlohmann::json s = to_json(check_mesh(cube_surface()));
  EXPECT_EQ(s.at("dim"), "surface");
  for (const char* k : {"quads", "euler_characteristic", "enclosed_volume", "quad_scaled_jacobian",
                        "genus", "closed", "manifold", "consistently_oriented", "outward", "even"})
    EXPECT_TRUE(s.contains(k)) << k;
  const nlohmann::json v = to_json(check_mesh(hex_grid(2)));
  for (const char* k : {"boundary_quads", "irregular_interior_edges", "volume", "boundary"})
    EXPECT_TRUE(v.contains(k)) << k;
  EXPECT_TRUE(to_json(check_mesh(Mesh{})).at("scaled_jacobian").empty());
}

TEST(QualityReport, TextShowsVerdictProblemsAndHistogram) {
  Mesh m = grid(2, 2);
  std::swap(m.quads[0][1], m.quads[0][3]);
  const std::string t = to_text(check_mesh(m));
  EXPECT_NE(t.find("INVALID"), std::string::npos);
  EXPECT_NE(t.find("PROBLEM: 1 inverted"), std::string::npos);
  EXPECT_NE(t.find("scaled Jacobian histogram"), std::string::npos);
  EXPECT_NE(t.find("[0.90, 1.00]"), std::string::npos);
  EXPECT_NE(to_text(check_mesh(grid(1, 1))).find("verdict: VALID"), std::string::npos);
}
