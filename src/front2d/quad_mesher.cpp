// 2-D ILA driver (paper Figure 1): pick the most constrained place, collect local information,
// categorise, choose a pattern, place nodes by fuzzy evaluation, update the front; regenerate when
// stuck (hypothesis 5) and close the last loops with templates, so that every run finishes or says
// where and why it could not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <queue>
#include <sstream>

#include "front2d/closure.hpp"
#include "front2d/front_update.hpp"
#include "front2d/outcome.hpp"
#include "front2d/parking.hpp"
#include "front2d/rebuild.hpp"
#include "front2d/validate.hpp"
#include "fuzzy/grid_search.hpp"
#include "fuzzy/quad_shape.hpp"
#include "geometry/predicates.hpp"
#include "ila/error.hpp"
#include "ila/quad.hpp"

namespace ila {
namespace {

using front2d::Front;
using front2d::Outcome;
using front2d::Plan;
using front2d::PlanKind;

/// Heap entry: lower key first; stale entries (version mismatch) are skipped.
struct Entry {
  double key;         ///< selection key (smaller = more constrained)
  std::uint32_t ver;  ///< version of the front vertex when pushed
  Index f;            ///< front vertex
  bool operator>(const Entry& o) const {
    if (key != o.key) return key > o.key;
    return f > o.f;  // deterministic tie-break
  }
};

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

/// Front angles below this (degrees) that are not input corners are sewn shut (try_collapse) when
/// the two sides' far ends are close (< kCollapseGap h). 55 degrees: measured on the examples (35
/// left sharp pattern-2 quads where fronts collide; 45-55 gave min scaled Jacobian 0.5 instead of
/// 0.1 on the plate with a hole, fewer irregular nodes everywhere).
constexpr double kCollapseAngle = 55.0 * M_PI / 180.0;
/// ... and only when the two nodes sewn together are closer than this many local sizes (0.7
/// before; 0.9 measured better: mean scaled Jacobian +0.01 and minimum up on most examples).
constexpr double kCollapseGap = 0.9;
/// Regenerations at one place (stalls within 4 sizes) before it counts as hopeless.
constexpr int kAttemptsPerPlace = 12;

/// One run of the 2-D mesher. Members are declared so that nodes_ outlives front_.
class QuadMesher {
 public:
  /// `scale` multiplies the size field; with `leftover_ok` a stuck run returns what it made and
  /// the loops left instead of failing (the coarse pass of the last-resort closure).
  QuadMesher(const Domain2D& d, const Fields& fields, const QuadOptions& opt, double scale = 1.0,
             bool leftover_ok = false)
      : domain_(d),
        fields_(fields),
        opt_(opt),
        scale_(scale),
        leftover_ok_(leftover_ok),
        extent_(extent_of(d)),
        cell_(mean_segment(d)),
        front_(std::make_unique<Front>(nodes_, grown_extent(), cell_)),
        parked_(std::make_unique<front2d::ParkedPlaces>(grown_extent(), cell_)) {
    params_.grid.points = opt.grid_points;
    params_.grid.refinements = opt.grid_refinements;
  }

  Outcome run() {
    try {
      return advance();
    } catch (const Stuck&) {
      return outcome(true);
    }
  }

 private:
  /// Thrown by fail() in leftover mode.
  struct Stuck {};

  /// Target size at p.
  double h(Vec2 p) const { return scale_ * fields_.size(lift(p)); }

  Outcome advance() {
    init();
    std::size_t stall = 0;
    const std::size_t bound = 50 * (estimate_ + domain_.segment_count()) + 10000;
    while (front_->size() > 0) {
      if (++iterations_ > bound)
        fail(domain_.source + ": no progress after " + std::to_string(bound) + " steps near " +
             where(last_place_));
      if (heap_.empty()) requeue_all();
      const Entry e = heap_.top();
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
      if (plan.kind == PlanKind::P2Seam) parked_->wake_all();
      wake();
      if (opt_.validate) validate();
      if (opt_.progress && (stats_.steps & 1023) == 0)
        opt_.progress(std::min(
            1.0, double(quads_.size() - dead_) / double(std::max<std::size_t>(1, estimate_))));
    }
    return outcome(false);
  }

  geom::Rect grown_extent() const {
    const double m = 0.05 * std::max(extent_.hi.x - extent_.lo.x, extent_.hi.y - extent_.lo.y);
    return extent_.grown(m + 1e-12);
  }

  /// Boundary nodes and the initial front (section 3.1); the element-count estimate.
  void init() {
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

  /// Domain area over the mean of h^2 sampled on a lattice over the bounding box.
  std::size_t estimate_elements() const {
    const int n = 32;
    double inv = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 p{extent_.lo.x + (i + 0.5) * (extent_.hi.x - extent_.lo.x) / n,
                     extent_.lo.y + (j + 0.5) * (extent_.hi.y - extent_.lo.y) / n, 0};
        const double hp = scale_ * fields_.size(p) * std::sqrt(std::max(1e-6, fields_.aspect(p)));
        inv += 1.0 / (hp * hp);
      }
    const double e = std::fabs(domain_area(domain_)) * inv / (n * n);
    return e > 1e15 ? std::size_t(1e15) : std::size_t(e) + 1;
  }

  /// Selection key. Section 3.3: the most restricted place (smallest angle) first; section 3.5
  /// (2c): creation priority. Default priority is boundary-inward: the layer (rows from the
  /// boundary) dominates, so the front advances row by row and meets itself nearly parallel;
  /// sharp angles (< 60 deg) are always taken first, wherever they are. A user priority field
  /// (directional, "as water fills a vase") replaces the layer. Failed places are postponed.
  double key(Index f) const {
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

  void push(Index f) {
    if (std::size_t(f) >= version_.size()) version_.resize(std::size_t(f) + 1, 0);
    heap_.push({key(f), ++version_[std::size_t(f)], f});
  }

  /// A step at f found no valid element: try it later (section 3.3's order, postponed). When
  /// every place has failed in a row (`stall` counts them), the front is stuck there.
  void failed(Index f, std::size_t& stall) {
    ++(*front_)[f].failures;
    push(f);
    if (++stall > front_->size() + 8) {
      handle_stall(f);
      wake();
      stall = 0;
    }
  }

  /// The local information a step at f uses (section 3.2).
  front2d::LocalInfo local_info(Index f) const {
    return front2d::collect_local_info(*front_, fields_, f, opt_.neighbourhood, 2.5, scale_);
  }

  /// Park f, whose attempt failed: until the front changes in the region it read (wake) or
  /// the parameters do (only at a regeneration, which starts a new front and forgets every
  /// parked place), it would fail again.
  void park(Index f, const front2d::LocalInfo& li) {
    parked_->park(f, front2d::attempt_region(*front_, li, f));
  }

  /// Validator of the parking (with opt_.validate): a parked place's plan must still fail.
  void check_parked(Index f) {
    if (front2d::plan_step(*front_, local_info(f), params_).kind != PlanKind::None)
      fail(domain_.source + ": parked place near " + where(front_->pos(f)) +
           " has a step now (its region missed a change) after step " +
           std::to_string(stats_.steps));
  }

  /// Unpark the places whose region meets what changed on the front since the last call.
  void wake() {
    geom::Rect r;
    if (front_->take_changes(r)) parked_->wake(r);
  }

  void requeue_all() {
    heap_ = {};
    for (Index f = 0; f < front_->capacity(); ++f)
      if ((*front_)[f].alive) push(f);
  }

  Index new_node(Vec2 p) {
    nodes_.push_back(p);
    node_quads_.emplace_back();
    is_boundary_.push_back(0);
    return Index(nodes_.size() - 1);
  }

  void add_quad(const Quad& q) {
    quads_.push_back(q);
    for (Index n : q) node_quads_[std::size_t(n)].push_back(Index(quads_.size() - 1));
  }

  /// Take the quads `gone` (sorted ids) out of the mesh: they are marked dead (all corners kNone)
  /// and leave their nodes' lists; compact_quads drops them later, keeping the others' order.
  void remove_quads(const std::vector<Index>& gone) {
    for (Index q : gone) {
      for (Index n : quads_[std::size_t(q)]) {
        auto& l = node_quads_[std::size_t(n)];
        l.erase(std::remove(l.begin(), l.end(), q), l.end());
      }
      quads_[std::size_t(q)] = {kNone, kNone, kNone, kNone};
    }
    dead_ += gone.size();
  }

  /// Drop the dead quads (the others keep their order) and rebuild the node lists.
  void compact_quads() {
    if (dead_ == 0) return;
    quads_.erase(
        std::remove_if(quads_.begin(), quads_.end(), [](const Quad& q) { return q[0] == kNone; }),
        quads_.end());
    dead_ = 0;
    rebuild_adjacency();
  }

  void rebuild_adjacency() {
    for (auto& l : node_quads_) l.clear();
    for (std::size_t i = 0; i < quads_.size(); ++i)
      for (Index n : quads_[i]) node_quads_[std::size_t(n)].push_back(Index(i));
  }

  void commit(const front2d::LocalInfo& li, const Plan& plan) {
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
    if (plan.kind == PlanKind::P2Seam) ++stats_.seams;
    for (Index t : touched)
      if ((*front_)[t].alive) push(t);
    if (opt_.trace) {
      TraceStep s;
      s.step = stats_.steps;
      s.action = "pattern" + std::to_string(front2d::pattern_number(plan.kind));
      if (plan.kind == PlanKind::P2Seam) s.action += "-seam";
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

  /// Our rule for front angles under kCollapseAngle that are not input corners (section 3.3 says
  /// nothing):
  /// the two sides of the notch are sewn together. The neighbours p1 and n1 of the sharp vertex v
  /// become one node (at their midpoint, or at the one on the input boundary), the doubled edge
  /// leaves the front, and every quad around the merged node must stay valid.
  bool try_collapse(Index f) {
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
          w = std::min(w, fuzzy::quad_scaled_jacobian(
                              {nodes_[std::size_t(Q[0])], nodes_[std::size_t(Q[1])],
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
          if (geom::segments_conflict(target, q2, u, w) ||
              geom::segments_conflict(r2, target, u, w))
            ok = false;
        }
      }
      if (ok && std::isfinite(area_before)) {
        // The loop after sewing: p1 (at target) -> n2 -> ... -> p2 -> p1.
        std::vector<Vec2> pts{target};
        for (Index g = F[n1].next; g != p1; g = F[g].next)
          pts.push_back(g == f ? target : F.pos(g));
        const double after = signed_area(pts);
        if ((after > 0) != (area_before > 0) || std::fabs(after) > std::fabs(area_before))
          ok = false;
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

  /// Signed area of the loop through f when it has at most 64 segments, else NaN.
  double small_loop_area(Index f) const {
    std::vector<Vec2> pts{front_->pos(f)};
    for (Index g = (*front_)[f].next; g != f; g = (*front_)[g].next) {
      if (pts.size() > 64) return NAN;
      pts.push_back(front_->pos(g));
    }
    return signed_area(pts);
  }

  /// Every loop of the front, as front vertex lists (each loop once, in order of its lowest id).
  std::vector<std::vector<Index>> front_loops() const {
    std::vector<std::vector<Index>> loops;
    std::vector<char> seen(std::size_t(front_->capacity()), 0);
    for (Index f = 0; f < front_->capacity(); ++f) {
      if (!(*front_)[f].alive || seen[std::size_t(f)]) continue;
      loops.push_back(loop_vertices(f));
      for (Index g : loops.back()) seen[std::size_t(g)] = 1;
    }
    return loops;
  }

  /// Positions of the front vertices fv.
  std::vector<Vec2> positions(const std::vector<Index>& fv) const {
    std::vector<Vec2> pts;
    for (Index g : fv) pts.push_back(front_->pos(g));
    return pts;
  }

  /// Nodes of the loop through f, in order.
  std::vector<Index> loop_vertices(Index f) const {
    std::vector<Index> v{f};
    for (Index g = (*front_)[f].next; g != f; g = (*front_)[g].next) v.push_back(g);
    return v;
  }

  /// True when no front vertex outside the loop lies inside it (the loop bounds an empty region).
  bool loop_is_empty(const std::vector<Index>& fv) const {
    std::vector<Vec2> poly;
    geom::Rect r{front_->pos(fv[0]), front_->pos(fv[0])};
    for (Index g : fv) {
      const Vec2 p = front_->pos(g);
      poly.push_back(p);
      r.lo = {std::min(r.lo.x, p.x), std::min(r.lo.y, p.y)};
      r.hi = {std::max(r.hi.x, p.x), std::max(r.hi.y, p.y)};
    }
    std::vector<Index> near;
    front_->query(r, near);
    for (Index s : near) {
      if (std::find(fv.begin(), fv.end(), s) != fv.end()) continue;
      const Vec2 p = front_->pos(s);
      if (std::find(poly.begin(), poly.end(), p) != poly.end()) continue;
      if (point_in_polygon(poly, p)) return false;
    }
    return true;
  }

  /// Loops of 2 vanish; loops of 6 get the closure templates (issue part 9).
  bool try_small_loop(Index f) {
    const auto& F = *front_;
    if (F[F[f].next].next == f) {  // a loop of 2: both sides of one edge are meshed
      front2d::remove_loop(*front_, f);
      ++stats_.closures;
      return true;
    }
    Index g = f;
    int n = 0;
    do {
      g = F[g].next;
      ++n;
    } while (g != f && n <= 6);
    if (n != 6) return false;
    const auto fv = loop_vertices(f);
    if (!loop_is_empty(fv)) return false;
    std::vector<Vec2> pts;
    for (Index h : fv) pts.push_back(F.pos(h));
    auto fill = front2d::close_hexagon(pts);
    if (!fill || fill->min_sj < 0.3) return false;  // let regular steps try first
    apply_fill(fv, *fill, "closure6");
    return true;
  }

  void apply_fill(const std::vector<Index>& fv, const front2d::Fill& fill, const char* action) {
    std::vector<Index> ids;
    for (Index g : fv) ids.push_back((*front_)[g].node);
    for (const Vec2& p : fill.new_points) ids.push_back(new_node(p));
    for (const auto& q : fill.quads)
      add_quad({ids[std::size_t(q[0])], ids[std::size_t(q[1])], ids[std::size_t(q[2])],
                ids[std::size_t(q[3])]});
    for (Index g : fv) front_->kill(g);
    ++stats_.closures;
    ++stats_.steps;
    if (opt_.trace) {
      TraceStep s;
      s.step = stats_.steps;
      s.action = action;
      s.place = front_->pos(fv[0]);
      s.new_nodes = int(fill.new_points.size());
      s.front_size = front_->size();
      opt_.trace(s);
    }
  }

  /// Every place of the front failed: fill small loops, else regenerate (hypothesis 5) with a
  /// growing radius and varied choices; give up after a bounded number of tries.
  void handle_stall(Index f) {
    const Vec2 c = front_->pos(f);
    if (fill_loops(0.2)) return;
    const std::size_t limit =
        opt_.max_regenerations >= 0 ? std::size_t(opt_.max_regenerations) : 40 + estimate_ / 200;
    // Attempts are counted by distance to earlier stalls (not by grid cell, which would make the
    // result depend on the orientation of the input).
    int attempt = 1;
    for (const Vec2& q : stalls_) attempt += norm(q - c) < 4 * h(c);
    // A place regenerated this often will not come right by regenerating it again: go to the
    // last resorts now rather than after the global limit (which grows with the mesh and made
    // big runs spend most of their time regenerating hopeless places).
    const bool hopeless = stats_.regenerations >= limit || attempt > kAttemptsPerPlace;
    // Last resort: any valid fill, of a loop or of a loop with the hole loops inside it.
    if (hopeless && (fill_loops(0.0) || fill_regions(0.0) || grow_fills())) return;
    if (hopeless)
      fail(domain_.source + ": front stuck near " + where(c) + " with " +
           std::to_string(front_->size()) + " segments left after " +
           std::to_string(stats_.regenerations) + " regenerations");
    ++stats_.regenerations;
    stalls_.push_back(c);
    const double radius = (1.0 + std::min(attempt, 4)) * h(c);
    // The quads with a node within the radius, found from the nodes (a pass over the node
    // positions and the quads of those inside), and the new front from the old one and them:
    // nothing here reads every quad (a regeneration of a 500k-quad mesh used to cost three
    // passes over it, and big runs regenerate hundreds of times).
    std::vector<Index> gone;
    for (std::size_t n = 0; n < nodes_.size(); ++n)
      if (norm(nodes_[n] - c) < radius)
        gone.insert(gone.end(), node_quads_[n].begin(), node_quads_[n].end());
    std::sort(gone.begin(), gone.end());
    gone.erase(std::unique(gone.begin(), gone.end()), gone.end());
    std::vector<front2d::Edge> front_edges;
    for (Index g = 0; g < front_->capacity(); ++g)
      if ((*front_)[g].alive)
        front_edges.push_back({(*front_)[g].node, (*front_)[(*front_)[g].next].node});
    std::vector<Quad> removed;
    for (Index q : gone) removed.push_back(quads_[std::size_t(q)]);
    auto edges = front2d::grown_region_edges(std::move(front_edges), removed);
    remove_quads(gone);
    stats_.removed += gone.size();
    if (opt_.validate) {
      compact_quads();
      if (edges != front2d::unmeshed_edges(nodes_, boundary_, quads_))
        fail(domain_.source + ": the front after a regeneration near " + where(c) +
             " is not the boundary of the unmeshed region");
    }
    // Vary the choices so that the regenerated part does not repeat itself.
    params_.pattern1_guard = attempt % 2 ? 0.25 : 0.5;
    params_.front_angle_good = attempt % 3 == 1 ? 60.0 : 75.0;
    new_front(front2d::trace_loops(nodes_, edges));
    if (opt_.trace) {
      TraceStep s;
      s.step = stats_.steps;
      s.action = "regenerate";
      s.place = c;
      s.front_size = front_->size();
      opt_.trace(s);
    }
  }

  /// fill_even_loop of a front loop when its worst quad beats `min_sj`. Fills are remembered by
  /// the loop's points: fill_even_loop is a pure function of them, and trying every small loop
  /// again at every stall (most of them unchanged) was most of the time of runs with many
  /// stalls (hilbert --size 0.25: a third of it in the splitting fill's quality checks).
  std::optional<front2d::Fill> fill_of(const std::vector<Index>& fv, double min_sj) {
    const std::vector<Vec2> pts = positions(fv);
    std::vector<double> key;
    key.reserve(2 * pts.size());
    for (const Vec2& p : pts) key.insert(key.end(), {p.x, p.y});
    auto it = fills_.find(key);
    if (it == fills_.end()) it = fills_.emplace(std::move(key), front2d::fill_even_loop(pts)).first;
    if (!it->second || it->second->min_sj <= min_sj) return std::nullopt;
    return it->second;
  }

  /// Fill every loop that is small, empty and simple with fill_even_loop when the fill's worst
  /// quad beats `min_sj`; true when any loop was closed.
  bool fill_loops(double min_sj) {
    bool any = false;
    for (const auto& fv : front_loops()) {
      if (fv.size() > 256 || !loop_is_empty(fv)) continue;
      auto fill = fill_of(fv, min_sj);
      if (!fill) continue;
      apply_fill(fv, *fill, "closure-fill");
      any = true;
    }
    if (any) requeue_all();
    return any;
  }

  /// Fill every region (a counter-clockwise loop and the clockwise loops directly inside it) of
  /// at most 512 segments with fill_even_region when its worst quad beats `min_sj`.
  bool fill_regions(double min_sj) {
    const auto loops = front_loops();
    std::vector<std::vector<Vec2>> pts;
    for (const auto& fv : loops) pts.push_back(positions(fv));
    const auto owner = front2d::enclosing_regions(pts);
    std::vector<std::vector<std::size_t>> holes(loops.size());
    for (std::size_t h = 0; h < loops.size(); ++h)
      if (owner[h] < loops.size()) holes[owner[h]].push_back(h);
    bool any = false;
    for (std::size_t r = 0; r < loops.size(); ++r) {
      if (holes[r].empty()) continue;  // (only region loops own holes)
      std::vector<std::vector<Vec2>> region = {pts[r]};
      std::vector<Index> fv = loops[r];
      std::size_t segs = fv.size();
      for (std::size_t h : holes[r]) {
        region.push_back(pts[h]);
        fv.insert(fv.end(), loops[h].begin(), loops[h].end());
        segs += loops[h].size();
      }
      if (segs > 512) continue;
      auto fill = front2d::fill_even_region(region);
      if (!fill || fill->min_sj <= min_sj) continue;
      apply_fill(fv, *fill, "closure-region");
      any = true;
    }
    if (any) requeue_all();
    return any;
  }

  /// Last resort for small loops that no fill can close (slivers, darts): merge each with the
  /// rings of quads around it and fill the larger, rounder loop instead (a regeneration whose
  /// refill is a closure, not the front). True when any loop was closed.
  bool grow_fills() {
    compact_quads();
    std::vector<std::vector<Index>> small;  // node ids of the small loops
    for (const auto& fv : front_loops()) {
      if (fv.size() > 64) continue;
      small.emplace_back();
      for (Index g : fv) small.back().push_back((*front_)[g].node);
    }
    // An odd loop is half of a pinched one (two loops through one node): no quads fill it alone,
    // so it grows together with the nearest other odd loop.
    auto centre = [&](const std::vector<Index>& l) {
      Vec2 c{0, 0};
      for (Index n : l) c = c + (1.0 / double(l.size())) * nodes_[std::size_t(n)];
      return c;
    };
    for (std::size_t i = 0; i < small.size(); ++i) {
      if (small[i].size() % 2 == 0) continue;
      std::size_t best = small.size();
      for (std::size_t j = 0; j < small.size(); ++j)
        if (j != i && small[j].size() % 2 &&
            (best == small.size() || norm(centre(small[j]) - centre(small[i])) <
                                         norm(centre(small[best]) - centre(small[i]))))
          best = j;
      if (best == small.size()) continue;
      small[i].insert(small[i].end(), small[best].begin(), small[best].end());
      small.erase(small.begin() + std::ptrdiff_t(best));
      if (best < i) --i;
    }
    bool any = false;
    for (const auto& loop : small) {
      std::vector<char> in(nodes_.size(), 0);
      for (Index n : loop) in[std::size_t(n)] = 1;
      for (int rings = 1; rings <= 5; ++rings) {
        // Grow the node set by one ring of quads.
        std::vector<char> grown = in;
        std::vector<char> drop(quads_.size(), 0);
        for (std::size_t q = 0; q < quads_.size(); ++q)
          for (Index n : quads_[q])
            if (in[std::size_t(n)]) drop[q] = 1;
        for (std::size_t q = 0; q < quads_.size(); ++q)
          if (drop[q])
            for (Index n : quads_[q]) grown[std::size_t(n)] = 1;
        in = grown;
        std::vector<Quad> keep, saved = quads_;
        for (std::size_t q = 0; q < quads_.size(); ++q)
          if (!drop[q]) keep.push_back(quads_[q]);
        quads_ = std::move(keep);
        rebuild_adjacency();
        rebuild_front();
        // The removal may pinch the region into several loops: each must be fillable.
        std::vector<std::vector<Index>> mine;
        std::vector<front2d::Fill> fills;
        bool ok = true;
        for (const auto& fv : front_loops()) {
          bool touches = false;
          for (Index g : fv) touches |= in[std::size_t((*front_)[g].node)] != 0;
          if (!touches) continue;
          std::optional<front2d::Fill> fill;
          if (fv.size() <= 256 && loop_is_empty(fv)) fill = fill_of(fv, 0.0);
          if (!fill) {
            ok = false;
            break;
          }
          mine.push_back(fv);
          fills.push_back(std::move(*fill));
        }
        const bool done = ok && !mine.empty();
        if (done) {
          stats_.removed += saved.size() - quads_.size();
          for (std::size_t k = 0; k < mine.size(); ++k)
            apply_fill(mine[k], fills[k], "closure-grown");
        }
        if (done) {
          any = true;
          break;
        }
        quads_ = std::move(saved);
        rebuild_adjacency();
        rebuild_front();
      }
    }
    if (any) requeue_all();
    return any;
  }

  /// The front as the boundary of the unmeshed region, recomputed from every quad.
  void rebuild_front() {
    compact_quads();
    new_front(front2d::unmeshed_loops(nodes_, boundary_, quads_));
  }

  /// A new front of these loops (layer 1, every place queued, nothing parked).
  void new_front(const std::vector<std::vector<Index>>& loops) {
    front_ = std::make_unique<Front>(nodes_, grown_extent(), cell_);
    parked_ = std::make_unique<front2d::ParkedPlaces>(grown_extent(), cell_);
    version_.clear();
    for (const auto& l : loops)
      if (!l.empty()) front_->add_loop(l, 1);
    requeue_all();
  }

  /// Report the state (on_failure) and throw.
  [[noreturn]] void fail(const std::string& message) {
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

  void validate() {
    compact_quads();
    const std::string problem = front2d::check_state(*front_, nodes_, quads_, domain_area(domain_));
    if (!problem.empty())
      fail(domain_.source + ": " + problem + " after step " + std::to_string(stats_.steps));
  }

  /// What the run made; with `leftover`, the front loops still open (node ids). The last call
  /// of a run: the nodes, quads and boundary are moved out, not copied.
  Outcome outcome(bool leftover) {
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

  const Domain2D& domain_;                         ///< the input
  const Fields& fields_;                           ///< size, aspect, priority
  const QuadOptions& opt_;                         ///< run parameters
  double scale_ = 1;                               ///< size field multiplier
  bool leftover_ok_ = false;                       ///< return open loops instead of failing
  geom::Rect extent_;                              ///< bounding box of the domain
  double cell_;                                    ///< bucket cell size (mean boundary segment)
  std::vector<Vec2> nodes_;                        ///< every node made (boundary first)
  std::unique_ptr<Front> front_;                   ///< the current front
  std::unique_ptr<front2d::ParkedPlaces> parked_;  ///< places known to fail (see park)
  std::vector<std::vector<Index>> boundary_;       ///< boundary loops as node ids
  std::vector<Quad> quads_;                        ///< elements made so far (dead: corners kNone)
  std::size_t dead_ = 0;                           ///< dead entries of quads_ (see remove_quads)
  std::vector<std::vector<Index>> node_quads_;     ///< quads around each node
  std::vector<char> is_boundary_;  ///< node lies on the input boundary (never moves)
  front2d::PlanParams params_;     ///< pattern tunables
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;  ///< places
  std::vector<std::uint32_t> version_;  ///< per front vertex: latest heap entry
  std::vector<Vec2> stalls_;            ///< where regenerations happened
  /// fill_even_loop's answer per loop (key: the loop's x, y coordinates in order), see fill_of.
  std::map<std::vector<double>, std::optional<front2d::Fill>> fills_;
  QuadStats stats_;             ///< what was done
  std::size_t estimate_ = 0;    ///< expected element count
  std::size_t iterations_ = 0;  ///< heap pops (progress bound)
  Vec2 last_place_;             ///< for messages
};

}  // namespace

front2d::Outcome front2d::run_front(const Domain2D& domain, const Fields& fields,
                                    const QuadOptions& options, double scale, bool leftover_ok) {
  return QuadMesher(domain, fields, options, scale, leftover_ok).run();
}

}  // namespace ila
