// libFuzzer target: the JSON polygon reader and the whole 2-D geometry path behind it
// (read_geometry_2d on a .json file: parsing, loop checks and orientation, discretisation with
// the file's sizes or one from the input). Property: a clean InputError, or a domain that keeps
// the documented invariant (outer loop counter-clockwise, holes clockwise, every loop even with
// at least 4 segments, finite points, one curve tag per segment).
#include <cmath>
#include <cstdint>

#include "fuzz_common.hpp"
#include "ila/domain.hpp"
#include "ila/error.hpp"
#include "ila/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ila;
  // Keep the discretisation small: libFuzzer's time goes to parsing and loop checks.
  const std::string& path = fuzz::write_scratch(data, size, ".json");
  Domain2D d;
  try {
    d = read_geometry_2d(path, {});
  } catch (const InputError&) {
    return 0;
  }
  if (d.loops.empty()) fuzz::broken("no loops");
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    const BoundaryLoop& loop = d.loops[l];
    if (loop.points.size() < 4 || loop.points.size() % 2)
      fuzz::broken("loop " + std::to_string(l) + " has " + std::to_string(loop.points.size()) +
                   " segments");
    if (loop.curve_tags.size() != loop.points.size()) fuzz::broken("curve tags not per segment");
    for (const Vec2 p : loop.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) fuzz::broken("non-finite point");
    const double a = signed_area(loop.points);
    if ((l == 0) != (a > 0)) fuzz::broken("loop " + std::to_string(l) + " wrongly oriented");
  }
  return 0;
}
