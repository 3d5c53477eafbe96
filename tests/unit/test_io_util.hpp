// Helpers for the I/O tests: small meshes of every kind, a scratch folder, file text helpers.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ila/error.hpp"
#include "ila/io.hpp"
#include "ila/mesh.hpp"

namespace ila::test {

/// A fresh folder under the system temp dir, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "io";
    path_ = std::filesystem::temp_directory_path() /
            ("ila_io_" + std::to_string(::getpid()) + "_" + name);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  /// Path of a file in the folder.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// The folder.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;  ///< the folder
};

/// Write raw bytes to a file (test inputs).
inline void put(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

/// Whole file as a string.
inline std::string get(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Path of a committed I/O fixture.
inline std::string fixture(const std::string& name) {
  return std::string(ILA_TEST_DATA) + "/io/" + name;
}

/// A 3x2 grid of unit quads in z = 0, counter-clockwise, with tagged boundary segments and names.
inline Mesh planar_grid() {
  Mesh m;
  m.kind = MeshKind::Planar;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 3; ++i) m.add_node({0.5 * i, 0.25 * j + (i == 1 ? 0.1 : 0.0), 0});
  auto id = [](int i, int j) { return static_cast<Index>(j * 4 + i); };
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      m.quad_tags.push_back(i == 2 ? 2 : 1);
    }
  for (int i = 0; i < 3; ++i) {
    m.segs.push_back({id(i, 0), id(i + 1, 0)});
    m.seg_tags.push_back(7);
    m.segs.push_back({id(i + 1, 2), id(i, 2)});
    m.seg_tags.push_back(8);
  }
  m.names[{1, 7}] = "bottom";
  m.names[{1, 8}] = "top";
  m.names[{2, 1}] = "left part";
  return m;
}

/// The unit cube as a closed quad surface, normals outward, one tag per pair of faces.
inline Mesh cube_surface() {
  Mesh m;
  m.kind = MeshKind::Surface;
  for (int k = 0; k < 8; ++k) m.add_node({double(k & 1), double((k >> 1) & 1), double(k >> 2)});
  m.quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  m.quad_tags = {1, 1, 2, 2, 3, 3};
  return m;
}

/// Two hexes side by side (x in [0, 2]) with their 10 boundary quads facing outward.
inline Mesh hex_pair() {
  Mesh m;
  m.kind = MeshKind::Volume;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) m.add_node({double(i), double(j), 0.5 * k});
  auto id = [](int i, int j, int k) { return static_cast<Index>(k * 6 + j * 3 + i); };
  for (int i = 0; i < 2; ++i) {
    m.hexes.push_back({id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0), id(i, 0, 1),
                       id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)});
    m.hex_tags.push_back(5);
  }
  for (int i = 0; i < 2; ++i) {
    m.quads.push_back({id(i, 0, 0), id(i, 1, 0), id(i + 1, 1, 0), id(i + 1, 0, 0)});  // bottom
    m.quads.push_back({id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)});  // top
    m.quads.push_back({id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 0, 1), id(i, 0, 1)});  // y = 0
    m.quads.push_back({id(i, 1, 0), id(i, 1, 1), id(i + 1, 1, 1), id(i + 1, 1, 0)});  // y = 1
  }
  m.quads.push_back({id(0, 0, 0), id(0, 0, 1), id(0, 1, 1), id(0, 1, 0)});  // x = 0
  m.quads.push_back({id(2, 0, 0), id(2, 1, 0), id(2, 1, 1), id(2, 0, 1)});  // x = 2
  m.quad_tags = {1, 2, 3, 3, 1, 2, 3, 3, 4, 0};
  m.names[{3, 5}] = "solid";
  m.names[{2, 4}] = "inlet";
  return m;
}

/// Expect two meshes to be identical (kind, nodes, elements, tags; names when `names`). Node
/// coordinates must be equal, or within `tol` (Gmsh's ASCII output has 16 digits, not 17).
inline void expect_same(const Mesh& a, const Mesh& b, bool names = true, bool segs = true,
                        double tol = 0) {
  EXPECT_EQ(a.kind, b.kind);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    if (tol == 0) {
      EXPECT_EQ(a.nodes[i], b.nodes[i]) << "node " << i;
    } else {
      EXPECT_LE(norm(a.nodes[i] - b.nodes[i]), tol) << "node " << i;
    }
  }
  if (segs) {
    EXPECT_EQ(a.segs, b.segs);
    EXPECT_EQ(a.seg_tags, b.seg_tags);
  }
  EXPECT_EQ(a.quads, b.quads);
  EXPECT_EQ(a.quad_tags, b.quad_tags);
  EXPECT_EQ(a.hexes, b.hexes);
  EXPECT_EQ(a.hex_tags, b.hex_tags);
  if (names) {
    EXPECT_EQ(a.names, b.names);
  }
}

/// The InputError message of f(), or "" when it does not throw InputError.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace ila::test
