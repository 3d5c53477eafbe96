// The front guard (see overlap.hpp): exact triangle tests, the strict inside test of a hex and the
// bucket grid of the current front.
#include "front3d/overlap.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/predicates.hpp"
#include "quality/quality_internal.hpp"

namespace ila::front3d {

namespace {

using geom::orient2d;
using geom::orient3d;
using quality_detail::kHexFaces;

/// Triangles (0, 1, 2), (0, 2, 3) of a quad, as corner positions within it: the split the input
/// check (surface_check.cpp) uses too.
constexpr int kQuadTriangles[2][3] = {{0, 1, 2}, {0, 2, 3}};

/// The axis to drop when projecting triangle (a, b, c) to 2-D: its normal's largest component,
/// so the projection keeps the triangle non-degenerate (any choice is exact; this one is safe).
int drop_axis(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 n = cross(b - a, c - a);
  const double x = std::fabs(n.x), y = std::fabs(n.y), z = std::fabs(n.z);
  return x >= y && x >= z ? 0 : y >= z ? 1 : 2;
}

/// p without coordinate `axis` (dropping a coordinate rounds nothing: the 2-D tests stay exact).
Vec2 project(Vec3 p, int axis) {
  return axis == 0 ? Vec2{p.y, p.z} : axis == 1 ? Vec2{p.z, p.x} : Vec2{p.x, p.y};
}

/// Closed 2-D point-in-triangle (either orientation; the triangle is not degenerate).
bool in_triangle_2d(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  const int s = orient2d(a, b, c);
  const int o0 = orient2d(a, b, p), o1 = orient2d(b, c, p), o2 = orient2d(c, a, p);
  return o0 != -s && o1 != -s && o2 != -s;
}

/// Closed segment [p, q] meets closed triangle (a, b, c), all in one plane.
bool coplanar_segment_meets(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  const int ax = drop_axis(a, b, c);
  const Vec2 p2 = project(p, ax), q2 = project(q, ax);
  const Vec2 a2 = project(a, ax), b2 = project(b, ax), c2 = project(c, ax);
  if (in_triangle_2d(p2, a2, b2, c2) || in_triangle_2d(q2, a2, b2, c2)) return true;
  return geom::segments_intersect(p2, q2, a2, b2) || geom::segments_intersect(p2, q2, b2, c2) ||
         geom::segments_intersect(p2, q2, c2, a2);
}

/// Closed segment [p, q] meets the closed, non-degenerate triangle (a, b, c). Exact: the segment
/// reaches the plane (orient3d of its ends), and the line through it passes through the triangle
/// (orient3d of the line against each edge: no two of opposite sign).
bool segment_meets_triangle(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  const int op = orient3d(a, b, c, p), oq = orient3d(a, b, c, q);
  if (op * oq > 0) return false;
  if (op == 0 && oq == 0) return coplanar_segment_meets(p, q, a, b, c);
  const int e0 = orient3d(p, q, a, b), e1 = orient3d(p, q, b, c), e2 = orient3d(p, q, c, a);
  return !((e0 > 0 || e1 > 0 || e2 > 0) && (e0 < 0 || e1 < 0 || e2 < 0));
}

/// Triangle (a, b, c) has zero area (exactly: all three 2-D projections collinear).
bool degenerate(Vec3 a, Vec3 b, Vec3 c) {
  for (int ax = 0; ax < 3; ++ax)
    if (orient2d(project(a, ax), project(b, ax), project(c, ax)) != 0) return false;
  return true;
}

/// Bounding boxes [alo, ahi] and [blo, bhi] overlap (closed).
bool boxes_overlap(Vec3 alo, Vec3 ahi, Vec3 blo, Vec3 bhi) {
  return alo.x <= bhi.x && blo.x <= ahi.x && alo.y <= bhi.y && blo.y <= ahi.y && alo.z <= bhi.z &&
         blo.z <= ahi.z;
}

Vec3 min3(Vec3 a, Vec3 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
Vec3 max3(Vec3 a, Vec3 b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}

/// The 12 outward boundary triangles of a hex (kHexFaces, each split like a front quad).
std::array<std::array<int, 3>, 12> hex_triangles() {
  std::array<std::array<int, 3>, 12> t{};
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 2; ++k)
      for (int c = 0; c < 3; ++c) t[2 * f + k][c] = kHexFaces[f][kQuadTriangles[k][c]];
  return t;
}

/// The hex's faces split along their other diagonal (1-3): the split a face gets when it joins
/// the front reversed (add_hex), which differs from the tested one on a warped face.
std::array<std::array<int, 3>, 12> hex_triangles_other_split() {
  std::array<std::array<int, 3>, 12> t{};
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 2; ++k)
      for (int c = 0; c < 3; ++c) t[2 * f + k][c] = kHexFaces[f][(kQuadTriangles[k][c] + 1) % 4];
  return t;
}

}  // namespace

bool triangles_meet_exact(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
  if (degenerate(a[0], a[1], a[2]) || degenerate(b[0], b[1], b[2])) return false;
  // Two non-coplanar triangles meet in a segment whose ends lie on edges of one of them; coplanar
  // ones overlap when an edge of one meets the other (containment: its edges lie in the other).
  for (int i = 0; i < 3; ++i) {
    if (segment_meets_triangle(a[i], a[(i + 1) % 3], b[0], b[1], b[2])) return true;
    if (segment_meets_triangle(b[i], b[(i + 1) % 3], a[0], a[1], a[2])) return true;
  }
  return false;
}

bool triangles_conflict(const std::array<Vec3, 3>& a, const std::array<Index, 3>& ia,
                        const std::array<Vec3, 3>& b, const std::array<Index, 3>& ib) {
  int shared = 0, sa[3] = {-1, -1, -1};  // sa[i]: corner of b equal to corner i of a
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ia[i] != kNone && ia[i] == ib[j]) {
        sa[i] = j;
        ++shared;
      }
  if (shared == 3) return true;
  // Plane rejection first (most pairs the bucket grid hands over are apart): when the corners of
  // one triangle that are not common lie strictly on one side of the other's plane, the
  // triangles can meet only at common corners (Moeller's test, with exact signs).
  if (shared <= 1) {
    auto one_side = [](const std::array<Vec3, 3>& t, const std::array<Vec3, 3>& u,
                       const int* common) {
      int pos = 0, neg = 0;
      for (int k = 0; k < 3; ++k) {
        if (common[k] >= 0) continue;
        const int o = orient3d(t[0], t[1], t[2], u[k]);
        pos += o > 0;
        neg += o < 0;
      }
      const int others = 3 - (common[0] >= 0) - (common[1] >= 0) - (common[2] >= 0);
      return pos == others || neg == others;
    };
    int sb[3] = {-1, -1, -1};  // sb[j]: corner of a equal to corner j of b
    for (int i = 0; i < 3; ++i)
      if (sa[i] >= 0) sb[sa[i]] = i;
    if (one_side(a, b, sb) || one_side(b, a, sa)) return false;
  }
  if (shared == 0) return triangles_meet_exact(a, b);
  if (degenerate(a[0], a[1], a[2]) || degenerate(b[0], b[1], b[2])) return false;
  if (shared == 1) {
    // With common corner v, the triangles meet elsewhere iff the edge of one opposite v meets
    // the other: T1 and T2 both hold a segment from v along their common line (or wedge, when
    // coplanar); the shorter one ends on the opposite edge of its triangle, inside the other.
    int i = 0;
    while (sa[i] < 0) ++i;
    const int j = sa[i];
    return segment_meets_triangle(a[(i + 1) % 3], a[(i + 2) % 3], b[0], b[1], b[2]) ||
           segment_meets_triangle(b[(j + 1) % 3], b[(j + 2) % 3], a[0], a[1], a[2]);
  }
  // A common edge (u, v): non-coplanar triangles meet only on it; coplanar ones overlap when
  // their third corners lie on the same side of it (one folded onto the other).
  int wa = 0;
  while (sa[wa] >= 0) ++wa;
  int wb = 0;
  while (wb == sa[(wa + 1) % 3] || wb == sa[(wa + 2) % 3]) ++wb;
  const Vec3 u = a[(wa + 1) % 3], v = a[(wa + 2) % 3];
  if (orient3d(u, v, a[wa], b[wb]) != 0) return false;
  const int ax = drop_axis(a[0], a[1], a[2]);
  const Vec2 u2 = project(u, ax), v2 = project(v, ax);
  return orient2d(u2, v2, project(a[wa], ax)) * orient2d(u2, v2, project(b[wb], ax)) > 0;
}

bool strictly_inside_hex(Vec3 p, const std::array<Vec3, 8>& x) {
  static const auto tris = hex_triangles();
  Vec3 centre{};
  for (const Vec3& c : x) centre = centre + 0.125 * c;
  // The winding number of the boundary around p is the signed count of the cones (apex, t) that
  // hold p, for any apex (the cones' side faces cancel in pairs); an apex whose cone sides pass
  // through p is replaced by the next one (the centre pulled towards each corner in turn).
  for (int attempt = 0; attempt <= 8; ++attempt) {
    const Vec3 apex = attempt == 0 ? centre : 0.875 * centre + 0.125 * x[attempt - 1];
    int winding = 0;
    bool unclear = false;
    for (const auto& t : tris) {
      const Vec3 a = x[t[0]], b = x[t[1]], c = x[t[2]];
      const int s = orient3d(a, b, c, apex);
      if (s == 0) continue;  // a flat cone: p in it lies on its neighbours' sides
      const int o[4] = {orient3d(p, b, c, apex), orient3d(a, p, c, apex), orient3d(a, b, p, apex),
                        orient3d(a, b, c, p)};
      bool out = false, zero = false;
      for (int k = 0; k < 4; ++k) {
        out = out || o[k] == -s;
        zero = zero || o[k] == 0;
      }
      if (out) continue;
      if (!zero) {
        winding -= s;  // outward triangles: an apex inside sees them with orientation -1
        continue;
      }
      if (o[3] == 0) return false;  // p on the boundary triangle t itself
      unclear = true;               // p on a side of the cone: try another apex
      break;
    }
    if (!unclear) return winding != 0;
  }
  return true;  // every apex degenerate (not met in practice): say inside, refuse the hex
}

// ----- bucket grid -----

FrontGuard::Grid::Grid(Vec3 lo, Vec3 hi, double cell) : origin_(lo), inv_cell_(1 / cell) {
  const double ext[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
  for (int a = 0; a < 3; ++a) n_[a] = std::clamp(int(std::ceil(ext[a] * inv_cell_)), 1, 256);
  cells_.assign(std::size_t(n_[0]) * n_[1] * n_[2], {});
}

int FrontGuard::Grid::cell_of(double v, int a) const {
  const double o = a == 0 ? origin_.x : a == 1 ? origin_.y : origin_.z;
  const double c = std::floor((v - o) * inv_cell_);
  if (!(c > 0)) return 0;  // also NaN
  return c >= n_[a] ? n_[a] - 1 : int(c);
}

void FrontGuard::Grid::insert(std::int32_t id, Vec3 lo, Vec3 hi) {
  if (std::size_t(id) >= span_.size()) span_.resize(std::size_t(id) + 1);
  Span& s = span_[id];
  s = {cell_of(lo.x, 0), cell_of(lo.y, 1), cell_of(lo.z, 2),
       cell_of(hi.x, 0), cell_of(hi.y, 1), cell_of(hi.z, 2)};
  for (int k = s.k0; k <= s.k1; ++k)
    for (int j = s.j0; j <= s.j1; ++j)
      for (int i = s.i0; i <= s.i1; ++i)
        cells_[(std::size_t(k) * n_[1] + j) * n_[0] + i].push_back(id);
}

void FrontGuard::Grid::remove(std::int32_t id) {
  if (id < 0 || std::size_t(id) >= span_.size() || span_[id].i0 < 0) return;
  const Span s = span_[id];
  for (int k = s.k0; k <= s.k1; ++k)
    for (int j = s.j0; j <= s.j1; ++j)
      for (int i = s.i0; i <= s.i1; ++i) {
        auto& c = cells_[(std::size_t(k) * n_[1] + j) * n_[0] + i];
        c.erase(std::find(c.begin(), c.end(), id));
      }
  span_[id].i0 = -1;
}

void FrontGuard::Grid::query(Vec3 lo, Vec3 hi, std::vector<std::int32_t>& out) const {
  out.clear();
  const int i0 = cell_of(lo.x, 0), j0 = cell_of(lo.y, 1), k0 = cell_of(lo.z, 2);
  const int i1 = cell_of(hi.x, 0), j1 = cell_of(hi.y, 1), k1 = cell_of(hi.z, 2);
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const auto& c = cells_[(std::size_t(k) * n_[1] + j) * n_[0] + i];
        out.insert(out.end(), c.begin(), c.end());
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

// ----- the guard -----

FrontGuard::FrontGuard(const std::vector<Vec3>& nodes, const std::vector<Quad>& faces)
    : nodes_(nodes) {
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  double edges = 0;
  for (const Quad& q : faces)
    for (int i = 0; i < 4; ++i) {
      lo = min3(lo, nodes[q[i]]);
      hi = max3(hi, nodes[q[i]]);
      edges += norm(nodes[q[(i + 1) % 4]] - nodes[q[i]]);
    }
  if (faces.empty()) lo = hi = Vec3{};
  // Cells about twice the mean edge (a hex's box then spans a few cells), at most about 8 per
  // face in all; items outside the box (none for inward layers) go to the border cells.
  const Vec3 ext = hi - lo;
  const double scale = std::max({ext.x, ext.y, ext.z, 1e-300});
  double cell =
      faces.empty() ? scale : std::max(2 * edges / double(4 * faces.size()), 1e-9 * scale);
  auto count = [&](double c) {
    return std::ceil(ext.x / c + 1) * std::ceil(ext.y / c + 1) * std::ceil(ext.z / c + 1);
  };
  while (count(cell) > 8.0 * double(faces.size()) + 64) cell *= 1.25;
  face_grid_ = Grid(lo, hi, cell);
  node_grid_ = Grid(lo, hi, cell);
  for (const Quad& q : faces) add_face(q);
}

void FrontGuard::add_face(const Quad& q) {
  std::int32_t s;
  if (!free_.empty()) {
    s = free_.back();
    free_.pop_back();
  } else {
    s = std::int32_t(slot_.size());
    slot_.emplace_back();
    alive_.push_back(0);
    box_.emplace_back();
  }
  slot_[s] = q;
  alive_[s] = 1;
  Vec3 lo = nodes_[q[0]], hi = lo;
  for (Index v : q) {
    lo = min3(lo, nodes_[v]);
    hi = max3(hi, nodes_[v]);
    if (uses_[v]++ == 0) node_grid_.insert(std::int32_t(v), nodes_[v], nodes_[v]);
  }
  box_[s] = {lo, hi};
  by_key_[quad_key(q)] = s;
  face_grid_.insert(s, lo, hi);
}

void FrontGuard::remove_face(std::int32_t s) {
  alive_[s] = 0;
  free_.push_back(s);
  by_key_.erase(quad_key(slot_[s]));
  face_grid_.remove(s);
  for (Index v : slot_[s]) {
    auto it = uses_.find(v);
    if (--it->second == 0) {
      uses_.erase(it);
      node_grid_.remove(std::int32_t(v));
    }
  }
}

std::optional<HexConflict> FrontGuard::hex_conflicts(const Hex& h, bool both_splits) const {
  std::array<Vec3, 8> x;
  for (int i = 0; i < 8; ++i) x[i] = nodes_[h[i]];
  if (auto c = hex_conflicts(x, h)) return c;
  if (both_splits) return hex_conflicts(x, h, true);
  return std::nullopt;
}

std::optional<HexConflict> FrontGuard::hex_conflicts(const std::array<Vec3, 8>& x,
                                                     const Hex& ids) const {
  return hex_conflicts(x, ids, false);
}

std::optional<HexConflict> FrontGuard::hex_conflicts(const std::array<Vec3, 8>& x, const Hex& ids,
                                                     bool other_split) const {
  static const auto first = hex_triangles(), second = hex_triangles_other_split();
  const auto& tris = other_split ? second : first;
  Vec3 lo = x[0], hi = x[0];
  for (const Vec3& p : x) {
    lo = min3(lo, p);
    hi = max3(hi, p);
  }
  // Faces of the hex that are front faces: closed by the hex, not tested.
  std::array<std::array<Index, 4>, 6> own;
  for (int f = 0; f < 6; ++f) own[f] = face_key(ids, f);
  std::array<std::array<Vec3, 2>, 12> tbox;  // bounding box of each hex triangle
  for (int t = 0; t < 12; ++t) {
    tbox[t] = {x[tris[t][0]], x[tris[t][0]]};
    for (int c : tris[t]) tbox[t] = {min3(tbox[t][0], x[c]), max3(tbox[t][1], x[c])};
  }
  std::vector<std::int32_t> hits;
  face_grid_.query(lo, hi, hits);
  for (std::int32_t s : hits) {
    if (!boxes_overlap(lo, hi, box_[s][0], box_[s][1])) continue;
    const Quad& q = slot_[s];
    if (std::find(own.begin(), own.end(), quad_key(q)) != own.end()) continue;
    for (const auto& qt : kQuadTriangles) {
      const std::array<Vec3, 3> b = {nodes_[q[qt[0]]], nodes_[q[qt[1]]], nodes_[q[qt[2]]]};
      const std::array<Index, 3> ib = {q[qt[0]], q[qt[1]], q[qt[2]]};
      const Vec3 blo = min3(min3(b[0], b[1]), b[2]), bhi = max3(max3(b[0], b[1]), b[2]);
      for (int t = 0; t < 12; ++t) {
        if (!boxes_overlap(tbox[t][0], tbox[t][1], blo, bhi)) continue;
        const auto& ht = tris[t];
        if (triangles_conflict({x[ht[0]], x[ht[1]], x[ht[2]]}, {ids[ht[0]], ids[ht[1]], ids[ht[2]]},
                               b, ib))
          return HexConflict{HexConflict::Kind::Crosses, q, kNone};
      }
    }
  }
  node_grid_.query(lo, hi, hits);
  for (std::int32_t v : hits) {
    if (std::find(ids.begin(), ids.end(), Index(v)) != ids.end()) continue;
    const Vec3 p = nodes_[v];
    if (!boxes_overlap(lo, hi, p, p)) continue;
    if (strictly_inside_hex(p, x)) return HexConflict{HexConflict::Kind::Contains, {}, Index(v)};
  }
  return std::nullopt;
}

void FrontGuard::add_hex(const Hex& h) {
  toggle_hex(h, false);
}

void FrontGuard::remove_hex(const Hex& h) {
  toggle_hex(h, true);
}

void FrontGuard::toggle_hex(const Hex& h, bool taking_back) {
  for (int f = 0; f < 6; ++f) {
    const auto it = by_key_.find(face_key(h, f));
    if (it != by_key_.end()) {
      remove_face(it->second);
      continue;
    }
    const auto& F = kHexFaces[f];
    if (taking_back)  // a face the hex closed: it was on the front seen from outside the hex
      add_face({h[F[0]], h[F[1]], h[F[2]], h[F[3]]});
    else  // the new front face, counter-clockwise seen from outside the unmeshed region (the hex)
      add_face({h[F[3]], h[F[2]], h[F[1]], h[F[0]]});
  }
}

void FrontGuard::node_moved(Index v) {
  for (std::size_t s = 0; s < slot_.size(); ++s) {
    if (!alive_[s] || std::find(slot_[s].begin(), slot_[s].end(), v) == slot_[s].end()) continue;
    Vec3 lo = nodes_[slot_[s][0]], hi = lo;
    for (Index u : slot_[s]) {
      lo = min3(lo, nodes_[u]);
      hi = max3(hi, nodes_[u]);
    }
    box_[s] = {lo, hi};
    face_grid_.remove(std::int32_t(s));
    face_grid_.insert(std::int32_t(s), lo, hi);
  }
  if (uses_.count(v)) {
    node_grid_.remove(std::int32_t(v));
    node_grid_.insert(std::int32_t(v), nodes_[v], nodes_[v]);
  }
}

std::vector<Quad> FrontGuard::faces() const {
  std::vector<Quad> out;
  for (std::size_t s = 0; s < slot_.size(); ++s)
    if (alive_[s]) out.push_back(slot_[s]);
  return out;
}

}  // namespace ila::front3d
