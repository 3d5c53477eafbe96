// 3-D front construction: adjacency through sorted edge keys (deterministic), shells by flood
// fill, dihedral angles from the outward normals, local information by rings (section 3.2).
#include "front3d/front.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>

namespace ila::front3d {

namespace {

/// Interior dihedral angle (degrees) between faces f and g across their common edge: 180 minus
/// the angle between the outward normals when g bends towards the inside (convex edge), 180 plus
/// it when g bends outwards (re-entrant edge).
double dihedral_angle(const Front& fr, Index f, Index g) {
  return dihedral_between(fr.normal[f], fr.centroid[f], fr.normal[g], fr.centroid[g]);
}

}  // namespace

double dihedral_between(Vec3 n1, Vec3 c1, Vec3 n2, Vec3 c2) {
  const double c = std::clamp(dot(n1, n2), -1.0, 1.0);
  const double between = std::acos(c) * 180.0 / M_PI;
  const bool convex = dot(n1, c2 - c1) <= 0;
  return convex ? 180.0 - between : 180.0 + between;
}

Front build_front(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads) {
  Front fr;
  fr.nodes = nodes;
  fr.faces = quads;
  const std::size_t n = quads.size();
  fr.neighbour.assign(n, {kNone, kNone, kNone, kNone});
  fr.neighbour_edge.assign(n, {-1, -1, -1, -1});
  fr.dihedral.assign(n, {180, 180, 180, 180});
  fr.area.resize(n);
  fr.normal.resize(n);
  fr.centroid.resize(n);
  for (std::size_t f = 0; f < n; ++f) {
    const Quad& q = quads[f];
    const Vec3 d = cross(nodes[q[2]] - nodes[q[0]], nodes[q[3]] - nodes[q[1]]);
    const double len = norm(d);
    fr.area[f] = 0.5 * len;
    fr.normal[f] = len > 0 ? (1.0 / len) * d : Vec3{};
    fr.centroid[f] = 0.25 * (nodes[q[0]] + nodes[q[1]] + nodes[q[2]] + nodes[q[3]]);
  }
  // (edge key, face, local edge), sorted: the faces of one edge are consecutive.
  std::vector<std::tuple<std::uint64_t, Index, int>> e;
  e.reserve(4 * n);
  for (std::size_t f = 0; f < n; ++f)
    for (int i = 0; i < 4; ++i)
      e.emplace_back(undirected_edge(quads[f][kQuadEdges[i][0]], quads[f][kQuadEdges[i][1]]),
                     Index(f), i);
  std::sort(e.begin(), e.end());
  for (std::size_t i = 0; i + 1 < e.size(); ++i) {
    if (std::get<0>(e[i]) != std::get<0>(e[i + 1])) continue;
    if (i + 2 < e.size() && std::get<0>(e[i + 2]) == std::get<0>(e[i])) continue;  // > 2 faces
    if (i > 0 && std::get<0>(e[i - 1]) == std::get<0>(e[i])) continue;
    const auto [k, f, a] = e[i];
    const auto [k2, g, b] = e[i + 1];
    fr.neighbour[f][a] = g;
    fr.neighbour_edge[f][a] = b;
    fr.neighbour[g][b] = f;
    fr.neighbour_edge[g][b] = a;
  }
  for (std::size_t f = 0; f < n; ++f)
    for (int i = 0; i < 4; ++i)
      if (fr.neighbour[f][i] != kNone)
        fr.dihedral[f][i] = dihedral_angle(fr, Index(f), fr.neighbour[f][i]);
  // Shells: flood fill through edges.
  fr.shell.assign(n, -1);
  std::vector<Index> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (fr.shell[s] >= 0) continue;
    fr.shell[s] = fr.shells;
    stack.assign(1, Index(s));
    while (!stack.empty()) {
      const Index f = stack.back();
      stack.pop_back();
      for (Index g : fr.neighbour[f])
        if (g != kNone && fr.shell[g] < 0) {
          fr.shell[g] = fr.shells;
          stack.push_back(g);
        }
    }
    ++fr.shells;
  }
  return fr;
}

LocalInfo local_info(const Front& front, Index f, int rings) {
  LocalInfo info;
  info.face = f;
  std::vector<char> seen(front.faces.size(), 0);
  info.faces.push_back(f);
  seen[f] = 1;
  std::size_t begin = 0;
  for (int r = 0; r < rings; ++r) {
    const std::size_t end = info.faces.size();
    for (std::size_t k = begin; k < end; ++k)
      for (Index g : front.neighbour[info.faces[k]])
        if (g != kNone && !seen[g]) {
          seen[g] = 1;
          info.faces.push_back(g);
        }
    begin = end;
  }
  for (Index g : info.faces) {
    info.sizes.push_back(std::sqrt(front.area[g]));
    for (int i = 0; i < 4; ++i) {
      const Index h = front.neighbour[g][i];
      if (h != kNone && seen[h] && g < h) info.angles.push_back(front.dihedral[g][i]);
    }
  }
  for (int i = 0; i < 4; ++i) {
    info.categories.push_back(front.category(f, i));
    info.smallest_angle = std::min(info.smallest_angle, front.dihedral[f][i]);
  }
  return info;
}

std::vector<Index> shell_faces(const Front& front, int s) {
  std::vector<Index> out;
  for (std::size_t f = 0; f < front.faces.size(); ++f)
    if (front.shell[f] == s) out.push_back(Index(f));
  return out;
}

}  // namespace ila::front3d
