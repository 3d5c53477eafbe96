// Property: any structured quad/hex mesh with random (valid) jitter, random coordinates scale and
// random tags survives a write/read through every format unchanged, bit for bit.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "test_io_util.hpp"

using namespace ila;
using namespace ila::test;

namespace {

/// Random jitter in (-0.2, 0.2) of the spacing keeps every grid cell convex and positively
/// oriented.
double jitter() {
  return (*rc::gen::inRange(-200, 200)) * 1e-3 * (1 + *rc::gen::inRange(0, 1000) * 1e-7);
}

/// A random nx x ny (x nz) grid: planar, curved surface or hexes, with random tags and names.
Mesh random_grid(int dim) {
  int nx = *rc::gen::inRange(1, 6), ny = *rc::gen::inRange(1, 6),
      nz = dim == 3 ? *rc::gen::inRange(1, 4) : 0;
  double scale = std::pow(10.0, *rc::gen::inRange(-6, 7));
  bool curved = dim == 2 && *rc::gen::arbitrary<bool>();
  Mesh m;
  auto id = [&](int i, int j, int k) {
    return static_cast<Index>((k * (ny + 1) + j) * (nx + 1) + i);
  };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        double z = dim == 3 ? k + jitter() : curved ? 0.3 * std::sin(i + 0.5 * j) : 0.0;
        m.add_node({scale * (i + jitter()), scale * (j + jitter()), scale * z});
      }
  auto tag = [] { return *rc::gen::inRange(0, 4); };
  if (dim == 2) {
    m.kind = curved ? MeshKind::Surface : MeshKind::Planar;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        m.quads.push_back({id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0)});
        m.quad_tags.push_back(tag());
      }
    if (!curved)
      for (int i = 0; i < nx; ++i) {
        m.segs.push_back({id(i, 0, 0), id(i + 1, 0, 0)});
        m.seg_tags.push_back(tag());
      }
  } else {
    m.kind = MeshKind::Volume;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                             id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                             id(i, j + 1, k + 1)});
          m.hex_tags.push_back(tag());
        }
    for (int j = 0; j < ny; ++j)  // bottom faces, facing -z
      for (int i = 0; i < nx; ++i) {
        m.quads.push_back({id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0)});
        m.quad_tags.push_back(tag());
      }
  }
  if (*rc::gen::arbitrary<bool>()) m.names[{dim, 1}] = "group one";
  return m;
}

/// Write and read back through `ext`; the mesh must be unchanged (names only where kept).
void check_roundtrip(const Mesh& m, const std::string& ext, bool names) {
  ScratchDir dir;
  std::string path = dir.file("m" + ext);
  write_mesh(m, path);
  Mesh back = read_mesh(path);
  RC_ASSERT(back.kind == m.kind);
  RC_ASSERT(back.nodes == m.nodes);
  RC_ASSERT(back.quads == m.quads);
  RC_ASSERT(back.quad_tags == m.quad_tags);
  RC_ASSERT(back.hexes == m.hexes);
  RC_ASSERT(back.hex_tags == m.hex_tags);
  if (ext != ".obj") {
    RC_ASSERT(back.segs == m.segs);
    RC_ASSERT(back.seg_tags == m.seg_tags);
  }
  if (names) RC_ASSERT(back.names == m.names);
}

}  // namespace

RC_GTEST_PROP(IoProperty, QuadMeshesRoundTripThroughEveryFormat, ()) {
  Mesh m = random_grid(2);
  check_roundtrip(m, ".msh", true);
  check_roundtrip(m, ".msh22", true);
  check_roundtrip(m, ".vtk", false);
  check_roundtrip(m, ".vtu", false);
  if (m.kind == MeshKind::Surface) check_roundtrip(m, ".obj", false);
}

RC_GTEST_PROP(IoProperty, HexMeshesRoundTripThroughEveryFormat, ()) {
  Mesh m = random_grid(3);
  check_roundtrip(m, ".msh", true);
  check_roundtrip(m, ".msh22", true);
  check_roundtrip(m, ".vtk", false);
  check_roundtrip(m, ".vtu", false);
}
