#include "front2d/closure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "fuzzy/grid_search.hpp"
#include "fuzzy/quad_shape.hpp"
#include "geometry/predicates.hpp"
#include "geometry/triangulate.hpp"
#include "ila/domain.hpp"

namespace ila::front2d {
namespace {

/// Calls one splitting-fill search may make (see split_fill).
constexpr int kSplitBudget = 2000;

Vec2 corner(const std::vector<Vec2>& loop, const Fill& f, int k) {
  const int n = int(loop.size());
  return k < n ? loop[std::size_t(k)] : f.new_points[std::size_t(k - n)];
}

/// Worst scaled Jacobian of a fill, signed and continuous (<= 0 when a quad is not strictly
/// convex, so that optimisers can climb out of tangles); -2 when the quads do not tile the loop
/// (their signed areas must add up to the loop's: a topological check that catches pinched
/// loops and missed parts, whatever the geometry).
/// `loop_area` is the area the fill must cover (loop vertices concatenated for a region with
/// holes: its outer area minus the holes').
double worst(const std::vector<Vec2>& loop, const Fill& f, double loop_area) {
  double w = 1, area = 0;
  for (const auto& q : f.quads) {
    const std::array<Vec2, 4> p = {corner(loop, f, q[0]), corner(loop, f, q[1]),
                                   corner(loop, f, q[2]), corner(loop, f, q[3])};
    double sj = fuzzy::quad_scaled_jacobian(p);
    for (int i = 0; i < 4; ++i)
      if (geom::orient2d(p[i], p[(i + 1) % 4], p[(i + 2) % 4]) <= 0) sj = std::min(sj, 0.0);
    w = std::min(w, sj);
    area += 0.5 * cross(p[2] - p[0], p[3] - p[1]);
  }
  if (std::fabs(area - loop_area) > 1e-9 * std::fabs(loop_area)) return -2;
  return w;
}

double loop_area(const std::vector<Vec2>& loop) {
  double a = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) a += cross(loop[i], loop[(i + 1) % loop.size()]);
  return 0.5 * a;
}

double worst(const std::vector<Vec2>& loop, const Fill& f) {
  return worst(loop, f, loop_area(loop));
}

/// True when the loop visits no position twice (a pinched loop is two regions, not one).
bool simple_vertices(const std::vector<Vec2>& loop) {
  std::vector<Vec2> s = loop;
  std::sort(s.begin(), s.end(), [](Vec2 a, Vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  return std::adjacent_find(s.begin(), s.end()) == s.end();
}

/// Laplacian smoothing of a fill's new nodes (each to the mean of its quad neighbours), a move
/// kept only when the fill's worst quad does not get worse; sets min_sj.
void smooth_fill(const std::vector<Vec2>& loop, Fill& f, double area) {
  const int n = int(loop.size());
  // Laplacian smoothing of the new nodes (each to the mean of its quad neighbours), a move kept
  // only when the fill's worst quad does not get worse.
  std::vector<std::vector<int>> nb(f.new_points.size());
  for (const auto& q : f.quads)
    for (int i = 0; i < 4; ++i)
      if (q[i] >= n) {
        nb[std::size_t(q[i] - n)].push_back(q[(i + 1) % 4]);
        nb[std::size_t(q[i] - n)].push_back(q[(i + 3) % 4]);
      }
  std::vector<std::vector<std::size_t>> qa(f.new_points.size());  // quads around each new node
  for (std::size_t q = 0; q < f.quads.size(); ++q)
    for (int i = 0; i < 4; ++i)
      if (f.quads[q][i] >= n) qa[std::size_t(f.quads[q][i] - n)].push_back(q);
  auto quad_sj = [&](std::size_t q) {  // worst()'s per-quad value
    const auto& Q = f.quads[q];
    const std::array<Vec2, 4> p = {corner(loop, f, Q[0]), corner(loop, f, Q[1]),
                                   corner(loop, f, Q[2]), corner(loop, f, Q[3])};
    double sj = fuzzy::quad_scaled_jacobian(p);
    for (int i = 0; i < 4; ++i)
      if (geom::orient2d(p[i], p[(i + 1) % 4], p[(i + 2) % 4]) <= 0) sj = std::min(sj, 0.0);
    return sj;
  };
  // worst(loop, f, area) after moving node k, without recomputing the quads the move leaves
  // alone: their values are cached (the same numbers, so the same minimum); the area check is
  // recomputed in full (cheap, and bit-identical to worst()'s). The fill of a 200-segment loop
  // has ~300 quads and ~200 new nodes: 20 passes of full recomputations were 11 % of a
  // 513k-quad run.
  std::vector<double> sj(f.quads.size());
  for (std::size_t q = 0; q < f.quads.size(); ++q) sj[q] = quad_sj(q);
  auto worst_after_move = [&](std::size_t k) {
    for (std::size_t q : qa[k]) sj[q] = quad_sj(q);
    double a = 0;
    for (const auto& q : f.quads) {
      const Vec2 p0 = corner(loop, f, q[0]), p1 = corner(loop, f, q[1]), p2 = corner(loop, f, q[2]),
                 p3 = corner(loop, f, q[3]);
      a += 0.5 * cross(p2 - p0, p3 - p1);
    }
    if (std::fabs(a - area) > 1e-9 * std::fabs(area)) return -2.0;
    double w = 1;
    for (double s : sj) w = std::min(w, s);
    return w;
  };
  double w = worst(loop, f, area);
  for (int it = 0; it < 20; ++it)
    for (std::size_t k = 0; k < f.new_points.size(); ++k) {
      Vec2 s{0, 0};
      for (int j : nb[k]) s = s + corner(loop, f, j);
      const Vec2 old = f.new_points[k];
      f.new_points[k] = (1.0 / double(nb[k].size())) * s;
      const double w2 = worst_after_move(k);
      if (w2 >= w || w < 0) {
        w = w2;
      } else {
        f.new_points[k] = old;
        for (std::size_t q : qa[k]) sj[q] = quad_sj(q);
      }
    }
  // Where averaging is not enough (darts, sharp corners), each new node goes to the point of a
  // local grid search (the fuzzy placement machinery) maximising the sum of the clipped scaled
  // Jacobians of its quads: unlike the worst alone, the sum also rewards fixing one of several
  // bad quads, so coordinate-wise moves can climb out of a tangle.
  auto local = [&](std::size_t k) {
    double sum = 0;
    for (std::size_t q : qa[k]) sum += std::min(quad_sj(q), 0.5);
    return sum;
  };
  for (int it = 0; it < 8 && w < 0.5; ++it) {
    for (std::size_t k = 0; k < f.new_points.size(); ++k) {
      double ext = 0;
      for (int j : nb[k]) ext = std::max(ext, norm(corner(loop, f, j) - f.new_points[k]));
      const Vec2 old = f.new_points[k];
      const double before = local(k);
      fuzzy::GridOptions go;
      go.grain = std::size_t(1) << 20;
      auto best = fuzzy::grid_search(fuzzy::LocalFrame{old, {ext, 0}, {0, ext}}, go, [&](Vec2 p) {
        f.new_points[k] = p;
        const double v = local(k);
        f.new_points[k] = old;
        return 10.0 + v;  // > 0 everywhere
      });
      if (best && best->score - 10.0 > before + 1e-12) f.new_points[k] = best->point;
    }
    w = worst(loop, f, area);
  }
  f.min_sj = w;
}

void smooth_fill(const std::vector<Vec2>& loop, Fill& f) {
  smooth_fill(loop, f, loop_area(loop));
}

}  // namespace

std::vector<Quad> place_hexagon_fill(Mesh& mesh, const std::array<Index, 6>& h, const Fill& fill) {
  const Index first_new = Index(mesh.nodes.size());
  for (const Vec2& p : fill.new_points) mesh.add_node(lift(p));
  std::vector<Quad> quads;
  for (const auto& fq : fill.quads) {
    Quad m;
    for (int k = 0; k < 4; ++k) {
      const int id = fq[std::size_t(k)];
      m[std::size_t(k)] = id < 6 ? h[std::size_t(id)] : first_new + Index(id - 6);
    }
    quads.push_back(m);
  }
  return quads;
}

void replace_quad_pair(Mesh& mesh, std::size_t q, std::size_t r, const std::vector<Quad>& made) {
  mesh.quads[q] = made[0];
  mesh.quads[r] = made[1];
  for (std::size_t k = 2; k < made.size(); ++k) {
    mesh.quads.push_back(made[k]);
    if (mesh.quad_tags.size() + 1 == mesh.quads.size()) mesh.quad_tags.push_back(mesh.quad_tags[q]);
  }
}

std::optional<Fill> close_hexagon(const std::vector<Vec2>& loop) {
  if (loop.size() != 6 || !simple_vertices(loop)) return std::nullopt;
  std::optional<Fill> best;
  auto keep = [&](Fill f) {
    f.min_sj = worst(loop, f);
    if (f.min_sj > 0.02 && (!best || f.min_sj > best->min_sj)) best = std::move(f);
  };
  for (int i = 0; i < 3; ++i) {  // a diagonal i - i+3 and two quads
    Fill f;
    f.quads = {{i, i + 1, i + 2, i + 3}, {(i + 3) % 6, (i + 4) % 6, (i + 5) % 6, i}};
    keep(f);
  }
  for (int s = 0; s < 2; ++s) {  // one interior node joined to every other vertex
    Fill f;
    f.quads = {{s, s + 1, s + 2, 6}, {s + 2, s + 3, s + 4, 6}, {s + 4, (s + 5) % 6, s, 6}};
    Vec2 c{0, 0};
    for (const Vec2& p : loop) c = c + (1.0 / 6) * p;
    double ext = 0;
    for (const Vec2& p : loop) ext = std::max(ext, norm(p - c));
    // Axes follow the loop (not the coordinate axes), so a rotated loop gets the rotated fill.
    const Vec2 d = loop[1] - loop[0];
    const Vec2 u = (0.6 * ext / std::max(norm(d), 1e-300)) * d;
    fuzzy::LocalFrame frame{c, u, perp(u)};
    auto score = [&](Vec2 x) {
      Fill g = f;
      g.new_points = {x};
      const double w = worst(loop, g);
      return w > 0 ? w : 0.0;
    };
    fuzzy::GridOptions go;
    go.grain = std::size_t(1) << 20;  // serial: templates are rare and tiny
    auto pl = fuzzy::grid_search(frame, go, score);
    if (!pl) continue;
    f.new_points = {pl->point};
    keep(f);
  }
  return best;
}

namespace {

/// Ear-clipping triangulation of polygon `idx` (indices into pts, counter-clockwise); an ear is
/// valid when no vertex of `all` lies in or on its triangle. Ears with the largest minimum angle
/// go first. Empty when the polygon is not simple.
std::optional<std::vector<std::array<int, 3>>> triangulate(const std::vector<Vec2>& pts,
                                                           std::vector<int> idx,
                                                           const std::vector<Vec2>& all) {
  std::vector<std::array<int, 3>> tris;
  auto min_angle = [&](int a, int b, int c) {
    double m = M_PI;
    const Vec2 p[3] = {pts[a], pts[b], pts[c]};
    for (int i = 0; i < 3; ++i) {
      const Vec2 u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
      m = std::min(m, std::atan2(std::fabs(cross(u, v)), dot(u, v)));
    }
    return m;
  };
  while (idx.size() > 3) {
    int best = -1;
    double best_q = -1;
    const int m = int(idx.size());
    for (int i = 0; i < m; ++i) {
      const int a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
      if (geom::orient2d(pts[a], pts[b], pts[c]) <= 0) continue;
      bool empty = true;
      const std::size_t na = all.size();
      for (std::size_t k = 0; k < na; ++k) {
        const Vec2 q = all[k];
        if (q == pts[a] || q == pts[b] || q == pts[c]) continue;
        // The loop vertices that are the midpoints of the ear's own two sides lie on them.
        // (Only for sides that are still original: a diagonal has no such vertex.)
        if (k == (std::size_t(a) + 1) % na && std::size_t(b) == (std::size_t(a) + 2) % na) continue;
        if (k == (std::size_t(b) + 1) % na && std::size_t(c) == (std::size_t(b) + 2) % na) continue;
        if (geom::orient2d(pts[a], pts[b], q) >= 0 && geom::orient2d(pts[b], pts[c], q) >= 0 &&
            geom::orient2d(pts[c], pts[a], q) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      const double qv = min_angle(a, b, c);
      if (qv > best_q) best_q = qv, best = i;
    }
    if (best < 0) return std::nullopt;
    tris.push_back({idx[(best + m - 1) % m], idx[best], idx[(best + 1) % m]});
    idx.erase(idx.begin() + best);
  }
  if (geom::orient2d(pts[idx[0]], pts[idx[1]], pts[idx[2]]) <= 0) return std::nullopt;
  tris.push_back({idx[0], idx[1], idx[2]});
  return tris;
}

}  // namespace

namespace {

/// Counter-clockwise angle from direction a to direction b, in [0, 2 pi).
double ccw_angle(Vec2 a, Vec2 b) {
  double t = std::atan2(cross(a, b), dot(a, b));
  if (t < 0) t += 2 * M_PI;
  return t;
}

/// Recursive splitting fill of a simple even counter-clockwise loop (in the spirit of Talbert and
/// Parkinson's polygon decomposition): the best diagonal between two loop vertices, carrying as
/// many new nodes as its length asks (parity chosen so that both parts stay even, both strictly
/// smaller than the loop), splits it in two until parts of 4 or 6 remain, which the quad, the
/// window frame and the hexagon templates close. Unlike the every-other-vertex triangulation it
/// does not need the polygon of every other vertex to be simple, so it fills jagged slivers.
/// Nodes are not smoothed here. Empty when no split works. `budget` bounds the calls of the whole
/// search (3 candidates per level make a failing search exponential: a 58-segment loop of
/// hilbert --size 0.25 took 15 072 calls to fail; successes in the examples need at most 243).
std::optional<Fill> split_fill(const std::vector<Vec2>& loop, double h, int depth, int& budget) {
  if (--budget < 0) return std::nullopt;
  const int n = int(loop.size());
  if (n < 4 || n % 2) return std::nullopt;
  if (n == 4) {
    Fill f;
    f.quads.push_back({0, 1, 2, 3});
    if (worst(loop, f) > 0) return f;
    return fill_even_loop(loop);  // the window frame
  }
  if (n == 6)
    if (auto f = close_hexagon(loop)) return f;
  if (depth > 64) return std::nullopt;
  struct Cand {
    double score;  ///< larger is better
    int i, j, k;   ///< diagonal ends and the number of nodes on it
  };
  std::vector<Cand> cands;
  const double min_split = 25.0 * M_PI / 180.0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent
      const Vec2 a = loop[std::size_t(i)], b = loop[std::size_t(j)];
      const double len = norm(b - a);
      if (!(len > 0)) continue;
      // Inside the interior angle at both ends, splitting each into parts of >= 25 degrees.
      double worst_part = M_PI;
      bool inside = true;
      for (int e = 0; e < 2 && inside; ++e) {
        const int v = e ? j : i, w = e ? i : j;
        const Vec2 pv = loop[std::size_t(v)];
        const Vec2 to_next = loop[std::size_t((v + 1) % n)] - pv;
        const Vec2 to_prev = loop[std::size_t((v + n - 1) % n)] - pv;
        const double A = ccw_angle(to_next, to_prev),
                     a1 = ccw_angle(to_next, loop[std::size_t(w)] - pv);
        if (!(a1 > 0 && a1 < A)) inside = false;
        worst_part = std::min({worst_part, a1, A - a1});
      }
      if (!inside || worst_part < min_split) continue;
      bool crosses = false;
      for (int e = 0; e < n && !crosses; ++e) {
        const int f = (e + 1) % n;
        if (e == i || f == i || e == j || f == j) continue;
        crosses = geom::segments_intersect(a, b, loop[std::size_t(e)], loop[std::size_t(f)]);
      }
      if (crosses) continue;
      // Nodes on the diagonal: about len / h segments, parity making part A even.
      const double want = len / h;
      int k = std::max(0, int(std::lround(want)) - 1);
      if ((j - i + 1 + k) % 2) k = (k > 0 && want - 1 < k) ? k - 1 : k + 1;
      if (j - i + 1 + k >= n || n - (j - i) + 1 + k >= n) continue;  // parts must shrink
      const double seg = len / double(k + 1);
      const double score = worst_part / (M_PI / 2) - 0.5 * std::fabs(std::log(seg / h));
      cands.push_back({score, i, j, k});
    }
  std::sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) {
    if (x.score != y.score) return x.score > y.score;
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  });
  for (std::size_t c = 0; c < cands.size() && c < 3; ++c) {
    const auto [score, i, j, k] = cands[c];
    (void)score;
    // Corner ids of the result: loop vertices 0..n-1, then the diagonal nodes n..n+k-1.
    std::vector<Vec2> diag;
    for (int t = 1; t <= k; ++t)
      diag.push_back(loop[std::size_t(i)] +
                     (double(t) / double(k + 1)) * (loop[std::size_t(j)] - loop[std::size_t(i)]));
    std::vector<int> ida, idb;  // part vertices as result corner ids
    for (int v = i; v <= j; ++v) ida.push_back(v);
    for (int t = k; t >= 1; --t) ida.push_back(n + t - 1);
    for (int v = j; v != i; v = (v + 1) % n) idb.push_back(v);
    idb.push_back(i);
    for (int t = 1; t <= k; ++t) idb.push_back(n + t - 1);
    Fill out;
    out.new_points = diag;
    bool ok = true;
    for (const auto* ids : {&ida, &idb}) {
      std::vector<Vec2> part;
      for (int id : *ids)
        part.push_back(id < n ? loop[std::size_t(id)] : diag[std::size_t(id - n)]);
      auto f = split_fill(part, h, depth + 1, budget);
      if (!f) {
        ok = false;
        break;
      }
      const int m = int(part.size()), base = n + int(out.new_points.size());
      out.new_points.insert(out.new_points.end(), f->new_points.begin(), f->new_points.end());
      for (const auto& q : f->quads) {
        std::array<int, 4> g{};
        for (int r = 0; r < 4; ++r)
          g[std::size_t(r)] = q[std::size_t(r)] < m ? (*ids)[std::size_t(q[std::size_t(r)])]
                                                    : base + q[std::size_t(r)] - m;
        out.quads.push_back(g);
      }
    }
    if (ok) return out;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Fill> fill_even_loop(const std::vector<Vec2>& loop) {
  const int n = int(loop.size());
  if (n < 4 || n % 2 || !simple_vertices(loop)) return std::nullopt;
  std::optional<Fill> best;
  if (n == 4) {
    // The loop is its own quad; failing that, the "window frame": an inner quad and four around
    // it (a 4-loop has no fill with 2-4 quads), which also splits a flat or reflex corner.
    Fill f;
    f.quads.push_back({0, 1, 2, 3});
    f.min_sj = worst(loop, f);
    if (f.min_sj >= 0.3) return f;
    if (f.min_sj > 0) best.emplace(std::move(f));
    Fill g;
    Vec2 c{0, 0};
    for (const Vec2& p : loop) c = c + 0.25 * p;
    for (const Vec2& p : loop) g.new_points.push_back(0.5 * (p + c));
    for (int i = 0; i < 4; ++i) g.quads.push_back({i, (i + 1) % 4, 4 + (i + 1) % 4, 4 + i});
    g.quads.push_back({4, 5, 6, 7});  // the inner quad
    smooth_fill(loop, g);
    if (g.min_sj > 0 && (!best || g.min_sj > best->min_sj)) best.emplace(std::move(g));
    return best;
  }
  for (int off = 0; off < 2; ++off) {
    std::vector<int> super;
    for (int i = off; i < n; i += 2) super.push_back(i);
    const int m = int(super.size());
    std::vector<int> pos_of(std::size_t(n), -1);
    for (int i = 0; i < m; ++i) pos_of[std::size_t(super[i])] = i;
    auto tris = triangulate(loop, super, loop);
    if (!tris) continue;
    Fill f;
    std::map<std::pair<int, int>, int> mid;  // diagonal -> new midpoint corner id
    auto midpoint = [&](int a, int b) {
      // Consecutive super vertices: the skipped loop vertex between them is the midpoint.
      const int ia = pos_of[std::size_t(a)], ib = pos_of[std::size_t(b)];
      if ((ia + 1) % m == ib) return (a + 1) % n;
      if ((ib + 1) % m == ia) return (b + 1) % n;
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      f.new_points.push_back(0.5 * (loop[std::size_t(a)] + loop[std::size_t(b)]));
      const int id = n + int(f.new_points.size()) - 1;
      mid[key] = id;
      return id;
    };
    for (const auto& t : *tris) {
      const int a = t[0], b = t[1], c = t[2];
      const int mab = midpoint(a, b), mbc = midpoint(b, c), mca = midpoint(c, a);
      f.new_points.push_back((1.0 / 3) *
                             (loop[std::size_t(a)] + loop[std::size_t(b)] + loop[std::size_t(c)]));
      const int g = n + int(f.new_points.size()) - 1;
      f.quads.push_back({a, mab, g, mca});
      f.quads.push_back({b, mbc, g, mab});
      f.quads.push_back({c, mca, g, mbc});
    }
    smooth_fill(loop, f);
    if (f.min_sj > 0 && (!best || f.min_sj > best->min_sj)) best = std::move(f);
  }
  // Jagged loops (slivers left where fronts met) often have no simple polygon of every other
  // vertex, or a poor fill from it: split recursively instead, and keep the better fill.
  if ((!best || best->min_sj < 0.3) && n <= 64) {
    double h = 0;
    for (int i = 0; i < n; ++i) h += norm(loop[std::size_t((i + 1) % n)] - loop[std::size_t(i)]);
    h /= n;
    int budget = kSplitBudget;
    if (auto f = split_fill(loop, h, 0, budget)) {
      smooth_fill(loop, *f);
      if (f->min_sj > 0 && (!best || f->min_sj > best->min_sj)) best = std::move(f);
    }
  }
  return best;
}

std::vector<std::size_t> enclosing_regions(const std::vector<std::vector<Vec2>>& loops) {
  const std::size_t none = loops.size();
  std::vector<double> area;
  for (const auto& l : loops) area.push_back(signed_area(l));
  auto inside = [&](std::size_t r, Vec2 q) { return point_in_polygon(loops[r], q); };
  std::vector<std::size_t> owner(loops.size(), none);
  for (std::size_t h = 0; h < loops.size(); ++h) {
    if (area[h] >= 0) continue;
    for (std::size_t r = 0; r < loops.size(); ++r) {
      if (area[r] <= 0) continue;
      for (const Vec2& q : loops[h]) {
        if (std::find(loops[r].begin(), loops[r].end(), q) != loops[r].end()) continue;
        if (inside(r, q) && (owner[h] == none || area[r] < area[owner[h]])) owner[h] = r;
        break;
      }
    }
  }
  return owner;
}

std::optional<Fill> fill_even_region(const std::vector<std::vector<Vec2>>& loops) {
  if (loops.empty()) return std::nullopt;
  if (loops.size() == 1) return fill_even_loop(loops[0]);
  // Concatenated vertices (the fill's corner ids) and where each loop starts.
  std::vector<Vec2> all;
  std::vector<int> start;
  double area = 0;
  for (const auto& l : loops) {
    if (l.size() < 4 || l.size() % 2) return std::nullopt;
    start.push_back(int(all.size()));
    all.insert(all.end(), l.begin(), l.end());
    area += loop_area(l);
  }
  if (!simple_vertices(all) || area <= 0) return std::nullopt;
  const int n = int(all.size());
  std::optional<Fill> best;
  // Variants: every loop keeps its even vertices, or its odd ones, or the choice that skips the
  // flattest vertices (a skipped vertex becomes the midpoint of a side, so it should lie near
  // the straight line between its neighbours).
  auto bend_offset = [&](const std::vector<Vec2>& l) {
    const std::size_t m = l.size();
    double w[2] = {0, 0};
    for (std::size_t i = 0; i < m; ++i) {
      const Vec2 p = l[(i + m - 1) % m], q = l[(i + 1) % m];
      w[(i + 1) % 2] = std::max(w[(i + 1) % 2], norm(l[i] - 0.5 * (p + q)) / norm(q - p));
    }
    return w[1] < w[0] ? 1 : 0;
  };
  for (int variant = 0; variant < 3; ++variant) {
    std::vector<std::vector<int>> super(loops.size());  // global ids of kept vertices
    std::vector<Vec2> outer;
    std::vector<std::vector<Vec2>> holes;
    std::vector<int> flat;  // triangulation index -> global id
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const int off = variant < 2 ? variant : bend_offset(loops[l]);
      for (int i = off; i < int(loops[l].size()); i += 2) super[l].push_back(start[l] + i);
      std::vector<Vec2> pts;
      for (int g : super[l]) pts.push_back(all[std::size_t(g)]), flat.push_back(g);
      if (l == 0)
        outer = std::move(pts);
      else
        holes.push_back(std::move(pts));
    }
    auto tris = geom::triangulate(outer, holes);
    if (!tris) continue;
    // The skipped vertex between consecutive kept vertices a, b of one loop, or -1.
    std::map<std::pair<int, int>, int> side;
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const int m = int(loops[l].size());
      for (std::size_t i = 0; i < super[l].size(); ++i) {
        const int a = super[l][i], b = super[l][(i + 1) % super[l].size()];
        side[{a, b}] = start[l] + (a - start[l] + 1) % m;
      }
    }
    Fill f;
    std::map<std::pair<int, int>, int> mid;  // diagonal -> new midpoint corner id
    auto midpoint = [&](int a, int b) {
      if (auto it = side.find({a, b}); it != side.end()) return it->second;
      if (auto it = side.find({b, a}); it != side.end()) return it->second;
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      f.new_points.push_back(0.5 * (all[std::size_t(a)] + all[std::size_t(b)]));
      const int id = n + int(f.new_points.size()) - 1;
      mid[key] = id;
      return id;
    };
    for (const auto& t : *tris) {
      const int a = flat[std::size_t(t[0])], b = flat[std::size_t(t[1])],
                c = flat[std::size_t(t[2])];
      const int mab = midpoint(a, b), mbc = midpoint(b, c), mca = midpoint(c, a);
      f.new_points.push_back((1.0 / 3) *
                             (all[std::size_t(a)] + all[std::size_t(b)] + all[std::size_t(c)]));
      const int g = n + int(f.new_points.size()) - 1;
      f.quads.push_back({a, mab, g, mca});
      f.quads.push_back({b, mbc, g, mab});
      f.quads.push_back({c, mca, g, mbc});
    }
    smooth_fill(all, f, area);
    if (f.min_sj > 0 && (!best || f.min_sj > best->min_sj)) best = std::move(f);
  }
  return best;
}

}  // namespace ila::front2d
