#include "front2d/front_update.hpp"

namespace ila::front2d {

void remove_loop(Front& front, Index f) {
  Index g = f;
  do {
    const Index n = front[g].next;
    front.kill(g);
    g = n;
  } while (g != f && front[g].alive);
}

int remove_spikes(Front& front, const std::vector<Index>& around, std::vector<Index>& touched) {
  std::vector<Index> todo;
  for (Index f : around)
    if (front[f].alive) todo.insert(todo.end(), {front[f].prev, f, front[f].next});
  int removed = 0;
  while (!todo.empty()) {
    const Index v = todo.back();
    todo.pop_back();
    if (!front[v].alive) continue;
    const Index p = front[v].prev, n = front[v].next;
    // A loop of 2 is the closure's business (try_small_loop); a loop of 3 through two nodes
    // cannot occur (it would need a zero-length segment).
    if (p == n || front[p].node != front[n].node || front[n].next == p) continue;
    // p -> v -> n -> nn becomes p -> nn (p and n stand on the same node).
    const Index nn = front[n].next;
    front.kill(v);
    front.kill(n);
    front.link(p, nn);
    ++removed;
    todo.insert(todo.end(), {front[p].prev, p, nn});
    touched.insert(touched.end(), {front[p].prev, p, nn});
  }
  return removed;
}

Quad apply_plan(Front& front, const LocalInfo& li, const Plan& plan, NewNodes nn,
                std::vector<Index>& touched) {
  const Index p2 = li.at(-2), p1 = li.at(-1), v = li.at(0), n1 = li.at(1), n2 = li.at(2);
  auto node = [&](Index f) { return front[f].node; };
  const int layer = front[v].layer + 1;
  touched.clear();
  switch (plan.kind) {
    case PlanKind::P0: {
      const Quad q = {node(p1), node(v), node(n1), node(n2)};
      remove_loop(front, v);
      return q;
    }
    case PlanKind::P1Next: {  // quad p1 v n1 n2: front p1 -> n2
      const Quad q = {node(p1), node(v), node(n1), node(n2)};
      front.kill(v);
      front.kill(n1);
      front.link(p1, n2);
      touched = {li.at(-2), p1, n2, li.at(3)};
      return q;
    }
    case PlanKind::P1Prev: {  // quad p2 p1 v n1: front p2 -> n1
      const Quad q = {node(p2), node(p1), node(v), node(n1)};
      front.kill(p1);
      front.kill(v);
      front.link(p2, n1);
      touched = {li.at(-3), p2, n1, n2};
      return q;
    }
    case PlanKind::P2: {  // quad p1 v n1 X: v moves to X
      const Quad q = {node(p1), node(v), node(n1), nn.x};
      front.set_node(v, nn.x);
      front[v].layer = layer;
      front[v].failures = 0;
      touched = {p2, p1, v, n1, n2};
      return q;
    }
    case PlanKind::P2Seam: {  // quad p1 v n1 w: loops split or merge at w
      const Index w = plan.seam, wp = front[w].prev, wn = front[w].next;
      const Quad q = {node(p1), node(v), node(n1), node(w)};
      const Index w2 = front.make_vertex(node(w), front[w].layer);
      front.kill(v);
      front.link(w, n1);   // loop 1: ... wp -> w -> n1 -> ...
      front.link(p1, w2);  // loop 2: ... p1 -> w2 -> wn -> ...
      front.link(w2, wn);
      touched = {p2, p1, w, w2, wp, wn, n1, n2};
      return q;
    }
    case PlanKind::P0Bridge: {  // quad v n1 a b: fronts ... p1 -> v -> b ... and ... a -> n1 ...
      const Index a = plan.seam, b = front[a].next;
      const Quad q = {node(v), node(n1), node(a), node(b)};
      front.link(v, b);
      front.link(a, n1);
      touched = {p1, v, b, front[b].next, front[a].prev, a, n1, n2};
      return q;
    }
    case PlanKind::P3Next: {  // quad v n1 Y X: front v -> X -> Y -> n1
      const Quad q = {node(v), node(n1), nn.y, nn.x};
      const Index fx = front.make_vertex(nn.x, layer), fy = front.make_vertex(nn.y, layer);
      front.link(v, fx);
      front.link(fx, fy);
      front.link(fy, n1);
      touched = {p1, v, fx, fy, n1, n2};
      return q;
    }
    case PlanKind::P3Prev: {  // quad p1 v X Y: front p1 -> Y -> X -> v
      const Quad q = {node(p1), node(v), nn.x, nn.y};
      const Index fx = front.make_vertex(nn.x, layer), fy = front.make_vertex(nn.y, layer);
      front.link(p1, fy);
      front.link(fy, fx);
      front.link(fx, v);
      touched = {p2, p1, fy, fx, v, n1};
      return q;
    }
    case PlanKind::None:
      break;
  }
  return {kNone, kNone, kNone, kNone};
}

}  // namespace ila::front2d
