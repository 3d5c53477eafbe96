// JSON polygons: an array of rings (the shared test polygons) or the object form of
// docs/geometry-json.md with sizes and curve names.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ila/error.hpp"
#include "io/geometry2d.hpp"

namespace ila::geometry {

namespace {

using nlohmann::json;

/// Throws InputError("PATH: message").
struct Reporter {
  const std::string& path;  ///< file name for messages
  [[noreturn]] void fail(std::string message) const {
    for (char& c : message)  // one line, no control bytes (keys and strings come from the file)
      if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
    throw InputError(path + ": " + message);
  }
};

/// Name of ring k in messages.
std::string ring_name(std::size_t k) {
  return k == 0 ? std::string("outer loop") : fmt::format("hole {}", k);
}

/// A ring: [[x, y], ...]; exact consecutive repeats (and the closing point) dropped.
std::vector<Vec2> parse_ring(const json& j, std::size_t k, const Reporter& r) {
  if (!j.is_array()) r.fail(fmt::format("{} must be an array of [x, y] points", ring_name(k)));
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& p = j[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      r.fail(fmt::format("{} point {} must be [x, y] with two numbers", ring_name(k), i + 1));
    const Vec2 v{p[0].get<double>(), p[1].get<double>()};
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
      r.fail(fmt::format("{} point {} is not finite", ring_name(k), i + 1));
    if (pts.empty() || !(pts.back() == v)) pts.push_back(v);
  }
  while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  return pts;
}

/// A curve tag given as an object key ("3").
int parse_tag(const std::string& key, int max_tag, const char* what, const Reporter& r) {
  std::size_t used = 0;
  int tag = 0;
  try {
    tag = std::stoi(key, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != key.size() || key.empty())
    r.fail(fmt::format("{} key \"{}\" must be a curve tag (an integer)", what, key));
  if (tag < 1 || tag > max_tag)
    r.fail(fmt::format("{} refers to curve {}, but the curves are 1..{}", what, tag, max_tag));
  return tag;
}

/// A size: finite and > 0.
double parse_size(const json& j, const std::string& what, const Reporter& r) {
  if (!j.is_number()) r.fail(what + " must be a number");
  const double h = j.get<double>();
  if (!std::isfinite(h) || !(h > 0)) r.fail(fmt::format("{} {:g} must be finite and > 0", what, h));
  return h;
}

}  // namespace

PolygonInput read_polygon_json(const std::string& path) {
  const Reporter r{path};
  std::ifstream file(path, std::ios::binary);
  if (!file) r.fail("cannot open");
  std::stringstream buffer;
  buffer << file.rdbuf();
  json doc;
  try {
    doc = json::parse(buffer.str());
  } catch (const json::exception& e) {
    std::string msg = e.what();
    const auto close = msg.find("] ");
    if (msg.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
      msg.erase(0, close + 2);
    for (char& ch : msg)
      if (ch == '\n' || ch == '\r') ch = ' ';
    r.fail("invalid JSON: " + msg);
  }
  std::vector<const json*> rings;
  const json* sizes = nullptr;
  const json* names = nullptr;
  PolygonInput in;
  if (doc.is_array()) {
    for (const json& ring : doc) rings.push_back(&ring);
  } else if (doc.is_object()) {
    bool have_outer = false;
    for (const auto& [key, v] : doc.items()) {
      if (key == "outer") {
        rings.insert(rings.begin(), &v);
        have_outer = true;
      } else if (key == "holes") {
        if (!v.is_array()) r.fail("\"holes\" must be an array of rings");
        for (const json& ring : v) rings.push_back(&ring);
      } else if (key == "size") {
        in.size = parse_size(v, "size", r);
      } else if (key == "curve_sizes") {
        if (!v.is_object()) r.fail("\"curve_sizes\" must be an object {\"tag\": size}");
        sizes = &v;
      } else if (key == "curve_names") {
        if (!v.is_object()) r.fail("\"curve_names\" must be an object {\"tag\": name}");
        names = &v;
      } else {
        r.fail(
            fmt::format("unknown key \"{}\" (expected outer, holes, size, curve_sizes, "
                        "curve_names)",
                        key));
      }
    }
    if (!have_outer) r.fail("missing \"outer\" ring");
  } else {
    r.fail("a polygon must be an array of rings or an object with \"outer\"");
  }
  if (rings.empty()) r.fail("no rings");
  int tag = 0;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    BoundaryLoop loop;
    loop.points = parse_ring(*rings[k], k, r);
    for (std::size_t i = 0; i < loop.points.size(); ++i) loop.curve_tags.push_back(++tag);
    in.rings.push_back(std::move(loop));
  }
  if (sizes)
    for (const auto& [key, v] : sizes->items())
      in.curve_sizes[parse_tag(key, tag, "curve_sizes", r)] =
          parse_size(v, fmt::format("curve_sizes[{}]", key), r);
  if (names)
    for (const auto& [key, v] : names->items()) {
      if (!v.is_string()) r.fail(fmt::format("curve_names[{}] must be a string", key));
      in.curve_names[parse_tag(key, tag, "curve_names", r)] = v.get<std::string>();
    }
  return in;
}

}  // namespace ila::geometry
