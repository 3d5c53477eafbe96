// 2-D ILA driver (paper Figure 1): pick the most constrained place, collect local information,
// categorise, choose a pattern, place nodes by fuzzy evaluation, update the front; regenerate when
// stuck (hypothesis 5, stall.cpp) and close the last loops with templates, so that every run
// finishes or says where and why it could not. The state is QuadMesher (quad_mesher.hpp).
#include "front2d/quad_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "front2d/rebuild.hpp"
#include "front2d/validate.hpp"
#include "fuzzy/grid_search.hpp"
#include "fuzzy/quad_shape.hpp"
#include "geometry/predicates.hpp"
#include "ila/error.hpp"

namespace ila::front2d {

std::string where(Vec2 p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

geom::Rect extent_of(const Domain2D& d) {
  geom::Rect r{{INFINITY, INFINITY}, {-INFINITY, -INFINITY}};
  for (const auto& l : d.loops)
    for (const Vec2& p : l.points) {
      r.lo = {std::min(r.lo.x, p.x), std::min(r.lo.y, p.y)};
      r.hi = {std::max(r.hi.x, p.x), std::max(r.hi.y, p.y)};
    }
  return r;
}

double mean_segment(const Domain2D& d) {
  double total = 0;
  std::size_t n = 0;
  for (const auto& l : d.loops)
    for (std::size_t i = 0; i < l.points.size(); ++i, ++n)
      total += norm(l.points[(i + 1) % l.points.size()] - l.points[i]);
  return n ? total / double(n) : 1.0;
}

Outcome QuadMesher::run() {
  try {
    return advance();
  } catch (const Stuck&) {
    return outcome(true);
  }
}

Outcome QuadMesher::advance() {
  init();
  std::size_t stall = 0;
  const std::size_t bound = 50 * (estimate_ + domain_.segment_count()) + 10000;
  while (front_->size() > 0) {
    if (++iterations_ > bound)
      fail(domain_.source + ": no progress after " + std::to_string(bound) + " steps near " +
           where(last_place_));
    if (heap_.empty()) requeue_all();
    const HeapEntry e = heap_.top();
    heap_.pop();
    if (!(*front_)[e.f].alive || e.ver != version_[std::size_t(e.f)]) continue;
    const Index f = e.f;
    last_place_ = front_->pos(f);
    // Nothing this place reads has changed since it last failed: it fails again (skipping
    // the work gives the same run: a failed step changes nothing but the failure count).
    if (opt_.skip_unchanged_failures && parked_->contains(f)) {
      if (opt_.validate) check_parked(f);
      failed(f, stall);
      continue;
    }
    if (try_small_loop(f)) {
      stall = 0;
      wake();
      if (opt_.validate) validate();
      continue;
    }
    if (front_->angle(f) < kCollapseAngle && try_collapse(f)) {
      stall = 0;
      wake();
      if (opt_.validate) validate();
      continue;
    }
    const auto li = local_info(f);
    const Plan plan = front2d::plan_step(*front_, li, params_);
    if (plan.kind == PlanKind::None) {
      park(f, li);
      failed(f, stall);
      continue;
    }
    stall = 0;
    commit(li, plan);
    // A seam splits or joins loops, which changes the loop parities that seams elsewhere read
    // (pattern2_seam): every parked place may have a new answer.
    if (plan.kind == PlanKind::P2Seam || plan.kind == PlanKind::P0Bridge) parked_->wake_all();
    wake();
    if (opt_.validate) validate();
    if (opt_.progress && (stats_.steps & 1023) == 0)
      opt_.progress(std::min(
          1.0, double(quads_.size() - dead_) / double(std::max<std::size_t>(1, estimate_))));
  }
  return outcome(false);
}

geom::Rect QuadMesher::grown_extent() const {
  const double m = 0.05 * std::max(extent_.hi.x - extent_.lo.x, extent_.hi.y - extent_.lo.y);
  return extent_.grown(m + 1e-12);
}

void QuadMesher::init() {
  for (const auto& l : domain_.loops) {
    if (l.points.size() % 2 && !leftover_ok_)
      throw InputError(domain_.source + ": a boundary loop has an odd number of segments (" +
                       std::to_string(l.points.size()) + "); every loop must be even");
    std::vector<Index> ids;
    for (const Vec2& p : l.points) {
      ids.push_back(new_node(p));
      is_boundary_.back() = 1;
    }
    boundary_.push_back(ids);
  }
  estimate_ = estimate_elements();
  if (estimate_ > opt_.max_elements)
    throw InputError(domain_.source + ": about " + std::to_string(estimate_) +
                     " elements would be made (limit " + std::to_string(opt_.max_elements) +
                     "); use a larger size or raise --max-elements");
  for (const auto& ids : boundary_) front_->add_loop(ids, 0);
  requeue_all();
}

std::size_t QuadMesher::estimate_elements() const {
  const double e = estimate_quad_count(domain_, fields_, scale_);
  return e > 1e15 ? std::size_t(1e15) : std::size_t(e) + 1;
}

double QuadMesher::key(Index f) const {
  const double deg = front_->angle(f) * 180.0 / M_PI;
  double k = deg + 360.0 * (*front_)[f].failures;
  double level = (*front_)[f].layer;
  if (fields_.has_priority()) {
    const Vec3 p = lift(front_->pos(f));
    level = std::floor(fields_.priority(p) / (0.5 * scale_ * fields_.size(p)));
  }
  if (deg >= 60.0) k += 1000.0 * level;
  return k;
}

void QuadMesher::push(Index f) {
  if (std::size_t(f) >= version_.size()) version_.resize(std::size_t(f) + 1, 0);
  heap_.push({key(f), ++version_[std::size_t(f)], f});
}

void QuadMesher::failed(Index f, std::size_t& stall) {
  ++(*front_)[f].failures;
  push(f);
  if (++stall > front_->size() + 8) {
    handle_stall(f);
    wake();
    stall = 0;
  }
}

front2d::LocalInfo QuadMesher::local_info(Index f) const {
  return front2d::collect_local_info(*front_, fields_, f, opt_.neighbourhood, 2.5, scale_);
}

void QuadMesher::park(Index f, const front2d::LocalInfo& li) {
  parked_->park(f, front2d::attempt_region(*front_, li, f));
}

void QuadMesher::check_parked(Index f) {
  if (front2d::plan_step(*front_, local_info(f), params_).kind != PlanKind::None)
    fail(domain_.source + ": parked place near " + where(front_->pos(f)) +
         " has a step now (its region missed a change) after step " + std::to_string(stats_.steps));
}

void QuadMesher::wake() {
  geom::Rect r;
  if (front_->take_changes(r)) parked_->wake(r);
}

void QuadMesher::requeue_all() {
  heap_ = {};
  for (Index f = 0; f < front_->capacity(); ++f)
    if ((*front_)[f].alive) push(f);
}

Index QuadMesher::new_node(Vec2 p) {
  nodes_.push_back(p);
  node_quads_.emplace_back();
  is_boundary_.push_back(0);
  return Index(nodes_.size() - 1);
}

void QuadMesher::add_quad(const Quad& q) {
  quads_.push_back(q);
  for (Index n : q) node_quads_[std::size_t(n)].push_back(Index(quads_.size() - 1));
}

void QuadMesher::remove_quads(const std::vector<Index>& gone) {
  for (Index q : gone) {
    for (Index n : quads_[std::size_t(q)]) {
      auto& l = node_quads_[std::size_t(n)];
      l.erase(std::remove(l.begin(), l.end(), q), l.end());
    }
    quads_[std::size_t(q)] = {kNone, kNone, kNone, kNone};
  }
  dead_ += gone.size();
}

void QuadMesher::compact_quads() {
  if (dead_ == 0) return;
  quads_.erase(
      std::remove_if(quads_.begin(), quads_.end(), [](const Quad& q) { return q[0] == kNone; }),
      quads_.end());
  dead_ = 0;
  rebuild_adjacency();
}

void QuadMesher::rebuild_adjacency() {
  for (auto& l : node_quads_) l.clear();
  for (std::size_t i = 0; i < quads_.size(); ++i)
    for (Index n : quads_[i]) node_quads_[std::size_t(n)].push_back(Index(i));
}

void QuadMesher::commit(const front2d::LocalInfo& li, const Plan& plan) {
  front2d::NewNodes nn;
  if (plan.kind == PlanKind::P2) nn.x = new_node(plan.x);
  if (plan.kind == PlanKind::P3Next || plan.kind == PlanKind::P3Prev) {
    nn.x = new_node(plan.x);
    nn.y = new_node(plan.y);
  }
  std::vector<Index> touched;
  const Quad q = front2d::apply_plan(*front_, li, plan, nn, touched);
  front2d::remove_spikes(*front_, std::vector<Index>(touched), touched);
  add_quad(q);
  ++stats_.steps;
  ++stats_.pattern[front2d::pattern_number(plan.kind)];
  if (plan.kind == PlanKind::P2Seam || plan.kind == PlanKind::P0Bridge) ++stats_.seams;
  for (Index t : touched)
    if ((*front_)[t].alive) push(t);
  if (opt_.trace) {
    TraceStep s;
    s.step = stats_.steps;
    s.action = "pattern" + std::to_string(front2d::pattern_number(plan.kind));
    if (plan.kind == PlanKind::P2Seam) s.action += "-seam";
    if (plan.kind == PlanKind::P0Bridge) s.action += "-bridge";
    s.category = name(plan.category);
    s.angle_deg = li.angle_at(0);
    s.place = nodes_[std::size_t(
        q[plan.kind == PlanKind::P1Prev ? 2 : (plan.kind == PlanKind::P3Next ? 0 : 1)])];
    s.new_nodes = (nn.x != kNone) + (nn.y != kNone);
    if (nn.x != kNone) s.node = plan.x;
    s.score = plan.score;
    s.quad = q;
    s.front_size = front_->size();
    opt_.trace(s);
  }
}

bool QuadMesher::try_collapse(Index f) {
  Front& F = *front_;
  const Index p1 = F[f].prev, n1 = F[f].next;
  Index a = F[p1].node, b = F[n1].node;
  if (a == b || F[F[n1].next].node == a) return false;
  const bool fa = is_boundary_[std::size_t(a)], fb = is_boundary_[std::size_t(b)];
  if (fa && fb) return false;
  // a survives (and keeps p1's front vertex), b disappears: a boundary node always survives.
  if (fb) std::swap(a, b);
  if (node_quads_[std::size_t(a)].empty() && node_quads_[std::size_t(b)].empty()) return false;
  // a and b must occur on the front only at p1 / n1 (moving a pinch node would move
  // segments elsewhere that the checks below do not see).
  std::vector<Index> near;
  for (Index node : {a, b}) {
    F.query(geom::Rect::of(nodes_[std::size_t(node)], nodes_[std::size_t(node)]).grown(1e-12),
            near);
    for (Index s : near)
      if (F[s].alive && s != n1 && s != p1 && s != f &&
          (F[s].node == node || F[F[s].next].node == node) && F[s].next != p1 && F[s].next != n1)
        return false;
  }
  const Vec2 mid =
      fa || fb ? nodes_[std::size_t(a)] : 0.5 * (nodes_[std::size_t(a)] + nodes_[std::size_t(b)]);
  if (norm(nodes_[std::size_t(a)] - nodes_[std::size_t(b)]) > kCollapseGap * h(mid)) return false;
  // In a small loop, the sewing must shrink the loop, never turn it inside out.
  const double area_before = small_loop_area(f);
  // Try it: replace b by a in b's quads, move a to a candidate place, check every quad around.
  const Vec2 old_a = nodes_[std::size_t(a)];
  std::vector<Index> qb = node_quads_[std::size_t(b)];
  std::vector<Quad> saved;
  for (Index q : qb) saved.push_back(quads_[std::size_t(q)]);
  for (Index q : qb)
    for (Index& n : quads_[std::size_t(q)])
      if (n == b) n = a;
  auto worst_at = [&](Vec2 p) {
    nodes_[std::size_t(a)] = p;
    double w = 1;
    for (const auto* list : {&node_quads_[std::size_t(a)], &qb})
      for (Index q : *list) {
        const Quad& Q = quads_[std::size_t(q)];
        w = std::min(
            w, fuzzy::quad_scaled_jacobian({nodes_[std::size_t(Q[0])], nodes_[std::size_t(Q[1])],
                                            nodes_[std::size_t(Q[2])], nodes_[std::size_t(Q[3])]}));
      }
    return w;
  };
  // Candidates: the place near the midpoint that maximises the worst quad around the merged
  // node (the fuzzy placement's grid search, section 3.5 (3a)), then the midpoint itself.
  std::vector<Vec2> candidates;
  if (!(fa || fb)) {
    // Frame along a -> b (not the axes): a rotated input gets the rotated grid, exactly.
    const Vec2 e1 = 0.3 * (nodes_[std::size_t(b)] - nodes_[std::size_t(a)]);
    fuzzy::LocalFrame frame{mid, e1, perp(e1)};
    fuzzy::GridOptions go;
    go.points = 7;
    go.refinements = 2;
    go.grain = std::size_t(1) << 30;  // serial: the same for any thread count
    const auto best = fuzzy::grid_search(frame, go, [&](Vec2 p) { return 2.0 + worst_at(p); });
    if (best && best->point != mid) candidates.push_back(best->point);
  }
  candidates.push_back(mid);
  bool ok = false;
  Vec2 target = mid;
  for (const Vec2 cand : candidates) {
    target = cand;
    ok = worst_at(target) > 0.15;
    // The moved node's other front segments must not cross anything.
    if (ok) {
      const Index n2 = F[n1].next, p2 = F[p1].prev;
      const Vec2 q2 = F.pos(n2), r2 = F.pos(p2);
      near.clear();
      F.query(geom::Rect::of(q2, r2).grown(norm(q2 - r2) + 1e-9), near);
      for (Index s : near) {
        if (!F[s].alive || s == p2 || s == p1 || s == f || s == n1) continue;
        const Vec2 u = F.pos(s), w = F.pos(F[s].next);
        if (geom::segments_conflict(target, q2, u, w) || geom::segments_conflict(r2, target, u, w))
          ok = false;
      }
    }
    if (ok && std::isfinite(area_before)) {
      // The loop after sewing: p1 (at target) -> n2 -> ... -> p2 -> p1.
      std::vector<Vec2> pts{target};
      for (Index g = F[n1].next; g != p1; g = F[g].next) pts.push_back(g == f ? target : F.pos(g));
      const double after = signed_area(pts);
      if ((after > 0) != (area_before > 0) || std::fabs(after) > std::fabs(area_before)) ok = false;
    }
    if (ok) break;
  }
  if (!ok) {
    nodes_[std::size_t(a)] = old_a;
    for (std::size_t i = 0; i < qb.size(); ++i) quads_[std::size_t(qb[i])] = saved[i];
    return false;
  }
  nodes_[std::size_t(a)] = target;
  for (Index q : qb) node_quads_[std::size_t(a)].push_back(q);
  node_quads_[std::size_t(b)].clear();
  // Front: p2 -> p1 -> v -> n1 -> n2 becomes p2 -> p1(=a) -> n2.
  const Index n2 = F[n1].next;
  F.kill(f);
  F.kill(n1);
  F.link(p1, n2);
  F.set_node(p1, a);
  ++stats_.collapses;
  std::vector<Index> touched{F[p1].prev, p1, n2};
  front2d::remove_spikes(F, std::vector<Index>(touched), touched);
  for (Index t : touched)
    if (F[t].alive) push(t);
  if (opt_.trace) {
    TraceStep s;
    s.step = ++stats_.steps;
    s.action = "collapse";
    s.place = F.pos(p1);
    s.front_size = F.size();
    opt_.trace(s);
  }
  return true;
}

[[noreturn]] void QuadMesher::fail(const std::string& message) {
  if (const char* dbg = std::getenv("ILA_DEBUG_FRONT"); dbg && !leftover_ok_) {
    if (FILE* fp = std::fopen(dbg, "w")) {
      for (const auto& fv : front_loops()) {
        for (const Vec2& p : positions(fv)) std::fprintf(fp, "%.17g %.17g\n", p.x, p.y);
        std::fprintf(fp, "\n");
      }
      std::fclose(fp);
    }
  }
  if (leftover_ok_) throw Stuck{};
  if (opt_.on_failure) {
    Mesh partial;
    partial.kind = MeshKind::Planar;
    for (const Vec2& p : nodes_) partial.add_node(lift(p));
    compact_quads();
    partial.quads = quads_;
    partial.normalise_tags();
    std::vector<std::vector<Vec2>> loops;
    for (const auto& fv : front_loops()) loops.push_back(positions(fv));
    opt_.on_failure(partial, loops);
  }
  throw MeshingError(message);
}

void QuadMesher::validate() {
  compact_quads();
  const std::string problem = front2d::check_state(*front_, nodes_, quads_, domain_area(domain_));
  if (!problem.empty())
    fail(domain_.source + ": " + problem + " after step " + std::to_string(stats_.steps));
}

Outcome QuadMesher::outcome(bool leftover) {
  Outcome o;
  if (leftover) {
    for (const auto& fv : front_loops()) {
      std::vector<Index> loop;
      for (Index g : fv) loop.push_back((*front_)[g].node);
      o.leftover.push_back(std::move(loop));
    }
  }
  o.nodes = std::move(nodes_);
  compact_quads();
  o.quads = std::move(quads_);
  o.boundary = std::move(boundary_);
  o.stats = stats_;
  return o;
}

Outcome run_front(const Domain2D& domain, const Fields& fields, const QuadOptions& options,
                  double scale, bool leftover_ok) {
  return QuadMesher(domain, fields, options, scale, leftover_ok).run();
}

}  // namespace ila::front2d

namespace ila {

double estimate_quad_count(const Domain2D& domain, const Fields& fields, double scale) {
  const Box box = bounding_box(domain);
  const int n = 32;
  double inv = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec3 p{box.lo.x + (i + 0.5) * (box.hi.x - box.lo.x) / n,
                   box.lo.y + (j + 0.5) * (box.hi.y - box.lo.y) / n, 0};
      const double h = scale * fields.size(p) * std::sqrt(std::max(1e-6, fields.aspect(p)));
      inv += 1.0 / (h * h);
    }
  return std::fabs(domain_area(domain)) * inv / (n * n);
}

}  // namespace ila
