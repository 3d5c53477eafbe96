// read_geometry_2d: format dispatch, boundary discretisation (graded, even segment count) and the
// validity checks every planar domain passes (simple disjoint loops, holes inside, orientation).
#include "io/geometry2d.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>

#include "ila/error.hpp"

namespace ila {
namespace geometry {

namespace {

/// More boundary segments than this is a size far too small for the model: refuse early.
constexpr double kMaxSegments = 1e7;

/// Cumulative ∫ ds / h sampled along a polyline.
struct Table {
  std::vector<double> s;  ///< arc-length positions of the samples, from 0 to the length
  std::vector<double> I;  ///< ∫ ds / h from 0 to s[k]
};

/// h at p, checked to be finite and > 0.
double checked_size(const std::function<double(Vec2)>& h, Vec2 p, const std::string& source) {
  const double v = h(p);
  if (!(std::isfinite(v) && v > 0))
    throw InputError(fmt::format("{}: size is {:g} at ({:g}, {:g}); it must be finite and > 0",
                                 source, v, p.x, p.y));
  return v;
}

/// Sample 1/h along the polyline with about `samples` trapezoids in all.
Table integrate(const std::vector<Vec2>& line, const std::function<double(Vec2)>& h, double samples,
                const std::string& source) {
  Table t;
  double length = 0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) length += norm(line[k + 1] - line[k]);
  t.s.push_back(0);
  t.I.push_back(0);
  if (length <= 0) return t;
  double prev = 1.0 / checked_size(h, line.front(), source);
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec2 a = line[k], b = line[k + 1];
    const double l = norm(b - a);
    if (l <= 0) continue;
    const auto m = static_cast<std::size_t>(std::max(1.0, std::ceil(samples * l / length)));
    const double s0 = t.s.back();
    for (std::size_t j = 1; j <= m; ++j) {
      const double f = static_cast<double>(j) / static_cast<double>(m);
      const double cur = 1.0 / checked_size(h, j == m ? b : a + f * (b - a), source);
      t.s.push_back(s0 + f * l);
      t.I.push_back(t.I.back() + 0.5 * (prev + cur) * (l / static_cast<double>(m)));
      prev = cur;
    }
  }
  return t;
}

/// The integral table, refined until there are at least 8 samples per expected segment.
Table size_table(const std::vector<Vec2>& line, const std::function<double(Vec2)>& h,
                 const std::string& source) {
  double samples = 64.0 + static_cast<double>(line.size());
  Table t = integrate(line, h, samples, source);
  if (!(t.I.back() < kMaxSegments)) return t;  // the caller refuses it: no need to refine
  const double wanted = std::min(8.0 * t.I.back(), 4e6);
  if (wanted > samples) t = integrate(line, h, wanted, source);
  return t;
}

/// Turn a number of segments from ∫ ds / h into a count, refusing absurd ones.
std::size_t segment_count(double integral, const std::string& source) {
  if (!(integral < kMaxSegments))
    throw InputError(
        fmt::format("{}: the size is too small: the boundary would need more than "
                    "{:g} segments",
                    source, kMaxSegments));
  return static_cast<std::size_t>(std::max(1.0, std::round(integral)));
}

/// Name of loop k in messages.
std::string loop_name(std::size_t k) {
  return k == 0 ? std::string("the outer loop") : fmt::format("hole {}", k);
}

/// Orientation of c relative to a-b: > 0 left, < 0 right, 0 collinear.
double orient(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}
int sign(double v) {
  return (v > 0) - (v < 0);
}
/// p (collinear with a-b) lies within the segment's box.
bool within(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// How two segments meet.
struct Contact {
  bool hit = false;     ///< they share at least one point
  bool proper = false;  ///< they cross at one interior point
  Vec2 where;           ///< a shared point
};

Contact contact(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = sign(orient(a, b, c)), o2 = sign(orient(a, b, d));
  const int o3 = sign(orient(c, d, a)), o4 = sign(orient(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) {
    const double t = cross(c - a, d - c) / cross(b - a, d - c);
    return {true, true, a + t * (b - a)};
  }
  if (o1 == 0 && within(a, b, c)) return {true, false, c};
  if (o2 == 0 && within(a, b, d)) return {true, false, d};
  if (o3 == 0 && within(c, d, a)) return {true, false, a};
  if (o4 == 0 && within(c, d, b)) return {true, false, b};
  return {};
}

/// One boundary segment for the intersection test.
struct Segment {
  Vec2 a, b;            ///< end points
  std::uint32_t loop;   ///< loop index
  std::uint32_t index;  ///< segment index within its loop
  int x0, x1, y0, y1;   ///< bucket range
};

/// Throw for the first pair of boundary segments that cross, touch or fold back. Segments are
/// bucketed on a uniform grid of about one segment per cell, and each pair is tested only in
/// the first bucket both share, so the test is near-linear for boundaries of even density.
void check_intersections(const std::vector<BoundaryLoop>& loops, const std::string& source,
                         const char* entity) {
  std::vector<Segment> segs;
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi = -1.0 * lo;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& pts = loops[l].points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      segs.push_back({pts[i], pts[(i + 1) % pts.size()], static_cast<std::uint32_t>(l),
                      static_cast<std::uint32_t>(i), 0, 0, 0, 0});
      lo = {std::min(lo.x, pts[i].x), std::min(lo.y, pts[i].y)};
      hi = {std::max(hi.x, pts[i].x), std::max(hi.y, pts[i].y)};
    }
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  const double per_side = std::ceil(std::sqrt(static_cast<double>(segs.size())));
  const double cell = extent > 0 ? extent / per_side : 1.0;
  const int nx = static_cast<int>((hi.x - lo.x) / cell) + 1;
  const int ny = static_cast<int>((hi.y - lo.y) / cell) + 1;
  auto bucket = [&](double v, double o, int n) {
    return std::clamp(static_cast<int>((v - o) / cell), 0, n - 1);
  };
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nx) * ny);
  for (std::uint32_t k = 0; k < segs.size(); ++k) {
    Segment& s = segs[k];
    s.x0 = bucket(std::min(s.a.x, s.b.x), lo.x, nx);
    s.x1 = bucket(std::max(s.a.x, s.b.x), lo.x, nx);
    s.y0 = bucket(std::min(s.a.y, s.b.y), lo.y, ny);
    s.y1 = bucket(std::max(s.a.y, s.b.y), lo.y, ny);
    for (int y = s.y0; y <= s.y1; ++y)
      for (int x = s.x0; x <= s.x1; ++x) grid[static_cast<std::size_t>(y) * nx + x].push_back(k);
  }
  auto fail = [&](const Segment& s, const Segment& t, const Contact& c) {
    const int ts = loops[s.loop].curve_tags[s.index], tt = loops[t.loop].curve_tags[t.index];
    const char* how = c.proper ? "cross near" : "touch at";
    std::string msg;
    if (s.loop == t.loop)
      msg = fmt::format("{} intersects itself: {}s {} and {} {} ({:g}, {:g})", loop_name(s.loop),
                        entity, ts, tt, how, c.where.x, c.where.y);
    else if (s.loop == 0 || t.loop == 0)
      msg = fmt::format("{} and the outer loop intersect: {}s {} and {} {} ({:g}, {:g})",
                        loop_name(std::max(s.loop, t.loop)), entity, s.loop == 0 ? tt : ts,
                        s.loop == 0 ? ts : tt, how, c.where.x, c.where.y);
    else
      msg = fmt::format("holes {} and {} overlap: {}s {} and {} {} ({:g}, {:g})",
                        std::min(s.loop, t.loop), std::max(s.loop, t.loop), entity, ts, tt, how,
                        c.where.x, c.where.y);
    throw InputError(source + ": " + msg);
  };
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const auto& cell_segs = grid[static_cast<std::size_t>(y) * nx + x];
      for (std::size_t i = 0; i < cell_segs.size(); ++i)
        for (std::size_t j = i + 1; j < cell_segs.size(); ++j) {
          const Segment& s = segs[cell_segs[i]];
          const Segment& t = segs[cell_segs[j]];
          // Test the pair only in the first bucket both occupy.
          if (std::max(s.x0, t.x0) != x || std::max(s.y0, t.y0) != y) continue;
          if (s.loop == t.loop) {
            const std::size_t n = loops[s.loop].points.size();
            const bool s_then_t = (s.index + 1) % n == t.index;
            const bool t_then_s = (t.index + 1) % n == s.index;
            if (s_then_t || t_then_s) {
              // Neighbours share a vertex; they meet elsewhere only by folding back on a line.
              const Segment& first = s_then_t ? s : t;
              const Segment& second = s_then_t ? t : s;
              const Vec2 u = first.b - first.a, v = second.b - second.a;
              if (cross(u, v) == 0 && dot(u, v) < 0) {
                throw InputError(fmt::format(
                    "{}: {} turns back on itself at ({:g}, {:g}) ({}s {} and {})", source,
                    loop_name(s.loop), first.b.x, first.b.y, entity,
                    loops[s.loop].curve_tags[first.index], loops[s.loop].curve_tags[second.index]));
              }
              continue;
            }
          }
          const Contact c = contact(s.a, s.b, t.a, t.b);
          if (c.hit) fail(s, t, c);
        }
    }
}

/// p strictly inside the polygon (crossing number; p is known not to be on its boundary).
bool inside(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x)) in = !in;
  }
  return in;
}

/// Bounding box of a loop, as {lo, hi}.
std::pair<Vec2, Vec2> loop_box(const std::vector<Vec2>& pts) {
  Vec2 lo = pts[0], hi = pts[0];
  for (const Vec2 p : pts) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  return {lo, hi};
}

/// Lower-case extension of a path, with the dot.
std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

double size_integral(const std::vector<Vec2>& line, const std::function<double(Vec2)>& h,
                     const std::string& source) {
  return size_table(line, h, source).I.back();
}

std::vector<double> equal_split(const std::vector<Vec2>& line, const std::function<double(Vec2)>& h,
                                std::size_t n, const std::string& source) {
  const Table t = size_table(line, h, source);
  std::vector<double> s(n + 1, 0.0);
  s[n] = t.s.back();
  std::size_t k = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double target = t.I.back() * static_cast<double>(i) / static_cast<double>(n);
    while (k + 2 < t.I.size() && t.I[k + 1] < target) ++k;
    const double span = t.I[k + 1] - t.I[k];
    const double f = span > 0 ? std::clamp((target - t.I[k]) / span, 0.0, 1.0) : 0.0;
    s[i] = t.s[k] + f * (t.s[k + 1] - t.s[k]);
  }
  return s;
}

std::vector<LinePosition> locate(const std::vector<Vec2>& line, const std::vector<double>& s) {
  std::vector<LinePosition> out;
  out.reserve(s.size());
  std::size_t k = 0;
  double start = 0;  // arc length at line[k]
  const std::size_t last = line.size() >= 2 ? line.size() - 2 : 0;
  for (const double pos : s) {
    while (k < last && start + norm(line[k + 1] - line[k]) < pos)
      start += norm(line[k + 1] - line[k]), ++k;
    const double l = line.size() >= 2 ? norm(line[k + 1] - line[k]) : 0.0;
    out.push_back({k, l > 0 ? std::clamp((pos - start) / l, 0.0, 1.0) : 0.0});
  }
  return out;
}

void reverse_loop(BoundaryLoop& loop) {
  const std::size_t n = loop.points.size();
  BoundaryLoop r;
  r.points.reserve(n);
  r.curve_tags.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    r.points.push_back(loop.points[(n - j) % n]);
    r.curve_tags.push_back(loop.curve_tags[n - 1 - j]);
  }
  loop = std::move(r);
}

void check_and_orient(std::vector<BoundaryLoop>& loops, const std::string& source,
                      const char* entity, bool find_outer) {
  if (loops.empty()) throw InputError(source + ": no boundary loop");
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& pts = loops[l].points;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y))
        throw InputError(
            fmt::format("{}: {} has a non-finite point (number {})", source, loop_name(l), i + 1));
  }
  // Choose the outer loop before naming loops in messages.
  if (find_outer) {
    auto larger = [](const BoundaryLoop& a, const BoundaryLoop& b) {
      return std::abs(signed_area(a.points)) < std::abs(signed_area(b.points));
    };
    std::iter_swap(loops.begin(), std::max_element(loops.begin(), loops.end(), larger));
  }
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& pts = loops[l].points;
    if (pts.size() < 3)
      throw InputError(fmt::format("{}: {} has {} distinct points; a loop needs at least 3", source,
                                   loop_name(l), pts.size()));
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (pts[i] == pts[(i + 1) % pts.size()])
        throw InputError(fmt::format("{}: {} has a zero-length {} {} at ({:g}, {:g})", source,
                                     loop_name(l), entity, loops[l].curve_tags[i], pts[i].x,
                                     pts[i].y));
    // All points on one line: zero area (a bow-tie with cancelling halves is caught below as
    // a self-intersection, which says more).
    std::size_t far = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (norm(pts[i] - pts[0]) > norm(pts[far] - pts[0])) far = i;
    const Vec2 axis = pts[far] - pts[0];
    double off = 0;
    for (const Vec2 p : pts) off = std::max(off, std::abs(cross(axis, p - pts[0])));
    if (off <= 1e-13 * dot(axis, axis))
      throw InputError(fmt::format("{}: {} has zero area", source, loop_name(l)));
  }
  check_intersections(loops, source, entity);
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto [lo, hi] = loop_box(loops[l].points);
    if (std::abs(signed_area(loops[l].points)) <= 1e-13 * dot(hi - lo, hi - lo))
      throw InputError(fmt::format("{}: {} has zero area", source, loop_name(l)));
  }
  // Loops are now simple and disjoint, so one vertex decides containment.
  for (std::size_t l = 1; l < loops.size(); ++l) {
    if (!inside(loops[0].points, loops[l].points[0]))
      throw InputError(fmt::format("{}: hole {} lies outside the outer loop", source, l));
    const auto [lo, hi] = loop_box(loops[l].points);
    for (std::size_t m = 1; m < loops.size(); ++m) {
      if (m == l) continue;
      const auto [mlo, mhi] = loop_box(loops[m].points);
      if (lo.x < mlo.x || lo.y < mlo.y || hi.x > mhi.x || hi.y > mhi.y) continue;
      if (inside(loops[m].points, loops[l].points[0]))
        throw InputError(fmt::format("{}: hole {} lies inside hole {}", source, l, m));
    }
  }
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const bool ccw = signed_area(loops[l].points) > 0;
    if (ccw != (l == 0)) reverse_loop(loops[l]);
  }
}

namespace {

/// Distance from p to the closed polyline `loop`.
double distance_to_loop(Vec2 p, const std::vector<Vec2>& loop) {
  double best = INFINITY;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, norm(p - (a + t * ab)));
  }
  return best;
}

/// Points of a loop of pieces (each piece's end is the next one's start).
std::vector<Vec2> loop_points(const std::vector<Piece>& loop) {
  std::vector<Vec2> pts;
  for (const Piece& p : loop)
    for (std::size_t i = 0; i + 1 < p.points.size(); ++i) pts.push_back(p.points[i]);
  return pts;
}

/// Interval matching of a thin annulus (Cubit's interval assignment for a mappable surface):
/// a domain of two loops whose mean gap is under 2.5 mean segment lengths (up to two or three rows
/// of quads across) can be meshed well only by mapping, which needs equally many segments on both
/// loops. The front cannot make it otherwise: rows between loops of n and m segments need |n - m|
/// wedge quads over a height of a segment or less, and fold (a ring 0.2 thick with 24 and 22
/// segments of 1.3, tests/data/geometry/regressions/thin-ring-unequal.geo). So the loop with fewer
/// segments gets the difference, one at a time to its piece with the longest segments. Both loops
/// are even before (assemble), so they stay even. Curves shared with another face are left alone
/// (the faces would no longer conform).
void match_thin_annulus(PieceLoops& loops) {
  if (loops.size() != 2) return;
  std::vector<Vec2> a = loop_points(loops[0]), b = loop_points(loops[1]);
  if (a.size() < 3 || b.size() < 3 || a.size() == b.size()) return;
  if (a.size() * b.size() > 4000000) return;  // far too many segments for a thin ring
  double length = 0;
  for (const auto* l : {&a, &b})
    for (std::size_t i = 0; i < l->size(); ++i) length += norm((*l)[(i + 1) % l->size()] - (*l)[i]);
  const double mean_segment = length / double(a.size() + b.size());
  double gap = 0;
  for (const Vec2 p : a) gap += distance_to_loop(p, b);
  for (const Vec2 p : b) gap += distance_to_loop(p, a);
  gap /= double(a.size() + b.size());
  if (!(gap < 2.5 * mean_segment)) return;
  // A thin ring's loops are about as long: refining the shorter one by more than 1 / 0.6 would
  // leave its sizes far below the target (a small hole in a square).
  if (double(std::min(a.size(), b.size())) < 0.6 * double(std::max(a.size(), b.size()))) return;
  std::vector<Piece>& few = a.size() < b.size() ? loops[0] : loops[1];
  std::size_t missing = std::max(a.size(), b.size()) - std::min(a.size(), b.size());
  std::vector<std::size_t> count(few.size());
  std::vector<double> piece_length(few.size(), 0);
  for (std::size_t i = 0; i < few.size(); ++i) {
    count[i] = few[i].points.size() - 1;
    for (std::size_t k = 0; k + 1 < few[i].points.size(); ++k)
      piece_length[i] += norm(few[i].points[k + 1] - few[i].points[k]);
  }
  std::vector<bool> changed(few.size(), false);
  for (; missing > 0; --missing) {
    std::size_t best = few.size();
    for (std::size_t i = 0; i < few.size(); ++i)
      if (few[i].resplit && !few[i].shared &&
          (best == few.size() ||
           piece_length[i] / double(count[i]) > piece_length[best] / double(count[best])))
        best = i;
    if (best == few.size()) return;  // nothing may be re-split
    ++count[best];
    changed[best] = true;
  }
  for (std::size_t i = 0; i < few.size(); ++i)
    if (changed[i]) few[i].points = few[i].resplit(count[i]);
}

}  // namespace

Domain2D assemble(PieceLoops loops, const CurveSize& h, std::map<int, std::string> names,
                  const std::string& source) {
  // Every loop is made even, not only the total: the front splits and merges loops, and a
  // region bounded by an odd loop can never be closed with quads (the mesher relies on it).
  for (auto& loop : loops) {
    std::size_t total = 0;
    double length = 0;
    for (const auto& p : loop) {
      total += p.points.size() - 1;
      for (std::size_t i = 0; i + 1 < p.points.size(); ++i)
        length += norm(p.points[i + 1] - p.points[i]);
    }
    if (total % 2 == 0) continue;
    // One more segment on the curve whose worst segment is longest relative to its target.
    const double mean = total > 0 ? length / static_cast<double>(total) : 1.0;
    Piece* worst = nullptr;
    double worst_ratio = -1;
    for (auto& p : loop)
      for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
        const Vec2 a = p.points[i], b = p.points[i + 1];
        double target = h ? h(0.5 * (a + b), p.tag) : 0.0;
        if (!(target > 0 && std::isfinite(target))) target = mean;
        const double ratio = norm(b - a) / target;
        if (ratio > worst_ratio && p.resplit) worst_ratio = ratio, worst = &p;
      }
    if (worst == nullptr) throw InputError(source + ": cannot make the segment count even");
    worst->points = worst->resplit(worst->points.size());  // n segments -> n + 1
  }
  match_thin_annulus(loops);
  Domain2D d;
  d.source = source;
  d.curve_names = std::move(names);
  for (const auto& loop : loops) {
    BoundaryLoop b;
    for (const auto& p : loop)
      for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
        b.points.push_back(p.points[i]);
        b.curve_tags.push_back(p.tag);
      }
    d.loops.push_back(std::move(b));
  }
  return d;
}

namespace {

/// Discretise a checked, oriented JSON polygon: every edge one curve, graded by its size.
Domain2D discretise_polygon(PolygonInput in, const SizeFunction& size, const std::string& path) {
  // The size of one edge: the caller's function, else the file's per-curve or global size.
  auto edge_size = [&](int tag) -> std::function<double(Vec2)> {
    if (size) return size;
    const auto it = in.curve_sizes.find(tag);
    if (it != in.curve_sizes.end()) return [h = it->second](Vec2) { return h; };
    if (in.size) return [h = *in.size](Vec2) { return h; };
    return {};
  };
  PieceLoops loops;
  double total = 0;
  for (const auto& ring : in.rings) {
    std::vector<Piece>& pieces = loops.emplace_back();
    const std::size_t n = ring.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = ring.points[i], b = ring.points[(i + 1) % n];
      const int tag = ring.curve_tags[i];
      const std::vector<Vec2> line = {a, b};
      const auto h = edge_size(tag);
      Piece p;
      p.tag = tag;
      p.resplit = [line, h, path](std::size_t k) {
        std::vector<double> s(k + 1);
        if (h) {
          s = equal_split(line, h, k, path);
        } else {
          for (std::size_t j = 0; j <= k; ++j)
            s[j] = norm(line[1] - line[0]) * static_cast<double>(j) / static_cast<double>(k);
        }
        std::vector<Vec2> pts;
        for (const auto& lp : locate(line, s))
          pts.push_back(line[0] + lp.fraction * (line[1] - line[0]));
        pts.front() = line[0];
        pts.back() = line[1];
        return pts;
      };
      const double integral = h ? size_integral(line, h, path) : 1.0;
      total += integral;
      if (total >= kMaxSegments) segment_count(total, path);  // throws
      p.points = p.resplit(segment_count(integral, path));
      pieces.push_back(std::move(p));
    }
  }
  CurveSize target = [&](Vec2 p, int tag) {
    const auto h = edge_size(tag);
    return h ? h(p) : 0.0;
  };
  return assemble(std::move(loops), target, std::move(in.curve_names), path);
}

}  // namespace

}  // namespace geometry

bool is_cad_file(const std::string& path) {
  const std::string ext = geometry::extension(path);
  return ext == ".geo" || ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" ||
         ext == ".brep" || ext == ".brp";
}

PlanarFaces read_planar_faces(const std::string& path, const SizeFunction& size) {
  if (is_cad_file(path)) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw InputError(path + ": cannot open (no such file)");
    return geometry::read_planar_faces_gmsh(path, size);
  }
  PlanarFaces f;
  f.faces.push_back(read_geometry_2d(path, size));
  f.tags.push_back(1);
  // A polygon's groups are its names: the edges that share one are a group, tagged by the
  // smallest of their tags (so it is no other edge's tag); an unnamed edge is its own group.
  std::map<std::string, int> first;
  for (const auto& [tag, name] : f.faces[0].curve_names) {
    const auto [it, fresh] = first.emplace(name, tag);
    if (!fresh) it->second = std::min(it->second, tag);
  }
  for (const BoundaryLoop& l : f.faces[0].loops)
    for (const int tag : l.curve_tags) {
      const auto n = f.faces[0].curve_names.find(tag);
      f.groups[{1, tag}] = n == f.faces[0].curve_names.end() ? tag : first.at(n->second);
    }
  return f;
}

Domain2D read_geometry_2d(const std::string& path, const SizeFunction& size) {
  const std::string ext = geometry::extension(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot open (no such file)");
  if (ext == ".json") {
    geometry::PolygonInput in = geometry::read_polygon_json(path);
    geometry::check_and_orient(in.rings, path, "edge", false);
    return geometry::discretise_polygon(std::move(in), size, path);
  }
  if (is_cad_file(path)) {
    PlanarFaces f = geometry::read_planar_faces_gmsh(path, size);
    if (f.faces.size() > 1)
      throw InputError(
          fmt::format("{}: has {} surfaces; only one is supported here", path, f.faces.size()));
    return std::move(f.faces.front());
  }
  throw InputError(
      fmt::format("{}: unknown geometry format \"{}\" (expected .json, .geo, "
                  ".step, .stp, .iges, .igs or .brep)",
                  path, ext));
}

}  // namespace ila
