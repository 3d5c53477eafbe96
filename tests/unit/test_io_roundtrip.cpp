// Round trips through every writable/readable format pair: nodes, connectivity, orientation and
// tags must survive unchanged; orientation is made consistent on write.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "ila/quality.hpp"
#include "test_io_util.hpp"

using namespace ila;
using namespace ila::test;

namespace {

/// Write with one extension, read back.
Mesh through(const Mesh& m, const ScratchDir& dir, const std::string& name, WriteOptions o = {}) {
  write_mesh(m, dir.file(name), o);
  return read_mesh(dir.file(name));
}

}  // namespace

TEST(IoRoundTrip, PlanarThroughMshVtkVtu) {
  ScratchDir dir;
  Mesh m = planar_grid();
  for (const char* name : {"a.msh", "b.vtk", "c.vtu"}) {
    SCOPED_TRACE(name);
    bool keeps_names = std::string(name).find(".msh") != std::string::npos;
    expect_same(m, through(m, dir, name), keeps_names);
  }
  WriteOptions v22;
  v22.msh_version = 22;
  expect_same(m, through(m, dir, "d.msh", v22));
  expect_same(m, through(m, dir, "e.msh22"));
  EXPECT_NE(get(dir.file("d.msh")).find("\n2.2 0 8\n"), std::string::npos);
  EXPECT_NE(get(dir.file("a.msh")).find("\n4.1 0 8\n"), std::string::npos);
}

TEST(IoRoundTrip, ChainOfAllVolumeFormatsKeepsEverything) {
  ScratchDir dir;
  Mesh m = hex_pair();
  Mesh a = through(m, dir, "a.msh");
  expect_same(m, a);
  WriteOptions v22;
  v22.msh_version = 22;
  Mesh b = through(a, dir, "b.msh", v22);
  expect_same(m, b);
  Mesh c = through(b, dir, "c.vtk");
  expect_same(m, c, false);
  Mesh d = through(c, dir, "d.vtu");
  expect_same(m, d, false);
  Mesh e = through(d, dir, "e.msh");
  expect_same(m, e, false);
}

TEST(IoRoundTrip, SurfaceThroughObjOffAndMsh) {
  ScratchDir dir;
  Mesh m = cube_surface();
  expect_same(m, through(m, dir, "s.msh"));
  expect_same(m, through(m, dir, "s.vtu"));
  expect_same(m, through(m, dir, "s.vtk"));
  expect_same(m, through(m, dir, "s.obj"), false);
  Mesh off = through(m, dir, "s.off");
  Mesh untagged = m;
  std::fill(untagged.quad_tags.begin(), untagged.quad_tags.end(), 0);
  expect_same(untagged, off, false);
}

TEST(IoRoundTrip, PlanarThroughObjKeepsSegmentsAndTags) {
  ScratchDir dir;
  Mesh m = planar_grid();
  Mesh back = through(m, dir, "p.obj");
  // OBJ writes all quads, then all lines: the blocks and their tags come back in order.
  expect_same(m, back, false);
}

TEST(IoRoundTrip, UntaggedMeshStaysUntagged) {
  ScratchDir dir;
  Mesh m = cube_surface();
  std::fill(m.quad_tags.begin(), m.quad_tags.end(), 0);
  for (const char* name : {"u.msh", "u.msh22", "u.vtk", "u.vtu", "u.obj", "u.off"}) {
    SCOPED_TRACE(name);
    expect_same(m, through(m, dir, name));
  }
  EXPECT_EQ(get(dir.file("u.msh")).find("$PhysicalNames"), std::string::npos);
}

TEST(IoRoundTrip, CoordinatesSurviveExactly) {
  ScratchDir dir;
  Mesh m = cube_surface();
  m.nodes[3] = {0.1 + 1e-17, 1.0 / 3.0, 123456789.123456789};
  m.nodes[5] = {-1e-300, 2.5e-7, 1e15};
  for (const char* name : {"x.msh", "x.msh22", "x.vtk", "x.vtu", "x.obj", "x.off"}) {
    SCOPED_TRACE(name);
    Mesh back = through(m, dir, name);
    EXPECT_EQ(back.nodes, m.nodes);
  }
}

TEST(IoOrientation, PlanarQuadsBecomeCounterClockwise) {
  ScratchDir dir;
  Mesh m = planar_grid();
  Mesh flipped = m;
  for (std::size_t i = 0; i < flipped.quads.size(); i += 2)
    std::swap(flipped.quads[i][1], flipped.quads[i][3]);
  for (const char* name : {"o.msh", "o.vtk", "o.vtu", "o.obj", "o.off"}) {
    SCOPED_TRACE(name);
    Mesh back = through(flipped, dir, name);
    EXPECT_EQ(back.quads, m.quads);
  }
}

TEST(IoOrientation, BoundarySegmentsGetTheDomainOnTheirLeft) {
  ScratchDir dir;
  Mesh m = planar_grid();
  Mesh bad = m;
  std::swap(bad.segs[0][0], bad.segs[0][1]);
  std::swap(bad.segs[3][0], bad.segs[3][1]);
  EXPECT_EQ(through(bad, dir, "s.msh").segs, m.segs);
}

TEST(IoOrientation, SurfaceGetsConsistentOutwardNormals) {
  ScratchDir dir;
  Mesh m = cube_surface();
  Mesh inward = m;
  for (Quad& q : inward.quads) std::swap(q[1], q[3]);
  EXPECT_EQ(through(inward, dir, "in.obj").quads, m.quads);
  Mesh mixed = m;
  std::swap(mixed.quads[0][1], mixed.quads[0][3]);
  std::swap(mixed.quads[3][1], mixed.quads[3][3]);
  EXPECT_EQ(through(mixed, dir, "mixed.vtu").quads, m.quads);
  Mesh open = m;  // an open surface is made consistent, with the first quad's orientation
  open.quads.pop_back();
  open.quad_tags.pop_back();
  Mesh open_bad = open;
  std::swap(open_bad.quads[2][1], open_bad.quads[2][3]);
  EXPECT_EQ(through(open_bad, dir, "open.off").quads, open.quads);
}

TEST(IoOrientation, ACavityShellFacesIntoTheCavity) {
  // A cube with a cube cavity: the outer shell encloses a positive volume, the cavity's shell
  // (normals into the cavity, away from the solid) a negative one. The writer keeps that, and
  // turns a cavity given the other way round. Before, every closed shell was turned positive,
  // so `ila extrude-surface --revolve-axis` of a holed profile wrote its cavity inside out.
  ScratchDir dir;
  const Mesh outer = cube_surface();
  Mesh m = outer;
  const Index off = Index(m.nodes.size());
  for (const Vec3& x : outer.nodes) m.nodes.push_back(Vec3{0.25, 0.25, 0.25} + 0.5 * x);
  for (Quad q : outer.quads) {
    for (Index& v : q) v += off;
    std::swap(q[1], q[3]);  // into the cavity
    m.quads.push_back(q);
    m.quad_tags.push_back(2);
  }
  auto volumes = [](const Mesh& s) {
    const std::size_t half = s.quads.size() / 2;
    const std::vector<Quad> a(s.quads.begin(), s.quads.begin() + long(half)),
        b(s.quads.begin() + long(half), s.quads.end());
    return std::pair{enclosed_volume(s.nodes, a), enclosed_volume(s.nodes, b)};
  };
  ASSERT_GT(volumes(m).first, 0);
  ASSERT_LT(volumes(m).second, 0);
  for (const char* name : {"cavity.obj", "cavity.vtu", "cavity.msh"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(through(m, dir, name).quads, m.quads);
    Mesh wrong = m;  // the cavity's shell facing into the solid
    for (std::size_t f = outer.quads.size(); f < wrong.quads.size(); ++f)
      std::swap(wrong.quads[f][1], wrong.quads[f][3]);
    EXPECT_EQ(through(wrong, dir, name).quads, m.quads);
  }
}

TEST(IoOrientation, InvertedHexesAndInwardFacesAreFlipped) {
  ScratchDir dir;
  Mesh m = hex_pair();
  Mesh bad = m;
  Hex& h = bad.hexes[1];
  h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
  for (std::size_t i = 0; i < bad.quads.size(); i += 3) std::swap(bad.quads[i][1], bad.quads[i][3]);
  Mesh back = through(bad, dir, "h.msh");
  EXPECT_EQ(back.hexes, m.hexes);
  EXPECT_EQ(back.quads, m.quads);
}

TEST(IoKind, DetectedFromElementsAndZ) {
  ScratchDir dir;
  Mesh p = planar_grid();
  p.kind = MeshKind::Surface;  // the file decides, not the writer's kind
  EXPECT_EQ(through(p, dir, "k.vtu").kind, MeshKind::Planar);
  Mesh tiny = planar_grid();
  tiny.nodes[4].z = 1e-14;  // |z| tiny relative to the size: still planar, snapped to 0
  Mesh back = through(tiny, dir, "t.vtk");
  EXPECT_EQ(back.kind, MeshKind::Planar);
  EXPECT_EQ(back.nodes[4].z, 0.0);
  EXPECT_EQ(through(cube_surface(), dir, "s.vtu").kind, MeshKind::Surface);
  EXPECT_EQ(through(hex_pair(), dir, "v.vtu").kind, MeshKind::Volume);
}

// The Abaqus deck read back by a tiny parser: nodes, element connectivity and element sets.
TEST(IoAbaqus, DeckHoldsNodesElementsAndSets) {
  ScratchDir dir;
  Mesh m = hex_pair();
  write_mesh(m, dir.file("h.inp"));
  std::istringstream in(get(dir.file("h.inp")));
  std::string line, section, set;
  std::vector<Vec3> nodes;
  std::vector<std::vector<Index>> elems;
  std::map<std::string, std::vector<int>> sets;
  std::string type;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '*') {
      std::string head = line.substr(0, line.find(','));
      section = head;
      if (head == "*ELEMENT") type = line.substr(line.find("TYPE=") + 5, 4);
      if (head == "*ELSET" || head == "*NSET") set = line.substr(line.find('=') + 1);
      continue;
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream f(line);
    if (section == "*NODE") {
      int id;
      Vec3 p;
      f >> id >> p.x >> p.y >> p.z;
      EXPECT_EQ(id, static_cast<int>(nodes.size()) + 1);
      nodes.push_back(p);
    } else if (section == "*ELEMENT") {
      int id, v;
      f >> id;
      std::vector<Index> e;
      while (f >> v) e.push_back(v - 1);
      elems.push_back(e);
    } else if (section == "*ELSET" || section == "*NSET") {
      int v;
      while (f >> v) sets[section + ":" + set].push_back(v);
    }
  }
  EXPECT_EQ(type, "C3D8");
  EXPECT_EQ(nodes, m.nodes);
  ASSERT_EQ(elems.size(), 2u);
  for (int e = 0; e < 2; ++e)
    EXPECT_EQ(elems[e], std::vector<Index>(m.hexes[e].begin(), m.hexes[e].end()));
  EXPECT_EQ(sets["*ELSET:solid"], (std::vector<int>{1, 2}));
  EXPECT_EQ(sets["*NSET:N_inlet"], (std::vector<int>{1, 4, 7, 10}));
  EXPECT_EQ(sets["*ELSET:E_inlet_S6"], (std::vector<int>{1}));  // x = 0 face of hex 1 is S6
  std::string text = get(dir.file("h.inp"));
  EXPECT_NE(text.find("*SURFACE, NAME=SURF_inlet, TYPE=ELEMENT"), std::string::npos);
}

TEST(IoAbaqus, PlanarUsesCps4AndSurfaceS4) {
  ScratchDir dir;
  write_mesh(planar_grid(), dir.file("p.inp"));
  write_mesh(cube_surface(), dir.file("s.inp"));
  EXPECT_NE(get(dir.file("p.inp")).find("TYPE=CPS4"), std::string::npos);
  EXPECT_NE(get(dir.file("p.inp")).find("*NSET, NSET=N_bottom"), std::string::npos);
  EXPECT_NE(get(dir.file("s.inp")).find("TYPE=S4"), std::string::npos);
}

TEST(IoWrite, AtomicWriteReplacesAndLeavesNoTemporary) {
  ScratchDir dir;
  std::string f = dir.file("out.txt");
  write_file_atomic(f, "first");
  write_file_atomic(f, "second");
  EXPECT_EQ(get(f), "second");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  std::string msg = error_of([&] { write_file_atomic(dir.file("missing/out.txt"), "x"); });
  EXPECT_NE(msg.find("missing/out.txt: cannot write"), std::string::npos) << msg;
}

TEST(IoWrite, FailedWriteKeepsTheOldFile) {
  ScratchDir dir;
  std::string f = dir.file("m.obj");
  write_mesh(cube_surface(), f);
  std::string before = get(f);
  std::string msg = error_of([&] { write_mesh(hex_pair(), f); });  // OBJ cannot hold hexes
  EXPECT_NE(msg.find("OBJ holds quad surfaces"), std::string::npos) << msg;
  EXPECT_EQ(get(f), before);
}

TEST(IoWrite, RejectsBadMeshesAndOptions) {
  ScratchDir dir;
  Mesh m = cube_surface();
  m.quads[2][1] = 99;
  EXPECT_NE(error_of([&] { write_mesh(m, dir.file("b.msh")); }).find("refers to node 99"),
            std::string::npos);
  WriteOptions o;
  o.msh_version = 30;
  EXPECT_NE(error_of([&] { write_mesh(cube_surface(), dir.file("b.msh"), o); }).find("version 30"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              write_mesh(cube_surface(), dir.file("b.stl"));
            }).find("unknown mesh extension '.stl'"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("b.msh")));
}
