// When every place of the front has failed (QuadMesher::handle_stall): fill the last small loops
// with the closure templates (issue part 9), else regenerate the quads near the stall with varied
// choices (hypothesis 5), and when a place stays hopeless, any valid fill of a loop, a region or a
// loop grown by rings of quads. The last loops' helpers (front loops, emptiness) live here too.
#include <algorithm>
#include <cstdio>

#include "front2d/quad_mesher.hpp"
#include "front2d/rebuild.hpp"
#include "geometry/predicates.hpp"
#include "ila/error.hpp"

namespace ila::front2d {

double QuadMesher::small_loop_area(Index f) const {
  std::vector<Vec2> pts{front_->pos(f)};
  for (Index g = (*front_)[f].next; g != f; g = (*front_)[g].next) {
    if (pts.size() > 64) return NAN;
    pts.push_back(front_->pos(g));
  }
  return signed_area(pts);
}

std::vector<std::vector<Index>> QuadMesher::front_loops() const {
  std::vector<std::vector<Index>> loops;
  std::vector<char> seen(std::size_t(front_->capacity()), 0);
  for (Index f = 0; f < front_->capacity(); ++f) {
    if (!(*front_)[f].alive || seen[std::size_t(f)]) continue;
    loops.push_back(loop_vertices(f));
    for (Index g : loops.back()) seen[std::size_t(g)] = 1;
  }
  return loops;
}

std::vector<Vec2> QuadMesher::positions(const std::vector<Index>& fv) const {
  std::vector<Vec2> pts;
  for (Index g : fv) pts.push_back(front_->pos(g));
  return pts;
}

std::vector<Index> QuadMesher::loop_vertices(Index f) const {
  std::vector<Index> v{f};
  for (Index g = (*front_)[f].next; g != f; g = (*front_)[g].next) v.push_back(g);
  return v;
}

bool QuadMesher::loop_is_empty(const std::vector<Index>& fv) const {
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

bool QuadMesher::try_small_loop(Index f) {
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

void QuadMesher::apply_fill(const std::vector<Index>& fv, const front2d::Fill& fill,
                            const char* action) {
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

void QuadMesher::handle_stall(Index f) {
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
  // Before giving up: allow bridges across narrow gaps (P0Bridge) and try every place again
  // (two small holes 0.2 apart in a coarse plate, where no pattern 2 or 3 node fits between
  // them). Only here, so that every run that finishes without them is unchanged. Parked places
  // were planned without bridges: wake them all.
  if (hopeless && !params_.allow_bridges) {
    params_.allow_bridges = true;
    parked_->wake_all();
    return;
  }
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

std::optional<front2d::Fill> QuadMesher::fill_of(const std::vector<Index>& fv, double min_sj) {
  const std::vector<Vec2> pts = positions(fv);
  std::vector<double> key;
  key.reserve(2 * pts.size());
  for (const Vec2& p : pts) key.insert(key.end(), {p.x, p.y});
  auto it = fills_.find(key);
  if (it == fills_.end()) it = fills_.emplace(std::move(key), front2d::fill_even_loop(pts)).first;
  if (!it->second || it->second->min_sj <= min_sj) return std::nullopt;
  return it->second;
}

bool QuadMesher::fill_loops(double min_sj) {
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

bool QuadMesher::fill_regions(double min_sj) {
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

bool QuadMesher::grow_fills() {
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

void QuadMesher::rebuild_front() {
  compact_quads();
  new_front(front2d::unmeshed_loops(nodes_, boundary_, quads_));
}

void QuadMesher::new_front(const std::vector<std::vector<Index>>& loops) {
  front_ = std::make_unique<Front>(nodes_, grown_extent(), cell_);
  parked_ = std::make_unique<front2d::ParkedPlaces>(grown_extent(), cell_);
  version_.clear();
  for (const auto& l : loops)
    if (!l.empty()) front_->add_loop(l, 1);
  requeue_all();
}

}  // namespace ila::front2d
