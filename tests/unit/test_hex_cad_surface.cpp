// ila hex's general CAD route: the boundary of a solid that is no sweep meshed with quads face by
// face (read_cad_surface: Gmsh's recombined and split quads; cad_quad_surface: 2-D ILA on the
// planar faces). On random brackets (an L of two boxes with a hole through each leg, across
// each other, at random sizes and places; 4 trials, ILA_CAD_SURFACE_TRIALS=N runs N) the surface
// must be closed, even, outward, keep Gmsh's nodes on every curve, give each planar face its own
// area back, and enclose the CAD volume up to the holes' chords (ILA_KEEP_CAD_SURFACE=1 keeps the
// .geo files in the temp directory).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>

#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/hex.hpp"
#include "ila/io.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"

using namespace ila;

namespace {

/// Volume enclosed by a closed quad surface of bilinear quads, > 0 when outward: each quad as the
/// mean of its two splits into triangles (exact for a bilinear patch, as a trilinear hex's
/// faces are).
double enclosed(const Mesh& m) {
  double v = 0;
  for (const Quad& q : m.quads)
    for (const auto& [a, b, c] : {std::array{q[0], q[1], q[2]}, std::array{q[0], q[2], q[3]},
                                  std::array{q[1], q[2], q[3]}, std::array{q[1], q[3], q[0]}})
      v += dot(m.nodes[a], cross(m.nodes[b], m.nodes[c])) / 12;
  return v;
}

/// Area of the quads tagged `tag` (each as two triangles).
double face_area(const Mesh& m, int tag) {
  double s = 0;
  for (std::size_t f = 0; f < m.quads.size(); ++f) {
    if (m.quad_tags[f] != tag) continue;
    const Quad& q = m.quads[f];
    s += 0.5 * norm(cross(m.nodes[q[1]] - m.nodes[q[0]], m.nodes[q[2]] - m.nodes[q[0]]));
    s += 0.5 * norm(cross(m.nodes[q[2]] - m.nodes[q[0]], m.nodes[q[3]] - m.nodes[q[0]]));
  }
  return s;
}

std::string bracket_geo(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double len = 3 + 2 * u(rng), depth = 1.5 + u(rng), t = 0.8 + 0.4 * u(rng);
  const double high = 2.5 + u(rng);
  const double r1 = 0.2 + 0.2 * u(rng), r2 = 0.15 + 0.15 * u(rng);
  const double x1 = t + r1 + 0.2 + (len - t - 2 * r1 - 0.4) * u(rng);
  const double z2 = t + r2 + 0.2 + (high - t - 2 * r2 - 0.4) * u(rng);
  auto s = [](double x) { return std::to_string(x); };
  return "SetFactory(\"OpenCASCADE\");\n"
         "Box(1) = {0, 0, 0, " +
         s(len) + ", " + s(depth) + ", " + s(t) +
         "};\n"
         "Box(2) = {0, 0, 0, " +
         s(t) + ", " + s(depth) + ", " + s(high) +
         "};\n"
         "BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; }\n"
         "Cylinder(3) = {" +
         s(x1) + ", " + s(depth / 2) + ", -1, 0, 0, " + s(t + 2) + ", " + s(r1) +
         "};\n"
         "Cylinder(4) = {-1, " +
         s(depth / 2) + ", " + s(z2) + ", " + s(t + 2) + ", 0, 0, " + s(r2) +
         "};\n"
         "BooleanDifference{ Volume{1}; Delete; }{ Volume{3}; Volume{4}; Delete; }\n";
}

}  // namespace

TEST(CadSurface, RandomBracketsAreMeshedFaceByFace) {
  std::mt19937 rng(20261222);
  const char* more = std::getenv("ILA_CAD_SURFACE_TRIALS");
  const int trials = more ? std::atoi(more) : 4;
  for (int trial = 0; trial < trials; ++trial) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("ila_cad_surface_" + std::to_string(trial) + ".geo");
    std::ofstream(path) << bracket_geo(rng);
    const double h = 0.25 + 0.1 * (trial % 4);
    const CadSurface cs = read_cad_surface(
        path.string(), [h](Vec3, Vec3) { return SizeFunction3([h](Vec3) { return h; }); });
    SCOPED_TRACE(path.string() + " at size " + std::to_string(h));
    // Gmsh's surface: all quads, even, closed and manifold (each edge in two quads). (Its quads
    // may cross where a hole's coarse wall meets a planar face: ILA's quads there do not.)
    ASSERT_EQ(cs.faces, 10u);
    ASSERT_EQ(cs.planar.size(), 8u);  // the two holes are the curved faces
    EXPECT_EQ(cs.surface.quads.size() % 2, 0u);
    std::map<std::pair<Index, Index>, int> uses;
    for (const Quad& q : cs.surface.quads)
      for (int i = 0; i < 4; ++i) ++uses[std::minmax(q[i], q[(i + 1) % 4])];
    for (const auto& [e, n] : uses) EXPECT_EQ(n, 2) << "edge " << e.first << "-" << e.second;
    ASSERT_GT(cs.cad_volume, 0);
    CadRemesh st;
    Mesh s;
    try {
      s = cad_quad_surface(
          cs, [](const CadPlanarFace& pf) { return Fields::from_boundary(pf.boundary, {}); }, {},
          &st);
    } catch (const MeshingError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ(st.ila_faces + st.kept_faces, 8u);
    EXPECT_GE(st.ila_faces, 7u);  // at most one keeps Gmsh's quads for the parity
    EXPECT_EQ(st.curved_faces, 2u);
    EXPECT_EQ(s.quads.size() % 2, 0u);
    Mesh again = s;
    EXPECT_EQ(prepare_hex_surface(again, nullptr), 0u);  // closed, coherent and outward already
    // Every node on a face's boundary is Gmsh's, where it was.
    std::set<std::array<double, 3>> kept;
    for (const Vec3& p : s.nodes) kept.insert({p.x, p.y, p.z});
    for (const CadPlanarFace& pf : cs.planar)
      for (const auto& loop : pf.loop_nodes)
        for (const Index v : loop) {
          const Vec3 p = cs.surface.nodes[v];
          EXPECT_TRUE(kept.count({p.x, p.y, p.z})) << "face " << pf.tag << " node " << v;
        }
    // Each planar face covers the area inside its loops (Gmsh's own quads may fold: one of face
    // 7's in trial 15 was inverted, so its area was not); the whole encloses the CAD volume (the
    // holes' circles are chords: within 1 %).
    for (const CadPlanarFace& pf : cs.planar)
      EXPECT_NEAR(face_area(s, pf.tag), domain_area(pf.boundary), 1e-9 * domain_area(pf.boundary))
          << "face " << pf.tag;
    EXPECT_NEAR(enclosed(s), cs.cad_volume, 0.01 * cs.cad_volume);
    if (!std::getenv("ILA_KEEP_CAD_SURFACE")) std::filesystem::remove(path);
  }
}

// Several volumes are read only when all are polycubes (then one closed surface per volume on
// one grid); a box and a cylinder are refused.
TEST(CadSurface, OneVolumeIsNeededUnlessPolycubes) {
  const auto path = std::filesystem::temp_directory_path() / "ila_cad_surface_two.geo";
  std::ofstream(path) << "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n"
                         "Cylinder(2) = {3, 0, 0, 0, 0, 1, 0.5};\n";
  try {
    (void)read_cad_surface(path.string(), {});
    ADD_FAILURE() << "two volumes were read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has 2 volumes"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n"
                         "Box(2) = {1, 0, 0, 2, 1, 0.5};\nCoherence;\n";
  const CadSurface cs = read_cad_surface(
      path.string(), [](Vec3, Vec3) { return SizeFunction3([](Vec3) { return 0.25; }); });
  ASSERT_EQ(cs.volumes.size(), 2u);
  // The first box's face at x = 1 split in two (the shared part and the rest): 7 + 6 - 1.
  EXPECT_EQ(cs.faces, 12u);
  const std::vector<Mesh> v = cad_polycube_volumes(cs, nullptr);
  ASSERT_EQ(v.size(), 2u);
  double volume = 0;
  for (const Mesh& m : v) volume += enclosed(m);
  EXPECT_NEAR(volume, 2.0, 1e-12);
  std::filesystem::remove(path);
}

// Random hexahedral blocks (a cube's corners moved by up to 0.2 of its side; faces filled by the
// built-in kernel, curved where their corners are not in a plane) are logical cubes: the surface
// must come out structured with matched curves (its quad count 2 (ab + bc + ca) for the three
// families' counts), and the hexes must fill it, valid, keeping every quad and its volume (4
// trials; ILA_CAD_SURFACE_TRIALS=N runs N).
TEST(CadSurface, RandomHexahedralBlocksAreMappedAndFilled) {
  std::mt19937 rng(20261223);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const char* more = std::getenv("ILA_CAD_SURFACE_TRIALS");
  const int trials = more ? std::atoi(more) : 4;
  for (int trial = 0; trial < trials; ++trial) {
    const double sx = 2 + u(rng) * 5, sy = 1.5 + u(rng) * 2, sz = 1 + u(rng) * 2;
    std::string geo;
    for (int k = 0; k < 8; ++k) {
      const double x = (k & 1 ? sx : 0) + u(rng), y = (k & 2 ? sy : 0) + u(rng),
                   z = (k & 4 ? sz : 0) + u(rng);
      geo += "Point(" + std::to_string(k + 1) + ") = {" + std::to_string(x) + ", " +
             std::to_string(y) + ", " + std::to_string(z) + "};\n";
    }
    // Corner k = bits (x, y, z); the twelve edges and six faces of the cube.
    const int edges[12][2] = {{1, 2}, {3, 4}, {5, 6}, {7, 8}, {1, 3}, {2, 4},
                              {5, 7}, {6, 8}, {1, 5}, {2, 6}, {3, 7}, {4, 8}};
    for (int e = 0; e < 12; ++e)
      geo += "Line(" + std::to_string(e + 1) + ") = {" + std::to_string(edges[e][0]) + ", " +
             std::to_string(edges[e][1]) + "};\n";
    const char* loops[6] = {"1, 6, -2, -5",   "3, 8, -4, -7",  "1, 10, -3, -9",
                            "2, 12, -4, -11", "5, 11, -7, -9", "6, 12, -8, -10"};
    for (int f = 0; f < 6; ++f)
      geo += "Curve Loop(" + std::to_string(f + 1) + ") = {" + loops[f] + "};\nSurface(" +
             std::to_string(f + 1) + ") = {" + std::to_string(f + 1) + "};\n";
    geo += "Surface Loop(1) = {1:6};\nVolume(1) = {1};\n";
    const auto path = std::filesystem::temp_directory_path() /
                      ("ila_cad_block_" + std::to_string(trial) + ".geo");
    std::ofstream(path) << geo;
    SCOPED_TRACE(path.string());
    const double h = 0.2 + 0.05 * trial;
    const CadSurface cs = read_cad_surface(
        path.string(), [h](Vec3, Vec3) { return SizeFunction3([h](Vec3) { return h; }); });
    CadRemesh st;
    const Mesh s = cad_quad_surface(
        cs, [](const CadPlanarFace& pf) { return Fields::from_boundary(pf.boundary, {}); }, {},
        &st);
    EXPECT_EQ(st.mapped_faces, st.ila_faces);  // every planar face (if any) is mapped
    // Structured: every node of the surface is in 3 (a corner) or 4 quads, 8 corners.
    std::map<Index, int> valence;
    for (const Quad& q : s.quads)
      for (const Index v : q) ++valence[v];
    int corners = 0;
    for (const auto& [v, n] : valence) {
      EXPECT_TRUE(n == 3 || n == 4) << "node " << v << " in " << n << " quads";
      corners += n == 3;
    }
    EXPECT_EQ(corners, 8);
    HexOptions opt;
    Box box{{-1, -1, -1}, {sx + 1, sy + 1, sz + 1}};
    const HexResult r = mesh_hex(s, Fields::constant(h, box, 3), opt);
    EXPECT_EQ(r.stats.changed_quads, 0u);
    EXPECT_EQ(r.mesh.quads.size(), s.quads.size());
    QualityOptions qo;
    const QualityReport q = check_mesh(r.mesh, qo);
    EXPECT_TRUE(q.valid);
    EXPECT_GT(q.scaled_jacobian.min, 0.3);
    EXPECT_NEAR(q.measure, enclosed(s), 1e-9 * enclosed(s));
    if (!std::getenv("ILA_KEEP_CAD_SURFACE")) std::filesystem::remove(path);
  }
}

// Random CAD polycubes: a block with 1-3 boxes cut out of it or added to it at random places
// (some cut through a side, some inside: cavities), turned about a random axis. Every face must
// be meshed on the solid's one grid and the grid fill must fill it with boxes: scaled Jacobian
// 1, every quad kept, the CAD volume exactly (6 trials; ILA_CAD_SURFACE_TRIALS=N runs N).
TEST(CadSurface, RandomPolycubesAreMeshedOnOneGrid) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const char* more = std::getenv("ILA_CAD_SURFACE_TRIALS");
  const int trials = more ? std::atoi(more) : 6;
  auto s = [](double x) { return std::to_string(x); };
  for (int trial = 0; trial < trials; ++trial) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("ila_cad_polycube_" + std::to_string(trial) + ".geo");
    const double lx = 2 + 2 * u(rng), ly = 1.5 + 1.5 * u(rng), lz = 1 + u(rng);
    std::string geo = "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, " + s(lx) + ", " + s(ly) +
                      ", " + s(lz) + "};\n";
    const int boxes = 1 + trial % 3;
    std::string tools;
    for (int b = 0; b < boxes; ++b) {
      // Inside the block (cavity or pocket) or across its side (notch), 0.3-0.6 of each side.
      const double sx = (0.3 + 0.3 * u(rng)) * lx, sy = (0.3 + 0.3 * u(rng)) * ly,
                   sz = (0.3 + 0.3 * u(rng)) * lz;
      const double x = (0.05 + 0.5 * u(rng)) * lx - (b == 1 ? 0.3 * lx : 0),
                   y = (0.05 + (0.9 - sy / ly) * u(rng)) * ly, z = (0.05 + 0.3 * u(rng)) * lz;
      geo += "Box(" + std::to_string(b + 2) + ") = {" + s(x) + ", " + s(y) + ", " + s(z) + ", " +
             s(sx) + ", " + s(sy) + ", " + s(sz) + "};\n";
      tools += (b ? ", " : "") + std::to_string(b + 2);
    }
    geo += "BooleanDifference(10) = { Volume{1}; Delete; }{ Volume{" + tools + "}; Delete; };\n";
    geo += "Rotate {{" + s(u(rng)) + ", " + s(u(rng)) + ", 1}, {0, 0, 0}, " + s(3 * u(rng)) +
           "} { Volume{10}; }\n";
    std::ofstream(path) << geo;
    const double h = 0.2 + 0.1 * u(rng);
    SCOPED_TRACE(path.string() + " at size " + std::to_string(h) + ":\n" + geo);
    const CadSurface cs = read_cad_surface(
        path.string(), [h](Vec3, Vec3) { return SizeFunction3([h](Vec3) { return h; }); });
    ASSERT_GT(cs.cad_volume, 0);
    CadRemesh st;
    const Mesh surface = cad_quad_surface(
        cs, [](const CadPlanarFace& pf) { return Fields::from_boundary(pf.boundary, {}); }, {},
        &st);
    EXPECT_EQ(st.grid_faces, cs.faces);
    EXPECT_EQ(surface.quads.size() % 2, 0u);
    Box box{{-10, -10, -10}, {10, 10, 10}};
    const HexResult r = mesh_hex(surface, Fields::constant(h, box, 3), HexOptions{});
    EXPECT_EQ(r.stats.changed_quads, 0u);
    EXPECT_EQ(r.mesh.quads.size(), surface.quads.size());
    const QualityReport q = check_mesh(r.mesh, QualityOptions{});
    EXPECT_TRUE(q.valid);
    EXPECT_GT(q.scaled_jacobian.min, 1 - 1e-9) << r.stats.strategy;
    EXPECT_NEAR(q.measure, cs.cad_volume, 1e-9 * cs.cad_volume);
    EXPECT_NEAR(enclosed(surface), cs.cad_volume, 1e-9 * cs.cad_volume);
    if (!std::getenv("ILA_KEEP_CAD_SURFACE")) std::filesystem::remove(path);
  }
}

// Random fragments of 2-4 overlapping boxes (several volumes sharing faces, as a multi-material
// block): each volume's surface on the model's one grid and filled, the volumes joining
// conformingly (every shared face the same quads from both sides), the CAD volume exactly.
// A fragment whose surface is not manifold (boxes touching along an edge) is refused cleanly.
// 6 trials; ILA_CAD_SURFACE_TRIALS=N runs N.
TEST(CadSurface, RandomPolycubeFragmentsShareOneGrid) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const char* more = std::getenv("ILA_CAD_SURFACE_TRIALS");
  const int trials = more ? std::atoi(more) : 6;
  auto s = [](double x) { return std::to_string(x); };
  int filled = 0;
  // A quad by its sorted corner coordinates: the same face from either volume.
  auto key = [](const Mesh& m, const std::array<Index, 4>& f) {
    std::array<std::array<double, 3>, 4> c;
    for (int i = 0; i < 4; ++i) {
      const Vec3 p = m.nodes[f[std::size_t(i)]];
      c[std::size_t(i)] = {p.x, p.y, p.z};
    }
    std::sort(c.begin(), c.end());
    return c;
  };
  const int hex_faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                               {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (int trial = 0; trial < trials; ++trial) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("ila_cad_fragments_" + std::to_string(trial) + ".geo");
    std::string geo = "SetFactory(\"OpenCASCADE\");\n";
    const int boxes = 2 + trial % 3;
    std::string list;
    for (int b = 0; b < boxes; ++b) {
      geo += "Box(" + std::to_string(b + 1) + ") = {" + s(1.5 * u(rng)) + ", " + s(1.5 * u(rng)) +
             ", " + s(u(rng)) + ", " + s(1 + 1.5 * u(rng)) + ", " + s(1 + 1.5 * u(rng)) + ", " +
             s(0.6 + u(rng)) + "};\n";
      list += (b ? ", " : "") + std::to_string(b + 1);
    }
    geo += "BooleanFragments{ Volume{" + list + "}; Delete; }{}\n";
    std::ofstream(path) << geo;
    SCOPED_TRACE(path.string() + ":\n" + geo);
    const CadSurface cs = read_cad_surface(
        path.string(), [](Vec3, Vec3) { return SizeFunction3([](Vec3) { return 0.2; }); });
    ASSERT_GT(cs.cad_volume, 0);
    const std::vector<Mesh> v = cad_polycube_volumes(cs, nullptr);
    if (v.empty()) continue;  // a fragment not manifold: refused
    ASSERT_EQ(v.size(), cs.volumes.size());
    ++filled;
    Box box{{-10, -10, -10}, {10, 10, 10}};
    double volume = 0;
    std::map<std::array<std::array<double, 3>, 4>, int> faces;  // hex faces of every volume
    std::map<std::array<std::array<double, 3>, 4>, int> quads;  // quads of every surface
    for (const Mesh& m : v) {
      const HexResult r = mesh_hex(m, Fields::constant(0.2, box, 3), HexOptions{});
      EXPECT_EQ(r.stats.changed_quads, 0u);
      const QualityReport q = check_mesh(r.mesh, QualityOptions{});
      EXPECT_TRUE(q.valid);
      EXPECT_GT(q.scaled_jacobian.min, 1 - 1e-9) << r.stats.strategy;
      volume += q.measure;
      for (const Hex& h : r.mesh.hexes)
        for (const auto& f : hex_faces)
          ++faces[key(r.mesh, {h[std::size_t(f[0])], h[std::size_t(f[1])], h[std::size_t(f[2])],
                               h[std::size_t(f[3])]})];
      for (const Quad& sq : m.quads) ++quads[key(m, sq)];
    }
    EXPECT_NEAR(volume, cs.cad_volume, 1e-9 * cs.cad_volume);
    // Conforming: the boundary faces of all volumes' hexes are exactly the model's skin (each
    // interface face is met twice, once from each side).
    std::size_t once = 0;
    for (const auto& [k, n] : faces) {
      EXPECT_LE(n, 2);
      once += n == 1;
    }
    std::size_t skin = 0;
    for (const auto& [k, n] : quads) skin += n == 1;
    EXPECT_EQ(once, skin);
    if (!std::getenv("ILA_KEEP_CAD_SURFACE")) std::filesystem::remove(path);
  }
  EXPECT_GE(filled, trials / 2);
  std::printf("  %d of %d fragment models filled\n", filled, trials);
}
