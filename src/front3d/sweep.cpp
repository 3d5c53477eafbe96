// Sweep detection (see sweep.hpp): column walks across the side faces of a prismatic front, and
// the face-by-face topological match of a source face set onto a target face set.
#include "front3d/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace ila::front3d {

namespace {

/// A directed edge a -> b as one integer key.
std::uint64_t directed(Index a, Index b) {
  return (std::uint64_t{static_cast<std::uint32_t>(a)} << 32) | static_cast<std::uint32_t>(b);
}

/// Matching of source faces onto target faces: face f = (p0 p1 p2 p3), seen from outside,
/// corresponds to a target face with the images in reversed cyclic order (both face away from
/// the volume between them).
class Matcher {
 public:
  Matcher(const Front& fr, const std::vector<char>& in_source, const std::vector<Index>& target)
      : fr_(fr),
        in_source_(in_source),
        preimage_(fr.nodes.size(), kNone),
        match_(fr.faces.size(), kNone),
        image(fr.nodes.size(), kNone) {
    for (Index g : target)
      for (int j = 0; j < 4; ++j)
        edge_[directed(fr.faces[g][j], fr.faces[g][(j + 1) % 4])] = {g, j};
    taken_.assign(fr.faces.size(), 0);
  }
  /// Set image(a) = b, false when it contradicts what is known.
  bool map(Index a, Index b) {
    if (image[a] == kNone && preimage_[b] == kNone) {
      image[a] = b;
      preimage_[b] = a;
      return true;
    }
    return image[a] == b && preimage_[b] == a;
  }
  /// Target face and local edge holding the directed edge a -> b, or {kNone, -1}.
  std::pair<Index, int> find(Index a, Index b) const {
    auto it = edge_.find(directed(a, b));
    return it == edge_.end() ? std::pair<Index, int>{kNone, -1} : it->second;
  }
  /// Match source face f with target face k so that f[(i + t) % 4] -> k[(j - t) mod 4].
  bool assign(Index f, int i, Index k, int j) {
    if (match_[f] != kNone) return match_[f] == k;
    if (taken_[k]) return false;
    for (int t = 0; t < 4; ++t)
      if (!map(fr_.faces[f][(i + t) % 4], fr_.faces[k][((j - t) % 4 + 4) % 4])) return false;
    match_[f] = k;
    taken_[k] = 1;
    queue_.push_back(f);
    return true;
  }
  /// Spread the match from the queued faces across their edges inside the source set.
  bool propagate(std::string* why) {
    while (!queue_.empty()) {
      const Index f = queue_.back();
      queue_.pop_back();
      for (int i = 0; i < 4; ++i) {
        const Index h = fr_.neighbour[f][i];
        if (h == kNone || !in_source_[h] || match_[h] != kNone) continue;
        const int e = fr_.neighbour_edge[f][i];
        const Index b = fr_.faces[h][e], a = fr_.faces[h][(e + 1) % 4];
        const auto [k, j] = find(image[a], image[b]);
        if (k == kNone || !assign(h, e, k, (j + 1) % 4)) {
          *why = fmt::format("source face {} has no matching target face", h);
          return false;
        }
      }
    }
    return true;
  }
  /// Source faces with a match.
  std::size_t matched() const {
    return std::size_t(
        std::count_if(match_.begin(), match_.end(), [](Index m) { return m != kNone; }));
  }

 private:
  const Front& fr_;                                                ///< the front matched on
  const std::vector<char>& in_source_;                             ///< per face: in the source
  std::unordered_map<std::uint64_t, std::pair<Index, int>> edge_;  ///< target directed edges
  std::vector<char> taken_;      ///< per face: a target face already matched
  std::vector<Index> preimage_;  ///< per node: the source node mapped onto it (or kNone)
  std::vector<Index> match_;     ///< per source face: its target face (or kNone)
  std::vector<Index> queue_;     ///< matched source faces whose neighbours are still to do

 public:
  std::vector<Index> image;  ///< per node: its image on the target (kNone: not mapped yet)
};

/// Mean direction and distance from source nodes to their images.
void finish_plan(const Front& fr, SweepPlan& plan) {
  Vec3 sum{};
  double dist = 0;
  std::size_t n = 0;
  for (std::size_t v = 0; v < plan.image.size(); ++v)
    if (plan.image[v] != kNone) {
      const Vec3 d = fr.nodes[plan.image[v]] - fr.nodes[v];
      sum = sum + d;
      dist += norm(d);
      ++n;
    }
  const double len = norm(sum);
  plan.direction = len > 0 ? (1.0 / len) * sum : Vec3{};
  plan.mean_distance = n ? dist / double(n) : 0;
}

/// Largest bend (degrees from flat) a side column follows: a C2 edge (155-200 degrees) is one,
/// and so is the edge between two slices of a revolution in slices of up to 30 degrees (150 on
/// its convex walls, 210 on the walls facing the axis). Beyond it the column has reached the
/// target cap, which meets the sides at about 90 degrees in a sweep.
constexpr double kMaxColumnBend = 40;

/// Try the faces of patch `patch` as the source cap of a prismatic sweep.
SweepSearch try_source(const Front& fr, const std::vector<int>& patch_of, int patch) {
  SweepSearch out;
  const std::size_t nf = fr.faces.size();
  std::vector<char> in_source(nf, 0), visited(nf, 0);
  SweepPlan plan;
  for (std::size_t f = 0; f < nf; ++f)
    if (patch_of[f] == patch) {
      in_source[f] = 1;
      plan.source.push_back(Index(f));
    }
  plan.column.assign(fr.nodes.size(), {});
  int layers = -1;
  // Column walks: from each boundary edge of the source, across side faces, until an edge that
  // is not nearly flat (the side meets the target cap there).
  std::vector<std::pair<Index, Index>> tops;  // target boundary edges reached (a', b')
  for (Index f : plan.source)
    for (int i = 0; i < 4; ++i) {
      Index g = fr.neighbour[f][i];
      int e = fr.neighbour_edge[f][i];
      if (g == kNone || in_source[g]) continue;
      std::vector<Index> ca{fr.faces[f][i]}, cb{fr.faces[f][(i + 1) % 4]};
      for (std::size_t steps = 0;; ++steps) {
        if (in_source[g] || visited[g] || steps > nf) {
          out.reason = fmt::format("side column from source face {} is not a strip", f);
          return out;
        }
        visited[g] = 1;
        // g holds the edge as (b, a) at e; the opposite edge (e + 2) carries (a', b').
        if (fr.faces[g][e] != cb.back() || fr.faces[g][(e + 1) % 4] != ca.back()) {
          out.reason = "inconsistent orientation along a side column";
          return out;
        }
        ca.push_back(fr.faces[g][(e + 2) % 4]);
        cb.push_back(fr.faces[g][(e + 3) % 4]);
        const int up = (e + 2) % 4;
        const Index next = fr.neighbour[g][up];
        if (next == kNone) {
          out.reason = "open side column";
          return out;
        }
        if (std::abs(fr.dihedral[g][up] - 180) > kMaxColumnBend) break;  // the target cap
        e = fr.neighbour_edge[g][up];
        g = next;
      }
      const int l = int(ca.size()) - 1;
      if (layers >= 0 && l != layers) {
        out.reason = fmt::format("side columns have {} and {} layers", layers, l);
        return out;
      }
      layers = l;
      for (const auto* c : {&ca, &cb}) {
        auto& col = plan.column[c->front()];
        if (col.empty())
          col = *c;
        else if (col != *c) {
          out.reason = "neighbouring side columns do not share their nodes";
          return out;
        }
      }
      tops.emplace_back(ca.back(), cb.back());
    }
  if (layers < 1) {
    out.reason = "the patch has no boundary (a closed patch cannot be a cap)";
    return out;
  }
  for (std::size_t f = 0; f < nf; ++f)
    if (!in_source[f] && !visited[f]) plan.target.push_back(Index(f));
  if (plan.target.size() != plan.source.size()) {
    out.reason = fmt::format("source cap has {} faces, the rest of the surface {}",
                             plan.source.size(), plan.target.size());
    out.mismatch = !plan.target.empty();
    return out;
  }
  Matcher m(fr, in_source, plan.target);
  for (std::size_t v = 0; v < plan.column.size(); ++v)
    if (!plan.column[v].empty() && !m.map(Index(v), plan.column[v].back())) {
      out.reason = "side columns meet the target cap inconsistently";
      return out;
    }
  // Start from the source faces along the boundary: their boundary edge's image is a target
  // edge, reversed.
  for (Index f : plan.source)
    for (int i = 0; i < 4; ++i) {
      const Index g = fr.neighbour[f][i];
      if (g == kNone || in_source[g]) continue;
      const Index a = fr.faces[f][i], b = fr.faces[f][(i + 1) % 4];
      const auto [k, j] = m.find(m.image[b], m.image[a]);
      if (k == kNone || !m.assign(f, i, k, (j + 1) % 4)) {
        out.reason = fmt::format("target cap does not match the source cap at source face {}", f);
        out.mismatch = true;
        return out;
      }
    }
  std::string why;
  if (!m.propagate(&why) || m.matched() != plan.source.size()) {
    out.reason = "target cap mesh does not match the source cap's topology (" +
                 (why.empty() ? std::string("unmatched faces") : why) + ")";
    out.mismatch = true;
    return out;
  }
  plan.image = m.image;
  plan.layers = layers;
  finish_plan(fr, plan);
  out.plan = std::move(plan);
  return out;
}

}  // namespace

std::vector<int> flat_patches(const Front& fr, int* count) {
  std::vector<int> patch(fr.faces.size(), -1);
  int n = 0;
  std::vector<Index> stack;
  for (std::size_t s = 0; s < fr.faces.size(); ++s) {
    if (patch[s] >= 0) continue;
    patch[s] = n;
    stack.assign(1, Index(s));
    while (!stack.empty()) {
      const Index f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        const Index g = fr.neighbour[f][i];
        if (g != kNone && patch[g] < 0 && fr.category(f, i) == Category::C2) {
          patch[g] = n;
          stack.push_back(g);
        }
      }
    }
    ++n;
  }
  if (count) *count = n;
  return patch;
}

SweepSearch find_prismatic_sweep(const Front& fr, int max_tries, Index first) {
  int n = 0;
  const std::vector<int> patch = flat_patches(fr, &n);
  std::vector<double> area(static_cast<std::size_t>(n), 0);
  for (std::size_t f = 0; f < fr.faces.size(); ++f) area[patch[f]] += fr.area[f];
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] > area[b]; });
  if (first != kNone && std::size_t(first) < patch.size()) {
    const auto at = std::find(order.begin(), order.end(), patch[first]);
    std::rotate(order.begin(), at, at + 1);  // the hinted patch first, the rest in order
  }
  SweepSearch best;
  best.reason = "no flat patch to start from";
  SweepSearch found;
  for (int k = 0; k < std::min(n, max_tries); ++k) {
    SweepSearch s = try_source(fr, patch, order[k]);
    if (s.plan) {
      // The reverse of a sweep already found makes the same hexes: skip it.
      bool reverse = found.plan && found.plan->target == s.plan->source;
      for (const SweepPlan& a : found.alternatives) reverse = reverse || a.target == s.plan->source;
      if (reverse) continue;
      if (!found.plan)
        found.plan = std::move(s.plan);
      else
        found.alternatives.push_back(std::move(*s.plan));
      continue;
    }
    if (k == 0 || (s.mismatch && !best.mismatch)) best = s;
  }
  return found.plan ? found : best;
}

SweepSearch find_two_shell_sweep(const Front& fr, int inner) {
  SweepSearch out;
  SweepPlan plan;
  plan.two_shell = true;
  plan.column.assign(fr.nodes.size(), {});
  std::vector<char> in_source(fr.faces.size(), 0);
  for (std::size_t f = 0; f < fr.faces.size(); ++f)
    (fr.shell[f] == inner ? plan.source : plan.target).push_back(Index(f));
  for (Index f : plan.source) in_source[f] = 1;
  if (plan.source.size() != plan.target.size()) {
    out.reason = fmt::format("inner shell has {} quads, outer shell {}", plan.source.size(),
                             plan.target.size());
    return out;
  }
  // Seed: the first inner face against the outer faces most likely to be its offset: nearest in
  // coordinates normalised to each shell's bounding box (offset and scaled shells agree there),
  // with opposite normals (the inner face faces the cavity); 4 rotations each. Of the complete
  // matches the one with the smallest sum of squared node distances wins.
  auto box_of = [&](const std::vector<Index>& faces) {
    std::pair<Vec3, Vec3> b{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    for (Index f : faces)
      for (Index v : fr.faces[f]) {
        const Vec3 p = fr.nodes[v];
        b.first = {std::min(b.first.x, p.x), std::min(b.first.y, p.y), std::min(b.first.z, p.z)};
        b.second = {std::max(b.second.x, p.x), std::max(b.second.y, p.y),
                    std::max(b.second.z, p.z)};
      }
    return b;
  };
  const auto bin = box_of(plan.source), bout = box_of(plan.target);
  auto normalised = [](Vec3 p, const std::pair<Vec3, Vec3>& b) {
    const Vec3 e = b.second - b.first;
    return Vec3{(p.x - b.first.x) / std::max(e.x, 1e-300),
                (p.y - b.first.y) / std::max(e.y, 1e-300),
                (p.z - b.first.z) / std::max(e.z, 1e-300)};
  };
  const Index f0 = plan.source.front();
  const Vec3 p0 = normalised(fr.centroid[f0], bin);
  std::vector<Index> cand = plan.target;
  std::vector<double> score(fr.faces.size(), 0);
  for (Index g : cand)
    score[g] =
        norm(normalised(fr.centroid[g], bout) - p0) + 0.5 * (1 + dot(fr.normal[g], fr.normal[f0]));
  std::stable_sort(cand.begin(), cand.end(), [&](Index a, Index b) { return score[a] < score[b]; });
  // Also the outer faces in the same direction from their shell's centre as the first inner face
  // from its own: where one shell is the central projection of the other (a cube in a sphere),
  // the box coordinates of the two disagree by up to a third near the cube's corners.
  std::vector<Index> ray = plan.target;
  {
    const Vec3 cin = 0.5 * (bin.first + bin.second), cout = 0.5 * (bout.first + bout.second);
    const Vec3 d0 = fr.centroid[f0] - cin;
    for (Index g : ray) {
      const Vec3 d = fr.centroid[g] - cout;
      score[g] = -dot(d, d0) / (norm(d) * norm(d0) + 1e-300);
    }
    std::stable_sort(ray.begin(), ray.end(), [&](Index a, Index b) { return score[a] < score[b]; });
  }
  cand.resize(std::min<std::size_t>(cand.size(), 16));
  for (std::size_t k = 0; k < std::min<std::size_t>(ray.size(), 8); ++k)
    if (std::find(cand.begin(), cand.end(), ray[k]) == cand.end()) cand.push_back(ray[k]);
  double best = INFINITY;
  for (Index g : cand)
    for (int r = 0; r < 4; ++r) {
      Matcher m(fr, in_source, plan.target);
      std::string why;
      if (!m.assign(f0, 0, g, r) || !m.propagate(&why) || m.matched() != plan.source.size())
        continue;
      double d2 = 0;
      for (std::size_t v = 0; v < m.image.size(); ++v)
        if (m.image[v] != kNone) {
          const Vec3 d = fr.nodes[m.image[v]] - fr.nodes[v];
          d2 += dot(d, d);
        }
      if (d2 < best) {
        best = d2;
        plan.image = m.image;
      }
    }
  if (plan.image.empty()) {
    out.reason = "inner and outer shells do not have the same quad topology";
    out.mismatch = true;
    return out;
  }
  finish_plan(fr, plan);
  out.plan = std::move(plan);
  return out;
}

std::string direction_name(Vec3 d) {
  const char* axes[3] = {"x", "y", "z"};
  const double c[3] = {d.x, d.y, d.z};
  for (int a = 0; a < 3; ++a)
    if (std::fabs(c[a]) >= std::cos(M_PI / 180)) return std::string(c[a] > 0 ? "+" : "-") + axes[a];
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", d.x, d.y, d.z);
}

}  // namespace ila::front3d
