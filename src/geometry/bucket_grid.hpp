// Bucketing (the authors' Bucketing method, paper section 1): a uniform grid of cells, each holding
// the ids of the items whose bounding box overlaps it, so intersection checks touch only nearby
// front pieces. A cell is 4 bytes (the head of a list in one shared pool of entries): the grid
// covers the whole domain at the boundary's segment size, but only the front is in it. Used by the
// 2-D front (segments); the 3-D front can store faces the same way.
#pragma once
#include <cstdint>
#include <vector>

#include "ila/geometry.hpp"

namespace ila::geom {

/// Axis-aligned rectangle.
struct Rect {
  Vec2 lo;  ///< minimum corner
  Vec2 hi;  ///< maximum corner
  /// Smallest rectangle holding both points.
  static Rect of(Vec2 a, Vec2 b) {
    return {{a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y},
            {a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y}};
  }
  /// Grow this rectangle to hold p.
  void add(Vec2 p) {
    lo = {p.x < lo.x ? p.x : lo.x, p.y < lo.y ? p.y : lo.y};
    hi = {p.x > hi.x ? p.x : hi.x, p.y > hi.y ? p.y : hi.y};
  }
  /// Grow this rectangle to hold r.
  void add(const Rect& r) {
    add(r.lo);
    add(r.hi);
  }
  /// This rectangle grown by r on every side.
  Rect grown(double r) const { return {{lo.x - r, lo.y - r}, {hi.x + r, hi.y + r}}; }
};

/// Uniform bucket grid over a fixed extent; items outside are clamped into border cells.
class BucketGrid {
 public:
  /// Grid covering `extent` with square cells of side about `cell` (capped in count).
  BucketGrid(Rect extent, double cell);
  /// Insert item `id` (>= 0) with bounding box r. An id may be inserted once at a time.
  void insert(std::int32_t id, Rect r);
  /// Remove item `id` (no-op when absent).
  void remove(std::int32_t id);
  /// Ids of items whose cells overlap r, sorted and unique, appended to out (cleared first).
  void query(Rect r, std::vector<std::int32_t>& out) const;
  /// The rectangle of the cells `id` is stored in (covers its inserted box); false when absent.
  bool stored_rect(std::int32_t id, Rect& out) const;
  /// True when `id` is currently stored.
  bool contains(std::int32_t id) const {
    return id >= 0 && std::size_t(id) < span_.size() && span_[id].x0 >= 0;
  }

 private:
  /// Cell range an item was inserted into (x0 < 0 when not stored); cells per axis fit 16 bits.
  struct Span {
    std::int16_t x0 = -1, y0 = 0, x1 = 0, y1 = 0;  ///< inclusive cell index range
  };
  /// One item in one cell: a link of the cell's list (entries of removed items are reused).
  struct Entry {
    std::int32_t id = -1;    ///< the item
    std::int32_t next = -1;  ///< next entry of the same cell (or of the free list), -1: last
  };
  int cx(double x) const;           ///< clamped column of x
  int cy(double y) const;           ///< clamped row of y
  Vec2 origin_;                     ///< lower-left corner of the grid
  double inv_cell_ = 1;             ///< 1 / cell side
  int nx_ = 1, ny_ = 1;             ///< cells per axis
  std::vector<std::int32_t> head_;  ///< first entry of each cell's list (-1: empty), row-major
  std::vector<Entry> entries_;      ///< entry pool: as many as items were ever stored at once
  std::int32_t free_ = -1;          ///< first unused entry of the pool (-1: none)
  std::vector<Span> span_;          ///< where each id is stored
};

}  // namespace ila::geom
