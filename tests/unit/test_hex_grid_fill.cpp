// The grid fill (front3d/grid_fill.hpp) through mesh_hex: random polycubes (unions of random
// boxes of a random non-uniform grid, turned by a random rotation), boxes with box cavities, and
// surfaces that are not a grid's boundary (refused by the grid fill with a reason).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <string>

#include "front3d/grid_fill.hpp"
#include "ila/fields.hpp"
#include "ila/hex.hpp"
#include "ila/quality.hpp"
#include "mesh_checks.hpp"

namespace ila {
namespace {

/// Cells (i, j, k) of a voxel set.
using Cells = std::set<std::array<int, 3>>;

/// The closed surface of the cell set `cells` of the grid with coordinates xs, ys, zs, in the
/// frame `e` (rows are the axes) and shifted by `shift`, each face turning counter-clockwise
/// seen from outside.
Mesh voxel_surface(const Cells& cells, const std::array<std::vector<double>, 3>& axis,
                   const std::array<Vec3, 3>& e, Vec3 shift) {
  Mesh m;
  m.kind = MeshKind::Surface;
  std::map<std::array<int, 3>, Index> id;
  auto node = [&](std::array<int, 3> g) {
    const auto [it, fresh] = id.emplace(g, Index(m.nodes.size()));
    if (fresh)
      m.nodes.push_back(shift + axis[0][std::size_t(g[0])] * e[0] +
                        axis[1][std::size_t(g[1])] * e[1] + axis[2][std::size_t(g[2])] * e[2]);
    return it->second;
  };
  for (const auto& c : cells)
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        std::array<int, 3> nb = c;
        nb[a] += s;
        if (cells.count(nb)) continue;
        std::array<int, 3> p = c;
        if (s == 1) p[a] += 1;
        const int b = (a + 1) % 3, d = (a + 2) % 3;
        std::array<std::array<int, 3>, 4> g{p, p, p, p};
        g[1][b] += 1;
        g[2][b] += 1;
        g[2][d] += 1;
        g[3][d] += 1;
        Quad q{node(g[0]), node(g[1]), node(g[2]), node(g[3])};
        if (s == -1) q = {q[0], q[3], q[2], q[1]};
        m.quads.push_back(q);
        m.quad_tags.push_back(1);
      }
  return m;
}

/// Volume of the cells.
double cells_volume(const Cells& cells, const std::array<std::vector<double>, 3>& axis) {
  double v = 0;
  for (const auto& c : cells) {
    double x = 1;
    for (int a = 0; a < 3; ++a) x *= axis[a][std::size_t(c[a]) + 1] - axis[a][std::size_t(c[a])];
    v += x;
  }
  return v;
}

/// Whether the surface is a closed 2-manifold (a voxel set touching itself along an edge or at
/// a corner is not).
bool manifold(const Mesh& s) {
  const SurfaceTopology t = surface_topology(s.nodes, s.quads);
  return t.open_edges == 0 && t.nonmanifold_edges == 0 && t.nonmanifold_vertices == 0;
}

/// A rotation from three angles.
std::array<Vec3, 3> rotation(double a, double b, double c) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b),
               cc = std::cos(c), sc = std::sin(c);
  // R = Rz(c) Ry(b) Rx(a); its columns are the images of the axes.
  const Vec3 x{cc * cb, sc * cb, -sb};
  const Vec3 y{cc * sb * sa - sc * ca, sc * sb * sa + cc * ca, cb * sa};
  return {x, y, cross(x, y)};
}

// Random unions of 2-4 boxes on a random 8 x 8 x 8 grid (spacings 0.2-1.3), turned and
// shifted: the grid fill must take them (when their surface is a manifold), every hex a box,
// every quad kept, the volume exact.
TEST(GridFill, RandomPolycubesAreFilledWithTheirCells) {
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> spacing(0.2, 1.3), angle(-M_PI, M_PI);
  std::uniform_int_distribution<int> lo(0, 5), len(2, 4), boxes(2, 4);
  int filled = 0, by_grid = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::array<std::vector<double>, 3> axis;
    for (auto& a : axis) {
      a.push_back(0);
      for (int k = 0; k < 11; ++k) a.push_back(a.back() + spacing(rng));
    }
    Cells cells;
    const int nb = boxes(rng);
    std::array<int, 3> at{lo(rng), lo(rng), lo(rng)};
    for (int b = 0; b < nb; ++b) {
      std::array<int, 3> size{len(rng), len(rng), len(rng)};
      for (int i = 0; i < size[0]; ++i)
        for (int j = 0; j < size[1]; ++j)
          for (int k = 0; k < size[2]; ++k) cells.insert({at[0] + i, at[1] + j, at[2] + k});
      // The next box overlaps this one (a connected union).
      for (int a = 0; a < 3; ++a) at[a] = std::min(7, at[a] + int(rng() % std::uint32_t(size[a])));
    }
    const std::array<Vec3, 3> e = rotation(angle(rng), angle(rng), angle(rng));
    const Mesh s = voxel_surface(cells, axis, e, {3.5, -1.25, 0.75});
    if (!manifold(s)) continue;
    ++filled;
    const HexResult r =
        mesh_hex(s, Fields::constant(0.5, Box{{-20, -20, -20}, {20, 20, 20}}, 3), HexOptions{});
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + r.stats.strategy);
    // A single box is a sweep; anything else must be the grid fill.
    if (r.stats.strategy.rfind("grid fill", 0) != 0) {
      EXPECT_NE(r.stats.strategy.find("sweep"), std::string::npos);
    }
    EXPECT_EQ(r.stats.changed_quads, 0u);
    const QualityReport q = test_support::check_filled(s, r.mesh.nodes, r.mesh.hexes);
    EXPECT_TRUE(q.valid);
    EXPECT_NEAR(q.measure, cells_volume(cells, axis), 1e-9 * cells_volume(cells, axis));
    if (r.stats.strategy.rfind("grid fill", 0) == 0) {
      ++by_grid;
      EXPECT_EQ(r.mesh.hexes.size(), cells.size());
      EXPECT_GT(q.scaled_jacobian.min, 1 - 1e-9);
    }
  }
  EXPECT_GE(filled, 20);  // most random unions are manifold
  EXPECT_GE(by_grid, filled / 2) << filled << " manifold unions";  // few are sweeps
  std::printf("  %d manifold unions of %d, %d by the grid fill\n", filled, 40, by_grid);
}

// A box of 10 x 8 x 6 cells with two box cavities, off-centre: three shells, one body. No
// sweep takes it (a body with two cavities); the grid fill does, with boxes only.
TEST(GridFill, BoxWithTwoBoxCavities) {
  std::array<std::vector<double>, 3> axis;
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k <= 10; ++k) axis[a].push_back(0.25 * k + 0.01 * k * k);
  Cells cells;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 6; ++k) {
        const bool first = i >= 2 && i < 5 && j >= 2 && j < 4 && k >= 1 && k < 3;
        const bool second = i >= 6 && i < 8 && j >= 4 && j < 7 && k >= 3 && k < 5;
        if (!first && !second) cells.insert({i, j, k});
      }
  const Mesh s = voxel_surface(cells, axis, {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}, {});
  const HexResult r =
      mesh_hex(s, Fields::constant(0.3, Box{{-1, -1, -1}, {5, 5, 5}}, 3), HexOptions{});
  EXPECT_EQ(r.stats.strategy, "grid fill: 456 cells of the surface's own 10 x 8 x 6 grid");
  const QualityReport q = test_support::check_filled(s, r.mesh.nodes, r.mesh.hexes);
  EXPECT_TRUE(q.valid);
  EXPECT_EQ(r.mesh.hexes.size(), 456u);
  EXPECT_NEAR(q.measure, cells_volume(cells, axis), 1e-9);
  EXPECT_GT(q.scaled_jacobian.min, 1 - 1e-12);
}

// Surfaces the grid fill refuses, each with its reason: a turned face (not along three axes),
// a face of 2 x 1 cells given as one quad (not one cell face).
TEST(GridFill, RefusesWhatIsNoGridBoundary) {
  Cells cube{{0, 0, 0}};
  std::array<std::vector<double>, 3> axis{{{0, 1}, {0, 1}, {0, 1}}};
  Mesh s = voxel_surface(cube, axis, {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}, {});
  Mesh skewed = s;
  for (Vec3& p : skewed.nodes) p.x += 0.3 * p.z;  // a sheared cube: two faces lean
  front3d::GridFillResult g = front3d::grid_fill(skewed.nodes, skewed.quads);
  EXPECT_FALSE(g.ok);
  EXPECT_FALSE(g.aligned);
  EXPECT_EQ(g.reason, "its quads do not face along three orthogonal axes");
  // Two cells in a row, whose top is one quad over both: its nodes miss the middle line.
  Cells two{{0, 0, 0}, {1, 0, 0}};
  std::array<std::vector<double>, 3> axis2{{{0, 1, 2}, {0, 1}, {0, 1}}};
  Mesh t = voxel_surface(two, axis2, {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}, {});
  g = front3d::grid_fill(t.nodes, t.quads);
  ASSERT_TRUE(g.ok) << g.reason;
  EXPECT_EQ(g.hexes.size(), 2u);
  std::vector<Quad> merged;
  std::map<std::array<double, 3>, Index> at;
  for (std::size_t v = 0; v < t.nodes.size(); ++v)
    at[{t.nodes[v].x, t.nodes[v].y, t.nodes[v].z}] = Index(v);
  for (const Quad& q : t.quads) {
    bool top = true;
    for (Index v : q) top = top && t.nodes[v].z == 1;
    if (!top) merged.push_back(q);
  }
  merged.push_back({at[{0, 0, 1}], at[{2, 0, 1}], at[{2, 1, 1}], at[{0, 1, 1}]});
  g = front3d::grid_fill(t.nodes, merged);
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(g.aligned);
  EXPECT_EQ(g.reason, "a quad is not one face of a grid cell");
}

}  // namespace
}  // namespace ila
