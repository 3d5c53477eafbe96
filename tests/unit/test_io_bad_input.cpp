// Every reader on bad input: one InputError line naming the file and the problem, never a crash
// (prefix sweeps and random byte mutations of valid files only ever give InputError).
#include <gtest/gtest.h>

#include <random>

#include "test_io_util.hpp"

using namespace ila;
using namespace ila::test;

namespace {

/// The message of reading `text` saved as `name`; expects an InputError that names the file and
/// holds one line.
std::string read_error(const ScratchDir& dir, const std::string& name, const std::string& text) {
  std::string path = dir.file(name);
  put(path, text);
  std::string msg = error_of([&] { read_mesh(path); });
  EXPECT_FALSE(msg.empty()) << name << " was accepted";
  EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  return msg;
}

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

const char* kMsh22 =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
    "$EndNodes\n$Elements\n1\n1 3 2 1 1 1 2 3 4\n$EndElements\n";

const char* kVtk =
    "# vtk DataFile Version 4.2\nq\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
    "0 0 0 1 0 0 1 1 0 0 1 0\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n9\n";

const char* kVtu =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>"
    "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\"><Points><DataArray type=\"Float64\" "
    "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 1 1 0 0 1 0</DataArray></Points>"
    "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">9</DataArray></Cells>"
    "</Piece></UnstructuredGrid></VTKFile>\n";

const char* kObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
const char* kOff = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";

/// Replace the first occurrence of `from` in `s` by `to`.
std::string with(std::string s, const std::string& from, const std::string& to) {
  std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST(IoBadInput, TheSmallValidFilesAreAccepted) {
  ScratchDir dir;
  for (auto [name, text] : {std::pair{"a.msh", kMsh22},
                            {"a.vtk", kVtk},
                            {"a.vtu", kVtu},
                            {"a.obj", kObj},
                            {"a.off", kOff}}) {
    put(dir.file(name), text);
    Mesh m = read_mesh(dir.file(name));
    EXPECT_EQ(m.quads.size(), 1u) << name;
    EXPECT_EQ(m.kind, MeshKind::Planar) << name;
  }
}

TEST(IoBadInput, MissingEmptyAndUnknown) {
  ScratchDir dir;
  std::string msg = error_of([&] { read_mesh(dir.file("nope.msh")); });
  EXPECT_HAS(msg, "nope.msh: cannot open: No such file or directory");
  for (const char* name : {"e.msh", "e.vtk", "e.vtu", "e.obj", "e.off"})
    EXPECT_HAS(read_error(dir, name, " \n\n"), "empty file");
  EXPECT_HAS(read_error(dir, "m.stl", "solid"), "unknown mesh extension '.stl'");
  EXPECT_HAS(read_error(dir, "m.inp", "*HEADING"), "Abaqus .inp is written, not read");
  EXPECT_HAS(error_of([&] { read_mesh(dir.path().string()); }), "is a directory");
}

TEST(IoBadInput, Garbage) {
  ScratchDir dir;
  std::string junk = "\x7f\x45\x4c\x46\x02\x01 garbage \xff\xfe";
  EXPECT_HAS(read_error(dir, "g.msh", junk), "not a Gmsh MSH file");
  EXPECT_HAS(read_error(dir, "g.vtk", junk), "not a VTK legacy file");
  EXPECT_HAS(read_error(dir, "g.vtu", junk), "not a VTK XML file");
  EXPECT_HAS(read_error(dir, "g.obj", junk), "unsupported OBJ statement");
  EXPECT_HAS(read_error(dir, "g.off", junk), "not an OFF file");
  EXPECT_HAS(read_error(dir, "g2.msh", with(kMsh22, "1 1 0\n4", "1 x 0\n4")),
             "expected a number for node coordinate, found 'x' (line 8)");
}

TEST(IoBadInput, WrongExtensionForContent) {
  ScratchDir dir;
  EXPECT_HAS(read_error(dir, "w.vtk", kMsh22),
             "content is Gmsh MSH, not VTK legacy (wrong extension?)");
  EXPECT_HAS(read_error(dir, "w.msh", kVtk), "content is VTK legacy, not Gmsh MSH");
  EXPECT_HAS(read_error(dir, "w.obj", kVtu), "content is VTK XML");
  EXPECT_HAS(read_error(dir, "w.vtu", kOff), "content is OFF");
}

TEST(IoBadInput, Truncated) {
  ScratchDir dir;
  std::string msh(kMsh22);
  EXPECT_HAS(read_error(dir, "t.msh", msh.substr(0, msh.find("3 1 1 0"))), "truncated file");
  std::string vtk(kVtk);
  EXPECT_HAS(read_error(dir, "t.vtk", vtk.substr(0, vtk.find("1 1 0"))), "truncated file");
  std::string off(kOff);
  EXPECT_HAS(read_error(dir, "t.off", off.substr(0, off.find("4 0 1"))), "truncated file");
  EXPECT_HAS(read_error(dir, "t2.msh", msh.substr(0, msh.find("$Elements"))), "no $Elements");
}

TEST(IoBadInput, NonFiniteCoordinates) {
  ScratchDir dir;
  EXPECT_HAS(read_error(dir, "n.msh", with(kMsh22, "2 1 0 0", "2 nan 0 0")),
             "NaN or infinite node coordinate 'nan'");
  EXPECT_HAS(read_error(dir, "n.vtk", with(kVtk, "1 1 0 0 1 0", "1 inf 0 0 1 0")),
             "NaN or infinite");
  EXPECT_HAS(read_error(dir, "n.vtu", with(kVtu, "1 1 0 0 1 0", "1 NaN 0 0 1 0")),
             "NaN or infinite");
  EXPECT_HAS(read_error(dir, "n.obj", with(kObj, "v 1 1 0", "v 1 -inf 0")), "NaN or infinite");
  EXPECT_HAS(read_error(dir, "n.off", with(kOff, "1 1 0", "1 1 1e999")), "out of range");
}

TEST(IoBadInput, NodeIndexOutOfRange) {
  ScratchDir dir;
  EXPECT_HAS(read_error(dir, "i.msh", with(kMsh22, "1 2 3 4\n$End", "1 2 3 9\n$End")),
             "element 1 refers to node 9, which does not exist");
  EXPECT_HAS(read_error(dir, "i.vtk", with(kVtk, "4 0 1 2 3", "4 0 1 2 4")),
             "cell 0 refers to point 4 of 4");
  EXPECT_HAS(read_error(dir, "i.vtu", with(kVtu, ">0 1 2 3<", ">0 1 2 7<")),
             "cell 0 refers to point 7 of 4");
  EXPECT_HAS(read_error(dir, "i.obj", with(kObj, "f 1 2 3 4", "f 1 2 3 5")),
             "vertex reference 5 out of range (4 vertices defined so far)");
  EXPECT_HAS(read_error(dir, "i.off", with(kOff, "4 0 1 2 3", "4 0 1 2 -1")),
             "face 0 refers to vertex -1 of 4");
}

TEST(IoBadInput, UnsupportedElements) {
  ScratchDir dir;
  std::string tri =
      with(with(kMsh22, "1\n1 3 2 1 1 1 2 3 4", "2\n1 2 2 1 1 1 2 3\n2 4 2 1 1 1 2 3 4"), "", "");
  EXPECT_HAS(read_error(dir, "u.msh", tri),
             "contains 1 tetrahedra and 1 triangles; ilamesh needs all-quad or all-hex");
  EXPECT_HAS(read_error(dir, "u2.msh", with(kMsh22, "1 3 2 1 1 1 2 3 4", "1 99 2 1 1 1 2 3 4")),
             "unknown Gmsh element type 99");
  EXPECT_HAS(read_error(dir, "u.vtk",
                        with(with(kVtk, "CELLS 1 5\n4 0 1 2 3", "CELLS 1 4\n3 0 1 2"), "TYPES 1\n9",
                             "TYPES 1\n5")),
             "contains 1 triangles");
  EXPECT_HAS(read_error(dir, "u.obj", with(kObj, "f 1 2 3 4", "f 1 2 3")),
             "contains 1 faces with 3 vertices; ilamesh needs all-quad or all-hex");
  EXPECT_HAS(read_error(dir, "u.off", with(kOff, "4 0 1 2 3", "5 0 1 2 3 0")),
             "contains 1 faces with 5 vertices");
  EXPECT_HAS(read_error(dir, "l.msh", with(kMsh22, "1 3 2 1 1 1 2 3 4", "1 1 2 1 1 1 2")),
             "no quadrilateral or hexahedral elements");
}

TEST(IoBadInput, UnsupportedVariants) {
  ScratchDir dir;
  EXPECT_HAS(read_error(dir, "v.msh", with(kMsh22, "2.2 0 8", "4 0 8")),
             "MSH 4.0 is not supported");
  EXPECT_HAS(read_error(dir, "v2.msh", with(kMsh22, "2.2 0 8", "3.0 0 8")),
             "unsupported MSH version '3.0'");
  EXPECT_HAS(read_error(dir, "v.vtk", with(kVtk, "UNSTRUCTURED_GRID", "STRUCTURED_POINTS")),
             "VTK dataset STRUCTURED_POINTS not supported");
  EXPECT_HAS(read_error(dir, "v2.vtk", with(kVtk, "ASCII", "ASCI")), "expected ASCII or BINARY");
  EXPECT_HAS(
      read_error(dir, "v.vtu",
                 with(kVtu, "format=\"ascii\">0 0 0", "format=\"appended\" offset=\"0\">0 0 0")),
      "appended DataArray without <AppendedData>");
  EXPECT_HAS(read_error(dir, "v2.vtu", with(kVtu, "UnstructuredGrid\">", "PolyData\">")),
             "VTK XML type 'PolyData' not supported");
  EXPECT_HAS(read_error(dir, "v.off", with(kOff, "OFF", "COFF")),
             "OFF variant 'COFF' not supported");
}

TEST(IoBadInput, CorruptCompressedVtu) {
  ScratchDir dir;
  std::string z = get(fixture("box_appended_zlib.vtu"));
  std::size_t data = z.find("encoding=\"raw\">\n_") + 200;  // inside the first zlib block
  z[data] = static_cast<char>(z[data] ^ 0x5a);
  std::string msg = read_error(dir, "z.vtu", z);
  EXPECT_HAS(msg, "compressed DataArray");
  EXPECT_HAS(read_error(dir, "c.vtu",
                        with(kVtu, "UnstructuredGrid\">",
                             "UnstructuredGrid\" compressor=\"vtkLZ4DataCompressor\">")),
             "VTU compressor 'vtkLZ4DataCompressor' not supported (zlib only)");
}

TEST(IoBadInput, HugeCountsDoNotAllocate) {
  ScratchDir dir;
  EXPECT_HAS(
      read_error(dir, "h.msh", with(kMsh22, "$Nodes\n4", "$Nodes\n999999999999999")),
      "truncated file: number of nodes 999999999999999 is more than the rest of the file can hold");
  EXPECT_HAS(read_error(dir, "h.vtk", with(kVtk, "POINTS 4", "POINTS 4000000000000")),
             "more than the rest");
  EXPECT_HAS(read_error(dir, "h.vtu",
                        with(kVtu, "NumberOfPoints=\"4\"", "NumberOfPoints=\"99999999999\"")),
             "more than the rest");
  EXPECT_HAS(read_error(dir, "h.off", with(kOff, "4 1 0", "4 100000000000 0")),
             "more than the rest");
  EXPECT_HAS(read_error(dir, "n.msh", with(kMsh22, "$Nodes\n4", "$Nodes\n-4")),
             "negative number of nodes");
}

// Every prefix of every Gmsh fixture is rejected with an InputError (and nothing else).
TEST(IoBadInput, EveryPrefixOfTheFixturesIsRejectedCleanly) {
  ScratchDir dir;
  for (const char* f : {"square_41.msh", "square_22.msh", "square_41_bin.msh", "square_22_bin.msh",
                        "box_41_bin.msh"}) {
    std::string text = get(fixture(f));
    ASSERT_FALSE(text.empty()) << f;
    std::string path = dir.file("p.msh");
    for (std::size_t n = 0; n + 1 < text.size(); n += 7) {  // the last byte is a newline
      put(path, text.substr(0, n));
      EXPECT_THROW(read_mesh(path), InputError) << f << " cut at " << n;
    }
  }
}

// Random byte mutations of valid files: either a mesh or an InputError, never anything else.
TEST(IoBadInput, RandomMutationsGiveMeshOrInputError) {
  ScratchDir dir;
  std::mt19937 rng(12345);
  ScratchDir out;
  Mesh hp = hex_pair();
  for (const char* ext : {".msh", ".vtk", ".vtu", ".obj"}) {
    std::string ref = out.file(std::string("ref") + ext);
    write_mesh(std::string(ext) == ".obj" ? cube_surface() : hp, ref);
  }
  std::vector<std::pair<std::string, std::string>> inputs = {
      {"m.msh", get(fixture("square_41_bin.msh"))},
      {"m2.msh", get(fixture("box_22_bin.msh"))},
      {"m3.msh", get(out.file("ref.msh"))},
      {"m.vtk", get(out.file("ref.vtk"))},
      {"m.vtu", get(out.file("ref.vtu"))},
      {"m.obj", get(out.file("ref.obj"))},
      {"m.off", kOff},
      {"b.vtk", get(fixture("box_meshio_42_bin.vtk"))},
      {"b2.vtk", get(fixture("square_meshio_51_bin.vtk"))},
      {"b.vtu", get(fixture("box_meshio_raw_bin.vtu"))},
      {"z.vtu", get(fixture("box_meshio_zlib.vtu"))},
      {"a.vtu", get(fixture("box_appended_raw.vtu"))},
      {"az.vtu", get(fixture("box_appended_zlib.vtu"))}};
  const char bytes[] = {'0', '9', '-', ' ', '\n', '$', '<', '>', '"', '\0', '\xff', 'e', '.'};
  int accepted = 0, rejected = 0;
  for (const auto& [name, text] : inputs) {
    std::string path = dir.file(name);
    for (int trial = 0; trial < 300; ++trial) {
      std::string t = text;
      int edits = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < edits; ++k) {
        std::size_t at = rng() % t.size();
        switch (rng() % 3) {
          case 0:
            t[at] = bytes[rng() % sizeof bytes];
            break;
          case 1:
            t.erase(at, 1 + rng() % 8);
            break;
          default:
            t.insert(at, 1, bytes[rng() % sizeof bytes]);
            break;
        }
        if (t.empty()) t = " ";
      }
      put(path, t);
      try {
        Mesh m = read_mesh(path);
        for (const Vec3& p : m.nodes) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z));
        for (const Quad& q : m.quads)
          for (Index v : q) ASSERT_TRUE(v >= 0 && v < static_cast<Index>(m.nodes.size()));
        for (const Hex& h : m.hexes)
          for (Index v : h) ASSERT_TRUE(v >= 0 && v < static_cast<Index>(m.nodes.size()));
        ++accepted;
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        ++rejected;
      }
    }
  }
  EXPECT_GT(rejected, 100);
  EXPECT_GT(accepted, 0);  // a changed digit in a coordinate still reads
}
