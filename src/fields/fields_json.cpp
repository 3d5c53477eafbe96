// The --fields JSON document (docs/fields.md): size, aspect and priority in one file.
#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string_view>

#include "ila/error.hpp"
#include "ila/fields.hpp"

namespace ila {

namespace {

using nlohmann::json;

/// Throws InputError("SOURCE: message") for one document.
struct Reporter {
  const std::string& source;  ///< file name for messages
  [[noreturn]] void fail(std::string message) const {
    for (char& c : message)  // one line, no control bytes (keys and strings come from the file)
      if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
    throw InputError(source + ": " + message);
  }
};

/// JSON type name for messages.
std::string type_name(const json& j) {
  return j.type_name();
}

/// A finite number or fail.
double number(const json& j, const std::string& what, const Reporter& r) {
  if (!j.is_number()) r.fail(fmt::format("{} must be a number, not {}", what, type_name(j)));
  const double v = j.get<double>();
  if (!std::isfinite(v)) r.fail(fmt::format("{} must be finite", what));
  return v;
}

/// One rule object {"curve"|"surface": tag, "value": v, "distance": d}.
FuzzyRule parse_rule(const json& j, const std::string& what, const Reporter& r) {
  if (!j.is_object()) r.fail(fmt::format("{} must be an object", what));
  FuzzyRule rule;
  bool have_entity = false, have_value = false, have_distance = false;
  for (const auto& [key, v] : j.items()) {
    if (key == "curve" || key == "surface") {
      if (have_entity) r.fail(fmt::format("{}: give one of \"curve\" or \"surface\"", what));
      if (!v.is_number_integer())
        r.fail(fmt::format("{}: \"{}\" must be an integer tag", what, key));
      rule.entity = v.get<int>();
      have_entity = true;
    } else if (key == "value") {
      rule.value = number(v, what + " value", r);
      have_value = true;
    } else if (key == "distance") {
      rule.distance = number(v, what + " distance", r);
      if (!(rule.distance > 0)) r.fail(fmt::format("{} distance must be > 0", what));
      have_distance = true;
    } else {
      r.fail(fmt::format("{}: unknown key \"{}\" (expected curve or surface, value, distance)",
                         what, key));
    }
  }
  if (!have_entity) r.fail(fmt::format("{}: missing \"curve\" (or \"surface\")", what));
  if (!have_value) r.fail(fmt::format("{}: missing \"value\"", what));
  if (!have_distance) r.fail(fmt::format("{}: missing \"distance\"", what));
  return rule;
}

/// One field: number, expression string, or {"base": v, "rules": [...]}.
FieldSpec parse_spec(const json& j, const std::string& name, bool positive, const Reporter& r) {
  FieldSpec spec;
  if (j.is_number()) {
    spec.kind = FieldSpec::Kind::Constant;
    spec.value = number(j, name, r);
    if (positive && !(spec.value > 0)) r.fail(fmt::format("{} must be > 0", name));
  } else if (j.is_string()) {
    spec.kind = FieldSpec::Kind::Expression;
    spec.expression = j.get<std::string>();
    try {
      validate_expression(spec.expression, name + " expression");
    } catch (const InputError& e) {
      r.fail(e.what());
    }
  } else if (j.is_object()) {
    spec.kind = FieldSpec::Kind::Rules;
    bool have_base = false;
    for (const auto& [key, v] : j.items()) {
      if (key == "base") {
        spec.value = number(v, name + " base", r);
        if (positive && !(spec.value > 0)) r.fail(fmt::format("{} base must be > 0", name));
        have_base = true;
      } else if (key == "rules") {
        if (!v.is_array()) r.fail(fmt::format("{} rules must be an array", name));
        for (std::size_t i = 0; i < v.size(); ++i) {
          spec.rules.push_back(parse_rule(v[i], fmt::format("{} rule {}", name, i + 1), r));
          if (positive && !(spec.rules.back().value > 0))
            r.fail(fmt::format("{} rule {} value must be > 0", name, i + 1));
        }
      } else {
        r.fail(fmt::format("{}: unknown key \"{}\" (expected base, rules)", name, key));
      }
    }
    if (!have_base) r.fail(fmt::format("{}: missing \"base\"", name));
  } else {
    r.fail(fmt::format("{} must be a number, an expression string or a rules object, not {}", name,
                       type_name(j)));
  }
  return spec;
}

/// nlohmann's parse error without its "[json.exception.parse_error.101] " prefix, on one line.
std::string tidy_json_error(std::string_view what) {
  std::string s(what);
  if (s.rfind("[json.exception.", 0) == 0) {
    const auto close = s.find("] ");
    if (close != std::string::npos) s.erase(0, close + 2);
  }
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

FieldsConfig parse_fields_json(const std::string& text, const std::string& source) {
  const Reporter r{source};
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    r.fail("invalid JSON: " + tidy_json_error(e.what()));
  }
  if (!doc.is_object()) r.fail("fields must be a JSON object, not " + type_name(doc));
  FieldsConfig config;
  for (const auto& [key, v] : doc.items()) {
    if (key == "size") {
      config.size = parse_spec(v, "size", true, r);
    } else if (key == "aspect") {
      config.aspect = parse_spec(v, "aspect", true, r);
    } else if (key == "priority") {
      // "boundary": generation from the boundary inward, which is the mesher's default order.
      if (v.is_string() && v.get<std::string>() == "boundary")
        config.priority = FieldSpec{};
      else
        config.priority = parse_spec(v, "priority", false, r);
    } else if (key == "grid_cells") {
      if (!v.is_number_integer()) r.fail("grid_cells must be an integer");
      const auto n = v.get<long long>();
      if (n < 1 || n > 1024) r.fail(fmt::format("grid_cells {} must be in 1..1024", n));
      config.grid_cells = static_cast<int>(n);
    } else {
      r.fail(fmt::format("unknown key \"{}\" (expected size, aspect, priority, grid_cells)", key));
    }
  }
  return config;
}

}  // namespace ila
