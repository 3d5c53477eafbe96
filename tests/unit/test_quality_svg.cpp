// mesh_to_svg: structure, colours, legend and size of the picture.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ila/quality.hpp"
#include "ila/svg.hpp"

using namespace ila;

namespace {

/// An n x n grid of unit squares with the interior nodes shifted by `wobble` (deterministic).
Mesh grid(int n, double wobble = 0) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      const double d = inner ? wobble * (((i * 7 + j * 13) % 5) - 2) / 2.0 : 0.0;
      m.add_node({i + d, 0.5 * j - 0.5 * d, 0});
    }
  auto id = [n](int i, int j) { return static_cast<Index>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  m.normalise_tags();
  return m;
}

/// Occurrences of s in text.
std::size_t count(const std::string& text, const std::string& s) {
  std::size_t n = 0;
  for (auto p = text.find(s); p != std::string::npos; p = text.find(s, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(QualitySvg, ColourMapEnds) {
  EXPECT_EQ(sj_colour(0), "#d72626");
  EXPECT_EQ(sj_colour(-3), "#d72626");
  EXPECT_EQ(sj_colour(0.5), "#f5d732");
  EXPECT_EQ(sj_colour(1), "#239b41");
}

TEST(QualitySvg, DrawsQuadsBoundaryAndLegend) {
  const Mesh m = grid(3);
  const std::string svg = mesh_to_svg(m);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "z") - count(svg, "font-size"), 9u);  // one closed subpath per quad
  EXPECT_EQ(count(svg, "<g"), 2u);  // the drawing and the legend, never one per element
  EXPECT_NE(svg.find("9 quads"), std::string::npos);
  EXPECT_NE(svg.find("min SJ 1.000"), std::string::npos);
  EXPECT_NE(svg.find("mean SJ 1.000"), std::string::npos);
  EXPECT_NE(svg.find("linearGradient"), std::string::npos);
  EXPECT_NE(svg.find(">0.50<"), std::string::npos);  // a tick label
  // Aspect kept: 3 x 1.5 mesh drawn 1000 x 500 px plus margins (and a legend column).
  EXPECT_NE(svg.find("height=\"520\""), std::string::npos);
  // Boundary: 12 segments in the thick path.
  const auto b = svg.find("stroke=\"#000\" stroke-width");
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(count(svg.substr(b, svg.find("/>", b) - b), "M"), 12u);
}

TEST(QualitySvg, YAxisPointsUp) {
  Mesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.quads = {{0, 1, 2, 3}};
  SvgOptions o;
  o.legend = false;
  o.size = 100;
  const std::string svg = mesh_to_svg(m, o);
  // Node 0 (0, 0) is at the bottom left: px (10, 110) in tenths -> "M100 1100".
  EXPECT_NE(svg.find("M100 1100l1000 0 0-1000-1000 0z"), std::string::npos) << svg;
}

TEST(QualitySvg, InvertedAndIrregularAreMarked) {
  Mesh m = grid(4, 0.3);
  std::swap(m.quads[5][1], m.quads[5][3]);
  const std::string svg = mesh_to_svg(m);
  EXPECT_NE(svg.find("#6a006a"), std::string::npos);
  EXPECT_NE(svg.find("1 inverted"), std::string::npos);
  Mesh hexagon;
  hexagon.nodes = {{0, 0, 0}};
  for (int k = 0; k < 6; ++k) hexagon.add_node({std::cos(M_PI * k / 3), std::sin(M_PI * k / 3), 0});
  hexagon.quads = {{0, 1, 2, 3}, {0, 3, 4, 5}, {0, 5, 6, 1}};
  const std::string h = mesh_to_svg(hexagon);
  EXPECT_NE(h.find("1 irregular"), std::string::npos);
  EXPECT_NE(h.find("#1040ff"), std::string::npos);
}

TEST(QualitySvg, RejectsNonPlanarMeshes) {
  Mesh s;
  s.kind = MeshKind::Surface;
  s.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}};
  s.quads = {{0, 1, 2, 3}};
  EXPECT_THROW(mesh_to_svg(s), std::invalid_argument);
  EXPECT_THROW(mesh_to_svg(Mesh{}), std::invalid_argument);
}

TEST(QualitySvg, StaysSmallForAHundredThousandQuads) {
  const Mesh m = grid(317, 0.2);  // 100 489 quads
  const std::string svg = mesh_to_svg(m);
  EXPECT_LT(svg.size(), 45u * m.quads.size()) << svg.size();
  EXPECT_LE(count(svg, "<path"), 40u);
}
