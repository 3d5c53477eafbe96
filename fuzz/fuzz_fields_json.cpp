// libFuzzer target: parse_fields_json, then building the fields on a small box (expressions
// evaluated, rules blended, grid sampled). Property: a clean InputError, or fields whose size
// and aspect are finite and > 0 at every probe point.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ila;
  const std::string text(reinterpret_cast<const char*>(data), size);
  FieldsConfig cfg;
  try {
    cfg = parse_fields_json(text, "fuzz.json");
  } catch (const InputError&) {
    return 0;
  }
  // A unit square with curves 1..4 as its sides, like a JSON polygon.
  RuleGeometry g;
  const Vec3 c[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int k = 0; k < 4; ++k) g.entities.push_back({k + 1, {{c[k], c[(k + 1) % 4]}}});
  const Box box{{0, 0, 0}, {1, 1, 0}};
  Fields f;
  try {
    f = Fields::build(cfg, box, 2, g, 0.25);
  } catch (const InputError&) {
    return 0;
  }
  for (int j = -2; j <= 12; ++j)
    for (int i = -2; i <= 12; ++i) {
      const Vec3 p{0.1 * i, 0.1 * j, 0};
      const double h = f.size(p), a = f.aspect(p), pr = f.priority(p);
      if (!(std::isfinite(h) && h > 0)) fuzz::broken("size " + std::to_string(h));
      if (!(std::isfinite(a) && a > 0)) fuzz::broken("aspect " + std::to_string(a));
      if (!std::isfinite(pr)) fuzz::broken("priority " + std::to_string(pr));
    }
  return 0;
}
