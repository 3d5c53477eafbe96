// The 2-D ILA driver (paper Figure 1) as one object: its state and steps. The steps live in
// quad_mesher.cpp (pick the most constrained place, local information, category, pattern,
// placement, front update; the sewing of sharp notches) and stall.cpp (what happens when every
// place fails: closure fills of the last loops and regeneration, hypothesis 5). Internal to
// src/front2d; the entry point is run_front (outcome.hpp).
#pragma once
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "front2d/closure.hpp"
#include "front2d/front_update.hpp"
#include "front2d/outcome.hpp"
#include "front2d/parking.hpp"
#include "ila/quad.hpp"

namespace ila::front2d {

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

/// Heap entry: lower key first; stale entries (version mismatch) are skipped.
struct HeapEntry {
  double key;         ///< selection key (smaller = more constrained)
  std::uint32_t ver;  ///< version of the front vertex when pushed
  Index f;            ///< front vertex
  bool operator>(const HeapEntry& o) const {
    if (key != o.key) return key > o.key;
    return f > o.f;  // deterministic tie-break
  }
};

/// Bounding box of the domain's loops.
geom::Rect extent_of(const Domain2D& d);

/// Mean boundary segment length (the bucket cell size), 1 for an empty domain.
double mean_segment(const Domain2D& d);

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

  /// The whole run: the outcome, or (leftover mode) what was made when the front got stuck.
  Outcome run();

 private:
  /// Thrown by fail() in leftover mode.
  struct Stuck {};

  /// Target size at p.
  double h(Vec2 p) const { return scale_ * fields_.size(lift(p)); }

  /// The step loop (Figure 1) until the front is empty; throws via fail() when it cannot go on.
  Outcome advance();

  /// The domain's box grown by 5 % (the bucket grids' extent).
  geom::Rect grown_extent() const;

  /// Boundary nodes and the initial front (section 3.1); the element-count estimate.
  void init();

  /// Domain area over the mean of h^2 sampled on a lattice over the bounding box.
  std::size_t estimate_elements() const;

  /// Selection key. Section 3.3: the most restricted place (smallest angle) first; section 3.5
  /// (2c): creation priority. Default priority is boundary-inward: the layer (rows from the
  /// boundary) dominates, so the front advances row by row and meets itself nearly parallel;
  /// sharp angles (< 60 deg) are always taken first, wherever they are. A user priority field
  /// (directional, "as water fills a vase") replaces the layer. Failed places are postponed.
  double key(Index f) const;

  /// Queue front vertex f with its current key (older entries of f become stale).
  void push(Index f);

  /// A step at f found no valid element: try it later (section 3.3's order, postponed). When
  /// every place has failed in a row (`stall` counts them), the front is stuck there.
  void failed(Index f, std::size_t& stall);

  /// The local information a step at f uses (section 3.2).
  front2d::LocalInfo local_info(Index f) const;

  /// Park f, whose attempt failed: until the front changes in the region it read (wake) or
  /// the parameters do (only at a regeneration, which starts a new front and forgets every
  /// parked place), it would fail again.
  void park(Index f, const front2d::LocalInfo& li);

  /// Validator of the parking (with opt_.validate): a parked place's plan must still fail.
  void check_parked(Index f);

  /// Unpark the places whose region meets what changed on the front since the last call.
  void wake();

  /// Queue every live front vertex afresh.
  void requeue_all();

  /// A new node at p (not on the boundary, no quads yet).
  Index new_node(Vec2 p);

  /// Append quad q and enter it in its nodes' lists.
  void add_quad(const Quad& q);

  /// Take the quads `gone` (sorted ids) out of the mesh: they are marked dead (all corners kNone)
  /// and leave their nodes' lists; compact_quads drops them later, keeping the others' order.
  void remove_quads(const std::vector<Index>& gone);

  /// Drop the dead quads (the others keep their order) and rebuild the node lists.
  void compact_quads();

  /// The node -> quads lists from quads_ afresh.
  void rebuild_adjacency();

  /// Make the planned element: new nodes, front update (front_update.hpp), quad, queue, trace.
  void commit(const front2d::LocalInfo& li, const Plan& plan);

  /// Our rule for front angles under kCollapseAngle that are not input corners (section 3.3 says
  /// nothing):
  /// the two sides of the notch are sewn together. The neighbours p1 and n1 of the sharp vertex v
  /// become one node (at their midpoint, or at the one on the input boundary), the doubled edge
  /// leaves the front, and every quad around the merged node must stay valid.
  bool try_collapse(Index f);

  /// Signed area of the loop through f when it has at most 64 segments, else NaN.
  double small_loop_area(Index f) const;

  /// Every loop of the front, as front vertex lists (each loop once, in order of its lowest id).
  std::vector<std::vector<Index>> front_loops() const;

  /// Positions of the front vertices fv.
  std::vector<Vec2> positions(const std::vector<Index>& fv) const;

  /// Nodes of the loop through f, in order.
  std::vector<Index> loop_vertices(Index f) const;

  /// True when no front vertex outside the loop lies inside it (the loop bounds an empty region).
  bool loop_is_empty(const std::vector<Index>& fv) const;

  /// Loops of 2 vanish; loops of 6 get the closure templates (issue part 9).
  bool try_small_loop(Index f);

  /// Put a closure fill of the front loop fv into the mesh and take the loop off the front.
  void apply_fill(const std::vector<Index>& fv, const front2d::Fill& fill, const char* action);

  /// Every place of the front failed: fill small loops, else regenerate (hypothesis 5) with a
  /// growing radius and varied choices; give up after a bounded number of tries.
  void handle_stall(Index f);

  /// fill_even_loop of a front loop when its worst quad beats `min_sj`. Fills are remembered by
  /// the loop's points: fill_even_loop is a pure function of them, and trying every small loop
  /// again at every stall (most of them unchanged) was most of the time of runs with many
  /// stalls (hilbert --size 0.25: a third of it in the splitting fill's quality checks).
  std::optional<front2d::Fill> fill_of(const std::vector<Index>& fv, double min_sj);

  /// Fill every loop that is small, empty and simple with fill_even_loop when the fill's worst
  /// quad beats `min_sj`; true when any loop was closed.
  bool fill_loops(double min_sj);

  /// Fill every region (a counter-clockwise loop and the clockwise loops directly inside it) of
  /// at most 512 segments with fill_even_region when its worst quad beats `min_sj`.
  bool fill_regions(double min_sj);

  /// Last resort for small loops that no fill can close (slivers, darts): merge each with the
  /// rings of quads around it and fill the larger, rounder loop instead (a regeneration whose
  /// refill is a closure, not the front). True when any loop was closed.
  bool grow_fills();

  /// The front as the boundary of the unmeshed region, recomputed from every quad.
  void rebuild_front();

  /// A new front of these loops (layer 1, every place queued, nothing parked).
  void new_front(const std::vector<std::vector<Index>>& loops);

  /// Report the state (on_failure) and throw.
  [[noreturn]] void fail(const std::string& message);

  /// The validators between steps (opt_.validate): front closed, mesh conforming, area.
  void validate();

  /// What the run made; with `leftover`, the front loops still open (node ids). The last call
  /// of a run: the nodes, quads and boundary are moved out, not copied.
  Outcome outcome(bool leftover);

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
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>>
      heap_;                            ///< places
  std::vector<std::uint32_t> version_;  ///< per front vertex: latest heap entry
  std::vector<Vec2> stalls_;            ///< where regenerations happened
  /// fill_even_loop's answer per loop (key: the loop's x, y coordinates in order), see fill_of.
  std::map<std::vector<double>, std::optional<front2d::Fill>> fills_;
  QuadStats stats_;             ///< what was done
  std::size_t estimate_ = 0;    ///< expected element count
  std::size_t iterations_ = 0;  ///< heap pops (progress bound)
  Vec2 last_place_;             ///< for messages
};

}  // namespace ila::front2d
