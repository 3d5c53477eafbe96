// Gmsh MSH writer, ASCII 4.1 and 2.2. Every distinct (dimension, tag) becomes one geometric entity;
// tags become physical groups so that Gmsh and meshio read the groups back.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <set>

#include "io/format_detail.hpp"

namespace ila::io {

namespace {

/// One geometric entity of the written file: all elements of one dimension with one tag.
struct Entity {
  int dim = 0;               ///< 1 curve, 2 surface, 3 volume (0: point holding stray nodes)
  int id = 0;                ///< entity tag in the file (1.. per dimension)
  int tag = 0;               ///< the Mesh tag (physical group)
  Vec3 lo, hi;               ///< bounding box of its nodes
  bool box_set = false;      ///< lo/hi hold a point
  std::vector<Index> elems;  ///< element indices in its block, in mesh order
  std::vector<Index> nodes;  ///< nodes classified on it, ascending
};

/// Entities and the classification of nodes and elements onto them.
struct Layout {
  std::vector<Entity> entities;     ///< ordered by dimension then tag
  bool physical = false;            ///< some tag is non-zero: write physical groups
  std::vector<int> elem_entity[3];  ///< per block, index into entities
};

template <class Block>
void group(const Block& block, const std::vector<int>& tags, int dim, Layout& L,
           std::vector<int>& of) {
  std::set<int> distinct(tags.begin(), tags.end());
  std::map<int, int> index;
  int id = 1;
  for (int t : distinct) {
    index[t] = static_cast<int>(L.entities.size());
    Entity e;
    e.dim = dim;
    e.id = id++;
    e.tag = t;
    L.entities.push_back(e);
  }
  of.resize(block.size());
  for (std::size_t i = 0; i < block.size(); ++i) {
    of[i] = index[tags[i]];
    L.entities[static_cast<std::size_t>(of[i])].elems.push_back(static_cast<Index>(i));
  }
}

Layout layout(const Mesh& m) {
  Layout L;
  group(m.segs, m.seg_tags, 1, L, L.elem_entity[0]);
  group(m.quads, m.quad_tags, 2, L, L.elem_entity[1]);
  group(m.hexes, m.hex_tags, 3, L, L.elem_entity[2]);
  for (const auto* t : {&m.seg_tags, &m.quad_tags, &m.hex_tags})
    L.physical = L.physical || std::any_of(t->begin(), t->end(), [](int v) { return v != 0; });
  if (L.entities.empty()) L.entities.push_back(Entity{0, 1, 0, {}, {}, false, {}, {}});
  // Each node goes to the highest-dimensional entity that first uses it; strays to the last.
  std::vector<int> owner(m.nodes.size(), -1);
  auto claim = [&](const auto& block, const std::vector<int>& of) {
    for (std::size_t i = 0; i < block.size(); ++i)
      for (Index v : block[i])
        if (owner[v] < 0) owner[v] = of[i];
  };
  claim(m.hexes, L.elem_entity[2]);
  claim(m.quads, L.elem_entity[1]);
  claim(m.segs, L.elem_entity[0]);
  auto last = static_cast<int>(L.entities.size() - 1);
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    int e = owner[v] < 0 ? last : owner[v];
    L.entities[static_cast<std::size_t>(e)].nodes.push_back(static_cast<Index>(v));
  }
  auto grow = [&](Entity& e, Index v) {
    const Vec3& p = m.nodes[v];
    if (!e.box_set) {
      e.lo = e.hi = p;
      e.box_set = true;
    }
    e.lo = {std::min(e.lo.x, p.x), std::min(e.lo.y, p.y), std::min(e.lo.z, p.z)};
    e.hi = {std::max(e.hi.x, p.x), std::max(e.hi.y, p.y), std::max(e.hi.z, p.z)};
  };
  auto boxes = [&](const auto& block, const std::vector<int>& of) {
    for (std::size_t i = 0; i < block.size(); ++i)
      for (Index v : block[i]) grow(L.entities[static_cast<std::size_t>(of[i])], v);
  };
  boxes(m.segs, L.elem_entity[0]);
  boxes(m.quads, L.elem_entity[1]);
  boxes(m.hexes, L.elem_entity[2]);
  for (Entity& e : L.entities)
    for (Index v : e.nodes) grow(e, v);
  return L;
}

/// Quote-safe physical name.
std::string quoted(const std::string& name) {
  std::string s = name;
  std::replace(s.begin(), s.end(), '"', '\'');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return "\"" + s + "\"";
}

void physical_names(const Mesh& m, std::string& out) {
  std::size_t n = 0;
  for (const auto& [key, name] : m.names) n += key.first >= 0 && key.first <= 3;
  if (n == 0) return;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "$PhysicalNames\n{}\n", n);
  for (const auto& [key, name] : m.names)
    if (key.first >= 0 && key.first <= 3)
      fmt::format_to(o, "{} {} {}\n", key.first, key.second, quoted(name));
  out += "$EndPhysicalNames\n";
}

/// The text of a file being written: handed to the sink whenever it passes a chunk, so that a
/// large mesh is never held whole as text.
struct Spill {
  static constexpr std::size_t kChunk = std::size_t(1) << 20;  ///< bytes handed over at a time
  const ChunkSink& sink;                                       ///< where the text goes
  std::string out;                                             ///< text not yet handed over
  /// Hand the text over when it has grown past a chunk.
  void check() {
    if (out.size() >= kChunk) flush();
  }
  /// Hand all the text over.
  void flush() {
    sink(out);
    out.clear();
  }
};

/// Gmsh element type and first element tag of each block (tags run over segs, quads, hexes).
constexpr int kGmshType[3] = {1, 3, 5};

template <class F>
void each_block(const Mesh& m, F&& f) {
  f(0, m.segs);
  f(1, m.quads);
  f(2, m.hexes);
}

void write41(const Mesh& m, Spill& spill) {
  Layout L = layout(m);
  std::string& out = spill.out;
  out += "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  auto o = std::back_inserter(out);
  physical_names(m, out);
  std::size_t count[4] = {0, 0, 0, 0};
  for (const Entity& e : L.entities) ++count[e.dim];
  fmt::format_to(o, "$Entities\n{} {} {} {}\n", count[0], count[1], count[2], count[3]);
  for (const Entity& e : L.entities) {
    std::string phys = L.physical ? fmt::format("1 {}", e.tag) : "0";
    if (e.dim == 0) {
      fmt::format_to(o, "{} {} {} {} {}\n", e.id, format_real(e.lo.x), format_real(e.lo.y),
                     format_real(e.lo.z), phys);
      continue;
    }
    fmt::format_to(o, "{} {} {} {} {} {} {} {} 0\n", e.id, format_real(e.lo.x), format_real(e.lo.y),
                   format_real(e.lo.z), format_real(e.hi.x), format_real(e.hi.y),
                   format_real(e.hi.z), phys);
  }
  out += "$EndEntities\n";
  std::size_t blocks = 0;
  for (const Entity& e : L.entities) blocks += !e.nodes.empty();
  fmt::format_to(o, "$Nodes\n{} {} {} {}\n", blocks, m.nodes.size(), m.nodes.empty() ? 0 : 1,
                 m.nodes.size());
  for (const Entity& e : L.entities) {
    if (e.nodes.empty()) continue;
    fmt::format_to(o, "{} {} 0 {}\n", e.dim, e.id, e.nodes.size());
    for (Index v : e.nodes) {
      fmt::format_to(o, "{}\n", v + 1);
      spill.check();
    }
    for (Index v : e.nodes) {
      const Vec3& p = m.nodes[v];
      fmt::format_to(o, "{} {} {}\n", format_real(p.x), format_real(p.y), format_real(p.z));
      spill.check();
    }
  }
  out += "$EndNodes\n";
  std::size_t total = m.segs.size() + m.quads.size() + m.hexes.size();
  blocks = 0;
  for (const Entity& e : L.entities) blocks += !e.elems.empty();
  fmt::format_to(o, "$Elements\n{} {} {} {}\n", blocks, total, total ? 1 : 0, total);
  std::size_t first[3] = {1, 1 + m.segs.size(), 1 + m.segs.size() + m.quads.size()};
  each_block(m, [&](int b, const auto& block) {
    for (const Entity& e : L.entities) {
      if (e.dim != b + 1 || e.elems.empty()) continue;
      fmt::format_to(o, "{} {} {} {}\n", e.dim, e.id, kGmshType[b], e.elems.size());
      for (Index i : e.elems) {
        fmt::format_to(o, "{}", first[b] + static_cast<std::size_t>(i));
        for (Index v : block[i]) fmt::format_to(o, " {}", v + 1);
        out += '\n';
        spill.check();
      }
    }
  });
  out += "$EndElements\n";
  spill.flush();
}

void write22(const Mesh& m, Spill& spill) {
  Layout L = layout(m);
  std::string& out = spill.out;
  out += "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  auto o = std::back_inserter(out);
  physical_names(m, out);
  fmt::format_to(o, "$Nodes\n{}\n", m.nodes.size());
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    const Vec3& p = m.nodes[v];
    fmt::format_to(o, "{} {} {} {}\n", v + 1, format_real(p.x), format_real(p.y), format_real(p.z));
    spill.check();
  }
  out += "$EndNodes\n";
  fmt::format_to(o, "$Elements\n{}\n", m.segs.size() + m.quads.size() + m.hexes.size());
  std::size_t id = 1;
  each_block(m, [&](int b, const auto& block) {
    for (std::size_t i = 0; i < block.size(); ++i) {
      const Entity& e = L.entities[static_cast<std::size_t>(L.elem_entity[b][i])];
      fmt::format_to(o, "{} {} 2 {} {}", id++, kGmshType[b], e.tag, e.id);
      for (Index v : block[i]) fmt::format_to(o, " {}", v + 1);
      out += '\n';
      spill.check();
    }
  });
  out += "$EndElements\n";
  spill.flush();
}

}  // namespace

void write_msh(const Mesh& mesh, int version, const ChunkSink& sink) {
  Spill spill{sink, {}};
  if (version == 22)
    write22(mesh, spill);
  else
    write41(mesh, spill);
}

std::string write_msh(const Mesh& mesh, int version) {
  std::string text;
  write_msh(mesh, version, [&text](std::string_view piece) { text += piece; });
  return text;
}

}  // namespace ila::io
