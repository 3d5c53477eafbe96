// Per-node lists of quad ids for the cleanup, in 25 bytes a node: up to six ids inline, longer
// lists in a side table. A std::vector per node cost 56 (its 24-byte header and a heap block),
// the largest part of the cleanup's memory on big meshes.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "ila/mesh.hpp"

namespace ila::front2d {

/// Quad ids around each node, in insertion order (erase keeps the order of the rest).
class NodeQuads {
 public:
  /// Read-only view of one node's list; valid until that list changes (adding nodes or changing
  /// other nodes' lists leaves it valid).
  class View {
   public:
    View(const Index* b, const Index* e) : b_(b), e_(e) {}
    const Index* begin() const { return b_; }
    const Index* end() const { return e_; }
    std::size_t size() const { return std::size_t(e_ - b_); }
    bool empty() const { return b_ == e_; }
    Index operator[](std::size_t i) const { return b_[i]; }
    /// A copy of the list.
    operator std::vector<Index>() const { return {b_, e_}; }

   private:
    const Index* b_;  ///< first id
    const Index* e_;  ///< past the last id
  };

  /// `nodes` empty lists (anything held before is dropped).
  void assign(std::size_t nodes) {
    chunks_.clear();
    count_.clear();
    spill_.clear();
    for (std::size_t v = 0; v < nodes; ++v) add_node();
  }
  /// Number of nodes.
  std::size_t size() const { return count_.size(); }
  /// Append an empty list (a new node).
  void add_node() {
    if ((count_.size() & kChunkMask) == 0)
      chunks_.push_back(std::make_unique<std::array<Index, kInline>[]>(kChunk));
    count_.push_back(0);
  }
  /// The list of node v.
  View operator[](std::size_t v) const {
    if (count_[v] == kSpilled) {
      const std::vector<Index>& l = spill_.at(Index(v));
      return {l.data(), l.data() + l.size()};
    }
    const Index* b = slot(v).data();
    return {b, b + count_[v]};
  }
  /// Append q to the list of node v.
  void push_back(std::size_t v, Index q) {
    std::uint8_t& c = count_[v];
    if (c == kSpilled) {
      spill_[Index(v)].push_back(q);
    } else if (c < kInline) {
      slot(v)[c++] = q;
    } else {
      std::vector<Index>& l = spill_[Index(v)];
      l.assign(slot(v).begin(), slot(v).end());
      l.push_back(q);
      c = kSpilled;
    }
  }
  /// Remove the first q from the list of node v (q must be in it).
  void erase(std::size_t v, Index q) {
    std::uint8_t& c = count_[v];
    if (c == kSpilled) {
      std::vector<Index>& l = spill_.at(Index(v));
      l.erase(std::find(l.begin(), l.end(), q));
      return;
    }
    Index* b = slot(v).data();
    Index* e = b + c;
    Index* at = std::find(b, e, q);
    std::copy(at + 1, e, at);
    --c;
  }

 private:
  static constexpr std::uint8_t kInline = 6;     ///< ids held in place
  static constexpr std::uint8_t kSpilled = 255;  ///< count_ of a list kept in spill_
  static constexpr unsigned kChunkBits = 12;     ///< 4096 lists per chunk
  static constexpr std::size_t kChunk = std::size_t(1) << kChunkBits;  ///< lists per chunk
  static constexpr std::size_t kChunkMask = kChunk - 1;                ///< v's place in its chunk
  /// In-place lists in fixed chunks: stable on add_node (views stay valid), and indexed by a
  /// shift and a mask. A std::deque did the same, but its iterator arithmetic was not inlined
  /// and cost 7 % of the plate at 100k quads.
  std::vector<std::unique_ptr<std::array<Index, kInline>[]>> chunks_;
  /// In-place list of node v.
  std::array<Index, kInline>& slot(std::size_t v) const {
    return chunks_[v >> kChunkBits][v & kChunkMask];
  }
  std::vector<std::uint8_t> count_;                      ///< ids in place, or kSpilled
  std::unordered_map<Index, std::vector<Index>> spill_;  ///< lists longer than kInline
};

}  // namespace ila::front2d
