// Orientation rules applied before every write: planar quads counter-clockwise from +z, boundary
// segments with the domain on their left, hexes with positive volume, boundary quads of volumes
// facing away from their hex, quad surfaces consistently oriented with outward normals.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "geometry/point_inside.hpp"
#include "io/format_detail.hpp"

namespace ila::io {

namespace {

/// node -> elements incidence in compressed rows.
struct Incidence {
  std::vector<Index> start;  ///< row i is list[start[i], start[i+1])
  std::vector<Index> list;   ///< element indices

  template <class Block>
  Incidence(const Block& block, std::size_t nodes) : start(nodes + 1, 0) {
    for (const auto& e : block)
      for (Index v : e) ++start[v + 1];
    for (std::size_t i = 0; i < nodes; ++i) start[i + 1] += start[i];
    list.resize(static_cast<std::size_t>(start.back()));
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < block.size(); ++e)
      for (Index v : block[e]) list[fill[v]++] = static_cast<Index>(e);
  }
};

void flip(Quad& q) {
  std::swap(q[1], q[3]);
}

/// Position of the directed edge a->b in q: +1 when q runs a->b, -1 when b->a, 0 when absent.
int edge_sense(const Quad& q, Index a, Index b) {
  for (int i = 0; i < 4; ++i) {
    if (q[i] == a && q[(i + 1) % 4] == b) return 1;
    if (q[i] == b && q[(i + 1) % 4] == a) return -1;
  }
  return 0;
}

/// Surface quads: one orientation per connected component (flood fill across edges used by exactly
/// two quads), then every closed component turned so that it faces away from the solid: a
/// positive volume, or a negative one for a cavity (inside an odd number of others).
void orient_surface(Mesh& m) {
  std::map<std::pair<Index, Index>, std::vector<Index>> edges;
  for (std::size_t e = 0; e < m.quads.size(); ++e)
    for (int i = 0; i < 4; ++i) {
      Index a = m.quads[e][i], b = m.quads[e][(i + 1) % 4];
      edges[{std::min(a, b), std::max(a, b)}].push_back(static_cast<Index>(e));
    }
  std::vector<int> component(m.quads.size(), -1);
  std::vector<bool> closed;
  for (std::size_t seed = 0; seed < m.quads.size(); ++seed) {
    if (component[seed] >= 0) continue;
    int c = static_cast<int>(closed.size());
    closed.push_back(true);
    std::vector<Index> stack = {static_cast<Index>(seed)};
    component[seed] = c;
    while (!stack.empty()) {
      Index e = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        Index a = m.quads[e][i], b = m.quads[e][(i + 1) % 4];
        const auto& users = edges[{std::min(a, b), std::max(a, b)}];
        if (users.size() != 2) {
          closed[c] = false;
          continue;
        }
        Index n = users[0] == e ? users[1] : users[0];
        if (component[n] >= 0) continue;
        // A consistent neighbour runs the shared edge the other way.
        if (edge_sense(m.quads[n], a, b) == 1) flip(m.quads[n]);
        component[n] = c;
        stack.push_back(n);
      }
    }
  }
  std::vector<double> volume(closed.size(), 0.0);
  for (std::size_t e = 0; e < m.quads.size(); ++e) {
    const Quad& q = m.quads[e];
    const Vec3 &p0 = m.nodes[q[0]], &p1 = m.nodes[q[1]], &p2 = m.nodes[q[2]], &p3 = m.nodes[q[3]];
    volume[component[e]] += (dot(p0, cross(p1, p2)) + dot(p0, cross(p2, p3))) / 6.0;
  }
  // A closed component inside an odd number of others bounds a cavity: its normals point into
  // the cavity, away from the solid, so it encloses a negative volume (a revolved holed profile,
  // a box with a cavity). The others enclose a positive one.
  std::vector<std::vector<Quad>> shells;  // the closed components' quads
  std::vector<int> shell_of(closed.size(), -1);
  for (std::size_t c = 0; c < closed.size(); ++c)
    if (closed[c]) {
      shell_of[c] = int(shells.size());
      shells.emplace_back();
    }
  for (std::size_t e = 0; e < m.quads.size(); ++e)
    if (closed[component[e]]) shells[std::size_t(shell_of[component[e]])].push_back(m.quads[e]);
  const std::vector<int> depth = geom::nesting_depths(m.nodes, shells);
  for (std::size_t e = 0; e < m.quads.size(); ++e) {
    const std::size_t c = std::size_t(component[e]);
    if (closed[c] && (volume[c] < 0) == (depth[std::size_t(shell_of[c])] % 2 == 0))
      flip(m.quads[e]);
  }
}

/// Boundary segments run with the quad they bound on their left (the quad's own direction).
void orient_segments(Mesh& m) {
  Incidence in(m.quads, m.nodes.size());
  for (Seg& s : m.segs)
    for (Index k = in.start[s[0]]; k < in.start[s[0] + 1]; ++k) {
      int sense = edge_sense(m.quads[in.list[k]], s[0], s[1]);
      if (sense == 0) continue;
      if (sense < 0) std::swap(s[0], s[1]);
      break;
    }
}

/// Boundary quads of a volume face away from the hex whose face they are.
void orient_boundary_quads(Mesh& m) {
  Incidence in(m.hexes, m.nodes.size());
  for (Quad& q : m.quads)
    for (Index k = in.start[q[0]]; k < in.start[q[0] + 1]; ++k) {
      const Hex& h = m.hexes[in.list[k]];
      if (!std::all_of(q.begin(), q.end(),
                       [&](Index v) { return std::find(h.begin(), h.end(), v) != h.end(); }))
        continue;
      Vec3 hc, qc;
      for (Index v : h) hc = hc + 0.125 * m.nodes[v];
      for (Index v : q) qc = qc + 0.25 * m.nodes[v];
      Vec3 n = cross(m.nodes[q[2]] - m.nodes[q[0]], m.nodes[q[3]] - m.nodes[q[1]]);
      if (dot(n, qc - hc) < 0) flip(q);
      break;
    }
}

}  // namespace

double hex_volume(const Mesh& m, const Hex& h) {
  static constexpr int kRef[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                     {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double vol = 0;
  for (double u : g)
    for (double v : g)
      for (double w : g) {
        const double p[3] = {u, v, w};
        Vec3 d[3];
        for (int axis = 0; axis < 3; ++axis)
          for (int a = 0; a < 8; ++a) {
            double s = 1;
            for (int k = 0; k < 3; ++k) {
              double t = kRef[a][k];
              s *= k == axis ? 2 * t - 1 : t * p[k] + (1 - t) * (1 - p[k]);
            }
            d[axis] = d[axis] + s * m.nodes[h[a]];
          }
        vol += dot(d[0], cross(d[1], d[2])) / 8.0;  // 2x2x2 Gauss: exact for trilinear maps
      }
  return vol;
}

bool is_oriented(const Mesh& m) {
  if (m.kind != MeshKind::Planar || m.seg_tags.size() != m.segs.size() ||
      m.quad_tags.size() != m.quads.size() || m.hex_tags.size() != m.hexes.size())
    return false;
  for (const Quad& q : m.quads) {
    double a = 0;
    for (int i = 0; i < 4; ++i) a += cross(xy(m.nodes[q[i]]), xy(m.nodes[q[(i + 1) % 4]]));
    if (a < 0) return false;
  }
  // As orient_segments: the first quad at s[0] that has the edge decides.
  Incidence in(m.quads, m.nodes.size());
  for (const Seg& s : m.segs)
    for (Index k = in.start[s[0]]; k < in.start[s[0] + 1]; ++k) {
      const int sense = edge_sense(m.quads[in.list[k]], s[0], s[1]);
      if (sense == 0) continue;
      if (sense < 0) return false;
      break;
    }
  return true;
}

Mesh oriented(const Mesh& in) {
  Mesh m = in;
  m.normalise_tags();
  switch (m.kind) {
    case MeshKind::Planar:
      for (Quad& q : m.quads) {
        double a = 0;
        for (int i = 0; i < 4; ++i) a += cross(xy(m.nodes[q[i]]), xy(m.nodes[q[(i + 1) % 4]]));
        if (a < 0) flip(q);
      }
      orient_segments(m);
      break;
    case MeshKind::Surface:
      orient_surface(m);
      break;
    case MeshKind::Volume:
      for (Hex& h : m.hexes)
        if (hex_volume(m, h) < 0) h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
      orient_boundary_quads(m);
      break;
  }
  return m;
}

}  // namespace ila::io
