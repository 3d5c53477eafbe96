#include "front2d/patterns.hpp"

#include <algorithm>
#include <cmath>

#include "front2d/feasibility.hpp"
#include "fuzzy/membership.hpp"

namespace ila::front2d {

int pattern_number(PlanKind k) {
  switch (k) {
    case PlanKind::P0:
    case PlanKind::P0Bridge:
      return 0;
    case PlanKind::P1Prev:
    case PlanKind::P1Next:
      return 1;
    case PlanKind::P2:
    case PlanKind::P2Seam:
      return 2;
    case PlanKind::P3Next:
    case PlanKind::P3Prev:
      return 3;
    case PlanKind::None:
      break;
  }
  return -1;
}

namespace {

constexpr double kDeg = M_PI / 180.0;

/// Everything the scoring of one step shares.
struct Ctx {
  const Front& f;
  const LocalInfo& li;
  const PlanParams& pp;
  fuzzy::ShapeTarget target;
  Vec2 P(int o) const { return f.pos(li.at(o)); }
  /// Membership of a remaining front angle (radians).
  double mu_angle(double a) const { return fuzzy::lower_membership(a, pp.front_angle_good * kDeg); }
  /// mu_angle(front_angle(prev, at, next)) without the atan2 where the answer is 1 anyway: an
  /// angle of at least 90 degrees (dot <= 0 or a right turn) is above any front_angle_good under
  /// 90, and this runs at every grid point of every step (exactly the same values).
  double mu_turn(Vec2 prev, Vec2 at, Vec2 next) const {
    const Vec2 a = next - at, b = prev - at;
    const double cr = cross(a, b), dt = dot(a, b);
    if (pp.front_angle_good < 89.0 && (cr < 0 || (cr > 0 && dt <= 0))) return 1.0;
    return mu_angle(front_angle(prev, at, next));
  }
  /// Membership of a new node's clearance d from the rest of the front: the gap it leaves will
  /// be bridged later by an element about d high (a virtual element of the step), so d near l0 or
  /// beyond 2 l0 is good, a sliver gap is bad.
  double mu_clear(Vec2 x, const OpenSegments& open) const {
    // Beyond clearance_good * h the membership is 1 whatever d is: no need to look farther.
    const double h = target.size * target.aspect, good = pp.clearance_good * h;
    const double d = clearance(open, x, good);
    return std::max(fuzzy::ratio_membership(d / h, pp.widths.size),
                    fuzzy::lower_membership(d, good));
  }
};

/// Shape membership with the base S1 chosen so that the aspect ratio is measured across the front.
double shape(const Ctx& c, const std::array<Vec2, 4>& q, const fuzzy::Floor& floor = {}) {
  return fuzzy::quad_membership(q, c.target, c.pp.widths, floor);
}

Plan make(PlanKind k, std::array<Vec2, 4> q, double score) {
  Plan p;
  p.kind = k;
  p.quad = q;
  p.score = score;
  return p;
}

/// Pattern 0: the loop is four segments.
Plan pattern0(const Ctx& c) {
  const std::array<Vec2, 4> q = {c.P(-1), c.P(0), c.P(1), c.P(2)};
  ElementCheck e{q, 0u, {c.li.at(-1), c.li.at(0), c.li.at(1), c.li.at(2)}};
  if (!feasible(c.f, c.li, e)) return {};
  fuzzy::ShapeTarget t = c.target;
  t.weight_size = false;
  return make(PlanKind::P0, q, std::max(1e-12, fuzzy::quad_membership(q, t, c.pp.widths)));
}

/// Pattern 1 on the side `dir` (+1: quad p1 v n1 n2; -1: quad p2 p1 v n1).
Plan pattern1(const Ctx& c, int dir) {
  const int s = dir > 0 ? -1 : -2;  // chain offset of the first corner
  const std::array<Vec2, 4> q = {c.P(s), c.P(s + 1), c.P(s + 2), c.P(s + 3)};
  ElementCheck e{q, 1u << 3, {c.li.at(s), c.li.at(s + 1), c.li.at(s + 2), kNone}};
  if (!feasible(c.f, c.li, e)) return {};
  // Remaining front: ... c.P(s-1) -> q[0] -> q[3] -> c.P(s+4) ...
  double mu = shape(c, q);
  mu *= c.mu_turn(c.P(s - 1), q[0], q[3]);
  mu *= c.mu_turn(q[0], q[3], c.P(s + 4));
  if (mu <= 0) return {};
  return make(dir > 0 ? PlanKind::P1Next : PlanKind::P1Prev, q, mu);
}

/// Pattern 2: one new node X opposite the corner v: quad p1 v n1 X, placed by the fuzzy grid.
Plan pattern2(const Ctx& c) {
  const Vec2 p1 = c.P(-1), v = c.P(0), n1 = c.P(1), p2 = c.P(-2), n2 = c.P(2);
  const std::array<Index, 4> consumed = {c.li.at(-1), c.li.at(0), kNone, kNone};
  const OpenSegments open = open_segments(c.f, c.li, consumed);
  // Ideal: the parallelogram completion, pulled to the target size along the diagonal from v.
  Vec2 ideal = p1 + n1 - v;
  const Vec2 diag = ideal - v;
  const double dl = norm(diag);
  const double want = c.target.size * std::sqrt(1.0 + c.target.aspect * c.target.aspect);
  if (dl > 0) ideal = v + (0.5 * (dl + want) / dl) * diag;
  const double ext = 0.6 * std::max(c.target.size, 0.5 * (norm(p1 - v) + norm(n1 - v)));
  const Vec2 u = dl > 0 ? (1.0 / dl) * diag : Vec2{1, 0};
  fuzzy::LocalFrame frame{ideal, ext * u, ext * perp(u)};
  // Every factor is <= 1, so each partial product bounds the score: below the floor (a feasible
  // point's score) the point cannot win and the rest (the clearance query) is skipped.
  auto score = [&](Vec2 x, const fuzzy::Floor& floor) {
    const std::array<Vec2, 4> q = {p1, v, n1, x};
    double mu = shape(c, q, floor);
    if (mu < 1e-12 || floor.beaten(mu)) return 0.0;
    mu *= c.mu_turn(p2, p1, x) * c.mu_turn(x, n1, n2);
    if (floor.beaten(mu)) return 0.0;
    mu *= c.mu_clear(x, open);
    return mu < 1e-12 ? 0.0 : mu;
  };
  auto ok = [&](Vec2 x) {
    ElementCheck e{{p1, v, n1, x}, (1u << 2) | (1u << 3), consumed};
    return feasible(c.f, c.li, e);
  };
  auto best = fuzzy::grid_search(frame, c.pp.grid, score, ok);
  if (!best) return {};
  Plan p = make(PlanKind::P2, {p1, v, n1, best->point}, best->score);
  p.x = best->point;
  return p;
}

/// Pattern 2 closed on an existing front vertex w near the ideal node: joins two parts of the
/// front (a split keeps both loops even; a merge joins two loops).
Plan pattern2_seam(const Ctx& c, Vec2 around, double radius) {
  Plan best;
  const Vec2 p1 = c.P(-1), v = c.P(0), n1 = c.P(1), p2 = c.P(-2), n2 = c.P(2);
  const std::array<Index, 4> consumed = {c.li.at(-1), c.li.at(0), kNone, kNone};
  for (Index w : c.li.nearby) {
    if (!c.f[w].alive) continue;
    const Index node = c.f[w].node;
    bool adjacent = false;
    for (int o = -2; o <= 2; ++o) adjacent |= c.f[c.li.at(o)].node == node;
    if (adjacent) continue;
    const Vec2 x = c.f.pos(w);
    if (norm(x - around) > radius) continue;
    // Same loop: the part from n1 to w must have an odd number of segments so that both new
    // loops are even (each loop of an all-quad region needs an even count).
    const long k = c.f.distance(c.li.at(1), w);
    if (k >= 0 && k % 2 == 0) continue;
    const std::array<Vec2, 4> q = {p1, v, n1, x};
    ElementCheck e{q, (1u << 2) | (1u << 3), consumed};
    if (!feasible(c.f, c.li, e)) continue;
    const Vec2 wp = c.f.pos(c.f[w].prev), wn = c.f.pos(c.f[w].next);
    // The quad must sit inside w's open angle: the two remaining angles at w and the quad's
    // corner there add up to it exactly when it does (otherwise they exceed it by 2 pi).
    const double left = front_angle(wp, x, n1), right = front_angle(p1, x, wn);
    const double corner_w = front_angle(n1, x, p1);
    if (std::fabs(left + corner_w + right - c.f.angle(w)) > 1e-6) continue;
    double mu = shape(c, q);
    mu *= c.mu_turn(p2, p1, x) * c.mu_turn(x, n1, n2);
    mu *= c.mu_angle(left) * c.mu_angle(right);
    if (mu > best.score) {
      best = make(PlanKind::P2Seam, q, mu);
      best.seam = w;
    }
  }
  return best;
}

/// The bridge's quad must keep this scaled Jacobian: it is a rescue, and a poor quad there
/// (e.g. across a sewn notch) costs more downstream than waiting for the neighbourhood to change.
constexpr double kBridgeMinQuality = 0.5;

/// Pattern 0 across a gap (ours, a rescue): the segment v -> n1 and a front segment a -> b
/// facing it make the quad v n1 a b, with the two new edges n1 - a and b - v and no new node.
/// Found by two holes 0.2 apart in a coarse plate: no pattern 2 or 3 node fits between them.
/// Taken only where no other pattern is feasible, once the run would otherwise fail
/// (stall.cpp). A split keeps both loops even; the quad must sit inside the open angles at its
/// four corners and keep kBridgeMinQuality; its cross edges are at most two sizes long. Scored
/// by shape (no size term: the gap sets it) and the four angles it leaves.
Plan pattern0_bridge(const Ctx& c) {
  Plan best;
  const Index fv = c.li.at(0), fn = c.li.at(1);
  const Vec2 v = c.P(0), n1 = c.P(1), p1 = c.P(-1), n2 = c.P(2);
  const double reach = 2.0 * c.li.size;
  for (Index s : c.li.nearby) {
    if (!c.f[s].alive) continue;
    const Index b = c.f[s].next;
    bool adjacent = false;
    for (int o = -2; o <= 2; ++o) {
      const Index n = c.f[c.li.at(o)].node;
      adjacent |= c.f[s].node == n || c.f[b].node == n;
    }
    if (adjacent) continue;
    const Vec2 a = c.f.pos(s), bb = c.f.pos(b);
    if (norm(a - n1) > reach || norm(bb - v) > reach) continue;
    // Same loop: the loop n1 .. a -> n1 has k + 1 segments (k from n1 to a) and must be even.
    const long k = c.f.distance(fn, s);
    if (k >= 0 && (k + 1) % 2 != 0) continue;
    const std::array<Vec2, 4> q = {v, n1, a, bb};
    ElementCheck e{q, (1u << 1) | (1u << 3), {fv, s, kNone, kNone}};
    if (!feasible(c.f, c.li, e) || fuzzy::quad_scaled_jacobian(q) < kBridgeMinQuality) continue;
    // Inside the open angle at each corner: quad corner + angle left = the front's angle there.
    const Vec2 ap = c.f.pos(c.f[s].prev), bn = c.f.pos(c.f[b].next);
    const double left_v = front_angle(p1, v, bb), left_n = front_angle(a, n1, n2);
    const double left_a = front_angle(ap, a, n1), left_b = front_angle(v, bb, bn);
    auto fits = [](double corner, double left, double whole) {
      return std::fabs(corner + left - whole) < 1e-6;
    };
    if (!fits(front_angle(bb, v, n1), left_v, c.f.angle(fv)) ||
        !fits(front_angle(v, n1, a), left_n, c.f.angle(fn)) ||
        !fits(front_angle(n1, a, bb), left_a, c.f.angle(s)) ||
        !fits(front_angle(a, bb, v), left_b, c.f.angle(b)))
      continue;
    fuzzy::ShapeTarget t = c.target;
    t.weight_size = false;
    double mu = fuzzy::quad_membership(q, t, c.pp.widths);
    mu *= c.mu_angle(left_v) * c.mu_angle(left_n) * c.mu_angle(left_a) * c.mu_angle(left_b);
    if (mu > best.score) {
      best = make(PlanKind::P0Bridge, q, std::max(mu, 1e-12));
      best.seam = s;
    }
  }
  return best;
}

/// Pattern 3: divide the angle at v into `k` parts; make the sub-element next to segment v -> n1
/// (side > 0) or p1 -> v (side < 0). X on the dividing ray, Y next to the far end; both placed by
/// the fuzzy grid, X first with Y following as the parallelogram, then Y with X fixed.
Plan pattern3(const Ctx& c, int k, int side) {
  const Vec2 v = c.P(0);
  const Vec2 a = c.P(side);       // far end of the base segment (n1 or p1)
  const Vec2 a2 = c.P(2 * side);  // beyond it (n2 or p2)
  const Vec2 o = c.P(-side);      // the other neighbour of v
  const double theta = c.f.angle(c.li.v);
  const Vec2 d = a - v;
  const double dl = norm(d);
  if (dl <= 0) return {};
  // Rotate the base direction into the angle by theta / k (counter-clockwise from n1, clockwise
  // from p1, since the region is on the left of the front).
  const double phi = side > 0 ? theta / k : -theta / k;
  const Vec2 u = (1.0 / dl) * Vec2{d.x * std::cos(phi) - d.y * std::sin(phi),
                                   d.x * std::sin(phi) + d.y * std::cos(phi)};
  const double height = c.target.aspect * c.target.size;
  const std::array<Index, 4> consumed = {side > 0 ? c.li.at(0) : c.li.at(-1), kNone, kNone, kNone};
  const OpenSegments open = open_segments(c.f, c.li, consumed);
  auto quad_of = [&](Vec2 x, Vec2 y) -> std::array<Vec2, 4> {
    return side > 0 ? std::array<Vec2, 4>{v, a, y, x} : std::array<Vec2, 4>{a, v, x, y};
  };
  const unsigned fresh =
      side > 0 ? (1u << 1) | (1u << 2) | (1u << 3) : (1u << 1) | (1u << 2) | (1u << 3);
  // Partial products bound the score from above, as in pattern 2.
  auto base_score = [&](Vec2 x, Vec2 y, const fuzzy::Floor& floor) {
    const auto q = quad_of(x, y);
    double mu = shape(c, q, floor);
    if (mu < 1e-12 || floor.beaten(mu)) return 0.0;
    mu *= (side > 0 ? c.mu_turn(o, v, x) : c.mu_turn(x, v, o));
    mu *= (side > 0 ? c.mu_turn(y, a, a2) : c.mu_turn(a2, a, y));
    if (floor.beaten(mu)) return 0.0;
    mu *= c.mu_clear(x, open) * c.mu_clear(y, open);
    return mu < 1e-12 ? 0.0 : mu;
  };
  auto ok = [&](Vec2 x, Vec2 y) {
    ElementCheck e{quad_of(x, y), fresh, consumed};
    return feasible(c.f, c.li, e);
  };
  const double ext = 0.5 * std::max(height, dl);
  fuzzy::LocalFrame fx{v + height * u, ext * u, ext * perp(u)};
  auto bx = fuzzy::grid_search(
      fx, c.pp.grid,
      [&](Vec2 x, const fuzzy::Floor& floor) { return base_score(x, a + (x - v), floor); },
      [&](Vec2 x) { return ok(x, a + (x - v)); });
  if (!bx) return {};
  const Vec2 x = bx->point;
  fuzzy::LocalFrame fy{a + (x - v), ext * u, ext * perp(u)};
  auto by = fuzzy::grid_search(
      fy, c.pp.grid, [&](Vec2 y, const fuzzy::Floor& floor) { return base_score(x, y, floor); },
      [&](Vec2 y) { return ok(x, y); });
  if (!by) return {};
  Plan p = make(side > 0 ? PlanKind::P3Next : PlanKind::P3Prev, quad_of(x, by->point), by->score);
  p.x = x;
  p.y = by->point;
  return p;
}

bool is_c1(double deg) {
  return deg <= 105.0;
}

}  // namespace

Plan plan_step(const Front& front, const LocalInfo& li, const PlanParams& params) {
  Ctx c{front, li, params, {li.size, li.aspect, true}};
  const double ang = li.angle_at(0);
  const Category cat = categorise(ang);
  Plan best;
  auto consider = [&](Plan p) {
    if (p.kind != PlanKind::None && p.score > best.score) best = p;
  };
  // Pattern 0 has the first priority (Table 2).
  if (front[front[front[li.v].next].next].next == front[li.v].prev) {  // a loop of 4
    Plan p = pattern0(c);
    if (p.kind != PlanKind::None) {
      p.category = cat;
      return p;
    }
  }
  const bool corner = cat == Category::Sharp || cat == Category::C1 || cat == Category::C12;
  if (corner) {
    // Pattern 1 (priority 2) where the neighbouring angle is also C1, guarded by quality.
    Plan p1;
    if (is_c1(li.angle_at(1))) p1 = pattern1(c, +1);
    if (is_c1(li.angle_at(-1))) {
      Plan q = pattern1(c, -1);
      if (q.score > p1.score) p1 = q;
    }
    Plan p2 = pattern2(c);
    if (params.allow_seams) {
      const Vec2 around = p2.kind != PlanKind::None ? p2.x : c.P(-1) + c.P(1) - c.P(0);
      Plan s = pattern2_seam(c, around, 1.5 * li.size);
      if (s.score > p2.score) p2 = s;
    }
    if (p1.kind != PlanKind::None && p1.score >= params.pattern1_guard * p2.score) {
      best = p1;
    } else {
      best = p2;
    }
    if (cat == Category::C12) {  // "1 or 2 divisions by circumstance": let the fuzzy score decide
      consider(pattern3(c, 2, li.angle_at(1) <= li.angle_at(-1) ? +1 : -1));
    }
  } else {
    const int k = divisions(cat);
    const int side = li.angle_at(1) <= li.angle_at(-1) ? +1 : -1;
    consider(pattern3(c, k, side));
    if (best.kind == PlanKind::None) consider(pattern3(c, k, -side));
    if (best.kind == PlanKind::None && params.allow_seams) {
      // A reflex place facing a close front: join across.
      consider(pattern2_seam(c,
                             c.P(0) + c.target.size * perp(c.P(1) - c.P(-1)) *
                                          (1.0 / std::max(1e-300, norm(c.P(1) - c.P(-1)))),
                             0.8 * li.size));
    }
  }
  // Nothing else fits: bridge a narrow gap to the front facing v -> n1.
  if (best.kind == PlanKind::None && params.allow_bridges) consider(pattern0_bridge(c));
  best.category = cat;
  return best;
}

}  // namespace ila::front2d
