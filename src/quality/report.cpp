// Statistics, histograms, size conformity and the JSON / text forms of a QualityReport.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

namespace ila {

namespace {

/// numpy's linear-interpolation percentile of sorted values (its _lerp, for the same rounding).
double percentile_sorted(const std::vector<double>& v, double q) {
  const double index = q / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(index));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double t = index - static_cast<double>(lo);
  const double a = v[lo], b = v[hi], d = b - a;
  return t >= 0.5 ? b - d * (1 - t) : a + d * t;
}

/// Stats as meshcheck writes them: {} when empty.
nlohmann::json stats_json(const Stats& s) {
  if (s.count == 0) return nlohmann::json::object();
  return {{"min", s.min}, {"p01", s.p01}, {"mean", s.mean}, {"median", s.median}, {"max", s.max}};
}

/// Topology of a surface as JSON (keys as meshcheck's where it has them).
nlohmann::json topology_json(const SurfaceTopology& t) {
  nlohmann::json j = {{"vertices", t.vertices},
                      {"edges", t.edges},
                      {"quads", t.faces},
                      {"open_edges", t.open_edges},
                      {"non_manifold_edges", t.nonmanifold_edges},
                      {"non_manifold_vertices", t.nonmanifold_vertices},
                      {"misoriented_edges", t.misoriented_edges},
                      {"components", t.components},
                      {"euler_characteristic", t.euler_characteristic},
                      {"enclosed_volume", t.enclosed_volume},
                      {"closed", t.closed()},
                      {"manifold", t.manifold()},
                      {"consistently_oriented", t.oriented()},
                      {"outward", t.outward()},
                      {"even", t.even()}};
  j["genus"] = t.genus ? nlohmann::json(*t.genus) : nlohmann::json(nullptr);
  return j;
}

/// "yes" / "no".
const char* yn(bool b) {
  return b ? "yes" : "no";
}

/// One table row of statistics.
std::string stats_row(const char* name, const Stats& s) {
  if (s.count == 0) return fmt::format("  {:<18}{:>10}\n", name, "-");
  return fmt::format("  {:<18}{:>10.4g}{:>10.4g}{:>10.4g}{:>10.4g}{:>10.4g}\n", name, s.min, s.p01,
                     s.mean, s.median, s.max);
}

}  // namespace

Stats statistics(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  Stats s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (double v : values) sum += v;
  s.min = values.front();
  s.max = values.back();
  s.mean = sum / static_cast<double>(values.size());
  s.p01 = percentile_sorted(values, 1);
  s.median = percentile_sorted(values, 50);
  return s;
}

Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(static_cast<std::size_t>(std::max(bins, 1)), 0);
  const double width = (hi - lo) / static_cast<double>(h.counts.size());
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    if (v < lo) {
      ++h.below;
    } else if (v > hi) {
      ++h.above;
    } else {
      auto b = static_cast<std::size_t>((v - lo) / width);
      h.counts[std::min(b, h.counts.size() - 1)]++;  // hi itself falls in the last bin
    }
  }
  return h;
}

std::string histogram_text(const Histogram& h, int width) {
  std::size_t top = std::max(h.below, h.above);
  for (std::size_t c : h.counts) top = std::max(top, c);
  auto bar = [&](std::size_t c) {
    if (top == 0 || c == 0) return std::string();
    const auto n = static_cast<std::size_t>(
        std::ceil(static_cast<double>(c) * width / static_cast<double>(top)));
    return std::string(n, '#');
  };
  std::string out;
  if (h.below)
    out += fmt::format("  {:>13} {:>8} {}\n", fmt::format("< {:.2f}", h.lo), h.below, bar(h.below));
  const double step = (h.hi - h.lo) / static_cast<double>(h.counts.size());
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    const double a = h.lo + step * static_cast<double>(i);
    const bool last = i + 1 == h.counts.size();
    const std::string range =
        fmt::format("[{:.2f}, {:.2f}{}", a, last ? h.hi : a + step, last ? ']' : ')');
    out += fmt::format("  {:>13} {:>8} {}\n", range, h.counts[i], bar(h.counts[i]));
  }
  if (h.above)
    out += fmt::format("  {:>13} {:>8} {}\n", fmt::format("> {:.2f}", h.hi), h.above, bar(h.above));
  return out;
}

SizeConformity size_conformity(const Mesh& mesh, const std::function<double(Vec3)>& h) {
  return quality_detail::size_conformity(mesh, measure_elements(mesh).size, h);
}

SizeConformity quality_detail::size_conformity(const Mesh& mesh, const std::vector<double>& size,
                                               const std::function<double(Vec3)>& h) {
  const bool vol = mesh.kind == MeshKind::Volume || !mesh.hexes.empty();  // as checked_kind
  const std::size_t n = size.size();
  std::vector<double> ratio(n);
  std::size_t within = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 c;
    if (vol) {
      for (Index v : mesh.hexes[i]) c = c + mesh.nodes[v];
      c = c * (1.0 / 8.0);
    } else {
      for (Index v : mesh.quads[i]) c = c + mesh.nodes[v];
      c = c * 0.25;
    }
    ratio[i] = size[i] / h(c);
    if (ratio[i] > 0.7 && ratio[i] < 1.4) ++within;
  }
  SizeConformity s;
  s.ratio = statistics(ratio);
  s.within = n ? static_cast<double>(within) / static_cast<double>(n) : 0.0;
  return s;
}

nlohmann::json to_json(const QualityReport& r) {
  using nlohmann::json;
  json j;
  j["file"] = r.file;
  j["valid"] = r.valid;
  j["problems"] = r.problems;
  j["warnings"] = r.warnings;
  j["elements"] = r.elements;
  j["other_elements"] = json::object();
  for (const auto& [k, v] : r.other_elements) j["other_elements"][k] = v;
  if (r.kind == MeshKind::Planar) j["dim"] = 2;
  if (r.kind == MeshKind::Volume) j["dim"] = 3;
  if (r.kind == MeshKind::Surface) {
    j["dim"] = "surface";
    j["quads"] = r.elements;
  }
  j["scaled_jacobian"] = stats_json(r.scaled_jacobian);
  if (!r.measured && r.nodes == 0) return j;
  j["nodes"] = r.nodes;
  j["duplicate_nodes"] = r.duplicate_nodes;
  if (!r.measured) return j;
  j["edge_ratio"] = stats_json(r.edge_ratio);
  j["inverted"] = r.inverted;
  j["sj_below"] = json::object();
  for (const auto& [t, f] : r.sj_below) j["sj_below"][fmt::format("{}", t)] = f;
  j["sj_histogram"] = {{"lo", r.sj_histogram.lo},
                       {"hi", r.sj_histogram.hi},
                       {"counts", r.sj_histogram.counts},
                       {"below", r.sj_histogram.below},
                       {"above", r.sj_histogram.above}};
  if (r.kind != MeshKind::Volume) {
    j["min_angle"] = stats_json(r.min_angle);
    j["max_angle"] = stats_json(r.max_angle);
    j["skew"] = stats_json(r.skew);
    j["taper"] = stats_json(r.taper);
    j["area"] = r.measure;
  }
  if (r.kind == MeshKind::Planar) {
    j["orientation"] = r.clockwise ? "clockwise (metrics taken with -z)" : "counter-clockwise";
    j["boundary_edges"] = r.boundary_edges;
    j["interior_vertices"] = r.interior_vertices;
    j["irregular_interior_vertex_count"] = r.irregular_vertices;
    j["irregular_interior_vertices"] = r.irregular_fraction;  // a fraction, as in meshcheck
  }
  if (r.kind == MeshKind::Volume) {
    j["volume"] = r.measure;
    j["boundary_quads"] = r.boundary_quads;
    j["interior_edges"] = r.interior_edges;
    j["irregular_interior_edge_count"] = r.irregular_edges;
    j["irregular_interior_edges"] = r.irregular_fraction;  // a fraction, as in meshcheck
    if (r.surface) j["boundary"] = topology_json(*r.surface);
  }
  if (r.kind == MeshKind::Surface) {
    j["quad_scaled_jacobian"] = j["scaled_jacobian"];
    if (r.surface) {
      j.update(topology_json(*r.surface));
      j["quads"] = r.elements;
    }
  }
  if (r.size) {
    j["size_ratio"] = stats_json(r.size->ratio);
    j["size_within_0.7_1.4"] = r.size->within;
  }
  return j;
}

std::string to_text(const QualityReport& r) {
  std::string out;
  const char* what = r.kind == MeshKind::Planar   ? "planar quad mesh"
                     : r.kind == MeshKind::Volume ? "hex mesh"
                                                  : "quad surface";
  const char* elem = r.kind == MeshKind::Volume ? "hexes" : "quads";
  out += fmt::format("{}: {}, {} {}, {} nodes\n", r.file.empty() ? "mesh" : r.file, what,
                     r.elements, elem, r.nodes);
  if (r.valid) {
    out += "verdict: VALID\n";
  } else {
    out += fmt::format("verdict: INVALID ({} problem{})\n", r.problems.size(),
                       r.problems.size() == 1 ? "" : "s");
    for (const auto& p : r.problems) out += fmt::format("  PROBLEM: {}\n", p);
  }
  for (const auto& w : r.warnings) out += fmt::format("  warning: {}\n", w);
  if (!r.measured) return out;
  if (r.kind == MeshKind::Planar)
    out += fmt::format(
        "orientation: {}; boundary edges: {}; area: {:.10g}\n"
        "interior vertices: {}, irregular (valence != 4): {} ({:.1f}%)\n",
        r.clockwise ? "clockwise" : "counter-clockwise", r.boundary_edges, r.measure,
        r.interior_vertices, r.irregular_vertices, 100 * r.irregular_fraction);
  if (r.kind == MeshKind::Volume)
    out += fmt::format(
        "volume: {:.10g}; boundary quads: {}\n"
        "interior edges: {}, irregular (not in 4 hexes): {} ({:.1f}%)\n",
        r.measure, r.boundary_quads, r.interior_edges, r.irregular_edges,
        100 * r.irregular_fraction);
  if (r.surface) {
    const SurfaceTopology& t = *r.surface;
    out += fmt::format(
        "{}closed: {}, manifold: {}, oriented: {}, outward: {}, even: {}\n"
        "  V {} E {} F {}, Euler characteristic {}, components {}, genus {}, enclosed volume "
        "{:.10g}\n",
        r.kind == MeshKind::Volume ? "boundary surface: " : "surface: ", yn(t.closed()),
        yn(t.manifold()), yn(t.oriented()), yn(t.outward()), yn(t.even()), t.vertices, t.edges,
        t.faces, t.euler_characteristic, t.components,
        t.genus ? std::to_string(*t.genus) : std::string("-"), t.enclosed_volume);
  }
  out += fmt::format("  {:<18}{:>10}{:>10}{:>10}{:>10}{:>10}\n", "metric", "min", "p01", "mean",
                     "median", "max");
  out += stats_row("scaled Jacobian", r.scaled_jacobian);
  if (r.kind != MeshKind::Volume) {
    out += stats_row("min angle (deg)", r.min_angle);
    out += stats_row("max angle (deg)", r.max_angle);
  }
  out += stats_row("edge ratio", r.edge_ratio);
  if (r.kind != MeshKind::Volume) {
    out += stats_row("skew", r.skew);
    out += stats_row("taper", r.taper);
  }
  if (r.size) {
    out += stats_row("size / h", r.size->ratio);
    out += fmt::format("size within (0.7, 1.4) of h: {:.1f}%\n", 100 * r.size->within);
  }
  out += "scaled Jacobian below:";
  for (const auto& [t, f] : r.sj_below) out += fmt::format("  {}: {:.2f}%", t, 100 * f);
  out += fmt::format("; inverted (<= 0): {}\n", r.inverted);
  out += "scaled Jacobian histogram:\n" + histogram_text(r.sj_histogram);
  return out;
}

}  // namespace ila
