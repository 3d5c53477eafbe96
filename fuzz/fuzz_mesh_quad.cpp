// libFuzzer target: mesh_quad on small random polygons decoded from the bytes.
//
// Bytes: [mode][n][size][hole] then pairs per vertex. mode bit 0 chooses a star-shaped outer
// loop (radius per vertex, angles increasing: always simple, so the mesher gets to work) or free
// points on a 17 x 17 lattice (mostly rejected by the loop checks); mode bit 1 adds a small
// star-shaped hole around the centre; mode bit 2 keeps the default placement grid (else a
// coarser, faster one). The polygon goes through the real path: a JSON file read
// by read_geometry_2d with a constant size, fields from the boundary, mesh_quad on one thread.
// Property: a clean InputError / MeshingError, or a valid all-quad mesh (check_mesh, the
// referee's rules) covering the domain's area. The element count is capped so that each input
// stays well under libFuzzer's -timeout.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "fuzz_common.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/io.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"

namespace {

/// Reads bytes, giving 0 once they run out.
struct Bytes {
  const uint8_t* data;
  size_t size;
  size_t pos = 0;
  unsigned next() { return pos < size ? data[pos++] : 0u; }
};

/// A star-shaped loop around (cx, cy): n vertices at increasing angles, radii from the bytes.
std::vector<ila::Vec2> star(Bytes& b, int n, double cx, double cy, double rmin, double rmax) {
  std::vector<ila::Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double jitter = (b.next() / 255.0 - 0.5) * 0.8;  // stays within its angular slot
    const double t = 2 * std::numbers::pi * (k + 0.5 + 0.5 * jitter) / n;
    const double r = rmin + (rmax - rmin) * (b.next() / 255.0);
    pts.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
  }
  return pts;
}

std::string ring_json(const std::vector<ila::Vec2>& pts) {
  std::string s = "[";
  for (std::size_t i = 0; i < pts.size(); ++i)
    s += fmt::format("{}[{:.17g},{:.17g}]", i ? "," : "", pts[i].x, pts[i].y);
  return s + "]";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ila;
  Bytes b{data, size};
  const unsigned mode = b.next();
  const int n = 3 + static_cast<int>(b.next() % 10);      // 3..12 outer vertices
  const double h = 1.2 + 4.0 * (b.next() / 255.0);        // size 1.2 .. 5.2 (domain ~16 wide)
  const int hole_n = 3 + static_cast<int>(b.next() % 6);  // 3..8 hole vertices
  std::vector<Vec2> outer;
  if (mode & 1) {
    outer = star(b, n, 8, 8, 3, 8);
  } else {
    for (int k = 0; k < n; ++k) {
      const double x = b.next() % 17, y = b.next() % 17;
      outer.push_back({x, y});
    }
  }
  std::string json = "[" + ring_json(outer);
  if (mode & 2) json += "," + ring_json(star(b, hole_n, 8, 8, 0.5, 1.5));
  json += "]";
  if (std::getenv("ILA_FUZZ_VERBOSE"))  // replay help: the polygon and size of this input
    std::fprintf(stderr, "polygon %s size %.17g options %s\n", json.c_str(), h,
                 mode & 4 ? "default" : "coarse grid");
  const std::string& path =
      fuzz::write_scratch(reinterpret_cast<const uint8_t*>(json.data()), json.size(), ".json");

  Domain2D domain;
  Fields fields;
  try {
    domain = read_geometry_2d(path, [h](Vec2) { return h; });
    FieldsConfig cfg;
    cfg.size = {FieldSpec::Kind::Constant, h, {}, {}};
    fields = Fields::from_boundary(domain, cfg);
  } catch (const InputError&) {
    return 0;  // invalid polygon (self-crossing, zero area, ...): the loop checks said so
  }
  QuadOptions opt;
  opt.threads = 1;
  opt.max_elements = 300;
  if (!(mode & 4)) {  // a coarser placement grid (faster); mode bit 2 keeps the CLI defaults
    opt.grid_points = 7;
    opt.grid_refinements = 1;
    opt.max_regenerations = 10;  // a stuck front fails sooner (40 take seconds under ASan)
  }
  QuadResult r;
  try {
    r = mesh_quad(domain, fields, opt);
  } catch (const InputError&) {
    return 0;
  } catch (const MeshingError& e) {
    if (std::getenv("ILA_FUZZ_VERBOSE")) std::fprintf(stderr, "meshing failed: %s\n", e.what());
    return 0;  // allowed: a clean failure with place and reason
  }
  if (std::getenv("ILA_FUZZ_VERBOSE"))
    std::fprintf(stderr, "meshed: %zu quads, %zu steps, %zu regenerations, %zu removed\n",
                 r.mesh.quads.size(), r.stats.steps, r.stats.regenerations, r.stats.removed);
  if (r.mesh.quads.empty() || !r.mesh.hexes.empty()) fuzz::broken("not an all-quad mesh");
  QualityOptions qo;
  qo.expect_area = domain_area(domain);
  const QualityReport rep = check_mesh(r.mesh, qo);
  if (!rep.valid)
    fuzz::broken("invalid mesh for " + json + ": " +
                 (rep.problems.empty() ? std::string("?") : rep.problems.front()));
  return 0;
}
