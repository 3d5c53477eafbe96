#include "front2d/front.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ila::front2d {

Front::Front(std::vector<Vec2>& nodes, geom::Rect extent, double cell)
    : nodes_(nodes), grid_(extent, cell) {}

Index Front::make_vertex(Index node, int layer) {
  FrontVertex fv;
  fv.node = node;
  fv.alive = true;
  fv.layer = layer;
  v_.push_back(fv);
  ++alive_;
  return Index(v_.size() - 1);
}

Index Front::add_loop(const std::vector<Index>& loop_nodes, int layer) {
  const Index first = capacity();
  for (Index n : loop_nodes) make_vertex(n, layer);
  const Index m = Index(loop_nodes.size());
  for (Index i = 0; i < m; ++i) link(first + i, first + (i + 1) % m);
  return first;
}

void Front::unindex(Index f) {
  geom::Rect was;
  if (grid_.stored_rect(f, was)) note(was);
  grid_.remove(f);
}

void Front::index_segment(Index f) {
  unindex(f);
  if (v_[f].alive && v_[f].next != kNone) {
    const geom::Rect r = geom::Rect::of(pos(f), pos(v_[f].next));
    grid_.insert(f, r);
    note(r);
  }
}

void Front::link(Index a, Index b) {
  v_[a].next = b;
  v_[b].prev = a;
  index_segment(a);
}

void Front::set_node(Index f, Index node) {
  v_[f].node = node;
  index_segment(f);
  if (v_[f].prev != kNone) index_segment(v_[f].prev);
}

void Front::kill(Index f) {
  if (!v_[f].alive) return;
  v_[f].alive = false;
  unindex(f);
  --alive_;
}

void Front::query(geom::Rect r, std::vector<Index>& out) const {
  grid_.query(r, out);
  std::size_t k = 0;
  for (Index s : out) {
    const Vec2 a = pos(s), b = pos(v_[s].next);
    if (std::max(a.x, b.x) >= r.lo.x && std::min(a.x, b.x) <= r.hi.x &&
        std::max(a.y, b.y) >= r.lo.y && std::min(a.y, b.y) <= r.hi.y)
      out[k++] = s;
  }
  out.resize(k);
}

double Front::angle(Index f) const {
  const Vec2 p = pos(f);
  const Vec2 a = pos(v_[f].next) - p, b = pos(v_[f].prev) - p;
  double t = std::atan2(cross(a, b), dot(a, b));
  if (t <= 0) t += 2 * M_PI;
  return t;
}

std::size_t Front::loop_length(Index f) const {
  std::size_t n = 1;
  for (Index g = v_[f].next; g != f; g = v_[g].next) {
    ++n;
    if (n > v_.size()) break;  // broken loop: caller validates
  }
  return n;
}

long Front::distance(Index a, Index b) const {
  long k = 0;
  for (Index g = a; k <= long(v_.size()); g = v_[g].next, ++k) {
    if (g == b) return k;
    if (k > 0 && g == a) break;
  }
  return -1;
}

std::string Front::validate() const {
  for (Index f = 0; f < capacity(); ++f) {
    const FrontVertex& x = v_[f];
    if (!x.alive) {
      if (grid_.contains(f)) return "dead front vertex " + std::to_string(f) + " still indexed";
      continue;
    }
    if (x.next == kNone || x.prev == kNone)
      return "front vertex " + std::to_string(f) + " unlinked";
    if (!v_[x.next].alive || v_[x.next].prev != f)
      return "front link " + std::to_string(f) + " -> next is not mutual";
    if (!grid_.contains(f)) return "front segment " + std::to_string(f) + " not in bucket grid";
    if (x.node == v_[x.next].node && loop_length(f) > 2)
      return "zero-length front segment at vertex " + std::to_string(f);
    if (x.prev != x.next && v_[x.prev].node == v_[x.next].node && loop_length(f) > 2)
      return "spike (out and back along one edge) at front vertex " + std::to_string(f);
  }
  return {};
}

}  // namespace ila::front2d
