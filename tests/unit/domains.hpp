// Domains made in code for the 2-D mesher tests: polygons split into segments of about h.
#pragma once
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "ila/domain.hpp"

namespace ila::shapes {

/// A loop through `corners` (closed), each side split into round(len / h) segments (>= 1);
/// if the loop ends up odd, its longest side gets one more segment.
inline BoundaryLoop polygon_loop(const std::vector<Vec2>& corners, double h, int tag) {
  const std::size_t n = corners.size();
  std::vector<int> k(n);
  int total = 0;
  std::size_t longest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double l = norm(corners[(i + 1) % n] - corners[i]);
    k[i] = std::max(1, int(std::lround(l / h)));
    total += k[i];
    if (l / k[i] > norm(corners[(longest + 1) % n] - corners[longest]) / k[longest]) longest = i;
  }
  if (total % 2) ++k[longest];
  BoundaryLoop loop;
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < k[i]; ++j) {
      const double t = double(j) / k[i];
      loop.points.push_back((1 - t) * corners[i] + t * corners[(i + 1) % n]);
      loop.curve_tags.push_back(tag + int(i));
    }
  return loop;
}

/// A circle of radius r around c with m segments (m even), counter-clockwise (cw = clockwise).
inline BoundaryLoop circle_loop(Vec2 c, double r, int m, bool cw, int tag) {
  BoundaryLoop loop;
  for (int i = 0; i < m; ++i) {
    const double a = 2 * M_PI * (cw ? -i : i) / m;
    loop.points.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    loop.curve_tags.push_back(tag);
  }
  return loop;
}

/// Rectangle [0,w]x[0,h] split with size s.
inline Domain2D rectangle(double w, double hgt, double s) {
  Domain2D d;
  d.source = "rectangle";
  d.loops.push_back(polygon_loop({{0, 0}, {w, 0}, {w, hgt}, {0, hgt}}, s, 1));
  return d;
}

/// Square plate [0,L]^2 with a central circular hole of radius r, size s.
inline Domain2D plate_with_hole(double L, double r, double s) {
  Domain2D d;
  d.source = "plate-with-hole";
  d.loops.push_back(polygon_loop({{0, 0}, {L, 0}, {L, L}, {0, L}}, s, 1));
  int m = std::max(8, int(std::lround(2 * M_PI * r / s)));
  m += m % 2;
  d.loops.push_back(circle_loop({L / 2, L / 2}, r, m, true, 5));
  return d;
}

/// The property tests' random domain: a star-shaped polygon with corners at radii
/// 6 + 0.5 * radii[i] around the origin, and 0-2 holes (circles of radius 1.2, 12 segments).
inline Domain2D star_with_holes(const std::vector<int>& radii, int holes, double h) {
  Domain2D d;
  d.source = "random";
  std::vector<Vec2> outer;
  const std::size_t n = radii.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * M_PI * double(i) / double(n);
    const double r = 6.0 + double(radii[i]) * 0.5;  // 6 .. 10
    outer.push_back({r * std::cos(a), r * std::sin(a)});
  }
  d.loops.push_back(polygon_loop(outer, h, 1));
  for (int k = 0; k < holes; ++k) {
    const double a = 2 * M_PI * k / std::max(1, holes);
    const Vec2 c = holes == 1 ? Vec2{0, 0} : Vec2{2.8 * std::cos(a), 2.8 * std::sin(a)};
    d.loops.push_back(circle_loop(c, 1.2, 12, true, 100 + k));
  }
  return d;
}

/// An OpenCASCADE .geo of a 10 x 6 plate fragmented by 1..max_disks random disks of radius
/// r0..r0 + 1 (BooleanFragments; the disks may overlap each other and make more faces). Circles
/// cross or miss each other clearly: a near-tangency (a gap of 0.005) pinches a face to a width
/// no element of the size can take. Draws from `rng` in a fixed order (count, then each disk).
inline std::string fragment_plate_geo(std::mt19937& rng, int max_disks, double r0) {
  std::uniform_real_distribution<double> u(0, 1);
  const int disks = 1 + int(u(rng) * max_disks);
  std::string geo = "SetFactory(\"OpenCASCADE\");\nRectangle(1) = {0, 0, 0, 10, 6};\n";
  std::vector<std::array<double, 3>> placed;
  while (int(placed.size()) < disks) {
    const double r = r0 + u(rng), x = 0.3 + r + u(rng) * (9.4 - 2 * r),
                 y = 0.3 + r + u(rng) * (5.4 - 2 * r);
    bool clear = true;
    for (const auto& [px, py, pr] : placed) {
      const double dist = std::hypot(x - px, y - py);
      clear &= std::fabs(dist - (r + pr)) > 0.3 && std::fabs(dist - std::fabs(r - pr)) > 0.3;
    }
    if (!clear) continue;
    placed.push_back({x, y, r});
    geo += "Disk(" + std::to_string(placed.size() + 1) + ") = {" + std::to_string(x) + ", " +
           std::to_string(y) + ", 0, " + std::to_string(r) + "};\n";
  }
  return geo + "BooleanFragments{ Surface{1}; Delete; }{ Surface{2:" + std::to_string(disks + 1) +
         "}; Delete; }\n";
}

}  // namespace ila::shapes
