// Wavefront OBJ: "v" vertices, "f" quad faces, "l" lines; groups "g tag_N" carry tags (other group
// names get new tags and become names). Faces with a vertex count other than 4 are rejected.
#include <fmt/format.h>

#include <charconv>
#include <iterator>

#include "io/format_detail.hpp"

namespace ila::io {

namespace {

/// Parse the vertex index of an OBJ reference "i", "i/t", "i//n" or "i/t/n" (1-based, negative =
/// relative to the end); returns the 0-based index.
long long vertex_ref(Cursor& c, std::string_view tok, long long defined) {
  std::string_view head = tok.substr(0, tok.find('/'));
  long long i = 0;
  auto [p, ec] = std::from_chars(head.data(), head.data() + head.size(), i);
  if (ec != std::errc() || p != head.data() + head.size() || i == 0)
    c.fail(fmt::format("bad vertex reference '{}'", shown(tok)));
  long long idx = i > 0 ? i - 1 : defined + i;
  if (idx < 0 || idx >= defined)
    c.fail(
        fmt::format("vertex reference {} out of range ({} vertices defined so far)", i, defined));
  return idx;
}

}  // namespace

Mesh read_obj(std::string_view text, const std::string& path) {
  Cursor c(text, path);
  MeshBuilder b(path);
  long long nv = 0, elem = 0;
  int tag = 0, next_tag = 1;
  std::map<std::string, int> group_tags;
  std::map<std::pair<int, int>, std::string> names;
  while (!c.at_end()) {
    if (c.at_line_end()) {
      c.line();
      continue;
    }
    std::string_view key = c.token("a statement");
    if (key == "v") {
      Vec3 p;
      p.x = c.real("vertex coordinate");
      p.y = c.real("vertex coordinate");
      p.z = c.at_line_end() ? 0.0 : c.real("vertex coordinate");
      b.add_node(nv++, p);
    } else if (key == "f" || key == "l") {
      std::vector<long long> v;
      while (!c.at_line_end()) {
        if (v.size() > 1000) c.fail("face with more than 1000 vertices");
        v.push_back(vertex_ref(c, c.token("vertex reference"), nv));
      }
      if (key == "f") {
        if (v.size() == 4)
          b.add_element(Shape::Quad, elem++, v.data(), tag);
        else
          b.reject(fmt::format("faces with {} vertices", v.size()));
      } else {
        if (v.size() < 2) c.fail("line with fewer than 2 vertices");
        for (std::size_t i = 0; i + 1 < v.size(); ++i)
          b.add_element(Shape::Line, elem++, v.data() + i, tag);
      }
    } else if (key == "g") {
      std::string name;
      while (!c.at_line_end()) {
        if (!name.empty()) name += ' ';
        name.append(c.token("group name"));
      }
      int t = 0;
      auto [p, ec] = std::from_chars(name.data() + std::min<std::size_t>(4, name.size()),
                                     name.data() + name.size(), t);
      if (name.empty() || name == "default") {
        tag = 0;
      } else if (name.rfind("tag_", 0) == 0 && ec == std::errc() &&
                 p == name.data() + name.size()) {
        tag = t;
        next_tag = std::max(next_tag, t + 1);
      } else {
        auto [it, fresh] = group_tags.try_emplace(name, 0);
        if (fresh) {
          it->second = next_tag++;
          names[{2, it->second}] = name;
        }
        tag = it->second;
      }
    } else if (key == "vt" || key == "vn" || key == "vp" || key == "o" || key == "s" ||
               key == "usemtl" || key == "mtllib" || key == "p" || key == "mg" || key[0] == '#') {
      // Not mesh data.
    } else {
      c.fail(fmt::format("unsupported OBJ statement '{}'", shown(key)));
    }
    c.line();
  }
  if (nv == 0) c.fail_file("no vertices");
  return b.finish(std::move(names));
}

std::string write_obj(const Mesh& m, const std::string& path) {
  if (m.kind == MeshKind::Volume)
    throw InputError(path +
                     ": OBJ holds quad surfaces, not hex meshes (use .msh, .vtu, .vtk or .inp)");
  std::string out = "# ilamesh quad mesh\n";
  auto o = std::back_inserter(out);
  for (const Vec3& p : m.nodes)
    fmt::format_to(o, "v {} {} {}\n", format_real(p.x), format_real(p.y), format_real(p.z));
  bool tagged = false;
  for (const auto* t : {&m.seg_tags, &m.quad_tags})
    for (int v : *t) tagged = tagged || v != 0;
  int current = 0;
  auto group = [&](int t) {
    if (tagged && t != current) fmt::format_to(o, "g tag_{}\n", t);
    current = t;
  };
  for (std::size_t i = 0; i < m.quads.size(); ++i) {
    group(m.quad_tags[i]);
    const Quad& q = m.quads[i];
    fmt::format_to(o, "f {} {} {} {}\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
  }
  for (std::size_t i = 0; i < m.segs.size(); ++i) {
    group(m.seg_tags[i]);
    fmt::format_to(o, "l {} {}\n", m.segs[i][0] + 1, m.segs[i][1] + 1);
  }
  return out;
}

}  // namespace ila::io
