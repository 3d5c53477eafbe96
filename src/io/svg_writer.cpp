// mesh_to_svg: a compact SVG of a planar quad mesh coloured by scaled Jacobian. Coordinates are
// integers in tenths of a pixel inside a scale(.1) group, and quads are drawn as relative moves
// grouped into one path per colour step, so 100k quads stay near 3 MB.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "ila/quality.hpp"
#include "ila/svg.hpp"

namespace ila {

namespace {

/// Colour of the inverted / degenerate quads (SJ <= 0): outside the red-green scale.
constexpr const char* kInvertedColour = "#6a006a";
/// Margin around the mesh drawing, in px.
constexpr double kMargin = 10;
/// Width of the legend column, in px.
constexpr double kLegendWidth = 170;

/// One RGB colour.
struct Rgb {
  double r;  ///< red in [0, 255]
  double g;  ///< green in [0, 255]
  double b;  ///< blue in [0, 255]
};
constexpr Rgb kRed{215, 38, 38};      ///< SJ 0
constexpr Rgb kYellow{245, 215, 50};  ///< SJ 0.5
constexpr Rgb kGreen{35, 155, 65};    ///< SJ 1

/// Linear blend of two colours.
Rgb mix(Rgb a, Rgb b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

/// Appends integers with the shortest separators SVG path data allows.
struct PathWriter {
  std::string& out;  ///< text being written
  /// Append v, preceded by a space unless it starts with '-' or follows a command letter.
  void num(std::int64_t v, bool after_command) {
    if (!after_command && v >= 0) out += ' ';
    char buf[24];
    auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, res.ptr);
  }
};

/// x / 10 with one decimal at most ("12", "12.5"), for attributes in the scaled group.
std::string tenths(double v) {
  const auto r = static_cast<long long>(std::llround(v * 10));
  return r % 10 == 0 ? fmt::format("{}", r / 10)
                     : fmt::format("{:.1f}", static_cast<double>(r) / 10);
}

}  // namespace

std::string sj_colour(double sj) {
  const double t = std::clamp(std::isfinite(sj) ? sj : 0.0, 0.0, 1.0);
  const Rgb c = t < 0.5 ? mix(kRed, kYellow, t / 0.5) : mix(kYellow, kGreen, (t - 0.5) / 0.5);
  return fmt::format("#{:02x}{:02x}{:02x}", static_cast<int>(std::lround(c.r)),
                     static_cast<int>(std::lround(c.g)), static_cast<int>(std::lround(c.b)));
}

std::string mesh_to_svg(const Mesh& mesh, const SvgOptions& opt) {
  const ElementQuality eq = measure_elements(mesh);
  if (eq.kind != MeshKind::Planar || mesh.quads.empty())
    throw std::invalid_argument("mesh_to_svg: not a planar quad mesh");
  for (const Quad& q : mesh.quads)
    for (Index v : q)
      if (v < 0 || static_cast<std::size_t>(v) >= mesh.nodes.size())
        throw std::invalid_argument("mesh_to_svg: quad refers to a missing node");

  // Bounding box of the quads' nodes and the px scale.
  double xmin = mesh.nodes[mesh.quads[0][0]].x, xmax = xmin;
  double ymin = mesh.nodes[mesh.quads[0][0]].y, ymax = ymin;
  double edge_sum = 0;
  for (const Quad& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      const Vec3 p = mesh.nodes[q[i]];
      xmin = std::min(xmin, p.x);
      xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y);
      ymax = std::max(ymax, p.y);
      edge_sum += norm(xy(mesh.nodes[q[(i + 1) % 4]] - p));
    }
  const double extent = std::max(xmax - xmin, ymax - ymin);
  const double s = extent > 0 ? opt.size / extent : 1.0;
  const double draw_w = (xmax - xmin) * s, draw_h = (ymax - ymin) * s;
  const double width = draw_w + 2 * kMargin + (opt.legend ? kLegendWidth : 0);
  // Node positions in tenths of a px, y up.
  std::vector<std::int64_t> px(mesh.nodes.size()), py(mesh.nodes.size());
  for (const Quad& q : mesh.quads)
    for (Index v : q) {
      px[v] = std::llround((kMargin + (mesh.nodes[v].x - xmin) * s) * 10);
      py[v] = std::llround((kMargin + (ymax - mesh.nodes[v].y) * s) * 10);
    }
  const double mean_edge_px = edge_sum * s / static_cast<double>(4 * mesh.quads.size());
  const double edge_w = std::clamp(0.06 * mean_edge_px, 0.05, 1.0);
  const double boundary_w = std::max(std::clamp(0.2 * mean_edge_px, 0.8, 3.0), 2 * edge_w);

  // Quads grouped by colour step: level -1 holds the inverted ones.
  const int levels = std::max(opt.colour_levels, 2);
  std::vector<std::vector<std::size_t>> by_level(static_cast<std::size_t>(levels) + 1);
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) {
    const double sj = eq.scaled_jacobian[i];
    const int level = !(sj > 0) ? -1 : std::min(levels - 1, static_cast<int>(sj * levels));
    by_level[static_cast<std::size_t>(level + 1)].push_back(i);
  }
  std::vector<Index> irregular;
  if (opt.mark_irregular) irregular = irregular_vertices(mesh);
  const std::size_t inverted = by_level[0].size();
  // The legend: title, bar (40..200), then 3 to 5 lines of 16 px.
  const double legend_h = 232 + 16.0 * (2 + (inverted > 0) + !irregular.empty());
  const double height = std::max(draw_h + 2 * kMargin, opt.legend ? legend_h : 0.0);

  std::string out;
  out.reserve(mesh.quads.size() * 32 + 4096);
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\">\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n",
      tenths(width), tenths(height));

  out += fmt::format(
      "<g transform=\"scale(.1)\" stroke=\"#222\" stroke-width=\"{}\" stroke-linejoin=\"round\">\n",
      tenths(edge_w * 10));
  PathWriter w{out};
  for (std::size_t l = 0; l < by_level.size(); ++l) {
    if (by_level[l].empty()) continue;
    const std::string colour =
        l == 0 ? std::string(kInvertedColour)
               : sj_colour((static_cast<double>(l - 1) + 0.5) / static_cast<double>(levels));
    out += "<path fill=\"" + colour + "\" d=\"";
    for (std::size_t e : by_level[l]) {
      const Quad& q = mesh.quads[e];
      out += 'M';
      w.num(px[q[0]], true);
      w.num(py[q[0]], false);
      out += 'l';
      for (int i = 1; i < 4; ++i) {
        w.num(px[q[i]] - px[q[i - 1]], i == 1);
        w.num(py[q[i]] - py[q[i - 1]], false);
      }
      out += 'z';
    }
    out += "\"/>\n";
  }
  // Boundary: edges used by one quad.
  std::vector<std::pair<std::uint64_t, Seg>> edges;
  edges.reserve(mesh.quads.size() * 4);
  for (const Quad& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      const Index a = q[i], b = q[(i + 1) % 4];
      const auto lo = static_cast<std::uint32_t>(std::min(a, b));
      const auto hi = static_cast<std::uint32_t>(std::max(a, b));
      edges.push_back({(std::uint64_t{lo} << 32) | hi, Seg{a, b}});
    }
  std::sort(edges.begin(), edges.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  out += fmt::format(
      "<path fill=\"none\" stroke=\"#000\" stroke-width=\"{}\" stroke-linecap=\"round\" d=\"",
      tenths(boundary_w * 10));
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].first == edges[i].first) ++j;
    if (j - i == 1) {
      const Seg sg = edges[i].second;
      out += 'M';
      w.num(px[sg[0]], true);
      w.num(py[sg[0]], false);
      out += 'l';
      w.num(px[sg[1]] - px[sg[0]], true);
      w.num(py[sg[1]] - py[sg[0]], false);
    }
    i = j;
  }
  out += "\"/>\n";
  if (!irregular.empty()) {
    const auto r = std::llround(std::clamp(0.25 * mean_edge_px, 1.0, 4.0) * 10);
    out += fmt::format("<path fill=\"none\" stroke=\"#1040ff\" stroke-width=\"{}\" d=\"",
                       tenths(std::max(edge_w, 0.4) * 20));
    for (Index v : irregular)
      out += fmt::format("M{} {}a{} {} 0 1 0 {} 0a{} {} 0 1 0 {} 0", px[v] - r, py[v], r, r, 2 * r,
                         r, r, -2 * r);
    out += "\"/>\n";
  }
  out += "</g>\n";

  if (opt.legend) {
    const double lx = draw_w + 2 * kMargin + 10, bar_top = 40, bar_h = 160;
    out +=
        "<defs><linearGradient id=\"sj\" x1=\"0\" y1=\"0\" x2=\"0\" y2=\"1\">"
        "<stop offset=\"0\" stop-color=\"" +
        sj_colour(1) + "\"/><stop offset=\".5\" stop-color=\"" + sj_colour(0.5) +
        "\"/><stop offset=\"1\" stop-color=\"" + sj_colour(0) + "\"/></linearGradient></defs>\n";
    out += fmt::format("<g font-family=\"sans-serif\" font-size=\"12\" fill=\"#000\">\n");
    if (!opt.title.empty()) {
      std::string t;
      for (char c : opt.title) t += c == '<' ? "&lt;" : c == '&' ? "&amp;" : std::string(1, c);
      out += fmt::format("<text x=\"{}\" y=\"16\">{}</text>\n", tenths(lx), t);
    }
    out += fmt::format("<text x=\"{}\" y=\"{}\">scaled Jacobian</text>\n", tenths(lx),
                       tenths(bar_top - 8));
    out += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"18\" height=\"{}\" fill=\"url(#sj)\" stroke=\"#000\" "
        "stroke-width=\".5\"/>\n",
        tenths(lx), tenths(bar_top), tenths(bar_h));
    for (int k = 0; k <= 4; ++k) {
      const double v = 1.0 - 0.25 * k, y = bar_top + bar_h * 0.25 * k;
      out += fmt::format(
          "<path d=\"M{0} {1}h5\" stroke=\"#000\"/><text x=\"{2}\" y=\"{3}\">{4:.2f}</text>\n",
          tenths(lx + 18), tenths(y), tenths(lx + 26), tenths(y + 4), v);
    }
    double ty = bar_top + bar_h + 22;
    const Stats st = statistics(eq.scaled_jacobian);
    auto line = [&](const std::string& text) {
      out += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", tenths(lx), tenths(ty), text);
      ty += 16;
    };
    line(fmt::format("{} quads", mesh.quads.size()));
    line(fmt::format("min SJ {:.3f}", st.min));
    line(fmt::format("mean SJ {:.3f}", st.mean));
    if (inverted) {
      out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"10\" height=\"10\" fill=\"{}\"/>\n",
                         tenths(lx), tenths(ty - 9), kInvertedColour);
      out += fmt::format("<text x=\"{}\" y=\"{}\">{} inverted</text>\n", tenths(lx + 14),
                         tenths(ty), inverted);
      ty += 16;
    }
    if (!irregular.empty()) line(fmt::format("{} irregular (blue)", irregular.size()));
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace ila
