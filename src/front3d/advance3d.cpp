// The element-by-element 3-D front (sections 3.3-3.5); the steps are listed in advance3d.hpp.
#include "front3d/advance3d.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "front3d/front.hpp"
#include "front3d/mapped.hpp"
#include "front3d/overlap.hpp"
#include "front3d/patterns.hpp"
#include "front3d/surface_check.hpp"
#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

namespace ila::front3d {

namespace {

using quality_detail::kHexEdges;
using quality_detail::kHexFaces;

Vec3 unit_or_zero(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : Vec3{};
}

/// The front of one step: its faces, their adjacency and dihedral angles (local information,
/// section 3.2), and lookups by node and by edge.
struct StepFront {
  std::vector<Quad> faces;                           ///< the faces on the front, by slot
  Front fr;                                          ///< adjacency, dihedral angles, normals
  std::unordered_map<Index, std::vector<Index>> at;  ///< faces at each front node
  std::unordered_map<std::array<Index, 4>, Index, FaceHash> by_key;  ///< face by sorted corners
  std::vector<Index> node_ids;                                       ///< front nodes, increasing
  double cell = 1;  ///< side of the node grid's cells
  /// Front nodes by grid cell (the bucketing of section 1, for the snap search).
  std::unordered_map<std::uint64_t, std::vector<Index>> grid;
  /// Key of the cell holding p.
  std::uint64_t cell_key(Vec3 p) const { return key_of(cell_of(p.x), cell_of(p.y), cell_of(p.z)); }
  /// Cell index of coordinate v.
  std::int64_t cell_of(double v) const { return std::int64_t(std::floor(v / cell)); }
  /// Key of cell (i, j, k) (21 bits per axis; far cells may share keys: only a filter).
  static std::uint64_t key_of(std::int64_t i, std::int64_t j, std::int64_t k) {
    const auto m = [](std::int64_t a) { return std::uint64_t(a) & 0x1fffff; };
    return m(i) | m(j) << 21 | m(k) << 42;
  }
};

StepFront step_front(const std::vector<Vec3>& nodes, std::vector<Quad> faces) {
  StepFront s;
  s.faces = std::move(faces);
  s.fr = build_front(nodes, s.faces);
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    s.by_key.emplace(quad_key(s.faces[f]), Index(f));
    for (Index v : s.faces[f]) s.at[v].push_back(Index(f));
  }
  s.node_ids.reserve(s.at.size());
  for (const auto& [v, fs] : s.at) s.node_ids.push_back(v);
  std::sort(s.node_ids.begin(), s.node_ids.end());
  double edges = 0;
  for (const Quad& q : s.faces)
    for (int i = 0; i < 4; ++i) edges += norm(nodes[q[(i + 1) % 4]] - nodes[q[i]]);
  s.cell = s.faces.empty() ? 1.0 : std::max(edges / (4.0 * double(s.faces.size())), 1e-300);
  for (Index v : s.node_ids) s.grid[s.cell_key(nodes[v])].push_back(v);
  return s;
}

/// Inward unit normal at front node v (area-weighted mean of its faces' outward normals, negated).
Vec3 inward_normal(const StepFront& s, Index v) {
  Vec3 n{};
  for (Index f : s.at.at(v)) n = n - s.fr.area[f] * s.fr.normal[f];
  return unit_or_zero(n);
}

/// One proposed hex: on base face `face`, tops `top` (kNone: a new node at `start`).
struct Candidate {
  Index face = kNone;           ///< base face (index into StepFront::faces)
  std::array<Index, 4> top{};   ///< top node of each base corner, kNone: new
  std::array<Vec3, 4> start{};  ///< start point of each new top
  int pattern = 8;              ///< HexStats::pattern index (the priority: lower first)
  double angle = 360;           ///< smallest dihedral at the base face (restriction)
  int variant = 0;              ///< 0: with snapped nodes, 1: without (tie-break)
  int depth = 0;                ///< creation priority: smallest depth of its front faces
};

/// Tops given by wrapped edges of face f (kNone where none), one set per maximal subset of the
/// wrapped edges that agree at every corner: where two wrapped edges give a corner different
/// tops (a node of four or more faces), each choice is a candidate of its own.
std::vector<std::array<Index, 4>> wrapped_tops(const StepFront& s, Index f, double wrap_below) {
  const Quad& q = s.faces[f];
  std::array<Index, 4> next_top, prev_top;  // top of corner i / i + 1 given by edge i
  int wrappable = 0;
  for (int i = 0; i < 4; ++i) {
    next_top[i] = prev_top[i] = kNone;
    if (!(s.fr.dihedral[f][i] < wrap_below)) continue;
    const Quad& g = s.faces[s.fr.neighbour[f][i]];
    int k = 0;
    while (g[k] != q[i]) ++k;
    if (g[(k + 3) % 4] != q[(i + 1) % 4]) continue;  // not the same edge reversed
    next_top[i] = g[(k + 1) % 4];
    prev_top[i] = g[(k + 2) % 4];
    wrappable |= 1 << i;
  }
  auto tops_of = [&](int mask) -> std::optional<std::array<Index, 4>> {
    std::array<Index, 4> top;
    top.fill(kNone);
    for (int i = 0; i < 4; ++i) {
      if (!(mask >> i & 1)) continue;
      for (const auto& [c, t] : {std::pair{i, next_top[i]}, std::pair{(i + 1) % 4, prev_top[i]}}) {
        if (top[c] != kNone && top[c] != t) return std::nullopt;
        top[c] = t;
      }
    }
    return top;
  };
  std::vector<int> masks;
  for (int m = wrappable; m >= 0; --m) {
    if ((m & ~wrappable) != 0 || !tops_of(m)) continue;
    bool maximal = true;  // no consistent wrapped superset
    for (int m2 : masks) maximal = maximal && (m2 & m) != m;
    if (maximal) masks.push_back(m);
  }
  std::vector<std::array<Index, 4>> out;
  for (int m : masks) out.push_back(*tops_of(m));
  return out;
}

/// The hex of a candidate with new tops numbered from `first_new` in corner order.
Hex candidate_hex(const Quad& q, const std::array<Index, 4>& top, Index first_new) {
  std::array<Index, 4> t = top;
  Index next = first_new;
  for (int c = 0; c < 4; ++c)
    if (t[c] == kNone) t[c] = next++;
  // Base (q0 q1 q2 q3) is counter-clockwise seen from outside, so clockwise from the hex.
  return {q[0], q[3], q[2], q[1], t[0], t[3], t[2], t[1]};
}

/// Which faces of hex h are on the front.
std::array<bool, 6> faces_on(const StepFront& s, const Hex& h) {
  std::array<bool, 6> on{};
  for (int i = 0; i < 6; ++i) on[i] = s.by_key.count(face_key(h, i)) > 0;
  return on;
}

/// The front after hex h near its nodes: the old faces at them that h does not close, then h's
/// other faces as they join the front (reversed). Read by the manifold and wedge tests.
std::vector<Quad> front_after_near(const StepFront& s, const Hex& h,
                                   const std::array<bool, 6>& on) {
  std::vector<Quad> near;
  std::set<Index> seen;
  for (Index v : h) {
    const auto it = s.at.find(v);
    if (it == s.at.end()) continue;
    for (Index f : it->second)
      if (seen.insert(f).second) near.push_back(s.faces[f]);
  }
  std::vector<Quad> after;
  for (const Quad& q : near) {
    bool closed = false;
    for (int i = 0; i < 6 && !closed; ++i) closed = on[i] && quad_key(q) == face_key(h, i);
    if (!closed) after.push_back(q);
  }
  for (int i = 0; i < 6; ++i)
    if (!on[i])
      after.push_back(
          {h[kHexFaces[i][3]], h[kHexFaces[i][2]], h[kHexFaces[i][1]], h[kHexFaces[i][0]]});
  return after;
}

/// After hex h the front is still a closed 2-manifold: every edge of h on 0 or 2 front faces,
/// and the front faces at each node of h one fan (or none).
bool keeps_manifold(const StepFront& s, const Hex& h, const std::array<bool, 6>& on) {
  std::array<Index, 8> key = h;
  std::sort(key.begin(), key.end());
  if (std::adjacent_find(key.begin(), key.end()) != key.end()) return false;
  const std::vector<Quad> after = front_after_near(s, h, on);
  // Edges of h: each on 0 or 2 faces of the front after.
  for (const auto& e : kHexEdges) {
    const Index a = h[e[0]], b = h[e[1]];
    int n = 0;
    for (const Quad& q : after)
      for (int i = 0; i < 4; ++i)
        if ((q[i] == a && q[(i + 1) % 4] == b) || (q[i] == b && q[(i + 1) % 4] == a)) ++n;
    if (n != 0 && n != 2) return false;
  }
  // Fans: faces at v joined through their edges at v must form one component.
  for (Index v : h) {
    std::vector<const Quad*> fan;
    for (const Quad& q : after)
      if (std::find(q.begin(), q.end(), v) != q.end()) fan.push_back(&q);
    if (fan.empty()) continue;
    std::vector<int> comp(fan.size());
    for (std::size_t i = 0; i < fan.size(); ++i) comp[i] = int(i);
    auto root = [&](int i) {
      while (comp[i] != i) i = comp[i];
      return i;
    };
    auto spokes = [&](const Quad& q) {
      int k = 0;
      while (q[k] != v) ++k;
      return std::array<Index, 2>{q[(k + 1) % 4], q[(k + 3) % 4]};
    };
    for (std::size_t i = 0; i < fan.size(); ++i)
      for (std::size_t j = i + 1; j < fan.size(); ++j) {
        const auto a = spokes(*fan[i]), b = spokes(*fan[j]);
        if (a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1])
          comp[root(int(j))] = root(int(i));
      }
    int roots = 0;
    for (std::size_t i = 0; i < fan.size(); ++i) roots += root(int(i)) == int(i);
    if (roots != 1) return false;
  }
  return true;
}

/// The candidates of face f: the wrapped tops, the others started by completion, with and
/// without snapping onto front nodes.
void propose_one(const std::vector<Vec3>& nodes, const StepFront& s, Index f,
                 const std::array<Index, 4>& tops, const Fields& fields, const AdvanceOptions& o,
                 std::vector<Candidate>& out);

void propose(const std::vector<Vec3>& nodes, const StepFront& s, Index f, const Fields& fields,
             const AdvanceOptions& o, std::vector<Candidate>& out) {
  for (const auto& tops : wrapped_tops(s, f, o.wrap_below))
    propose_one(nodes, s, f, tops, fields, o, out);
}

/// The candidates of face f with the given tops.
void propose_one(const std::vector<Vec3>& nodes, const StepFront& s, Index f,
                 const std::array<Index, 4>& tops, const Fields& fields, const AdvanceOptions& o,
                 std::vector<Candidate>& out) {
  const Quad& q = s.faces[f];
  Candidate c;
  c.face = f;
  c.top = tops;
  for (int i = 0; i < 4; ++i) c.angle = std::min(c.angle, s.fr.dihedral[f][i]);
  std::array<Vec3, 4> d{};  // height vectors of the given tops
  std::array<bool, 4> given{};
  for (int i = 0; i < 4; ++i)
    if (c.top[i] != kNone) {
      given[i] = true;
      d[i] = nodes[c.top[i]] - nodes[q[i]];
    }
  double edge = 0;
  for (int i = 0; i < 4; ++i) edge += 0.25 * norm(nodes[q[(i + 1) % 4]] - nodes[q[i]]);
  for (int i = 0; i < 4; ++i) {
    if (given[i]) continue;
    const int a = (i + 3) % 4, b = (i + 1) % 4, opp = (i + 2) % 4;
    Vec3 h{};
    if (given[a] && given[b])
      h = 0.5 * (d[a] + d[b]);  // parallelepiped completion (pattern 5)
    else if (given[a] || given[b])
      h = given[a] ? d[a] : d[b];  // parallelogram completion (pattern 6)
    else if (given[opp])
      h = d[opp];
    else {  // pattern 7: the inward offset by aspect x size (section 3.5 (2))
      const Vec3 p = nodes[q[i]];
      h = (fields.aspect(p) * fields.size(p)) * inward_normal(s, q[i]);
    }
    c.start[i] = nodes[q[i]] + h;
  }
  // Without snapping.
  Candidate plain = c;
  plain.variant = 1;
  // With snapping: the nearest front node within snap x edge of each start point.
  bool snapped = false;
  const double r2 = (o.snap * edge) * (o.snap * edge);
  for (int i = 0; i < 4; ++i) {
    if (given[i]) continue;
    Index best = kNone;
    double bd = r2;
    const Vec3 y = c.start[i];
    const double r = std::sqrt(r2);
    for (std::int64_t a = s.cell_of(y.x - r); a <= s.cell_of(y.x + r); ++a)
      for (std::int64_t b = s.cell_of(y.y - r); b <= s.cell_of(y.y + r); ++b)
        for (std::int64_t k = s.cell_of(y.z - r); k <= s.cell_of(y.z + r); ++k) {
          const auto it = s.grid.find(StepFront::key_of(a, b, k));
          if (it == s.grid.end()) continue;
          for (Index v : it->second) {
            if (std::find(q.begin(), q.end(), v) != q.end() ||
                std::find(c.top.begin(), c.top.end(), v) != c.top.end())
              continue;
            const Vec3 e = nodes[v] - y;
            const double dd = dot(e, e);
            if (dd < bd || (dd == bd && best != kNone && v < best)) {
              bd = dd;
              best = v;
            }
          }
        }
    if (best != kNone) {
      c.top[i] = best;
      snapped = true;
    }
  }
  const Index first_new = Index(nodes.size());
  c.pattern = pattern_index(faces_on(s, candidate_hex(q, c.top, first_new)));
  out.push_back(c);
  if (snapped) {
    plain.pattern = pattern_index(faces_on(s, candidate_hex(q, plain.top, first_new)));
    out.push_back(plain);
  }
}

/// Sorted node ids of a hex: the key by which a taken-back hex is barred.
std::array<Index, 8> hex_key(const Hex& h) {
  std::array<Index, 8> k = h;
  std::sort(k.begin(), k.end());
  return k;
}

/// A candidate's identity across steps: its base face, its tops (kNone: new) and its variant.
using CandidateKey = std::array<Index, 9>;

CandidateKey key_of(const Candidate& c, const Quad& q) {
  return {q[0], q[1], q[2], q[3], c.top[0], c.top[1], c.top[2], c.top[3], Index(c.variant)};
}

/// Axis-aligned box (lo, hi) of points, grown by `pad` on every side.
std::array<Vec3, 2> box_of(const std::vector<Vec3>& pts, double pad) {
  Vec3 lo = pts.front(), hi = lo;
  for (const Vec3& p : pts) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return {Vec3{lo.x - pad, lo.y - pad, lo.z - pad}, Vec3{hi.x + pad, hi.y + pad, hi.z + pad}};
}

bool boxes_meet(const std::array<Vec3, 2>& a, const std::array<Vec3, 2>& b) {
  return a[0].x <= b[1].x && b[0].x <= a[1].x && a[0].y <= b[1].y && b[0].y <= a[1].y &&
         a[0].z <= b[1].z && b[0].z <= a[1].z;
}

/// The faces of hex h, split as the front splits them (the face reversed, then triangles
/// (0, 1, 2), (0, 2, 3)), meet each other beyond
/// their common nodes: a hex so warped that its own faces cross (the scaled Jacobian, taken at
/// the corners, does not see it; the front would then intersect itself).
bool hex_faces_cross(const std::vector<Vec3>& nodes, const Hex& h) {
  std::array<std::array<Index, 3>, 12> tri;
  for (int f = 0; f < 6; ++f) {  // each face as it joins the front: reversed, (0 1 2) (0 2 3)
    const auto& F = kHexFaces[f];
    tri[2 * f] = {h[F[3]], h[F[2]], h[F[1]]};
    tri[2 * f + 1] = {h[F[3]], h[F[1]], h[F[0]]};
  }
  auto pts = [&](const std::array<Index, 3>& t) {
    return std::array<Vec3, 3>{nodes[t[0]], nodes[t[1]], nodes[t[2]]};
  };
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b)
      if (b != (a ^ 1) && triangles_conflict(pts(tri[a]), tri[a], pts(tri[b]), tri[b])) return true;
  return false;
}

/// Smallest interior dihedral angle the hex h leaves at the edges of its new front faces: a
/// thin wedge left between a new face and its neighbour is a place no hex fills well later.
/// Called only when keeps_manifold holds, so each such edge has one partner face.
double smallest_new_dihedral(const std::vector<Vec3>& nodes, const StepFront& s, const Hex& h,
                             const std::array<bool, 6>& on) {
  auto geometry = [&](const Quad& q, Vec3& n, Vec3& c) {
    const Vec3 d = cross(nodes[q[2]] - nodes[q[0]], nodes[q[3]] - nodes[q[1]]);
    n = unit_or_zero(d);
    c = 0.25 * (nodes[q[0]] + nodes[q[1]] + nodes[q[2]] + nodes[q[3]]);
  };
  const std::vector<Quad> after = front_after_near(s, h, on);
  const std::size_t first_own = after.size() - std::size_t(std::count(on.begin(), on.end(), false));
  double smallest = 360;
  for (std::size_t i = first_own; i < after.size(); ++i) {
    const Quad& face = after[i];
    Vec3 n1, c1;
    geometry(face, n1, c1);
    for (int e = 0; e < 4; ++e) {
      const Index a = face[e], b = face[(e + 1) % 4];
      const Quad* partner = nullptr;
      for (std::size_t j = 0; j < after.size() && !partner; ++j)
        for (int k = 0; k < 4 && j != i && !partner; ++k)
          if (after[j][k] == b && after[j][(k + 1) % 4] == a) partner = &after[j];
      if (!partner) continue;
      Vec3 n2, c2;
      geometry(*partner, n2, c2);
      smallest = std::min(smallest, dihedral_between(n1, c1, n2, c2));
    }
  }
  return smallest;
}

/// Local regeneration by moving made nodes (hypothesis 5): the candidate hex `h` is too poor
/// (a pocket the neighbours lean over); its nodes at or above `first_movable` (never input
/// nodes) are moved one at a time, by axis steps from a quarter of their mean edge halved four
/// times, to raise the worst scaled Jacobian of the candidate and their hexes, none of which may
/// drop below min_sj. Returns whether the candidate reached min_sj; otherwise nothing moved.
bool relieve(std::vector<Vec3>& nodes, const Hex& h, Index first_movable,
             const std::vector<Hex>& made,
             const std::unordered_map<Index, std::vector<std::size_t>>& hexes_at, double min_sj,
             std::vector<Index>& moved) {
  std::vector<Index> movable;
  for (Index v : h)
    if (v >= first_movable && std::find(movable.begin(), movable.end(), v) == movable.end())
      movable.push_back(v);
  if (movable.empty()) return false;
  std::vector<std::pair<Index, Vec3>> saved;
  for (Index v : movable) saved.emplace_back(v, nodes[v]);
  for (int pass = 0; pass < 3 && hex_sj(nodes, h) < min_sj; ++pass)
    for (Index v : movable) {
      std::vector<const Hex*> around{&h};
      const auto it = hexes_at.find(v);
      if (it != hexes_at.end())
        for (std::size_t k : it->second) around.push_back(&made[k]);
      auto score = [&]() {
        double own = hex_sj(nodes, h), others = 2;
        for (std::size_t k = 1; k < around.size(); ++k)
          others = std::min(others, hex_sj(nodes, *around[k]));
        return others < min_sj ? -2.0 : std::min(own, others);
      };
      double edge = 0;
      int n = 0;
      for (const Hex* x : around)
        for (const auto& e : kHexEdges)
          if ((*x)[e[0]] == v || (*x)[e[1]] == v) {
            edge += norm(nodes[(*x)[e[1]]] - nodes[(*x)[e[0]]]);
            ++n;
          }
      double step = n > 0 ? 0.25 * edge / n : 0;
      double best = score();
      for (int halving = 0, tries = 0; halving <= 4 && step > 0 && tries < 24; ++tries) {
        const Vec3 x0 = nodes[v];
        Vec3 pick = x0;
        for (int a = 0; a < 3; ++a)
          for (double sgn : {1.0, -1.0}) {
            Vec3 d{};
            (a == 0 ? d.x : a == 1 ? d.y : d.z) = sgn * step;
            nodes[v] = x0 + d;
            const double sc = score();
            if (sc > best) {
              best = sc;
              pick = nodes[v];
            }
          }
        nodes[v] = pick;
        if (pick.x == x0.x && pick.y == x0.y && pick.z == x0.z) {
          step *= 0.5;
          ++halving;
        }
      }
    }
  if (hex_sj(nodes, h) >= min_sj && !hex_faces_cross(nodes, h)) {
    for (Index v : movable) moved.push_back(v);
    return true;
  }
  for (const auto& [v, x] : saved) nodes[v] = x;
  return false;
}

}  // namespace

AdvanceResult advance_front(std::vector<Vec3>& nodes, const std::vector<Quad>& faces,
                            const Fields& fields, const AdvanceOptions& o) {
  AdvanceResult res;
  const std::size_t max_hexes = o.max_hexes > 0 ? o.max_hexes : 8 * faces.size() + 64;
  const std::size_t max_undo = o.max_undo;
  FrontGuard guard(nodes, faces);
  std::vector<std::size_t> made_nodes;  // per hex: nodes it appended
  std::set<std::array<Index, 8>> barred;
  // Creation priority, boundary inward (section 3.5 (2c)): the depth of a front face is 0 on
  // the input and one more than the hex that made it; the shallowest place goes first, so the
  // front advances layer by layer as in plastering, not in towers.
  std::unordered_map<std::array<Index, 4>, int, FaceHash> depth;
  for (const Quad& q : faces) depth.emplace(quad_key(q), 0);
  std::vector<std::vector<std::pair<std::array<Index, 4>, int>>> closed;  // per hex, for undo
  std::unordered_map<Index, std::vector<std::size_t>> hexes_at;           // made hexes at each node
  const Index first_movable = Index(nodes.size());  // nodes before it are never moved
  std::string stuck;
  // Candidates refused at a step: barred, manifold, shape, crosses, holds a node, too big.
  std::array<int, 6> why{};
  // Candidates refused for a reason that only a change near them can lift (manifold, shape,
  // conflict), with their boxes: skipped until a hex is made or taken back near them. Exact: every
  // test reads the front within the box only.
  std::map<CandidateKey, std::pair<std::array<Vec3, 2>, int>> refused;  // box, reason (why)
  auto changed_near = [&](const Hex& h) {
    std::vector<Vec3> pts;
    for (Index v : h) pts.push_back(nodes[v]);
    double edge = 0;
    for (const auto& e : kHexEdges) edge += norm(nodes[h[e[1]]] - nodes[h[e[0]]]) / 12;
    const auto b = box_of(pts, edge);
    for (auto it = refused.begin(); it != refused.end();)
      it = boxes_meet(it->second.first, b) ? refused.erase(it) : std::next(it);
  };
  for (;;) {
    if (guard.size() == 0) {
      res.ok = true;
      break;
    }
    std::vector<Quad> now = guard.faces();
    if (o.mapped_core) {
      if (auto cube = find_logical_cube(now)) {
        const std::size_t before = nodes.size();
        const std::vector<Hex> core = mapped_fill(nodes, *cube);
        double w = 2;
        for (const Hex& h : core) w = std::min(w, hex_sj(nodes, h));
        if (w > 0) {
          res.element_hexes = res.hexes.size();
          res.core = cube->n;
          for (const PatternStep& p : label_patterns(now, core)) res.pattern.push_back(p.pattern);
          res.hexes.insert(res.hexes.end(), core.begin(), core.end());
          res.ok = true;
          break;
        }
        nodes.resize(before);
      }
    }
    if (res.hexes.size() >= max_hexes) {
      stuck = fmt::format("element budget of {} hexes spent", max_hexes);
      break;
    }
    const StepFront s = step_front(nodes, std::move(now));
    std::vector<Candidate> cands;
    for (std::size_t f = 0; f < s.faces.size(); ++f) propose(nodes, s, Index(f), fields, o, cands);
    for (Candidate& c : cands) {
      const Hex h = candidate_hex(s.faces[c.face], c.top, Index(nodes.size()));
      c.depth = std::numeric_limits<int>::max();
      for (int i = 0; i < 6; ++i) {
        const auto it = depth.find(face_key(h, i));
        if (it != depth.end()) c.depth = std::min(c.depth, it->second);
      }
    }
    std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
      if (a.depth != b.depth) return a.depth < b.depth;
      if (a.pattern != b.pattern) return a.pattern < b.pattern;
      if (a.angle != b.angle) return a.angle < b.angle;
      if (a.face != b.face) return a.face < b.face;
      return a.variant < b.variant;
    });
    // The unmeshed volume: a hex may not take all of it unless it closes the front (a hex that
    // covers a small last cavity and more turns the front inside out without crossing it).
    const double left_volume = enclosed_volume(nodes, s.faces);
    bool made = false;
    why = {};
    // Three tiers: first no hex that leaves a wedge thinner than o.sliver, then any, then the
    // hexes too poor in shape, with relief (moving made nodes: the costliest).
    for (int tier = 0; tier < 3 && !made; ++tier) {
      why = {};
      for (std::size_t ci = 0; ci < std::min(cands.size(), o.max_tries); ++ci) {
        const Candidate& c = cands[ci];
        const Quad& q = s.faces[c.face];
        const Index first_new = Index(nodes.size());
        const Hex h = candidate_hex(q, c.top, first_new);
        const CandidateKey ck = key_of(c, q);
        if (const auto it = refused.find(ck); it != refused.end()) {
          ++why[std::size_t(it->second.second)];
          continue;
        }
        auto refuse = [&](int reason) {
          std::vector<Vec3> pts;
          for (Index v : q) pts.push_back(nodes[v]);
          for (int i = 0; i < 4; ++i)
            pts.push_back(c.top[i] == kNone ? c.start[i] : nodes[c.top[i]]);
          double edge = 0;
          for (int i = 0; i < 4; ++i) edge += 0.25 * norm(nodes[q[(i + 1) % 4]] - nodes[q[i]]);
          refused.emplace(ck, std::pair{box_of(pts, edge), reason});
        };
        if (barred.count(hex_key(h))) {
          ++why[0];
          continue;
        }
        const std::array<bool, 6> on = faces_on(s, h);
        if (!keeps_manifold(s, h, on)) {
          ++why[1];
          refuse(1);
          continue;
        }
        std::size_t fresh = 0;
        for (int i = 0; i < 4; ++i)
          if (c.top[i] == kNone) {
            nodes.push_back(c.start[i]);
            ++fresh;
          }
        // Fuzzy placement of the new nodes (section 3.5 (3b)) in the hex being made.
        const std::vector<const Hex*> own{&h};
        for (int i = 0, k = 0; i < 4; ++i) {
          if (c.top[i] != kNone) continue;
          const Index id = first_new + k++;
          NodeFrame fm;
          fm.n = inward_normal(s, q[i]);
          const Vec3 e = nodes[q[(i + 1) % 4]] - nodes[q[i]];
          fm.t1 = unit_or_zero(e - dot(e, fm.n) * fm.n);
          fm.t2 = cross(fm.n, fm.t1);
          if (norm(fm.n) > 0 && norm(fm.t1) > 0)
            place_on_planes(nodes, id, fm, own, fields, std::size_t(first_new), o.search);
        }
        bool sj_ok = hex_sj(nodes, h) >= o.min_sj && !hex_faces_cross(nodes, h);
        std::vector<Index> moved;
        std::vector<std::pair<Index, Vec3>> moved_from;
        const bool relief = tier == 2 && o.relieve;
        if (!sj_ok && tier < 2) {
          nodes.resize(std::size_t(first_new));
          ++why[2];
          continue;
        }
        if (!sj_ok && relief)
          for (Index v : h)
            if (v >= first_movable && v < first_new) moved_from.emplace_back(v, nodes[v]);
        if (!sj_ok && relief &&
            relieve(nodes, h, first_movable, res.hexes, hexes_at, o.min_sj, moved)) {
          // The moved nodes' front faces are not checked one by one: the move is kept only
          // when the front stays free of self-intersections.
          if (find_self_intersection(nodes, s.faces)) {
            for (const auto& [v, x] : moved_from) nodes[v] = x;
            moved.clear();
          } else {
            sj_ok = true;
            for (Index v : moved) guard.node_moved(v);
          }
        }
        const auto conflict = sj_ok ? guard.hex_conflicts(h, true) : std::nullopt;
        bool too_big = false;
        if (sj_ok && !conflict && std::count(on.begin(), on.end(), true) < 6) {
          HexCorners k;
          for (int i = 0; i < 8; ++i) k[i] = nodes[h[i]];
          if (!(hex_volume(k) < (1 - 1e-9) * left_volume)) {
            too_big = true;
            ++why[5];
          }
        }
        if (!sj_ok)
          ++why[2];
        else if (conflict)
          ++why[conflict->kind == HexConflict::Kind::Crosses ? 3 : 4];
        const bool ok = sj_ok && !conflict && !too_big &&
                        (tier > 0 || smallest_new_dihedral(nodes, s, h, on) >= o.sliver);
        if (!ok && !moved.empty()) {  // the relief did not help: its moves are undone
          for (const auto& [v, x] : moved_from) nodes[v] = x;
          for (Index v : moved) guard.node_moved(v);
        }
        if (!ok) {
          nodes.resize(std::size_t(first_new));
          if (conflict || too_big || tier == 2)
            refuse(conflict  ? (conflict->kind == HexConflict::Kind::Crosses ? 3 : 4)
                   : too_big ? 5
                             : 2);
          continue;
        }
        guard.add_hex(h);
        changed_near(h);
        std::vector<std::pair<std::array<Index, 4>, int>> gone;
        for (int i = 0; i < 6; ++i) {
          const auto key = face_key(h, i);
          if (on[i]) {
            gone.emplace_back(key, depth.at(key));
            depth.erase(key);
          } else {
            depth[key] = c.depth + 1;
          }
        }
        closed.push_back(std::move(gone));
        for (Index v : h) hexes_at[v].push_back(res.hexes.size());
        res.hexes.push_back(h);
        res.pattern.push_back(pattern_index(on));
        made_nodes.push_back(fresh);
        made = true;
        break;
      }
    }
    if (made) continue;
    // Regeneration: take the last hex back and bar it.
    if (res.hexes.empty() || res.undone >= max_undo) {
      stuck = fmt::format(
          "no front face can make a valid hex ({} faces left, {} candidates: {} would break the "
          "front's manifold, {} too poor, {} cross the front, {} hold a front node, {} take more "
          "than the volume left, {} taken back before)",
          s.faces.size(), cands.size(), why[1], why[2], why[3], why[4], why[5], why[0]);
      break;
    }
    const Hex last = res.hexes.back();
    guard.remove_hex(last);
    changed_near(last);
    for (int i = 0; i < 6; ++i) depth.erase(face_key(last, i));
    for (const auto& [key, d] : closed.back()) depth[key] = d;
    closed.pop_back();
    for (Index v : last) {
      auto& at = hexes_at[v];
      if (!at.empty() && at.back() == res.hexes.size() - 1) at.pop_back();
    }
    barred.insert(hex_key(last));
    nodes.resize(nodes.size() - made_nodes.back());
    res.hexes.pop_back();
    res.pattern.pop_back();
    made_nodes.pop_back();
    ++res.undone;
  }
  if (!res.ok) {
    res.reason =
        fmt::format("element-by-element front: {} after {} hexes", stuck, res.hexes.size());
    res.left = guard.faces();
  }
  if (res.core == std::array<int, 3>{}) res.element_hexes = res.hexes.size();
  return res;
}

}  // namespace ila::front3d
