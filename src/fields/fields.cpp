// Building the three user fields on the background grid: constants, expressions, fuzzy rules,
// and the default size interpolated from a boundary discretisation.
#include "ila/fields.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "fields/expression.hpp"
#include "ila/error.hpp"

namespace ila {

namespace {

/// Distance from p to the segment a-b (a point when a == b).
double segment_distance(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double len2 = dot(ab, ab);
  double t = len2 > 0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

/// Grid geometry of a GridField, passed around while rules are evaluated.
struct GridFrame {
  Vec3 origin;           ///< grid point (0, 0, 0)
  double step = 1;       ///< spacing
  int n[3] = {1, 1, 1};  ///< points per axis
  /// Position of grid point (ix, iy, iz).
  Vec3 point(int ix, int iy, int iz) const {
    return {origin.x + ix * step, origin.y + iy * step, origin.z + iz * step};
  }
  /// Number of grid points.
  std::size_t size() const { return static_cast<std::size_t>(n[0]) * n[1] * n[2]; }
};

/// Index range [lo, hi] of grid points along one axis within [a, b].
std::pair<int, int> index_range(double a, double b, double origin, double step, int n) {
  const double lo = std::floor((a - origin) / step), hi = std::ceil((b - origin) / step);
  return {static_cast<int>(std::clamp(lo, 0.0, n - 1.0)),
          static_cast<int>(std::clamp(hi, 0.0, n - 1.0))};
}

/// Minimum distance from every grid point to the entity's polylines, exact where it is below
/// `cutoff` (larger distances stay +inf). Each segment updates only the grid points within
/// `cutoff` of its bounding box, so the cost is that of brute force at worst.
std::vector<double> distances(const GridFrame& g, const RuleGeometry::Entity& e, double cutoff) {
  std::vector<double> d(g.size(), std::numeric_limits<double>::infinity());
  auto splat = [&](Vec3 a, Vec3 b) {
    const auto [x0, x1] = index_range(std::min(a.x, b.x) - cutoff, std::max(a.x, b.x) + cutoff,
                                      g.origin.x, g.step, g.n[0]);
    const auto [y0, y1] = index_range(std::min(a.y, b.y) - cutoff, std::max(a.y, b.y) + cutoff,
                                      g.origin.y, g.step, g.n[1]);
    const auto [z0, z1] = index_range(std::min(a.z, b.z) - cutoff, std::max(a.z, b.z) + cutoff,
                                      g.origin.z, g.step, g.n[2]);
    for (int iz = z0; iz <= z1; ++iz)
      for (int iy = y0; iy <= y1; ++iy)
        for (int ix = x0; ix <= x1; ++ix) {
          const std::size_t k =
              (static_cast<std::size_t>(iz) * g.n[1] + static_cast<std::size_t>(iy)) * g.n[0] +
              static_cast<std::size_t>(ix);
          const double r = segment_distance(g.point(ix, iy, iz), a, b);
          if (r < d[k]) d[k] = r;
        }
  };
  for (const auto& line : e.lines) {
    if (line.size() == 1) splat(line[0], line[0]);
    for (std::size_t i = 0; i + 1 < line.size(); ++i) splat(line[i], line[i + 1]);
  }
  return d;
}

/// Samples of a rules field: base, coarsening rules by max, refining rules by min.
std::vector<double> rules_values(const GridFrame& g, const FieldSpec& spec, int dim,
                                 const RuleGeometry& geometry, const std::string& name) {
  std::vector<double> coarse(g.size(), spec.value);
  std::vector<double> fine(g.size(), std::numeric_limits<double>::infinity());
  const char* entity_kind = dim == 2 ? "curve" : "surface";
  for (std::size_t ri = 0; ri < spec.rules.size(); ++ri) {
    const FuzzyRule& r = spec.rules[ri];
    if (!(r.distance > 0) || !std::isfinite(r.distance))
      throw InputError(fmt::format("{} rule {}: distance must be finite and > 0", name, ri + 1));
    if (!std::isfinite(r.value))
      throw InputError(fmt::format("{} rule {}: value must be finite", name, ri + 1));
    const auto it = std::find_if(geometry.entities.begin(), geometry.entities.end(),
                                 [&](const RuleGeometry::Entity& e) { return e.tag == r.entity; });
    if (it == geometry.entities.end())
      throw InputError(
          fmt::format("{} rule {}: {} {} does not exist", name, ri + 1, entity_kind, r.entity));
    const std::vector<double> d = distances(g, *it, r.distance);
    for (std::size_t k = 0; k < d.size(); ++k) {
      const double m = std::max(0.0, 1.0 - d[k] / r.distance);
      if (m <= 0) continue;
      const double f = spec.value + m * (r.value - spec.value);
      if (r.value >= spec.value)
        coarse[k] = std::max(coarse[k], f);
      else
        fine[k] = std::min(fine[k], f);
    }
  }
  for (std::size_t k = 0; k < coarse.size(); ++k) coarse[k] = std::min(coarse[k], fine[k]);
  return coarse;
}

/// What values a field accepts.
enum class Range { Positive, Finite };

/// Throw InputError when a sample is out of range, naming the field and the place.
void check_range(const std::vector<double>& v, const GridFrame& g, const Box& box, int dim,
                 Range range, const std::string& name) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    const bool ok =
        range == Range::Positive ? (std::isfinite(v[k]) && v[k] > 0) : std::isfinite(v[k]);
    if (ok) continue;
    const int ix = static_cast<int>(k % g.n[0]);
    const int iy = static_cast<int>((k / g.n[0]) % g.n[1]);
    const int iz = static_cast<int>(k / (static_cast<std::size_t>(g.n[0]) * g.n[1]));
    // Ring points outside the box carry the value of the nearest box point: report that one.
    Vec3 p = g.point(ix, iy, iz);
    p = {std::clamp(p.x, box.lo.x, box.hi.x), std::clamp(p.y, box.lo.y, box.hi.y),
         dim == 3 ? std::clamp(p.z, box.lo.z, box.hi.z) : p.z};
    const std::string where = dim == 2 ? fmt::format("({:g}, {:g})", p.x, p.y)
                                       : fmt::format("({:g}, {:g}, {:g})", p.x, p.y, p.z);
    const char* want = range == Range::Positive ? "finite and > 0" : "finite";
    throw InputError(
        fmt::format("{} field is {:g} at {}; it must be {} everywhere", name, v[k], where, want));
  }
}

}  // namespace

void Fields::fill(GridField& grid, const FieldSpec& spec, const Box& box, int dim,
                  const RuleGeometry& geometry, const std::string& name, bool positive,
                  const std::function<double(Vec3)>& fallback) {
  GridFrame g;
  g.origin = grid.origin_;
  g.step = grid.step_;
  for (int a = 0; a < 3; ++a) g.n[a] = grid.n_[a];
  std::vector<double>& v = grid.values_;
  // Grid points of the ring outside the box where f is out of range take f at the nearest box
  // point: a field valid on the model is never rejected for values outside it.
  auto valid = [&](double x) { return positive ? (std::isfinite(x) && x > 0) : std::isfinite(x); };
  auto each = [&](auto&& f) {
    std::size_t k = 0;
    for (int iz = 0; iz < g.n[2]; ++iz)
      for (int iy = 0; iy < g.n[1]; ++iy)
        for (int ix = 0; ix < g.n[0]; ++ix, ++k) {
          const Vec3 p = g.point(ix, iy, iz);
          v[k] = f(p);
          if (valid(v[k])) continue;
          const Vec3 q{std::clamp(p.x, box.lo.x, box.hi.x), std::clamp(p.y, box.lo.y, box.hi.y),
                       dim == 3 ? std::clamp(p.z, box.lo.z, box.hi.z) : p.z};
          if (!(q == p)) v[k] = f(q);
        }
  };
  switch (spec.kind) {
    case FieldSpec::Kind::Unset:
      each(fallback);
      break;
    case FieldSpec::Kind::Constant:
      std::fill(v.begin(), v.end(), spec.value);
      break;
    case FieldSpec::Kind::Expression: {
      fields::Expression e(spec.expression, name + " expression");
      each([&](Vec3 p) { return e(p); });
      break;
    }
    case FieldSpec::Kind::Rules:
      if (!std::isfinite(spec.value))
        throw InputError(fmt::format("{} field: base must be finite", name));
      v = rules_values(g, spec, dim, geometry, name);
      break;
  }
  check_range(v, g, box, dim, positive ? Range::Positive : Range::Finite, name);
}

Fields Fields::build(const FieldsConfig& config, const Box& box, int dim,
                     const RuleGeometry& geometry, double default_size) {
  if (config.size.kind == FieldSpec::Kind::Unset &&
      !(default_size > 0 && std::isfinite(default_size)))
    throw InputError(fmt::format("size {:g} must be finite and > 0", default_size));
  return build_with(config, box, dim, geometry, [&](Vec3) { return default_size; });
}

Fields Fields::build(const FieldsConfig& config, const Box& box, int dim,
                     const RuleGeometry& geometry, const GridField& default_size) {
  if (config.size.kind == FieldSpec::Kind::Unset && !default_size.valid())
    throw InputError("size: no size field given");
  return build_with(config, box, dim, geometry, [&](Vec3 p) { return default_size.at(p); });
}

Fields Fields::build_with(const FieldsConfig& config, const Box& box, int dim,
                          const RuleGeometry& geometry,
                          const std::function<double(Vec3)>& default_size) {
  Fields f;
  f.size_.setup(box, config.grid_cells, dim);
  fill(f.size_, config.size, box, dim, geometry, "size", true, default_size);
  f.aspect_ = f.size_;
  fill(f.aspect_, config.aspect, box, dim, geometry, "aspect", true, [](Vec3) { return 1.0; });
  f.has_aspect_ = config.aspect.kind != FieldSpec::Kind::Unset &&
                  (f.aspect_.min_value() != 1.0 || f.aspect_.max_value() != 1.0);
  if (config.priority.kind != FieldSpec::Kind::Unset) {
    f.priority_ = f.size_;
    fill(f.priority_, config.priority, box, dim, geometry, "priority", false,
         [](Vec3) { return 0.0; });
  }
  return f;
}

Fields Fields::constant(double h, const Box& box, int dim) {
  return build(FieldsConfig{}, box, dim, RuleGeometry{}, h);
}

Fields Fields::from_boundary(const Domain2D& domain, const FieldsConfig& config) {
  const Box box = bounding_box(domain);
  const RuleGeometry geometry = rule_geometry(domain);
  if (config.size.kind != FieldSpec::Kind::Unset) return build(config, box, 2, geometry, 1.0);
  return build(config, box, 2, geometry, boundary_size_field(domain, config.grid_cells));
}

Box bounding_box(const Domain2D& domain) {
  const double inf = std::numeric_limits<double>::infinity();
  Box b{{inf, inf, 0}, {-inf, -inf, 0}};
  for (const auto& l : domain.loops)
    for (const Vec2 p : l.points) {
      b.lo.x = std::min(b.lo.x, p.x);
      b.lo.y = std::min(b.lo.y, p.y);
      b.hi.x = std::max(b.hi.x, p.x);
      b.hi.y = std::max(b.hi.y, p.y);
    }
  if (b.lo.x > b.hi.x) throw InputError(domain.source + ": empty domain");
  return b;
}

RuleGeometry rule_geometry(const Domain2D& domain) {
  std::map<int, std::vector<std::vector<Vec3>>> lines;
  for (const auto& l : domain.loops) {
    const std::size_t n = l.points.size();
    int current = 0;
    std::vector<Vec3>* line = nullptr;
    for (std::size_t i = 0; i < n; ++i) {
      // A run of consecutive segments on one curve becomes one polyline.
      if (line == nullptr || l.curve_tags[i] != current) {
        current = l.curve_tags[i];
        line = &lines[current].emplace_back();
        line->push_back(lift(l.points[i]));
      }
      line->push_back(lift(l.points[(i + 1) % n]));
    }
  }
  RuleGeometry g;
  for (auto& [tag, ls] : lines) g.entities.push_back({tag, std::move(ls)});
  return g;
}

namespace {

/// Largest growth of the default size per unit distance (h(p) <= h(q) + g |p - q|): neighbouring
/// elements differ by at most about 1 + g. The weighted mean alone grew from a 0.05-radius hole's
/// 0.045 to the plate's 1.4 within one unit (a factor 30), and the front stuck there.
constexpr double kDefaultGradation = 0.3;

/// Lower the grid values h (nx x ny, x fastest, spacing step) until h_i <= h_j + g d_ij between
/// neighbouring grid points.
void limit_gradation(std::vector<double>& h, int nx, int ny, double step, double g) {
  // Alternating forward and backward sweeps over the 8-neighbourhood (a Gauss-Seidel fast sweep
  // of h_i = min(h_i, h_j + g d_ij)); each only lowers values, so it ends, usually in 2 or 3.
  const double axis = g * step, diag = g * step * std::sqrt(2.0);
  auto at = [&](int x, int y) -> double& { return h[std::size_t(y) * std::size_t(nx) + x]; };
  for (int it = 0; it < 64; ++it) {
    bool changed = false;
    for (int dir : {1, -1}) {
      const int y0 = dir > 0 ? 0 : ny - 1, x0 = dir > 0 ? 0 : nx - 1;
      for (int y = y0; y >= 0 && y < ny; y += dir)
        for (int x = x0; x >= 0 && x < nx; x += dir) {
          double v = at(x, y);
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int u = x + dx, w = y + dy;
              if ((dx == 0 && dy == 0) || u < 0 || w < 0 || u >= nx || w >= ny) continue;
              v = std::min(v, at(u, w) + (dx != 0 && dy != 0 ? diag : axis));
            }
          if (v < at(x, y)) {
            at(x, y) = v;
            changed = true;
          }
        }
    }
    if (!changed) break;
  }
}

}  // namespace

GridField boundary_size_field(const Domain2D& domain, int cells) {
  /// A boundary segment prepared for the weighted mean.
  struct Segment {
    Vec2 a;           ///< start
    Vec2 ab;          ///< end - start
    double inv_len2;  ///< 1 / |ab|^2
    double length;    ///< |ab|
    double soft2;     ///< (|ab| / 2)^2, the softening of the distance
  };
  /// Segments grouped by a coarse bucket grid, with the sums a far point needs.
  struct Cluster {
    std::vector<std::size_t> members;  ///< indices into segs
    double length = 0;                 ///< sum of l
    double length2 = 0;                ///< sum of l^2
    double soft2 = 0;                  ///< length-weighted mean softening
    Vec2 centre;                       ///< length-weighted centre of the segment midpoints
    double radius = 0;                 ///< farthest segment end from the centre
  };
  std::vector<Segment> segs;
  for (const auto& l : domain.loops)
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      const Vec2 a = l.points[i], ab = l.points[(i + 1) % l.points.size()] - a;
      const double len2 = dot(ab, ab);
      if (len2 > 0) segs.push_back({a, ab, 1.0 / len2, std::sqrt(len2), 0.25 * len2});
    }
  if (segs.empty()) throw InputError(domain.source + ": no boundary segments");
  const Box box = bounding_box(domain);
  // About 16 segments per cluster, at most 64 x 64 clusters.
  const double extent = std::max({box.hi.x - box.lo.x, box.hi.y - box.lo.y, 1e-300});
  const int per_side =
      std::clamp(static_cast<int>(std::sqrt(static_cast<double>(segs.size()) / 16.0)), 1, 64);
  const double csize = extent / per_side;
  std::map<std::pair<int, int>, Cluster> by_cell;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const Vec2 mid = segs[k].a + 0.5 * segs[k].ab;
    const auto key = std::make_pair(static_cast<int>((mid.x - box.lo.x) / csize),
                                    static_cast<int>((mid.y - box.lo.y) / csize));
    Cluster& c = by_cell[key];
    c.members.push_back(k);
    c.length += segs[k].length;
    c.length2 += segs[k].length * segs[k].length;
    c.soft2 += segs[k].length * segs[k].soft2;
    c.centre = c.centre + segs[k].length * mid;
  }
  std::vector<Cluster> clusters;
  for (auto& [key, c] : by_cell) {
    c.centre = (1.0 / c.length) * c.centre;
    c.soft2 /= c.length;
    for (const std::size_t k : c.members)
      c.radius =
          std::max({c.radius, norm(segs[k].a - c.centre), norm(segs[k].a + segs[k].ab - c.centre)});
    clusters.push_back(std::move(c));
  }
  GridField g;
  g.setup(box, cells, 2);
  // w = l / r2^(3/2) with r2 = distance^2 + (l/2)^2; only squared distances and one square root
  // per term. A cluster seen from farther than 6 times its radius acts as one segment of its
  // total length at its centre: the kernel varies by a few percent across it there, the result
  // stays a weighted mean of segment lengths (so within [min, max]), and the cost per grid point
  // drops from all segments to the clusters plus the nearby segments. Rows run in parallel.
  tbb::parallel_for(0, g.n_[1], [&](int iy) {
    const double y = g.origin_.y + iy * g.step_;
    for (int ix = 0; ix < g.n_[0]; ++ix) {
      const Vec2 p{g.origin_.x + ix * g.step_, y};
      double wsum = 0, lsum = 0;
      for (const Cluster& c : clusters) {
        const Vec2 pc = p - c.centre;
        const double d2 = dot(pc, pc);
        if (d2 > 36.0 * c.radius * c.radius) {
          const double r2 = d2 + c.soft2;
          const double f = 1.0 / (r2 * std::sqrt(r2));
          wsum += c.length * f;
          lsum += c.length2 * f;
          continue;
        }
        for (const std::size_t k : c.members) {
          const Segment& s = segs[k];
          const Vec2 ap = p - s.a;
          const double t = std::clamp(dot(ap, s.ab) * s.inv_len2, 0.0, 1.0);
          const Vec2 q = ap - t * s.ab;
          const double r2 = dot(q, q) + s.soft2;
          const double w = s.length / (r2 * std::sqrt(r2));
          wsum += w;
          lsum += w * s.length;
        }
      }
      g.values_[static_cast<std::size_t>(iy) * g.n_[0] + ix] = lsum / wsum;
    }
  });
  limit_gradation(g.values_, g.n_[0], g.n_[1], g.step_, kDefaultGradation);
  return g;
}

}  // namespace ila
