// Micro and macro benchmarks of the 2-D ILA mesher (issue 5), Google Benchmark.
//
//   build/bench/ila_bench                                   # everything
//   build/bench/ila_bench --benchmark_filter=Placement      # one group
//
// Groups: fuzzy placement (grid_search with the quad-membership score of pattern 2, 1 and 2 TBB
// threads), front update (Front::link / set_node on a big loop), bucket-grid queries, field
// interpolation (constant and expression GridField), and mesh_quad on a square (~1k and ~10k
// quads). The macro benchmark runs one iteration per repetition: it is seconds long.
#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "front2d/front.hpp"
#include "fuzzy/grid_search.hpp"
#include "fuzzy/quad_shape.hpp"
#include "geometry/bucket_grid.hpp"
#include "ila/domain.hpp"
#include "ila/fields.hpp"
#include "ila/quad.hpp"

namespace {

using namespace ila;

// ---------------------------------------------------------------------------------------------
// Fuzzy placement: one pattern-2 node (quad p1 v n1 X) on a right-angle corner, as
// front2d::pattern2 sets it up: frame centred on the size-corrected parallelogram completion,
// score = quad membership of {p1, v, n1, X}. Args: threads, grid points per axis, floor (1: the
// bounded score that stops below the feasible centre's score, as the mesher runs it).
void BM_Placement(benchmark::State& state) {
  const int threads = int(state.range(0));
  fuzzy::GridOptions opt;
  opt.points = int(state.range(1));
  const Vec2 v{0, 0}, p1{0, 1.0}, n1{1.1, 0.05};
  const fuzzy::ShapeTarget target{1.0, 1.0, true};
  const fuzzy::MembershipWidths widths;
  Vec2 ideal = p1 + n1 - v;
  const Vec2 diag = ideal - v;
  const double dl = norm(diag), want = target.size * std::sqrt(2.0);
  ideal = v + (0.5 * (dl + want) / dl) * diag;
  const double ext = 0.6 * std::max(target.size, 0.5 * (norm(p1 - v) + norm(n1 - v)));
  const Vec2 u = (1.0 / dl) * diag;
  const fuzzy::LocalFrame frame{ideal, ext * u, ext * perp(u)};
  auto score = [&](Vec2 x) {
    const double mu = fuzzy::quad_membership({p1, v, n1, x}, target, widths);
    return mu < 1e-12 ? 0.0 : mu;
  };
  // The same score with the floor of the grid's feasible centre (branch and bound, same argmax).
  auto bounded = [&](Vec2 x, const fuzzy::Floor& floor) {
    const double mu = fuzzy::quad_membership({p1, v, n1, x}, target, widths, floor);
    return mu < 1e-12 ? 0.0 : mu;
  };
  const bool use_floor = state.range(2) != 0;
  tbb::task_arena arena(threads);
  double sink = 0;
  for (auto _ : state) {
    arena.execute([&] {
      auto best = use_floor ? fuzzy::grid_search(frame, opt, bounded)
                            : fuzzy::grid_search(frame, opt, score);
      sink += best ? best->score : 0.0;
    });
  }
  benchmark::DoNotOptimize(sink);
  const int n = opt.points, r = opt.refine_points;
  state.counters["evals"] = double(n * n + opt.refinements * r * r);
  state.SetItemsProcessed(state.iterations() * (n * n + opt.refinements * r * r));
}
BENCHMARK(BM_Placement)
    ->ArgNames({"threads", "grid", "floor"})
    ->Args({1, 11, 0})
    ->Args({2, 11, 0})
    ->Args({1, 11, 1})
    ->Args({2, 11, 1})
    ->Args({1, 41, 0})
    ->Args({2, 41, 0})
    ->Args({1, 41, 1})
    ->Args({2, 41, 1})
    ->Args({1, 201, 0})
    ->Args({2, 201, 0})
    ->Args({1, 201, 1})
    ->Args({2, 201, 1})
    ->UseRealTime();

// ---------------------------------------------------------------------------------------------
// Front update on a big loop (a circle of N segments of length ~1): the operations a step does.
struct LoopFront {
  std::vector<Vec2> nodes;
  std::unique_ptr<front2d::Front> front;
  Index first = 0;
  explicit LoopFront(int n) {
    const double r = n / (2 * M_PI);
    std::vector<Index> ids;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      nodes.push_back({r * std::cos(a), r * std::sin(a)});
      ids.push_back(Index(i));
    }
    // A shifted copy of every node (inwards by 0.5): set_node moves a vertex there and back.
    for (int i = 0; i < n; ++i) nodes.push_back((1.0 - 0.5 / r) * nodes[std::size_t(i)]);
    const geom::Rect ext{{-1.1 * r, -1.1 * r}, {1.1 * r, 1.1 * r}};
    front = std::make_unique<front2d::Front>(nodes, ext, 1.0);
    first = front->add_loop(ids, 0);
  }
};

/// set_node: move front vertex f to its inner copy and back (re-indexes two segments each time).
void BM_FrontSetNode(benchmark::State& state) {
  const int n = int(state.range(0));
  LoopFront L(n);
  std::int64_t k = 0;
  for (auto _ : state) {
    const Index f = L.first + Index(k % n);
    const Index node = (*L.front)[f].node;
    L.front->set_node(f, node < n ? node + n : node - n);
    k += 7919;  // stride through the loop (prime): no cache-friendly sweep
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FrontSetNode)->Arg(10'000)->Arg(100'000)->Arg(1'000'000);

/// A pattern-2-like update: new vertex x between v and n1 (link v->x, x->n1), then undone by
/// killing x and linking v->n1 again. Vertex storage grows (as in a run); the loop keeps N.
void BM_FrontLinkStep(benchmark::State& state) {
  const int n = int(state.range(0));
  LoopFront L(n);
  std::int64_t k = 0;
  for (auto _ : state) {
    const Index v = L.first + Index(k % n);
    const Index n1 = (*L.front)[v].next;
    const Index x = L.front->make_vertex(Index(n + (k % n)), 1);
    L.front->link(v, x);
    L.front->link(x, n1);
    L.front->kill(x);
    L.front->link(v, n1);
    k += 7919;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FrontLinkStep)->Arg(10'000)->Arg(100'000)->Arg(1'000'000);

// ---------------------------------------------------------------------------------------------
// Bucket grid: N unit segments on a circle (the front of a big loop), queries of boxes of 5 x 5
// cells around random points on it (what collect_local_info asks for with reach 2.5).
void BM_BucketQuery(benchmark::State& state) {
  const int n = int(state.range(0));
  const double r = n / (2 * M_PI);
  geom::BucketGrid grid({{-1.1 * r, -1.1 * r}, {1.1 * r, 1.1 * r}}, 1.0);
  std::vector<Vec2> p(std::size_t(n) + 1);
  for (int i = 0; i <= n; ++i)
    p[std::size_t(i)] = {r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n)};
  for (int i = 0; i < n; ++i)
    grid.insert(i, geom::Rect::of(p[std::size_t(i)], p[std::size_t(i) + 1]));
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<geom::Rect> boxes(4096);
  for (auto& b : boxes) {
    const Vec2 c = p[std::size_t(pick(rng))];
    b = geom::Rect::of(c, c).grown(2.5);
  }
  std::vector<std::int32_t> out;
  std::size_t hits = 0, i = 0;
  for (auto _ : state) {
    grid.query(boxes[i++ & 4095], out);
    hits += out.size();
  }
  benchmark::DoNotOptimize(hits);
  state.counters["hits/query"] = double(hits) / double(state.iterations());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BucketQuery)->Arg(10'000)->Arg(1'000'000);

/// Insert + remove of one segment (the grid side of every link).
void BM_BucketInsertRemove(benchmark::State& state) {
  const int n = int(state.range(0));
  const double r = n / (2 * M_PI);
  geom::BucketGrid grid({{-1.1 * r, -1.1 * r}, {1.1 * r, 1.1 * r}}, 1.0);
  std::vector<Vec2> p(std::size_t(n) + 1);
  for (int i = 0; i <= n; ++i)
    p[std::size_t(i)] = {r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n)};
  for (int i = 0; i < n; ++i)
    grid.insert(i, geom::Rect::of(p[std::size_t(i)], p[std::size_t(i) + 1]));
  std::int64_t k = 0;
  for (auto _ : state) {
    const int i = int(k % n);
    grid.remove(i);
    grid.insert(i, geom::Rect::of(p[std::size_t(i)], p[std::size_t(i) + 1]));
    k += 7919;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BucketInsertRemove)->Arg(10'000)->Arg(1'000'000);

// ---------------------------------------------------------------------------------------------
// Field interpolation: GridField::at through Fields::size, on a 64-cell grid over [0, 10]^2.
std::vector<Vec3> random_points(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<Vec3> pts(n);
  for (auto& p : pts) p = {u(rng), u(rng), 0};
  return pts;
}

void run_field(benchmark::State& state, const Fields& f) {
  const auto pts = random_points(4096);
  double sink = 0;
  std::size_t i = 0;
  for (auto _ : state) sink += f.size(pts[i++ & 4095]);
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
}

void BM_FieldConstant(benchmark::State& state) {
  const Box box{{0, 0, 0}, {10, 10, 0}};
  run_field(state, Fields::constant(0.25, box, 2));
}
BENCHMARK(BM_FieldConstant);

void BM_FieldExpression(benchmark::State& state) {
  const Box box{{0, 0, 0}, {10, 10, 0}};
  FieldsConfig cfg;
  cfg.size = {FieldSpec::Kind::Expression, 0, "0.1 + 0.05 * x + 0.02 * sin(y)", {}};
  run_field(state, Fields::build(cfg, box, 2, RuleGeometry{}, 1.0));
}
BENCHMARK(BM_FieldExpression);

/// Building (sampling) the expression field itself: muparser at every grid point.
void BM_FieldExpressionBuild(benchmark::State& state) {
  const Box box{{0, 0, 0}, {10, 10, 0}};
  FieldsConfig cfg;
  cfg.grid_cells = int(state.range(0));
  cfg.size = {FieldSpec::Kind::Expression, 0, "0.1 + 0.05 * x + 0.02 * sin(y)", {}};
  for (auto _ : state) {
    Fields f = Fields::build(cfg, box, 2, RuleGeometry{}, 1.0);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_FieldExpressionBuild)->Arg(64)->Arg(512)->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------------------------------------
// mesh_quad on the unit square with size 1/sqrt(N): about N quads. Arg: N.
Domain2D unit_square(double h) {
  const int k = int(std::lround(1.0 / h));
  Domain2D d;
  d.source = "square";
  BoundaryLoop loop;
  const Vec2 c[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int s = 0; s < 4; ++s)
    for (int j = 0; j < k; ++j) {
      const double t = double(j) / k;
      loop.points.push_back((1 - t) * c[s] + t * c[(s + 1) % 4]);
      loop.curve_tags.push_back(s + 1);
    }
  d.loops.push_back(std::move(loop));
  return d;
}

void BM_MeshSquare(benchmark::State& state) {
  const double h = 1.0 / std::sqrt(double(state.range(0)));
  const Domain2D d = unit_square(h);
  const Fields f = Fields::constant(h, bounding_box(d), 2);
  QuadOptions opt;
  opt.threads = int(state.range(1));
  std::size_t quads = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    QuadResult r = mesh_quad(d, f, opt);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    quads = r.mesh.quads.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["quads"] = double(quads);
  state.counters["us_per_quad"] = 1e6 * seconds / (double(quads) * double(state.iterations()));
}
BENCHMARK(BM_MeshSquare)
    ->ArgNames({"quads", "threads"})
    ->Args({1'000, 1})
    ->Args({10'000, 1})
    ->Args({10'000, 2})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
