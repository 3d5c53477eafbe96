// Property tests of `ila hex` on extruded random 2-D domains: random unit-square masks (with
// holes and notches), random height and layers, a random rotation. Either a valid hex mesh whose
// boundary is exactly the input quads and whose volume is the enclosed volume (masks falling
// apart into several bodies included), or a clean InputError for masks whose cells touch only
// at a corner (not manifold).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "domains.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"

using namespace ila;

namespace {

/// Planar mesh of the cells of an nx x ny mask that are set (unit quads, counter-clockwise).
Mesh masked_grid(int nx, int ny, const std::vector<bool>& keep) {
  Mesh m;
  m.kind = MeshKind::Planar;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.add_node({double(i), double(j), 0});
  auto id = [&](int i, int j) { return Index(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (keep[std::size_t(j * nx + i)])
        m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  m.normalise_tags();
  return m;
}

/// p rotated by angles a (about x), b (about y), c (about z).
Vec3 rotate(Vec3 p, double a, double b, double c) {
  p = {p.x, std::cos(a) * p.y - std::sin(a) * p.z, std::sin(a) * p.y + std::cos(a) * p.z};
  p = {std::cos(b) * p.x + std::sin(b) * p.z, p.y, -std::sin(b) * p.x + std::cos(b) * p.z};
  return {std::cos(c) * p.x - std::sin(c) * p.y, std::sin(c) * p.x + std::cos(c) * p.y, p.z};
}

/// A random star-shaped polygon (radii 4..8) with 0-1 circular holes (as in
/// test_quad_properties.cpp, smaller so that the 2-D meshes stay quick).
Domain2D random_star(const std::vector<int>& radii, bool hole, double h) {
  Domain2D d;
  d.source = "random";
  std::vector<Vec2> outer;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const double a = 2 * M_PI * double(i) / double(radii.size());
    const double r = 4.0 + double(radii[i]) * 0.5;
    outer.push_back({r * std::cos(a), r * std::sin(a)});
  }
  d.loops.push_back(shapes::polygon_loop(outer, h, 1));
  if (hole) d.loops.push_back(shapes::circle_loop({0, 0}, 1.2, 12, true, 100));
  return d;
}

}  // namespace

RC_GTEST_PROP(HexProperties, ExtrudedRandomQuadMeshesSweepWithoutLoss, ()) {
  const auto radii = *rc::gen::container<std::vector<int>>(*rc::gen::inRange<std::size_t>(5, 10),
                                                           rc::gen::inRange(0, 9));
  const bool hole = *rc::gen::arbitrary<bool>();
  const double h = *rc::gen::element(0.8, 1.0);
  const int layers = *rc::gen::inRange(1, 4);
  const double height = *rc::gen::element(1.0, 3.0);
  const Domain2D d = random_star(radii, hole, h);
  Mesh m2;
  try {
    m2 = mesh_quad(d, Fields::constant(h, bounding_box(d), 2), {}).mesh;
  } catch (const MeshingError&) {
    RC_DISCARD("2-D mesher failed (not what this property tests)");
  }
  const Mesh s = extrude_surface(m2, height, layers);
  const HexResult r = mesh_hex(s, Fields::constant(h, Box{{-10, -10, -1}, {10, 10, 4}}, 3), {});
  const QualityReport q2 = check_mesh(m2), q = check_mesh(r.mesh);
  RC_ASSERT(q.valid);
  RC_ASSERT(r.mesh.hexes.size() == m2.quads.size() * std::size_t(layers));
  RC_ASSERT(q.scaled_jacobian.min >=
            q2.scaled_jacobian.min - 1e-9);  // a straight sweep loses nothing
  RC_ASSERT(std::fabs(q.measure - q2.measure * height) < 1e-9 * q.measure);
  RC_ASSERT(boundary_faces(r.mesh.hexes).size() == s.quads.size());
}

RC_GTEST_PROP(HexProperties, ExtrudedRandomDomainsGiveValidHexMeshes, ()) {
  const int nx = *rc::gen::inRange(1, 7), ny = *rc::gen::inRange(1, 7);
  auto keep = *rc::gen::container<std::vector<bool>>(
      std::size_t(nx * ny), rc::gen::weightedElement<bool>({{4, true}, {1, false}}));
  keep[0] = true;
  const int layers = *rc::gen::inRange(1, 5);
  const double height = *rc::gen::element(0.5, 1.0, 2.5);
  const double a = *rc::gen::inRange(0, 628) / 100.0, b = *rc::gen::inRange(0, 628) / 100.0,
               c = *rc::gen::inRange(0, 628) / 100.0;
  Mesh s = extrude_surface(masked_grid(nx, ny, keep), height, layers);
  for (Vec3& p : s.nodes) p = rotate(p, a, b, c);
  HexResult r;
  try {
    r = mesh_hex(s, Fields::constant(1, Box{{-20, -20, -20}, {20, 20, 20}}, 3), {});
  } catch (const InputError& e) {
    RC_LOG() << e.what() << "\n";
    RC_ASSERT(std::string(e.what()).find("manifold") != std::string::npos);
    RC_TAG("not manifold");
    return;
  } catch (const MeshingError& e) {
    RC_FAIL(std::string("meshing failed: ") + e.what());  // separate bodies are swept one by one
  }
  RC_TAG("meshed");
  const QualityReport q = check_mesh(r.mesh);
  RC_ASSERT(q.valid);
  RC_ASSERT(q.scaled_jacobian.min > 0.999);  // unit cells swept straight: cubes
  std::set<std::array<Index, 4>> in, out;
  for (Quad f : s.quads) {
    std::sort(f.begin(), f.end());
    in.insert(f);
  }
  for (Quad f : boundary_faces(r.mesh.hexes)) {
    std::sort(f.begin(), f.end());
    out.insert(f);
  }
  RC_ASSERT(in == out);
  RC_ASSERT(std::fabs(q.measure - enclosed_volume(s.nodes, s.quads)) < 1e-9 * q.measure);
}
