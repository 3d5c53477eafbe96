// Abaqus input deck (.inp), write only: CPS4 (planar), S4 (surface) or C3D8 (volume) elements,
// one *ELSET per domain tag, and per boundary tag a *NSET plus an element-face *SURFACE.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <set>

#include "io/format_detail.hpp"

namespace ila::io {

namespace {

/// Abaqus-safe set name: letters, digits and '_', starting with a letter.
std::string set_name(const Mesh& m, int dim, int tag, const char* fallback) {
  auto it = m.names.find({dim, tag});
  std::string s = it == m.names.end() ? "" : it->second;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  if (s.empty()) s = fmt::format("{}{}{}", fallback, tag < 0 ? "M" : "", std::abs(tag));
  if (!std::isalpha(static_cast<unsigned char>(s[0]))) s = "S_" + s;
  return s;
}

/// Write numbers 16 per line (Abaqus data lines are limited in length).
void id_lines(std::string& out, const std::vector<std::size_t>& ids) {
  auto o = std::back_inserter(out);
  for (std::size_t i = 0; i < ids.size(); ++i)
    fmt::format_to(o, "{}{}", ids[i], (i + 1) % 16 == 0 || i + 1 == ids.size() ? "\n" : ", ");
}

/// Faces of C3D8 (S1..S6) and edges of CPS4 (S1..S4) in Abaqus numbering (0-based nodes).
constexpr int kHexFaces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                                 {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
constexpr int kQuadEdges[4][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};

/// For each boundary element (nodes `b`), the domain element and side it lies on, if any.
template <class Domain, class Boundary>
std::vector<std::pair<Index, int>> sides(const Domain& dom, const Boundary& bnd, std::size_t nnodes,
                                         bool hex) {
  std::vector<std::vector<Index>> of(nnodes);
  for (std::size_t e = 0; e < dom.size(); ++e)
    for (Index v : dom[e]) of[v].push_back(static_cast<Index>(e));
  std::vector<std::pair<Index, int>> res(bnd.size(), {kNone, 0});
  for (std::size_t i = 0; i < bnd.size(); ++i) {
    std::vector<Index> want(bnd[i].begin(), bnd[i].end());
    std::sort(want.begin(), want.end());
    for (Index e : of[bnd[i][0]]) {
      int nsides = hex ? 6 : 4;
      for (int s = 0; s < nsides; ++s) {
        std::vector<Index> have;
        for (int k = 0; k < (hex ? 4 : 2); ++k)
          have.push_back(dom[e][hex ? kHexFaces[s][k] : kQuadEdges[s][k]]);
        std::sort(have.begin(), have.end());
        if (have == want) res[i] = {e, s + 1};
      }
      if (res[i].first != kNone) break;
    }
  }
  return res;
}

template <class Domain, class Boundary>
void boundary_sets(const Mesh& m, const Domain& dom, const Boundary& bnd,
                   const std::vector<int>& tags, int dim, const char* fallback, bool hex,
                   std::string& out) {
  auto o = std::back_inserter(out);
  auto where = sides(dom, bnd, m.nodes.size(), hex);
  std::set<int> distinct(tags.begin(), tags.end());
  for (int t : distinct) {
    std::string name = set_name(m, dim, t, fallback);
    std::set<Index> nodes;
    std::map<int, std::vector<std::size_t>> by_side;
    for (std::size_t i = 0; i < bnd.size(); ++i) {
      if (tags[i] != t) continue;
      nodes.insert(bnd[i].begin(), bnd[i].end());
      if (where[i].first != kNone)
        by_side[where[i].second].push_back(static_cast<std::size_t>(where[i].first) + 1);
    }
    fmt::format_to(o, "*NSET, NSET=N_{}\n", name);
    std::vector<std::size_t> ids;
    for (Index v : nodes) ids.push_back(static_cast<std::size_t>(v) + 1);
    id_lines(out, ids);
    if (by_side.empty()) continue;
    for (auto& [s, elems] : by_side) {
      std::sort(elems.begin(), elems.end());
      fmt::format_to(o, "*ELSET, ELSET=E_{}_S{}\n", name, s);
      id_lines(out, elems);
    }
    fmt::format_to(o, "*SURFACE, NAME=SURF_{}, TYPE=ELEMENT\n", name);
    for (auto& [s, elems] : by_side) fmt::format_to(o, "E_{}_S{}, S{}\n", name, s, s);
  }
}

template <class Block>
void elements(const Mesh& m, const Block& block, const std::vector<int>& tags, int dim,
              const char* type, const char* fallback, std::string& out) {
  auto o = std::back_inserter(out);
  fmt::format_to(o, "*ELEMENT, TYPE={}, ELSET=ALL\n", type);
  for (std::size_t e = 0; e < block.size(); ++e) {
    fmt::format_to(o, "{}", e + 1);
    for (Index v : block[e]) fmt::format_to(o, ", {}", v + 1);
    out += '\n';
  }
  std::set<int> distinct(tags.begin(), tags.end());
  for (int t : distinct) {
    fmt::format_to(o, "*ELSET, ELSET={}\n", set_name(m, dim, t, fallback));
    std::vector<std::size_t> ids;
    for (std::size_t e = 0; e < block.size(); ++e)
      if (tags[e] == t) ids.push_back(e + 1);
    id_lines(out, ids);
  }
}

}  // namespace

std::string write_inp(const Mesh& m) {
  std::string out = "*HEADING\nilamesh mesh\n*NODE\n";
  auto o = std::back_inserter(out);
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    const Vec3& p = m.nodes[v];
    fmt::format_to(o, "{}, {}, {}, {}\n", v + 1, format_real(p.x), format_real(p.y),
                   format_real(p.z));
  }
  if (m.kind == MeshKind::Volume) {
    elements(m, m.hexes, m.hex_tags, 3, "C3D8", "VOLUME_", out);
    boundary_sets(m, m.hexes, m.quads, m.quad_tags, 2, "BOUNDARY_", true, out);
  } else {
    elements(m, m.quads, m.quad_tags, 2, m.kind == MeshKind::Planar ? "CPS4" : "S4", "SURFACE_",
             out);
    if (m.kind == MeshKind::Planar)
      boundary_sets(m, m.quads, m.segs, m.seg_tags, 1, "CURVE_", false, out);
  }
  return out;
}

}  // namespace ila::io
