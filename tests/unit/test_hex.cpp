// ila hex: input validation, the 3-D front, sweep detection and the sweep's hexes on tiny fronts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "front3d/front.hpp"
#include "front3d/surface_check.hpp"
#include "front3d/sweep.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/quality.hpp"
#include "mesh_checks.hpp"

using namespace ila;

namespace {

/// Planar nx x ny grid of unit quads (counter-clockwise from +z), origin at (x0, y0).
Mesh grid2d(int nx, int ny, double x0 = 0, double y0 = 0) {
  Mesh m;
  m.kind = MeshKind::Planar;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.add_node({x0 + i, y0 + j, 0});
  auto id = [&](int i, int j) { return Index(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  m.normalise_tags();
  return m;
}

/// Box [x0, x0 + n]^2 x [0, n] with n x n quads per face.
Mesh box(int n, double x0 = 0, double y0 = 0) {
  return extrude_surface(grid2d(n, n, x0, y0), n, n);
}

/// Two surfaces in one, coincident nodes (within 1e-12) merged.
Mesh merge(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  std::map<std::tuple<double, double, double>, Index> at;
  for (std::size_t v = 0; v < m.nodes.size(); ++v)
    at[{m.nodes[v].x, m.nodes[v].y, m.nodes[v].z}] = Index(v);
  std::vector<Index> renum;
  for (const Vec3& p : b.nodes) {
    auto it = at.find({p.x, p.y, p.z});
    renum.push_back(it != at.end() ? it->second : m.add_node(p));
  }
  for (Quad q : b.quads) {
    for (Index& v : q) v = renum[v];
    m.quads.push_back(q);
  }
  m.normalise_tags();
  return m;
}

std::string input_error(Mesh m) {
  try {
    prepare_hex_surface(m, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Sorted corner ids of a quad (faces compared without orientation).
std::array<Index, 4> key(Quad q) {
  std::sort(q.begin(), q.end());
  return q;
}

Fields unit_fields(double h) {
  return Fields::constant(h, Box{{-10, -10, -10}, {10, 10, 10}}, 3);
}

}  // namespace

TEST(HexValidation, GoodBoxPasses) {
  Mesh b = box(2);
  EXPECT_EQ(prepare_hex_surface(b, {}), 0u);
}

TEST(HexValidation, InwardSurfaceIsFlippedWithWarning) {
  Mesh b = box(2);
  for (Quad& q : b.quads) std::swap(q[1], q[3]);
  std::string warning;
  EXPECT_EQ(prepare_hex_surface(b, [&](const std::string& w) { warning = w; }), b.quads.size());
  EXPECT_NE(warning.find("inwards"), std::string::npos);
  EXPECT_GT(enclosed_volume(b.nodes, b.quads), 0);
}

TEST(HexValidation, OpenSurface) {
  Mesh b = box(2);
  b.quads.pop_back();
  b.quads.pop_back();
  b.quad_tags.resize(b.quads.size());
  EXPECT_NE(input_error(b).find("not closed"), std::string::npos);
}

TEST(HexValidation, NonManifoldEdge) {
  // Two cubes sharing one vertical edge (x = y = 1).
  EXPECT_NE(input_error(merge(box(1), box(1, 1, 1))).find("edges are used by more than two"),
            std::string::npos);
}

TEST(HexValidation, NonManifoldVertex) {
  // Two cubes sharing one corner (1, 1, 1).
  Mesh b = box(1, 1, 1);
  for (Vec3& p : b.nodes) p.z += 1;
  EXPECT_NE(input_error(merge(box(1), b)).find("vertices"), std::string::npos);
}

TEST(HexValidation, InconsistentOrientationIsMadeCoherent) {
  // One quad reversed, and a whole side reversed (as when patches are meshed one by one): the
  // quads are flipped back with a warning, and the surface is then coherent and outward.
  for (int variant = 0; variant < 2; ++variant) {
    Mesh b = box(2);
    const Mesh want = b;
    std::vector<std::size_t> reversed{3};
    if (variant == 1) reversed = {0, 1, 2, 3};  // box(2)'s first side (4 quads)
    for (std::size_t f : reversed) std::swap(b.quads[f][1], b.quads[f][3]);
    std::vector<std::string> warnings;
    EXPECT_EQ(prepare_hex_surface(b, [&](const std::string& w) { warnings.push_back(w); }),
              reversed.size());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("orientation made consistent"), std::string::npos);
    EXPECT_EQ(b.quads, want.quads);
    EXPECT_TRUE(surface_topology(b.nodes, b.quads).oriented());
  }
}

TEST(HexValidation, NonOrientableSheetIsRefused) {
  // A Klein bottle's quad grid (4 x 4, one direction glued with a reflection): no coherent
  // orientation exists. make_coherent is topological, so the coordinates do not matter.
  std::vector<Quad> q;
  const int n = 4;
  auto id = [&](int i, int j) {
    if (j == n) i = (n - i) % n, j = 0;  // glued with a flip
    return Index((i % n) + n * (j % n));
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      q.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  try {
    front3d::make_coherent(q);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not orientable"), std::string::npos) << e.what();
  }
}

TEST(HexValidation, DegenerateQuad) {
  Mesh b = box(2);
  b.nodes[b.quads[0][1]] = b.nodes[b.quads[0][0]];
  EXPECT_NE(input_error(b).find("degenerate"), std::string::npos);
}

TEST(HexValidation, OddQuadCount) {
  // Unit cube, one quad per face, the top split into two quads by a node near its diagonal.
  Mesh b = box(1);
  const auto top = std::find(b.quad_tags.begin(), b.quad_tags.end(), 2) - b.quad_tags.begin();
  const Quad q = b.quads[top];  // (A B C D) counter-clockwise from +z
  const Index p = b.add_node({0.5, 0.45, 1});
  b.quads[top] = {q[0], q[1], q[2], p};
  b.quads.push_back({q[0], p, q[2], q[3]});
  b.normalise_tags();
  EXPECT_NE(input_error(b).find("odd number of quads (7)"), std::string::npos);
}

TEST(HexValidation, SelfIntersection) {
  Mesh a = box(2);
  Mesh c = box(2, 1.1, 1.1);
  for (Vec3& p : c.nodes) p.z += 0.7;
  EXPECT_NE(input_error(merge(a, c)).find("intersects itself"), std::string::npos);
}

TEST(HexValidation, TriangleTriangle) {
  using T = std::array<Vec3, 3>;
  const T a{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
  EXPECT_TRUE(
      front3d::triangles_intersect(a, T{{{0.2, 0.2, -1}, {0.2, 0.2, 1}, {0.3, 0.3, 1}}}, 1e-12));
  EXPECT_FALSE(front3d::triangles_intersect(a, T{{{2, 2, -1}, {2, 2, 1}, {3, 3, 1}}}, 1e-12));
  EXPECT_FALSE(front3d::triangles_intersect(a, T{{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}}, 1e-12));
  EXPECT_TRUE(front3d::triangles_intersect(a, T{{{0.1, 0.1, 0}, {2, 0.1, 0}, {0.1, 2, 0}}}, 1e-12));
  // Coplanar with collinear but disjoint edges (a structured row of a 2-D mesh): no hit.
  EXPECT_FALSE(front3d::triangles_intersect(a, T{{{3, 0, 0}, {2, -1, 0}, {2, 0, 0}}}, 1e-12));
  EXPECT_TRUE(front3d::triangles_intersect(a, T{{{1, 0, 0}, {2, -1, 0}, {2, 0, 0}}}, 1e-12));
}

TEST(HexFront, BoxAdjacencyAndDihedrals) {
  const Mesh b = box(2);
  const front3d::Front fr = front3d::build_front(b.nodes, b.quads);
  ASSERT_EQ(fr.faces.size(), 24u);
  EXPECT_EQ(fr.shells, 1);
  int right = 0, flat = 0;
  for (std::size_t f = 0; f < fr.faces.size(); ++f)
    for (int i = 0; i < 4; ++i) {
      ASSERT_NE(fr.neighbour[f][i], kNone);
      const Index g = fr.neighbour[f][i];
      EXPECT_EQ(fr.neighbour[g][fr.neighbour_edge[f][i]], Index(f));
      if (std::fabs(fr.dihedral[f][i] - 90) < 1e-9) ++right;
      if (std::fabs(fr.dihedral[f][i] - 180) < 1e-9) ++flat;
      EXPECT_EQ(fr.category(Index(f), i), fr.dihedral[f][i] < 100 ? Category::C1 : Category::C2);
    }
  EXPECT_EQ(right, 12 * 2 * 2);  // 12 box edges x 2 segments x 2 sides
  EXPECT_EQ(flat, 96 - 48);
  const front3d::LocalInfo li = front3d::local_info(fr, 0, 1);
  EXPECT_EQ(li.faces.size(), 5u);
  EXPECT_DOUBLE_EQ(li.smallest_angle, 90);
}

TEST(HexFront, TwoShellsAreFound) {
  Mesh outer = box(3);
  Mesh inner = box(1, 1, 1);
  for (Vec3& p : inner.nodes) p.z += 1;
  const Mesh m = merge(outer, inner);
  EXPECT_EQ(front3d::build_front(m.nodes, m.quads).shells, 2);
}

TEST(HexSweep, ExtrudedGridIsPrismatic) {
  const Mesh s = extrude_surface(grid2d(3, 2), 2.0, 4);
  const front3d::Front fr = front3d::build_front(s.nodes, s.quads);
  const front3d::SweepSearch r = front3d::find_prismatic_sweep(fr);
  ASSERT_TRUE(r.plan) << r.reason;
  EXPECT_EQ(r.plan->layers, 4);
  EXPECT_EQ(r.plan->source.size(), 6u);
  EXPECT_EQ(r.plan->target.size(), 6u);
  EXPECT_EQ(front3d::direction_name(r.plan->direction), "+z");
}

TEST(HexSweep, ClosedSphereHasNoSweep) {
  // A cube's 4 x 4 face grids projected on a sphere: one smooth patch without boundary.
  Mesh s = box(4);
  for (Vec3& p : s.nodes) {
    const Vec3 d = p - Vec3{2, 2, 2};
    p = Vec3{2, 2, 2} + (2.0 / norm(d)) * d;
  }
  const front3d::Front fr = front3d::build_front(s.nodes, s.quads);
  EXPECT_FALSE(front3d::find_prismatic_sweep(fr).plan);
  // The general front closes it instead: inward layers and a mapped core.
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_NE(r.stats.strategy.find("mapped core"), std::string::npos) << r.stats.strategy;
  EXPECT_TRUE(check_mesh(r.mesh).valid);
}

TEST(HexSweep, MismatchedTargetCapFails) {
  // Octagonal prism: bottom = 4 kites around a centre node, top = a trapezoid + 3 quads around
  // an off-centre node (same 8-edge boundary, different topology).
  Mesh s;
  s.kind = MeshKind::Surface;
  std::vector<Index> b, t;
  for (int k = 0; k < 8; ++k)
    b.push_back(s.add_node({std::cos(k * M_PI / 4), std::sin(k * M_PI / 4), 0}));
  for (int k = 0; k < 8; ++k)
    t.push_back(s.add_node({std::cos(k * M_PI / 4), std::sin(k * M_PI / 4), 1}));
  const Index c = s.add_node({0, 0, 0});
  Vec3 mid{};
  for (int k : {3, 4, 5, 6, 7, 0}) mid = mid + (1.0 / 6) * s.nodes[t[k]];
  const Index u = s.add_node(mid);
  for (int i = 0; i < 8; i += 2) s.quads.push_back({c, b[(i + 2) % 8], b[i + 1], b[i]});  // -z
  s.quads.push_back({t[0], t[1], t[2], t[3]});
  s.quads.push_back({u, t[3], t[4], t[5]});
  s.quads.push_back({u, t[5], t[6], t[7]});
  s.quads.push_back({u, t[7], t[0], t[3]});
  for (int i = 0; i < 8; ++i) s.quads.push_back({b[i], b[(i + 1) % 8], t[(i + 1) % 8], t[i]});
  s.normalise_tags();
  EXPECT_EQ(input_error(s), "");
  try {
    mesh_hex(s, unit_fields(1), {});
    FAIL() << "expected MeshingError";
  } catch (const MeshingError& e) {
    EXPECT_NE(std::string(e.what()).find("does not match"), std::string::npos) << e.what();
  }
}

TEST(HexMesh, ExtrusionPatternsOnTinyFronts) {
  // One cube: the hex closes the front at once (all 6 faces on it: pattern 0).
  HexResult r = mesh_hex(box(1), unit_fields(1), {});
  ASSERT_EQ(r.mesh.hexes.size(), 1u);
  EXPECT_EQ(r.stats.pattern[0], 1u);
  // 1 x 1 x 2: the first hex is built on the bottom face with its 4 sides on the front (5
  // faces: pattern 2), the second closes (pattern 0). Trace sees both.
  std::vector<HexTraceStep> steps;
  HexOptions o;
  o.trace = [&](const HexTraceStep& s) { steps.push_back(s); };
  r = mesh_hex(extrude_surface(grid2d(1, 1), 2, 2), unit_fields(1), o);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].pattern, "2");
  EXPECT_EQ(steps[0].new_nodes, 0);
  EXPECT_EQ(steps[1].pattern, "0");
  EXPECT_EQ(steps[1].front_size, 0u);
  // 2 x 1 x 1 (the extrusion of two quads with one layer): first hex has 5 faces on the front
  // (pattern 2), the second 6 (pattern 0).
  r = mesh_hex(extrude_surface(grid2d(2, 1), 1, 1), unit_fields(1), {});
  EXPECT_EQ(r.stats.pattern[2], 1u);
  EXPECT_EQ(r.stats.pattern[0], 1u);
}

TEST(HexMesh, SweptGridKeepsBoundaryAndIsPerfect) {
  const Mesh s = extrude_surface(grid2d(3, 2), 3.0, 3);
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_EQ(r.mesh.hexes.size(), 18u);  // any axis of the box may be chosen: 3 x 2 x 3 hexes
  EXPECT_EQ(r.stats.source_faces * std::size_t(r.stats.layers), 18u);
  std::set<std::array<Index, 4>> in, out;
  for (const Quad& q : s.quads) in.insert(key(q));
  for (const Quad& q : boundary_faces(r.mesh.hexes)) out.insert(key(q));
  EXPECT_EQ(in, out);
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_NEAR(q.scaled_jacobian.min, 1.0, 1e-12);
  EXPECT_NEAR(q.measure, 18.0, 1e-9);
}

TEST(HexMesh, CapWithHoleAndInteriorNodes) {
  // A 4 x 4 grid with the middle 2 x 2 removed (a square annulus), swept 2 layers.
  Mesh g = grid2d(4, 4);
  std::vector<Quad> keep;
  for (const Quad& q : g.quads) {
    const Vec3 c = 0.25 * (g.nodes[q[0]] + g.nodes[q[1]] + g.nodes[q[2]] + g.nodes[q[3]]);
    if (!(c.x > 1 && c.x < 3 && c.y > 1 && c.y < 3)) keep.push_back(q);
  }
  g.quads = keep;
  g.normalise_tags();
  g.quad_tags.resize(g.quads.size());
  const Mesh s = extrude_surface(g, 1.0, 2);
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_EQ(r.mesh.hexes.size(), 24u);
  EXPECT_TRUE(check_mesh(r.mesh).valid);
}

TEST(HexMesh, TwoShellSweep) {
  Mesh outer = box(2);                                      // [0, 2]^3
  for (Vec3& p : outer.nodes) p = 3.0 * p - Vec3{3, 3, 3};  // [-3, 3]^3
  Mesh inner = box(2);
  for (Vec3& p : inner.nodes) p = p - Vec3{1, 1, 1};  // [-1, 1]^3
  for (Quad& q : inner.quads) std::swap(q[1], q[3]);  // faces into the cavity
  const Mesh m = merge(outer, inner);
  const HexResult r = mesh_hex(m, unit_fields(1.5), {});
  EXPECT_EQ(r.stats.layers, 2);  // gaps 2 (face centres) .. 2 sqrt 3 (corners): mean 2.83 / 1.5
  EXPECT_EQ(r.mesh.hexes.size(), 24u * std::size_t(r.stats.layers));
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_NEAR(q.measure, 216 - 8, 1e-9);
}

TEST(HexExtrude, SurfaceIsClosedAndTagged) {
  const Mesh s = extrude_surface(grid2d(2, 3), 1.5, 2);
  const SurfaceTopology t = surface_topology(s.nodes, s.quads);
  EXPECT_TRUE(t.closed());
  EXPECT_TRUE(t.oriented());
  EXPECT_NEAR(t.enclosed_volume, 6 * 1.5, 1e-12);
  EXPECT_EQ(s.quads.size(), 6u + 6u + 10u * 2u);
  EXPECT_EQ(std::count(s.quad_tags.begin(), s.quad_tags.end(), 3), 20);
  EXPECT_THROW(extrude_surface(grid2d(1, 1), 0, 1), InputError);
  EXPECT_THROW(extrude_surface(grid2d(1, 1), 1, 0), InputError);
}

TEST(HexMesh, TaperedShearedPrismWithUnevenLayers) {
  // Layers are placed from the side columns (arc length and deviation blended inwards), so a
  // prism that tapers, leans and has uneven layer heights still gives good hexes.
  Mesh s = extrude_surface(grid2d(4, 4), 4.0, 4);
  for (Vec3& p : s.nodes) {
    const double z = p.z * p.z / 4;  // uneven layers: 0, 0.25, 1, 2.25, 4
    const double shrink = 1 - 0.08 * z;
    p = {2 + (p.x - 2) * shrink + 0.3 * z, 2 + (p.y - 2) * shrink, z};
  }
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_EQ(r.mesh.hexes.size(), 64u);
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_GT(q.scaled_jacobian.min, 0.8);
  EXPECT_NEAR(q.measure, enclosed_volume(s.nodes, s.quads), 1e-9);
}

TEST(HexMesh, TwoShellSpheres) {
  // A cube-sphere cavity of radius 1 inside one of radius 3 (same 3 x 3 face grids).
  auto sphere = [](double radius, bool inward) {
    Mesh m = box(3);
    for (Vec3& p : m.nodes) {
      const Vec3 d = p - Vec3{1.5, 1.5, 1.5};
      p = (radius / norm(d)) * d;
    }
    if (inward)
      for (Quad& q : m.quads) std::swap(q[1], q[3]);
    return m;
  };
  const Mesh m = merge(sphere(3, false), sphere(1, true));
  const HexResult r = mesh_hex(m, unit_fields(0.5), {});
  EXPECT_EQ(r.stats.layers, 4);
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_GT(q.scaled_jacobian.min, 0.3);
}

TEST(HexMesh, NestedHollowBodies) {
  // A hollow ball (radii 4 and 3) around another hollow ball (radii 2 and 1): two bodies, each
  // an outer shell with its cavity, found by nesting parity.
  auto sphere = [](double radius, bool inward) {
    Mesh m = box(3);
    for (Vec3& p : m.nodes) {
      const Vec3 d = p - Vec3{1.5, 1.5, 1.5};
      p = (radius / norm(d)) * d;
    }
    if (inward)
      for (Quad& q : m.quads) std::swap(q[1], q[3]);
    return m;
  };
  const Mesh m =
      merge(merge(sphere(4, false), sphere(3, true)), merge(sphere(2, false), sphere(1, true)));
  const HexResult r = mesh_hex(m, unit_fields(0.5), {});
  EXPECT_NE(r.stats.strategy.find("2 bodies"), std::string::npos) << r.stats.strategy;
  EXPECT_TRUE(check_mesh(r.mesh).valid);
}

TEST(HexMesh, SmoothingRepairsAPerturbedInteriorNode) {
  HexResult r = mesh_hex(extrude_surface(grid2d(3, 3), 3, 3), unit_fields(1), {});
  const Index first_free = Index(extrude_surface(grid2d(3, 3), 3, 3).nodes.size());
  ASSERT_LT(std::size_t(first_free), r.mesh.nodes.size());
  r.mesh.nodes[first_free] = r.mesh.nodes[first_free] + Vec3{0.3, -0.2, 0.25};
  const double before = check_mesh(r.mesh).scaled_jacobian.min;
  EXPECT_GT(smooth_hexes(r.mesh, first_free, 3), 0u);
  const double after = check_mesh(r.mesh).scaled_jacobian.min;
  EXPECT_GT(after, before);
  EXPECT_GT(after, 0.99);
}

TEST(HexMesh, UnusedInputNodesAreDropped) {
  Mesh s = extrude_surface(grid2d(2, 2), 1, 1);
  s.add_node({100, 100, 100});
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_EQ(r.mesh.nodes.size(), s.nodes.size() - 1);
  EXPECT_TRUE(check_mesh(r.mesh).valid);
}

TEST(HexMesh, BentDuctFollowsItsWalls) {
  // A 3 x 3 square duct bent through 90 degrees around an axis 5 away: the layers follow the
  // side walls' arcs (inverse-distance blend of their deviation from the straight chord).
  Mesh s = extrude_surface(grid2d(3, 3), 3, 8);
  const double R = 5;
  for (Vec3& p : s.nodes) {
    const double t = p.z / 3 * M_PI / 2;
    p = {(R + p.x) * std::cos(t) - R, p.y, (R + p.x) * std::sin(t)};
  }
  const HexResult r = mesh_hex(s, unit_fields(1), {});
  EXPECT_EQ(r.mesh.hexes.size(), 72u);
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_GT(q.scaled_jacobian.min, 0.9);
  EXPECT_NEAR(q.measure, enclosed_volume(s.nodes, s.quads), 1e-9 * q.measure);
}

TEST(HexMesh, SeveralBodiesAreSweptOneByOne) {
  // Two separate prisms, and a box with a cavity, in one surface.
  Mesh a = extrude_surface(grid2d(2, 1), 1, 2);
  Mesh b = extrude_surface(grid2d(1, 3, 5, 0), 2, 1);
  Mesh outer = box(2);
  for (Vec3& p : outer.nodes) p = 3.0 * p + Vec3{10, 0, 0};  // [10, 16] x [0, 6] x [0, 6]
  Mesh inner = box(2);
  for (Vec3& p : inner.nodes) p = p + Vec3{12, 2, 2};  // [12, 14] x [2, 4] x [2, 4]
  for (Quad& q : inner.quads) std::swap(q[1], q[3]);
  const Mesh m = merge(merge(merge(a, b), outer), inner);
  std::vector<HexTraceStep> steps;
  HexOptions o;
  o.trace = [&](const HexTraceStep& t) { steps.push_back(t); };
  const HexResult r = mesh_hex(m, unit_fields(1), o);
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid);
  EXPECT_NE(r.stats.strategy.find("3 bodies"), std::string::npos) << r.stats.strategy;
  EXPECT_NEAR(q.measure, 2 + 6 + 216 - 8, 1e-9);
  ASSERT_EQ(steps.size(), r.mesh.hexes.size());
  for (std::size_t i = 0; i < steps.size(); ++i) EXPECT_EQ(steps[i].step, i);
}

TEST(HexMesh, TwistedPrisms) {
  // A 4 x 4 prism (one layer) twisted about its axis: by 60 degrees it still sweeps into valid
  // (twisted) hexes; by 170 degrees its walls cross each other and the input is refused.
  auto twisted = [](double degrees) {
    Mesh s = extrude_surface(grid2d(4, 4, -2, -2), 1, 1);
    for (Vec3& p : s.nodes) {
      const double t = p.z * degrees * M_PI / 180;
      p = {std::cos(t) * p.x - std::sin(t) * p.y, std::sin(t) * p.x + std::cos(t) * p.y, p.z};
    }
    return s;
  };
  const HexResult r = mesh_hex(twisted(60), unit_fields(1), {});
  EXPECT_TRUE(check_mesh(r.mesh).valid);
  EXPECT_EQ(r.mesh.hexes.size(), 16u);
  EXPECT_NE(input_error(twisted(170)).find("intersects itself"), std::string::npos);
}

TEST(HexValidation, QuadFoldedOntoItsNeighbour) {
  // Two quads sharing edge a-b, the second folded back through the first: found through the
  // triangles that do not touch the shared edge.
  const std::vector<Vec3> x = {{0, 0, 0},      {1, 0, 0},     {1, 1, 0},  {0, 1, 0},
                               {0, 0.6, -0.1}, {1, 0.6, 0.1}, {0, -1, 0}, {1, -1, 0}};
  EXPECT_TRUE(front3d::find_self_intersection(x, {{0, 1, 2, 3}, {1, 0, 4, 5}}));
  EXPECT_FALSE(front3d::find_self_intersection(x, {{0, 1, 2, 3}, {1, 0, 6, 7}}));  // flat, fine
}

// The CAD route's sweep (`ila hex` of an extruded solid): a 3 x 2 cap in a tilted plane frame,
// swept obliquely through graded levels, makes a closed surface whose quads carry the CAD tags
// (source cap, target cap, the side face of each boundary curve) and whose hexes fill exactly
// area x height.
TEST(PrismSweep, SurfaceIsClosedTaggedAndFillsTheVolume) {
  Mesh cap = grid2d(3, 2);
  // Boundary segments tagged by curve: bottom 11, right 12, top 13, left 14.
  auto id = [](int i, int j) { return Index(j * 4 + i); };
  for (int i = 0; i < 3; ++i) {
    cap.segs.push_back({id(i, 0), id(i + 1, 0)});
    cap.seg_tags.push_back(11);
    cap.segs.push_back({id(i + 1, 2), id(i, 2)});
    cap.seg_tags.push_back(13);
  }
  for (int j = 0; j < 2; ++j) {
    cap.segs.push_back({id(3, j), id(3, j + 1)});
    cap.seg_tags.push_back(12);
    cap.segs.push_back({id(0, j + 1), id(0, j)});
    cap.seg_tags.push_back(14);
  }
  SweptSolid p;
  const double c = std::cos(0.3), s = std::sin(0.3);
  p.origin = {1, 2, 3};
  p.e1 = {c, s, 0};
  p.e2 = {0, 0, 1};  // the cap stands upright; e1 x e2 = (s, -c, 0) points into the solid
  p.sweep = 2.0 * Vec3{s, -c, 0} + Vec3{0, 0, 0.5};  // height 2, slanted along z
  p.source_tag = 5;
  p.target_tag = 6;
  p.side_of_curve = {{11, 21}, {12, 22}, {13, 23}, {14, 24}};
  p.names = {{{2, 21}, "floor"}};
  const std::vector<double> levels = {0, 0.1, 0.4, 1};
  const Mesh surf = swept_surface(cap, p, levels);
  EXPECT_EQ(surf.quads.size(), 2u * 6 + 3u * 10);
  std::map<int, int> count;
  for (int t : surf.quad_tags) ++count[t];
  EXPECT_EQ(count, (std::map<int, int>{{5, 6}, {6, 6}, {21, 9}, {22, 6}, {23, 9}, {24, 6}}));
  EXPECT_EQ(surf.names.at({2, 21}), "floor");
  Mesh checked = surf;
  EXPECT_EQ(prepare_hex_surface(checked, {}), 0u);  // closed, outward already
  const HexResult r = mesh_hex(surf, unit_fields(1), {});
  const QualityReport q = check_mesh(r.mesh, {});
  EXPECT_TRUE(q.valid);
  EXPECT_NEAR(q.measure, 6.0 * 2.0, 1e-9);
  EXPECT_EQ(r.mesh.hexes.size(), 18u);
  // Levels must run from 0 to 1 and increase.
  EXPECT_THROW(swept_surface(cap, p, {0, 0.5}), InputError);
  EXPECT_THROW(swept_surface(cap, p, {0, 0.6, 0.5, 1}), InputError);
}

// Layers follow the size along the sweep: 4 units at size 1 and 4 at size 2 make 4 + 2 layers,
// the lower four 1 high and the upper two 2 high.
TEST(PrismSweep, LevelsFollowTheSizeAlongTheSweep) {
  SweptSolid p;
  p.sweep = {0, 0, 8};
  p.cap_center = {0, 0, 0};
  const auto size = [](Vec3 x) { return x.z < 4 ? 1.0 : 2.0; };
  const std::vector<double> lv = sweep_levels(p, size, 1.0);
  ASSERT_EQ(lv.size(), 7u);
  const double want[] = {0, 1, 2, 3, 4, 6, 8};
  for (std::size_t k = 0; k < lv.size(); ++k) EXPECT_NEAR(8 * lv[k], want[k], 0.02) << k;
  // No size: the default everywhere (8 / 1.5 = 5.33 -> 5 equal layers).
  const std::vector<double> flat = sweep_levels(p, {}, 1.5);
  ASSERT_EQ(flat.size(), 6u);
  for (std::size_t k = 0; k < flat.size(); ++k) EXPECT_NEAR(flat[k], double(k) / 5.0, 1e-12);
}

// A revolution: swept_point turns the cap about the axis, and the levels follow the arc of the
// cap's centre with at least one layer per 15 degrees (the side walls then stay in category C2
// from layer to layer, which the sweep's column walks follow).
TEST(PrismSweep, RevolutionLevelsFollowTheArc) {
  SweptSolid p;
  p.revolution = true;
  p.axis_point = {-3, 0, 0};
  p.axis = {0, 1, 0};
  p.angle = M_PI / 2;
  p.cap_center = {0, 0, 0};
  const Vec3 end = swept_point(p, {0, 0, 0}, 1);
  EXPECT_NEAR(end.x, -3, 1e-12);
  EXPECT_NEAR(end.z, -3, 1e-12);  // right-handed about +y: +x turns to -z
  // The arc of the centre is 3 pi / 2 = 4.71 long: 5 layers of ~0.94 at size 1 would turn by
  // 18 degrees each, so 6 layers of 15 degrees are made; at size 0.25, 19 equal layers.
  EXPECT_EQ(sweep_levels(p, {}, 1.0).size(), 7u);
  const std::vector<double> fine = sweep_levels(p, {}, 0.25);
  ASSERT_EQ(fine.size(), 20u);
  for (std::size_t k = 0; k < fine.size(); ++k) EXPECT_NEAR(fine[k], double(k) / 19, 1e-12);
}

// A cap revolved by 90 degrees (an elbow): interior nodes of every layer are the cap's nodes
// turned with it (similarity fitted to the side columns), so the hexes keep the cap's quad
// shape up to the half-layer lean. The straight blend between the caps that this replaced gave
// 0.649 against the cap's 0.806 on examples/plate-with-hole.
/// A window-frame cap (an off-centre inner quad and 4 trapezoids): no strip of it runs across,
/// so the only sweep of its revolution is from cap to cap, carrying the inner quad's nodes.
Mesh window_frame_cap() {
  Mesh cap;
  cap.kind = MeshKind::Planar;
  for (const Vec3 x :
       {Vec3{1, -2, 0}, Vec3{5, -2, 0}, Vec3{5, 2, 0}, Vec3{1, 2, 0}, Vec3{2.2, -0.8, 0},
        Vec3{3.6, -0.8, 0}, Vec3{3.6, 1.0, 0}, Vec3{2.2, 1.0, 0}})
    cap.add_node(x);
  cap.quads = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  cap.normalise_tags();
  return cap;
}

TEST(HexMesh, RevolvedCapKeepsItsShapeInEveryLayer) {
  const Mesh cap = window_frame_cap();
  const double cap_min = check_mesh(cap, {}).scaled_jacobian.min;
  const int slices = 12;
  const Mesh surf = revolve_surface(cap, 0, 90, slices);
  const HexResult r = mesh_hex(surf, unit_fields(1), {});
  const QualityReport q = check_mesh(r.mesh, {});
  EXPECT_TRUE(q.valid);
  EXPECT_EQ(r.mesh.hexes.size(), 5u * slices);
  EXPECT_GE(q.scaled_jacobian.min, cap_min * std::cos(0.5 * M_PI / 2 / slices) - 1e-9)
      << "cap " << cap_min << ", " << r.stats.strategy;
  // Every node is a cap node (radius x, height y) turned by a whole number of slices.
  for (const Vec3& x : r.mesh.nodes) {
    const double turns = std::atan2(x.y, x.x) / (M_PI / 2 / slices);
    EXPECT_NEAR(turns, std::round(turns), 1e-9) << x.x << " " << x.y << " " << x.z;
    const double radius = std::hypot(x.x, x.y);
    bool found = false;
    for (const Vec3& c : cap.nodes)
      found = found || (std::fabs(c.x - radius) < 1e-9 && std::fabs(c.y - x.z) < 1e-9);
    EXPECT_TRUE(found) << x.x << " " << x.y << " " << x.z;
  }
}

// Coarse revolutions of a quad surface (slices of 30 and 36 degrees, as another tool may write
// them): the side columns follow bends of up to 40 degrees from flat (150 degrees on the convex
// walls, 210 on the walls facing the axis), so the cap-to-cap sweep is found. Before, columns
// stopped at every bend outside C2 (155-200 degrees) and no sweep was found for slices over
// ~20 degrees.
TEST(HexMesh, CoarseRevolutionsAreSweptCapToCap) {
  const Mesh cap = window_frame_cap();
  const double cap_min = check_mesh(cap, {}).scaled_jacobian.min;
  for (const auto& [angle, slices] : {std::pair{90.0, 3}, std::pair{180.0, 5}}) {
    const Mesh surf = revolve_surface(cap, 0, angle, slices);
    const HexResult r = mesh_hex(surf, unit_fields(1), {});
    const QualityReport q = test_support::check_filled(surf, r.mesh.nodes, r.mesh.hexes);
    EXPECT_TRUE(q.valid) << angle << ": " << (q.problems.empty() ? "" : q.problems.front());
    EXPECT_EQ(r.mesh.hexes.size(), 5u * std::size_t(slices)) << r.stats.strategy;
    const double half = 0.5 * angle / slices * M_PI / 180;
    EXPECT_GE(q.scaled_jacobian.min, cap_min * std::cos(half) - 1e-9) << angle;
  }
}

// A full turn (the CAD reader's ring: profile in the meridian half-plane, rotation along e1 x e2):
// swept_surface closes the last slice on the first, makes no caps, faces outwards, tags each quad
// with the face of its profile curve, and the ring sweep fills it (volume by Pappus, up to the
// slices' chords: 2 pi x area 4 x centroid radius 2, times sin(t) / t of half a slice).
TEST(PrismSweep, FullTurnMakesAClosedRingSurface) {
  Mesh cap = grid2d(2, 2, 1, 0);  // radius 1..3, height 0..2
  auto id = [](int i, int j) { return Index(j * 3 + i); };
  for (int i = 0; i < 2; ++i) {
    cap.segs.push_back({id(i, 0), id(i + 1, 0)});
    cap.seg_tags.push_back(1);
    cap.segs.push_back({id(i + 1, 2), id(i, 2)});
    cap.seg_tags.push_back(3);
    cap.segs.push_back({id(2, i), id(2, i + 1)});
    cap.seg_tags.push_back(2);
    cap.segs.push_back({id(0, i + 1), id(0, i)});
    cap.seg_tags.push_back(4);
  }
  SweptSolid p;
  p.revolution = true;
  p.angle = 2 * M_PI;
  p.axis_point = {0, 0, 0};
  p.e1 = {1, 0, 0};
  p.e2 = {0, 0, 1};
  p.axis = {0, 0, -1};  // turning along e1 x e2 = -y at the profile
  p.origin = {0, 0, 0};
  p.side_of_curve = {{1, 11}, {2, 12}, {3, 13}, {4, 14}};
  const int slices = 24;
  std::vector<double> levels;
  for (int k = 0; k <= slices; ++k) levels.push_back(double(k) / slices);
  const Mesh surf = swept_surface(cap, p, levels);
  EXPECT_EQ(surf.quads.size(), 8u * slices);
  EXPECT_EQ(surf.nodes.size(), 8u * slices);
  std::map<int, int> count;
  for (int t : surf.quad_tags) ++count[t];
  EXPECT_EQ(count, (std::map<int, int>{{11, 48}, {12, 48}, {13, 48}, {14, 48}}));
  Mesh checked = surf;
  EXPECT_EQ(prepare_hex_surface(checked, {}), 0u);  // closed, outward already
  const HexResult r = mesh_hex(surf, unit_fields(1), {});
  const QualityReport q = check_mesh(r.mesh, {});
  EXPECT_TRUE(q.valid);
  const double half = M_PI / slices;
  EXPECT_NEAR(q.measure, 2 * M_PI * 4 * 2 * std::sin(half) / half * std::cos(half), 0.05);
}
