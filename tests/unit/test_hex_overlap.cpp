// The front guard (issue 4 part 7, front3d/overlap.hpp): exact orient3d on near-degenerate input,
// hexes that poke through the front, touch it where they share nodes, or hold a front node, the
// front update, and a replay of valid block meshes in any order.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "front3d/general.hpp"
#include "front3d/layer3d.hpp"
#include "front3d/overlap.hpp"
#include "geometry/predicates.hpp"
#include "hex_shapes.hpp"
#include "ila/hex.hpp"
#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

using namespace ila;
using namespace ila::front3d;

namespace {

__extension__ typedef __int128 Int128;  ///< exact reference determinants of integer points

/// Sign of det[b - a, c - a, d - a] of integer points, exactly.
int reference_orient(const std::array<std::int64_t, 3>& a, const std::array<std::int64_t, 3>& b,
                     const std::array<std::int64_t, 3>& c, const std::array<std::int64_t, 3>& d) {
  Int128 u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = b[i] - a[i];
    v[i] = c[i] - a[i];
    w[i] = d[i] - a[i];
  }
  const Int128 det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                     u[2] * (v[0] * w[1] - v[1] * w[0]);
  return det > 0 ? 1 : det < 0 ? -1 : 0;
}

/// The straightforward floating-point orientation (what the exact predicate replaces).
int naive_orient(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  const double det = dot(cross(b - a, c - a), d - a);
  return det > 0 ? 1 : det < 0 ? -1 : 0;
}

/// Unit-lattice hex [i, i + s] x [j, j + s] x [k, k + s] (VTK order) as corner positions.
std::array<Vec3, 8> cube(double i, double j, double k, double s = 1) {
  return {
      Vec3{i, j, k},     Vec3{i + s, j, k},     Vec3{i + s, j + s, k},     Vec3{i, j + s, k},
      Vec3{i, j, k + s}, Vec3{i + s, j, k + s}, Vec3{i + s, j + s, k + s}, Vec3{i, j + s, k + s}};
}

/// A front sheet: the 3 x 3 grid of unit quads on z = 0 over [0, 3]^2 (nodes 0..15, node
/// (i, j) = 4 j + i), faces facing -z (the region above is unmeshed).
struct Sheet {
  std::vector<Vec3> nodes;  ///< grid nodes, then any extra ones
  std::vector<Quad> faces;  ///< the 9 quads
  Sheet() {
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 3; ++i) nodes.push_back({double(i), double(j), 0});
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        faces.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)});
  }
  static Index id(int i, int j) { return Index(4 * j + i); }
  /// Append node p, return its id.
  Index add(Vec3 p) {
    nodes.push_back(p);
    return Index(nodes.size() - 1);
  }
  /// The unit hex standing on grid cell (i, j) with height h; its top nodes appended.
  Hex hex_on(int i, int j, double h = 1) {
    Hex x;
    const Index b[4] = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
    for (int c = 0; c < 4; ++c) {
      x[c] = b[c];
      x[c + 4] = add(nodes[b[c]] + Vec3{0, 0, h});
    }
    return x;
  }
};

/// The 6 outward faces of a hex as quads (the front a hex would leave alone).
std::vector<Quad> hex_surface(const Hex& h) {
  std::vector<Quad> out;
  for (const auto& f : quality_detail::kHexFaces)
    out.push_back({h[f[0]], h[f[1]], h[f[2]], h[f[3]]});
  return out;
}

/// The cube-sphere of 6 n x n quads (examples/make_cube_sphere.py: the cube's grids projected
/// equiangularly on the unit sphere), each node p then moved to shape(p); quads
/// counter-clockwise seen from outside.
template <class Shape>
Mesh cube_sphere(int n, Shape shape) {
  return shapes::lattice_box(n, n, n, [n, shape](int i, int j, int k) {
    const Vec3 p{std::tan(M_PI / 4 * (2.0 * i / n - 1)), std::tan(M_PI / 4 * (2.0 * j / n - 1)),
                 std::tan(M_PI / 4 * (2.0 * k / n - 1))};
    return shape((1.0 / norm(p)) * p);
  });
}

/// A lens: the cube-sphere flattened to half-thickness c along z.
Mesh lens(int n, double c) {
  return cube_sphere(n, [c](Vec3 p) { return Vec3{p.x, p.y, c * p.z}; });
}

}  // namespace

TEST(Orient3d, SignsAndPermutations) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_EQ(geom::orient3d(a, b, c, {0.2, 0.2, 1}), 1);  // on the normal's side
  EXPECT_EQ(geom::orient3d(a, b, c, {0.2, 0.2, -1}), -1);
  EXPECT_EQ(geom::orient3d(a, b, c, {5, -7, 0}), 0);      // coplanar
  EXPECT_EQ(geom::orient3d(b, a, c, {0.2, 0.2, 1}), -1);  // swapped pair
  // Far from the origin, a point 2^-40 above a plane through non-representable directions.
  const Vec3 o{1e6, 1e6, 1e6};
  EXPECT_EQ(geom::orient3d(o, o + Vec3{1, 0, 0}, o + Vec3{0, 1, 0}, o + Vec3{0.3, 0.3, 0}), 0);
  EXPECT_EQ(geom::orient3d(o, o + Vec3{1, 0, 0}, o + Vec3{0, 1, 0},
                           o + Vec3{0.5, 0.5, std::ldexp(1.0, -33)}),
            1);
}

TEST(Orient3d, NearDegenerateAgreesWithExactIntegers) {
  // Exactly coplanar integer points (d = a + i (b - a) + j (c - a), differences of 2^26 bits so
  // the plain determinant's products overflow the mantissa), scaled by 2^-20 and shifted by
  // 1024 (still exact): the predicate must say 0, under every permutation. Then d moved by one
  // ulp along z (2^-42, far below the lattice): the sign is that of the normal's z component.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> coord(-(std::int64_t(1) << 25), std::int64_t(1)
                                                                                  << 25);
  std::uniform_int_distribution<int> small(-2, 2);
  int naive_wrong = 0, tested = 0;
  const int cases = 5000;
  for (int n = 0; n < cases; ++n) {
    std::array<std::array<std::int64_t, 3>, 4> p;
    for (int v = 0; v < 3; ++v)
      for (int i = 0; i < 3; ++i) p[v][i] = coord(rng);
    const int si = small(rng), sj = small(rng);
    for (int i = 0; i < 3; ++i)
      p[3][i] = p[0][i] + si * (p[1][i] - p[0][i]) + sj * (p[2][i] - p[0][i]);
    std::array<Vec3, 4> x;
    for (int v = 0; v < 4; ++v)
      x[v] = {1024 + std::ldexp(double(p[v][0]), -20), 1024 + std::ldexp(double(p[v][1]), -20),
              1024 + std::ldexp(double(p[v][2]), -20)};
    ASSERT_EQ(reference_orient(p[0], p[1], p[2], p[3]), 0);
    ASSERT_EQ(geom::orient3d(x[0], x[1], x[2], x[3]), 0) << "case " << n;
    ASSERT_EQ(geom::orient3d(x[1], x[0], x[2], x[3]), 0);
    ASSERT_EQ(geom::orient3d(x[3], x[1], x[2], x[0]), 0);
    naive_wrong += naive_orient(x[0], x[1], x[2], x[3]) != 0;
    // n_z of the normal (b - a) x (c - a), exactly.
    const Int128 nz = Int128(p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                      Int128(p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
    if (nz == 0) continue;
    const int want = nz > 0 ? 1 : -1;
    for (int dir : {1, -1}) {
      Vec3 d = x[3];
      d.z = std::nextafter(d.z, dir > 0 ? INFINITY : -INFINITY);
      ASSERT_EQ(geom::orient3d(x[0], x[1], x[2], d), dir * want) << "case " << n;
      ASSERT_EQ(geom::orient3d(x[1], x[2], x[0], d), dir * want);
      ASSERT_EQ(geom::orient3d(x[1], x[0], x[2], d), -dir * want);
      naive_wrong += naive_orient(x[0], x[1], x[2], d) != dir * want;
      ++tested;
    }
  }
  // The inputs are hard: the plain floating-point determinant gets many of them wrong.
  EXPECT_GT(naive_wrong, cases / 10) << naive_wrong << " naive errors of " << cases + tested;
}

TEST(FrontGuard, HexOnAFrontFaceIsAccepted) {
  Sheet s;
  FrontGuard g(s.nodes, s.faces);
  const Hex h = s.hex_on(1, 1);
  EXPECT_FALSE(g.hex_conflicts(h));  // its bottom is a front face; the neighbours share edges
}

TEST(FrontGuard, HexPokingThroughAFrontFaceIsRefused) {
  Sheet s;
  // A second sheet quad above the centre at z = 0.5 (a thin gap): a unit-high hex pierces it.
  const Index a = s.add({0.8, 0.8, 0.5}), b = s.add({2.2, 0.8, 0.5}), c = s.add({2.2, 2.2, 0.5}),
              d = s.add({0.8, 2.2, 0.5});
  s.faces.push_back({a, b, c, d});
  const Hex h = s.hex_on(1, 1);
  FrontGuard g(s.nodes, s.faces);
  const auto conflict = g.hex_conflicts(h);
  ASSERT_TRUE(conflict);
  EXPECT_EQ(conflict->kind, HexConflict::Kind::Crosses);
  EXPECT_EQ(conflict->face, (Quad{a, b, c, d}));
  // A lower hex (height 0.4) stays below it.
  Sheet t = s;
  FrontGuard g2(t.nodes, t.faces);
  EXPECT_FALSE(g2.hex_conflicts(t.hex_on(1, 1, 0.4)));
  // Exactly touching it (height 0.5, no shared node) is a non-conforming contact: refused.
  Sheet u = s;
  FrontGuard g3(u.nodes, u.faces);
  EXPECT_TRUE(g3.hex_conflicts(u.hex_on(1, 1, 0.5)));
}

TEST(FrontGuard, SharedFaceEdgeOrNodeIsFineCrossingIsNot) {
  Sheet s;
  const Hex h = s.hex_on(1, 1);  // top nodes 16..19
  std::vector<Vec3> x = s.nodes;
  auto conflicts = [&](std::vector<Quad> front) {
    FrontGuard g(x, front);
    return bool(g.hex_conflicts(h));
  };
  // The face it stands on, a face sharing an edge, a face sharing a node: fine.
  EXPECT_FALSE(conflicts({s.faces[4]}));
  EXPECT_FALSE(conflicts({s.faces[3]}));
  EXPECT_FALSE(conflicts({s.faces[0]}));
  EXPECT_FALSE(conflicts(s.faces));
  // A face through the hex's edge (1, 1)-(1, 2) that turns into the hex: crossing.
  const Index p = Index(x.size()), q = p + 1;
  x.push_back({1.5, 2, 0.5});
  x.push_back({1.5, 1, 0.5});
  EXPECT_TRUE(conflicts({{Sheet::id(1, 1), Sheet::id(1, 2), p, q}}));
  // The same edge, the face turning away from the hex (outside it): fine.
  x[p] = {0.5, 2, 0.5};
  x[q] = {0.5, 1, 0.5};
  EXPECT_FALSE(conflicts({{Sheet::id(1, 1), Sheet::id(1, 2), p, q}}));
  // Folded flat onto the hex's bottom (coplanar, same side of the shared edge): overlapping.
  x[p] = {1.5, 2, 0};
  x[q] = {1.5, 1, 0};
  EXPECT_TRUE(conflicts({{Sheet::id(1, 1), Sheet::id(1, 2), p, q}}));
  // Sharing only node (1, 1) and passing through the hex's inside: crossing.
  const Index r = Sheet::id(0, 1);  // (0, 1, 0): not a node of the hex
  x[p] = {1.5, 1.5, 0.5};
  x[q] = {0.5, 1.5, 0.5};
  EXPECT_TRUE(conflicts({{Sheet::id(1, 1), p, q, r}}));
  // Sharing only node (1, 1), in the plane y = 1 of a hex side face but beside it: fine.
  x[p] = {0.5, 1, 0.8};
  x[q] = {0, 1, 0.8};
  EXPECT_FALSE(conflicts({{Sheet::id(1, 1), p, q, r}}));
  // The same plane, reaching over the hex's side face: crossing (coplanar overlap).
  x[p] = {1.5, 1, 0.8};
  EXPECT_TRUE(conflicts({{Sheet::id(1, 1), p, q, r}}));
}

TEST(FrontGuard, FrontNodeInsideIsFound) {
  // A small closed box (a cavity's shell) strictly inside a candidate hex: no face crosses the
  // hex, its nodes are inside.
  std::vector<Vec3> x;
  Hex inner;
  const auto c = cube(0.4, 0.4, 0.4, 0.2);
  for (int i = 0; i < 8; ++i) {
    x.push_back(c[i]);
    inner[i] = Index(i);
  }
  const std::vector<Quad> front = hex_surface(inner);
  FrontGuard g(x, front);
  const auto conflict =
      g.hex_conflicts(cube(0, 0, 0), {kNone, kNone, kNone, kNone, kNone, kNone, kNone, kNone});
  ASSERT_TRUE(conflict);
  EXPECT_EQ(conflict->kind, HexConflict::Kind::Contains);
  EXPECT_EQ(conflict->node, 0);
  // Beside it: nothing.
  EXPECT_FALSE(
      g.hex_conflicts(cube(2, 0, 0), {kNone, kNone, kNone, kNone, kNone, kNone, kNone, kNone}));
}

TEST(FrontGuard, StrictlyInsideHex) {
  const auto x = cube(0, 0, 0);
  EXPECT_TRUE(strictly_inside_hex({0.5, 0.5, 0.5}, x));   // the centre: apex degenerate, retried
  EXPECT_TRUE(strictly_inside_hex({0.9, 0.9, 0.9}, x));   // on the centre-corner diagonal
  EXPECT_TRUE(strictly_inside_hex({0.25, 0.5, 0.5}, x));  // on a cone side
  EXPECT_FALSE(strictly_inside_hex({1, 0.5, 0.5}, x));    // on a face
  EXPECT_FALSE(strictly_inside_hex({1, 1, 1}, x));        // a corner
  EXPECT_FALSE(strictly_inside_hex({1, 1, 0.5}, x));      // on an edge
  EXPECT_FALSE(strictly_inside_hex({1.5, 0.5, 0.5}, x));
  EXPECT_FALSE(strictly_inside_hex({0.5, 0.5, 1 + std::ldexp(1.0, -40)}, x));
  EXPECT_TRUE(strictly_inside_hex({0.5, 0.5, 1 - std::ldexp(1.0, -40)}, x));
  // A sheared, non-convex-looking hex (top face shifted): its slanted sides.
  std::array<Vec3, 8> y = x;
  for (int i = 4; i < 8; ++i) y[i] = y[i] + Vec3{0.8, 0, 0};
  EXPECT_TRUE(strictly_inside_hex({1.5, 0.5, 0.9}, y));
  EXPECT_FALSE(strictly_inside_hex({0.2, 0.5, 0.9}, y));
}

TEST(FrontGuard, AddHexUpdatesTheFront) {
  Sheet s;
  std::vector<Quad> two = {s.faces[3], s.faces[4]};  // cells (0, 1) and (1, 1)
  const Hex a = s.hex_on(0, 1);
  // The second hex shares the first one's side nodes on the common wall: reuse them.
  Hex b = s.hex_on(1, 1);
  b[4] = a[5];
  b[7] = a[6];
  FrontGuard g(s.nodes, two);
  EXPECT_EQ(g.size(), 2u);
  ASSERT_FALSE(g.hex_conflicts(a));
  g.add_hex(a);
  EXPECT_EQ(g.size(), 1u + 5u);
  ASSERT_FALSE(g.hex_conflicts(b));  // shares a face, edges and nodes with the front
  g.add_hex(b);
  EXPECT_EQ(g.size(), 6u - 2u + 4u);
  // A hex overlapping a's volume from above is now caught against a's top face. (A hex wholly
  // inside the meshed region, touching no front face, is not: the guard sees the front only.)
  std::array<Vec3, 8> over = cube(0.5, 1.2, 0.5, 1.0);
  EXPECT_TRUE(g.hex_conflicts(over, {kNone, kNone, kNone, kNone, kNone, kNone, kNone, kNone}));
}

TEST(FrontGuard, ValidBlockReplaysInAnyOrder) {
  // A 3 x 3 x 3 block of hexes (interior nodes jiggled, still valid) replayed from its surface
  // in shuffled orders: every hex touches the front only where it shares nodes, the front ends
  // empty. The same hexes with one interior node pushed into a hex not holding it are caught.
  const int n = 3;
  std::vector<Vec3> x;
  auto id = [&](int i, int j, int k) { return Index((k * (n + 1) + j) * (n + 1) + i); };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jig(-0.2, 0.2);
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Vec3 p{double(i), double(j), double(k)};
        if (i > 0 && i < n && j > 0 && j < n && k > 0 && k < n)
          p = p + Vec3{jig(rng), jig(rng), jig(rng)};
        x.push_back(p);
      }
  std::vector<Hex> hexes;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                         id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                         id(i, j + 1, k + 1)});
  const std::vector<Quad> surface = ila::boundary_faces(hexes);
  for (int order = 0; order < 5; ++order) {
    std::vector<Hex> h = hexes;
    if (order > 0) std::shuffle(h.begin(), h.end(), rng);
    FrontGuard g(x, surface);
    for (std::size_t i = 0; i < h.size(); ++i) {
      ASSERT_FALSE(g.hex_conflicts(h[i])) << "order " << order << " hex " << i;
      g.add_hex(h[i]);
    }
    EXPECT_EQ(g.size(), 0u);
  }
  // Node (1, 1, 1) pushed to (2.5, 1.5, 0.5), into cell (2, 1, 0), made (in this order) while
  // the node is still on the front: the node is found inside that hex.
  x[id(1, 1, 1)] = {2.5, 1.5, 0.5};
  FrontGuard g(x, surface);
  bool caught = false;
  for (const Hex& h : hexes) {
    if (g.hex_conflicts(h)) {
      caught = true;
      break;
    }
    g.add_hex(h);
  }
  EXPECT_TRUE(caught);
}

TEST(FrontGuard, InwardLayerPiercingTheOppositeSideIsRefusedByTheGuard) {
  // A lens 0.3 thick meshed at size 0.3: the layer's hexes on the flat top and bottom (start
  // height 0.15 at height_scale 0.5) meet in the middle and cross the opposite side's hexes.
  // Without the guard the layer is refused only after placement, by the volume balance (a
  // reason that names no hex); the guard refuses it at the first hex that crosses the front as
  // it stands, naming the face. The general front then keeps the valid mapped core.
  const Mesh s = lens(4, 0.15);
  const Fields f = Fields::constant(0.3, Box{{-2, -2, -2}, {2, 2, 2}}, 3);
  LayerOptions lo;
  lo.height_scale = 0.5;
  std::vector<Vec3> x = s.nodes;
  const LayerResult with = inward_layer(x, s.quads, f, lo);
  EXPECT_FALSE(with.ok);
  EXPECT_NE(with.reason.find("crosses the front face"), std::string::npos) << with.reason;
  EXPECT_EQ(x.size(), s.nodes.size());  // refused: nodes left as they were
  lo.check_overlap = false;
  const LayerResult without = inward_layer(x, s.quads, f, lo);
  EXPECT_FALSE(without.ok);
  EXPECT_NE(without.reason.find("overlaps itself"), std::string::npos) << without.reason;
  // Through mesh_hex with the whole-mesh replay on: a valid mesh, no conflict.
  HexOptions ho;
  ho.validate = true;
  const HexResult r = mesh_hex(s, f, ho);
  const QualityReport q = check_mesh(r.mesh);
  EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
  EXPECT_NE(r.stats.strategy.find("mapped core"), std::string::npos) << r.stats.strategy;
}

TEST(FrontGuard, MeshHexValidateReplaysSweepsAndLayers) {
  // The debug replay accepts what the sweeps and the general front make (a prism, a thicker
  // lens with one inward layer) and changes nothing in the result.
  const Fields f = Fields::constant(0.3, Box{{-2, -2, -2}, {2, 2, 2}}, 3);
  Mesh grid;  // 3 x 3 unit quads, swept 2 high in 2 layers
  grid.kind = MeshKind::Planar;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) grid.add_node({double(i), double(j), 0});
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      grid.quads.push_back(
          {Index(4 * j + i), Index(4 * j + i + 1), Index(4 * j + i + 5), Index(4 * j + i + 4)});
  grid.normalise_tags();
  HexOptions sweep;
  sweep.validate = true;
  const HexResult swept = mesh_hex(extrude_surface(grid, 2, 2), f, sweep);
  EXPECT_EQ(swept.mesh.hexes.size(), 18u);
  const Mesh s = lens(4, 0.3);
  HexOptions ho;
  const HexResult plain = mesh_hex(s, f, ho);
  ho.validate = true;
  const HexResult checked = mesh_hex(s, f, ho);
  EXPECT_EQ(plain.mesh.hexes, checked.mesh.hexes);
  EXPECT_EQ(plain.mesh.nodes, checked.mesh.nodes);
  EXPECT_NE(checked.stats.strategy.find("inward ILA layer"), std::string::npos)
      << checked.stats.strategy;
}

TEST(FrontGuard, GuardRefusesALayerTheOldChecksAccepted) {
  // The peanut of examples/make_cube_sphere.py (2 long, waist pinched by 0.7) at size 0.6: the
  // first layer at full height passes the scaled-Jacobian, new-front and volume checks, but its
  // hex 72 crosses a face of an earlier hex of the same layer (the new-front test skips
  // triangles sharing a node; the hexes' own faces are never compared). The guard refuses it,
  // the retry at half height passes, and the general front's result differs: min scaled
  // Jacobian 0.693 instead of 0.684 (both valid after the optimiser).
  const Mesh s = cube_sphere(4, [](Vec3 p) {
    const double g = 1 - 0.7 * std::exp(-p.x * p.x / 0.1);
    return Vec3{2 * p.x, g * p.y, g * p.z};
  });
  const Fields f = Fields::constant(0.6, Box{{-3, -3, -3}, {3, 3, 3}}, 3);
  LayerOptions lo;
  std::vector<Vec3> x = s.nodes;
  const LayerResult refused = inward_layer(x, s.quads, f, lo);
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.reason.find("hex 72 of the layer crosses the front face"), std::string::npos)
      << refused.reason;
  lo.check_overlap = false;
  const LayerResult unguarded = inward_layer(x, s.quads, f, lo);
  ASSERT_TRUE(unguarded.ok) << unguarded.reason;  // what the old checks let through
  x.resize(s.nodes.size());
  lo.check_overlap = true;
  lo.height_scale = 0.5;
  EXPECT_TRUE(inward_layer(x, s.quads, f, lo).ok);
  GeneralOptions go;
  const GeneralResult with = general_front(s.nodes, s.quads, f, go);
  go.layer.check_overlap = false;
  const GeneralResult without = general_front(s.nodes, s.quads, f, go);
  ASSERT_TRUE(with.ok) << with.reason;
  ASSERT_TRUE(without.ok) << without.reason;
  EXPECT_EQ(with.strategy, "1 inward ILA layer + mapped core 4x4x4");
  EXPECT_NE(with.nodes, without.nodes);
  EXPECT_GT(with.min_sj, 0.69);
  Mesh m;
  m.kind = MeshKind::Volume;
  m.nodes = with.nodes;
  m.quads = s.quads;
  m.hexes = with.hexes;
  m.hex_tags.assign(m.hexes.size(), 1);
  m.normalise_tags();
  QualityOptions qo;
  qo.expect_volume = enclosed_volume(s.nodes, s.quads);
  const QualityReport q = check_mesh(m, qo);
  EXPECT_TRUE(q.valid) << (q.problems.empty() ? "" : q.problems.front());
}
