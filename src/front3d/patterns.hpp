// The nine basic 3-D generation patterns (paper section 3.4, Figure 6; reading in
// docs/algorithm.md): a hex's pattern is the configuration of its faces that are already on the
// front when it is made. Shared by the sweeps, the inward layers and the mapped core.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "ila/mesh.hpp"
#include "quality/quality_internal.hpp"

namespace ila::front3d {

/// Opposite face of each hex face (kHexFaces order: bottom, top, front, right, back, left).
inline constexpr int kOppositeFace[6] = {1, 0, 4, 5, 2, 3};

/// Index into HexStats::pattern of a hex with the given faces on the front (notes' reading of
/// Figure 6: 6 faces -> 0, tube -> 1, 5 -> 2, 4 with two adjacent missing -> 2a, U-trough -> 3,
/// sandwich -> 4, corner -> 5, two adjacent -> 6, one face -> 7); 8 when no face is on it.
inline int pattern_index(const std::array<bool, 6>& on) {
  int n = 0;
  for (bool b : on) n += b;
  auto has_opposite_pair = [&](bool value) {
    for (int f = 0; f < 6; ++f)
      if (on[f] == value && on[kOppositeFace[f]] == value) return true;
    return false;
  };
  switch (n) {
    case 6:
      return 0;
    case 5:
      return 2;
    case 4:
      return has_opposite_pair(false) ? 1 : 3;
    case 3:
      return has_opposite_pair(true) ? 4 : 6;
    case 2:
      return has_opposite_pair(true) ? 5 : 7;
    default:
      return 8;
  }
}

/// Hash of a sorted face key (FNV-1a over the four ids); only membership is asked, never order,
/// so the output does not depend on it.
struct FaceHash {
  std::size_t operator()(const std::array<Index, 4>& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (Index v : k) h = (h ^ std::uint64_t(std::uint32_t(v))) * 1099511628211ull;
    return std::size_t(h);
  }
};

/// Sorted corners of face f of hex h: the key of the face in a front set.
inline std::array<Index, 4> face_key(const Hex& h, int f) {
  std::array<Index, 4> k;
  for (int i = 0; i < 4; ++i) k[i] = h[quality_detail::kHexFaces[f][i]];
  std::sort(k.begin(), k.end());
  return k;
}

/// Sorted corners of a quad.
inline std::array<Index, 4> quad_key(const Quad& q) {
  std::array<Index, 4> k = q;
  std::sort(k.begin(), k.end());
  return k;
}

/// Make hex h against the front set: returns which of its faces were on the front (the input of
/// pattern_index); those leave the front, the others join it.
inline std::array<bool, 6> toggle_faces(std::unordered_set<std::array<Index, 4>, FaceHash>& front,
                                        const Hex& h) {
  std::array<bool, 6> on{};
  for (int i = 0; i < 6; ++i) on[i] = front.count(face_key(h, i)) > 0;
  for (int i = 0; i < 6; ++i) {
    const auto key = face_key(h, i);
    if (on[i])
      front.erase(key);
    else
      front.insert(key);
  }
  return on;
}

/// One hex made in order from a front: its pattern (HexStats::pattern index, 8 = none), the
/// number of its faces on the front and the front size after it.
struct PatternStep {
  int pattern = 8;             ///< HexStats::pattern index (8: no face on the front)
  int front_faces = 0;         ///< faces of the hex on the front when made
  std::size_t front_size = 0;  ///< front faces after the hex
};

/// Patterns of `hexes` made one after the other from the front `faces` (faces toggled in and
/// out of the front set as in the sweeps).
inline std::vector<PatternStep> label_patterns(const std::vector<Quad>& faces,
                                               const std::vector<Hex>& hexes) {
  std::unordered_set<std::array<Index, 4>, FaceHash> front;
  for (const Quad& q : faces) front.insert(quad_key(q));
  std::vector<PatternStep> out;
  out.reserve(hexes.size());
  for (const Hex& h : hexes) {
    const std::array<bool, 6> on = toggle_faces(front, h);
    PatternStep s;
    s.pattern = pattern_index(on);
    s.front_faces = int(std::count(on.begin(), on.end(), true));
    s.front_size = front.size();
    out.push_back(s);
  }
  return out;
}

}  // namespace ila::front3d
