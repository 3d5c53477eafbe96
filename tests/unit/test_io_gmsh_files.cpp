// Readers on files made by Gmsh (committed fixtures from tests/data/io/*.geo), on binary files of
// both byte orders, and on binary VTK / VTU files written by meshio from those fixtures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>

#include "io/format_detail.hpp"
#include "test_io_util.hpp"

using namespace ila;
using namespace ila::test;

namespace {

/// Append a binary value, byte-swapped when `swap`.
template <class T>
void bin(std::string& out, T v, bool swap) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

/// A binary MSH 2.2 file of a quad mesh (physical = elementary = tag), native or swapped order.
std::string binary_msh22(const Mesh& m, bool swap) {
  std::string s = "$MeshFormat\n2.2 1 8\n";
  bin<int>(s, 1, swap);
  s += "\n$EndMeshFormat\n$Nodes\n" + std::to_string(m.nodes.size()) + "\n";
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    bin<int>(s, static_cast<int>(i) + 1, swap);
    for (double c : {m.nodes[i].x, m.nodes[i].y, m.nodes[i].z}) bin<double>(s, c, swap);
  }
  s += "\n$EndNodes\n$Elements\n" + std::to_string(m.quads.size()) + "\n";
  for (std::size_t e = 0; e < m.quads.size(); ++e) {  // one header per element: blocks of 1
    for (int h : {3, 1, 2}) bin<int>(s, h, swap);
    bin<int>(s, static_cast<int>(e) + 1, swap);
    bin<int>(s, m.quad_tags[e], swap);
    bin<int>(s, m.quad_tags[e], swap);
    for (Index v : m.quads[e]) bin<int>(s, v + 1, swap);
  }
  s += "\n$EndElements\n";
  return s;
}

/// A binary MSH 4.1 file of a quad mesh: one surface entity per tag, nodes in one block.
std::string binary_msh41(const Mesh& m, bool swap) {
  std::set<int> tags(m.quad_tags.begin(), m.quad_tags.end());
  std::string s = "$MeshFormat\n4.1 1 8\n";
  bin<int>(s, 1, swap);
  s += "\n$EndMeshFormat\n$Entities\n";
  for (std::size_t n : {std::size_t{0}, std::size_t{0}, tags.size(), std::size_t{0}})
    bin<std::uint64_t>(s, n, swap);
  for (int t : tags) {
    bin<int>(s, t, swap);
    for (int k = 0; k < 6; ++k) bin<double>(s, 0.0, swap);
    bin<std::uint64_t>(s, 1, swap);
    bin<int>(s, t, swap);
    bin<std::uint64_t>(s, 0, swap);
  }
  s += "\n$EndEntities\n$Nodes\n";
  for (std::uint64_t v : {std::uint64_t{1}, std::uint64_t{m.nodes.size()}, std::uint64_t{1},
                          std::uint64_t{m.nodes.size()}})
    bin<std::uint64_t>(s, v, swap);
  for (int v : {2, *tags.begin(), 0}) bin<int>(s, v, swap);
  bin<std::uint64_t>(s, m.nodes.size(), swap);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) bin<std::uint64_t>(s, i + 1, swap);
  for (const Vec3& p : m.nodes)
    for (double c : {p.x, p.y, p.z}) bin<double>(s, c, swap);
  s += "\n$EndNodes\n$Elements\n";
  for (std::uint64_t v : {std::uint64_t{tags.size()}, std::uint64_t{m.quads.size()},
                          std::uint64_t{1}, std::uint64_t{m.quads.size()}})
    bin<std::uint64_t>(s, v, swap);
  for (int t : tags) {
    std::vector<std::size_t> mine;
    for (std::size_t e = 0; e < m.quads.size(); ++e)
      if (m.quad_tags[e] == t) mine.push_back(e);
    for (int v : {2, t, 3}) bin<int>(s, v, swap);
    bin<std::uint64_t>(s, mine.size(), swap);
    for (std::size_t e : mine) {
      bin<std::uint64_t>(s, e + 1, swap);
      for (Index v : m.quads[e]) bin<std::uint64_t>(s, static_cast<std::uint64_t>(v) + 1, swap);
    }
  }
  s += "\n$EndElements\n";
  return s;
}

double quad_area(const Mesh& m, const Quad& q) {
  double a = 0;
  for (int i = 0; i < 4; ++i) a += cross(xy(m.nodes[q[i]]), xy(m.nodes[q[(i + 1) % 4]]));
  return 0.5 * a;
}

}  // namespace

TEST(IoGmshFiles, SquareInEveryGmshVariantReadsTheSame) {
  Mesh ref = read_mesh(fixture("square_41.msh"));
  EXPECT_EQ(ref.kind, MeshKind::Planar);
  EXPECT_EQ(ref.nodes.size(), 25u);
  EXPECT_EQ(ref.quads.size(), 16u);
  EXPECT_EQ(ref.segs.size(), 16u);
  EXPECT_TRUE(
      std::all_of(ref.quad_tags.begin(), ref.quad_tags.end(), [](int t) { return t == 20; }));
  EXPECT_EQ(std::set<int>(ref.seg_tags.begin(), ref.seg_tags.end()),
            (std::set<int>{11, 12, 13, 14}));
  EXPECT_EQ(ref.names.at({1, 11}), "bottom");
  EXPECT_EQ(ref.names.at({2, 20}), "plate");
  double area = 0;
  for (const Quad& q : ref.quads) area += quad_area(ref, q);
  EXPECT_NEAR(area, 1.0, 1e-12);
  for (const char* f : {"square_22.msh", "square_41_bin.msh", "square_22_bin.msh"}) {
    SCOPED_TRACE(f);
    expect_same(ref, read_mesh(fixture(f)), true, true, 1e-15);
  }
}

TEST(IoGmshFiles, ExtrudedHexBoxInEveryVariantReadsTheSame) {
  Mesh ref = read_mesh(fixture("box_41_bin.msh"));
  EXPECT_EQ(ref.kind, MeshKind::Volume);
  EXPECT_EQ(ref.nodes.size(), 48u);
  EXPECT_EQ(ref.hexes.size(), 18u);
  EXPECT_EQ(ref.quads.size(), 42u);
  EXPECT_EQ(std::count(ref.quad_tags.begin(), ref.quad_tags.end(), 1), 9);
  EXPECT_EQ(std::count(ref.quad_tags.begin(), ref.quad_tags.end(), 2), 9);
  EXPECT_EQ(std::count(ref.quad_tags.begin(), ref.quad_tags.end(), 3), 24);
  EXPECT_EQ(ref.names.at({3, 10}), "solid");
  expect_same(ref, read_mesh(fixture("box_22_bin.msh")));  // binary: bit for bit
  for (const char* f : {"box_41.msh"}) {
    SCOPED_TRACE(f);
    expect_same(ref, read_mesh(fixture(f)), true, true, 1e-15);
  }
}

TEST(IoGmshFiles, ParametricNodesAreRead) {
  Mesh ref = read_mesh(fixture("square_41.msh"));
  for (const char* f : {"square_41_param.msh", "square_22_param.msh"}) {
    SCOPED_TRACE(f);
    expect_same(ref, read_mesh(fixture(f)), true, true, 1e-15);
  }
}

TEST(IoGmshFiles, SecondOrderMeshIsRejected) {
  std::string msg = error_of([] { read_mesh(fixture("square_o2.msh")); });
  EXPECT_NE(msg.find("contains 16 3-node lines and 16 8-node quadrangles; ilamesh needs all-quad"),
            std::string::npos)
      << msg;
}

TEST(IoGmshFiles, TriangleMeshIsRejectedWithACount) {
  std::string msg = error_of([] { read_mesh(fixture("tri_41.msh")); });
  EXPECT_NE(msg.find("tri_41.msh: contains "), std::string::npos) << msg;
  EXPECT_NE(msg.find(" triangles; ilamesh needs all-quad or all-hex"), std::string::npos) << msg;
}

TEST(IoGmshFiles, BinaryFilesOfBothByteOrders) {
  ScratchDir dir;
  Mesh m = cube_surface();
  for (bool swap : {false, true}) {
    SCOPED_TRACE(swap ? "swapped" : "native");
    put(dir.file("b22.msh"), binary_msh22(m, swap));
    expect_same(m, read_mesh(dir.file("b22.msh")), false);
    put(dir.file("b41.msh"), binary_msh41(m, swap));
    expect_same(m, read_mesh(dir.file("b41.msh")), false);
  }
}

TEST(IoGmshFiles, BadByteOrderMarkerIsRejected) {
  ScratchDir dir;
  std::string s = binary_msh22(cube_surface(), false);
  std::size_t at = s.find("8\n") + 2;
  s[at] = 7;  // the "1" int becomes 7
  put(dir.file("m.msh"), s);
  std::string msg = error_of([&] { read_mesh(dir.file("m.msh")); });
  EXPECT_NE(msg.find("bad byte-order marker"), std::string::npos) << msg;
}

TEST(IoMeshioFiles, BinaryVtkAndVtuFromMeshio) {
  for (const char* f : {"box_meshio_42_bin.vtk", "box_meshio_raw_bin.vtu", "box_meshio_zlib.vtu",
                        "box_appended_raw.vtu", "box_appended_zlib.vtu"}) {
    SCOPED_TRACE(f);
    Mesh m = read_mesh(fixture(f));
    EXPECT_EQ(m.kind, MeshKind::Volume);
    EXPECT_EQ(m.nodes.size(), 48u);
    EXPECT_EQ(m.hexes.size(), 18u);
    EXPECT_EQ(m.quads.size(), 42u);
    EXPECT_EQ(std::count(m.quad_tags.begin(), m.quad_tags.end(), 3), 24);  // gmsh:physical
    EXPECT_EQ(std::count(m.hex_tags.begin(), m.hex_tags.end(), 10), 18);
    double volume = 0;
    for (const Hex& h : m.hexes) volume += ila::io::hex_volume(m, h);
    EXPECT_NEAR(volume, 0.5, 1e-12);
  }
  Mesh sq = read_mesh(fixture("square_meshio_51_bin.vtk"));
  EXPECT_EQ(sq.kind, MeshKind::Planar);
  EXPECT_EQ(sq.quads.size(), 16u);
  EXPECT_EQ(sq.segs.size(), 16u);
  EXPECT_EQ(std::set<int>(sq.seg_tags.begin(), sq.seg_tags.end()), (std::set<int>{11, 12, 13, 14}));
}
