// User fields of element size, aspect ratio and creation priority (paper section 3.5 (2)):
// sampled on a uniform Cartesian background grid enveloping the model, linearly interpolated.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ila/domain.hpp"
#include "ila/geometry.hpp"

namespace ila {

/// "Near curve/surface `entity` the value is `value`, blended into the base value over `distance`"
/// (FuzzyMesh-style rule). Membership of distance r is 1 for r <= 0 and falls linearly to 0 at
/// r = distance; each rule alone gives f_r = base + membership * (value - base). Rules combine
/// continuously (docs/fields.md): coarsening rules (value > base) by the maximum,
/// c = max(base, max f_r); refining rules (value < base) by the minimum, f = min(c, min f_r).
/// So the finest request wins where rules overlap, and the field is continuous everywhere.
struct FuzzyRule {
  int entity = 0;       ///< curve tag (2-D) or surface tag (3-D) the rule is attached to
  double value = 1;     ///< value on the entity
  double distance = 1;  ///< blending distance (> 0)
};

/// How one field is given: a constant, a muparser expression in x, y, z, or fuzzy rules over a
/// base.
struct FieldSpec {
  enum class Kind { Unset, Constant, Expression, Rules };
  Kind kind = Kind::Unset;       ///< Unset: the mesher's default applies
  double value = 0;              ///< Constant: the value; Rules: the base value away from rules
  std::string expression;        ///< Expression: muparser text in x, y, z
  std::vector<FuzzyRule> rules;  ///< Rules: the rules
};

/// Everything `--fields FILE` can say (JSON, documented in docs/fields.md), after CLI overrides.
struct FieldsConfig {
  FieldSpec size;       ///< target element size h
  FieldSpec aspect;     ///< target height/width ratio of new elements (1 = square)
  FieldSpec priority;   ///< creation priority: lower values are meshed first
  int grid_cells = 64;  ///< background cells along the longest side of the bounding box
};

/// Parse a fields JSON document; `source` names the file in error messages (InputError).
FieldsConfig parse_fields_json(const std::string& text, const std::string& source);
/// Check a muparser expression in x, y, z; throws InputError with the error position.
void validate_expression(const std::string& expression, const std::string& what);

/// Geometry the rules measure distance to: entity tag -> polylines (2-D curves or sampled
/// surface points in 3-D), as points in space.
struct RuleGeometry {
  struct Entity {
    int tag = 0;                           ///< curve / surface tag
    std::vector<std::vector<Vec3>> lines;  ///< polylines lying on the entity
  };
  std::vector<Entity> entities;  ///< every taggable entity
};

/// Axis-aligned box.
struct Box {
  Vec3 lo;  ///< minimum corner
  Vec3 hi;  ///< maximum corner
};

class GridField;
/// Default interior size of a 2-D domain (declared again with its documentation below).
GridField boundary_size_field(const Domain2D& domain, int cells);

/// A scalar field on the uniform background grid, interpolated (bi/tri)linearly.
class GridField {
 public:
  GridField() = default;
  /// Sample f at the grid points of a grid with `cells` cells along the longest side of box
  /// (the box is grown by one cell on every side). dim = 2 ignores z.
  template <class F>
  static GridField sample(const Box& box, int cells, int dim, F&& f);
  /// Interpolated value at p (clamped to the grid).
  double at(Vec3 p) const;
  /// True when the field was sampled.
  bool valid() const { return !values_.empty(); }
  /// Smallest sample (0 when not sampled).
  double min_value() const;
  /// Largest sample (0 when not sampled).
  double max_value() const;

 private:
  void setup(const Box& box, int cells, int dim);
  Vec3 origin_;                 ///< position of grid point (0,0,0)
  double step_ = 1;             ///< grid spacing
  int n_[3] = {0, 0, 0};        ///< grid points per axis
  std::vector<double> values_;  ///< values, x fastest
  friend class Fields;
  friend GridField boundary_size_field(const Domain2D& domain, int cells);
};

/// The three user fields of a run. Build once per run; thread-safe to query.
class Fields {
 public:
  /// Build from a config. `box` envelops the model, `dim` is 2 or 3, `geometry` is what rules
  /// refer to. Unset size: `default_size` constant; unset aspect: 1; unset priority: none.
  /// Throws InputError on bad expressions, non-positive or non-finite sizes (aspects) anywhere in
  /// the box; grid points outside the box where a value is out of range take the value at the
  /// nearest point of the box.
  static Fields build(const FieldsConfig& config, const Box& box, int dim,
                      const RuleGeometry& geometry, double default_size);
  /// As above, but an unset size comes from the field `default_size` (e.g. boundary_size_field).
  static Fields build(const FieldsConfig& config, const Box& box, int dim,
                      const RuleGeometry& geometry, const GridField& default_size);
  /// The fields of a 2-D run over a discretised domain: rules refer to its curve tags, an unset
  /// size is boundary_size_field(domain, config.grid_cells).
  static Fields from_boundary(const Domain2D& domain, const FieldsConfig& config);
  /// Target element size at p (> 0).
  double size(Vec3 p) const { return size_.at(p); }
  /// Target height/width ratio at p (> 0, 1 = square).
  double aspect(Vec3 p) const { return aspect_.at(p); }
  /// Creation priority at p (lower first); 0 when no priority field was given.
  double priority(Vec3 p) const { return priority_.valid() ? priority_.at(p) : 0.0; }
  /// True when the user gave a priority field (directional generation).
  bool has_priority() const { return priority_.valid(); }
  /// True when the aspect field is not the constant 1.
  bool has_aspect() const { return has_aspect_; }
  /// A field of constant size h (aspect 1, no priority) over box.
  static Fields constant(double h, const Box& box, int dim);

 private:
  GridField size_;           ///< element size samples
  GridField aspect_;         ///< aspect ratio samples
  GridField priority_;       ///< creation priority samples (invalid when not given)
  bool has_aspect_ = false;  ///< aspect differs from 1 somewhere

  /// Common part of the build overloads: `default_size` gives the size where it is unset.
  static Fields build_with(const FieldsConfig& config, const Box& box, int dim,
                           const RuleGeometry& geometry,
                           const std::function<double(Vec3)>& default_size);
  /// Sample one spec on `grid` (set up over `box`) and check its range (> 0 when `positive`).
  static void fill(GridField& grid, const FieldSpec& spec, const Box& box, int dim,
                   const RuleGeometry& geometry, const std::string& name, bool positive,
                   const std::function<double(Vec3)>& fallback);
};

/// Bounding box of a domain's boundary points (z = 0).
Box bounding_box(const Domain2D& domain);
/// The domain's boundary as rule geometry: one entity per curve tag, its segments as polylines.
RuleGeometry rule_geometry(const Domain2D& domain);
/// Default interior size of a 2-D domain (no size given): at every grid point the weighted mean
/// of the boundary segment lengths, weight l / (r^2 + (l/2)^2)^(3/2) for a segment of length l at
/// distance r. Smooth, equal to the local segment length near the boundary, and always between
/// the shortest and the longest segment (docs/fields.md).
GridField boundary_size_field(const Domain2D& domain, int cells);

template <class F>
GridField GridField::sample(const Box& box, int cells, int dim, F&& f) {
  GridField g;
  g.setup(box, cells, dim);
  std::size_t k = 0;
  for (int iz = 0; iz < g.n_[2]; ++iz)
    for (int iy = 0; iy < g.n_[1]; ++iy)
      for (int ix = 0; ix < g.n_[0]; ++ix, ++k)
        g.values_[k] = f(Vec3{g.origin_.x + ix * g.step_, g.origin_.y + iy * g.step_,
                              g.origin_.z + iz * g.step_});
  return g;
}

}  // namespace ila
