// The 2-D front (paper section 3.1): oriented segment loops with the unmeshed region on their left
// (outer loop counter-clockwise, holes clockwise). Loops are doubly linked lists of front vertices
// over mesh nodes; a node may occur more than once (a pinch), so front vertices have their own ids.
#pragma once
#include <vector>

#include "geometry/bucket_grid.hpp"
#include "ila/mesh.hpp"

namespace ila::front2d {

/// One occurrence of a mesh node on the front; segment `id` runs from this vertex to `next`.
struct FrontVertex {
  Index node = kNone;  ///< mesh node
  Index prev = kNone;  ///< previous front vertex of the loop
  Index next = kNone;  ///< next front vertex of the loop
  bool alive = false;  ///< false once removed from the front
  int layer = 0;       ///< generation layer (0 on the input boundary): boundary-inward ordering
  int failures = 0;    ///< steps tried here that found no valid element
};

/// The front: node positions, front vertices, and a bucket grid of its segments.
class Front {
 public:
  /// Front over `nodes` (positions are appended to as nodes are created).
  Front(std::vector<Vec2>& nodes, geom::Rect extent, double cell);
  /// Append a closed loop through these nodes; returns the id of its first front vertex.
  Index add_loop(const std::vector<Index>& loop_nodes, int layer);
  /// Create a front vertex for `node`, not yet linked.
  Index make_vertex(Index node, int layer);
  /// Link a -> b (a.next = b, b.prev = a) and (re)index segment a in the bucket grid.
  void link(Index a, Index b);
  /// Move front vertex f to another node; re-indexes its two segments.
  void set_node(Index f, Index node);
  /// Remove front vertex f from the front (caller relinks its neighbours).
  void kill(Index f);

  const FrontVertex& operator[](Index f) const { return v_[f]; }
  FrontVertex& operator[](Index f) { return v_[f]; }
  /// Position of front vertex f.
  Vec2 pos(Index f) const { return nodes_[v_[f].node]; }
  /// Interior angle at f (radians in (0, 2 pi]): from the next segment counter-clockwise to the
  /// previous one, i.e. measured inside the unmeshed region.
  double angle(Index f) const;
  /// Number of front vertices ever made (alive or not).
  Index capacity() const { return Index(v_.size()); }
  /// Number of alive front vertices (= front segments).
  std::size_t size() const { return alive_; }
  /// Segments whose bounding boxes meet r: their start vertex ids, in id order. Exactly those
  /// (not every segment of the bucket cells), so that what a step sees does not depend on how
  /// the cells fall (rotating the input rotates the output).
  void query(geom::Rect r, std::vector<Index>& out) const;
  /// Length of the loop through f (walks it).
  std::size_t loop_length(Index f) const;
  /// Steps from a to b walking `next` (or -1 if b is not reached within the loop).
  long distance(Index a, Index b) const;
  /// Node positions (read-only view).
  const std::vector<Vec2>& nodes() const { return nodes_; }
  /// Where the front changed since the last call (a rectangle covering every segment indexed,
  /// re-indexed or removed, before and after); false when nothing changed. Lets the mesher retry
  /// a failed place only when something it reads has changed.
  bool take_changes(geom::Rect& r) {
    if (!changed_any_) return false;
    r = changed_;
    changed_any_ = false;
    return true;
  }
  /// Check the invariants: links are mutual, every alive loop closes, grid holds alive segments.
  /// Returns an empty string when valid, else what is wrong.
  std::string validate() const;

 private:
  void index_segment(Index f);      ///< (re)insert segment f -> next(f) into the grid
  void unindex(Index f);            ///< remove segment f from the grid, noting where it was
  void note(const geom::Rect& r) {  ///< add r to the changed region
    if (changed_any_) {
      changed_.add(r);
    } else {
      changed_ = r;
      changed_any_ = true;
    }
  }
  std::vector<Vec2>& nodes_;    ///< mesh node positions
  std::vector<FrontVertex> v_;  ///< front vertices
  geom::BucketGrid grid_;       ///< segments by start vertex id
  std::size_t alive_ = 0;       ///< alive vertex count
  geom::Rect changed_;          ///< region changed since the last take_changes (if changed_any_)
  bool changed_any_ = false;    ///< whether anything changed since then
};

}  // namespace ila::front2d
