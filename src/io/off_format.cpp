// Object File Format (.off): vertices and quad faces (0-based); no tags. Extra values after a face
// (colours) are ignored; faces with a vertex count other than 4 are rejected.
#include <fmt/format.h>

#include <iterator>

#include "io/format_detail.hpp"

namespace ila::io {

namespace {
/// Skip blank lines and '#' comment lines.
void skip_comments(Cursor& c) {
  while (!c.at_end() && c.at_line_end()) c.line();
}
}  // namespace

Mesh read_off(std::string_view text, const std::string& path) {
  Cursor c(text, path);
  skip_comments(c);
  std::string_view head = c.token("the OFF header");
  if (head != "OFF") {
    if (head.size() > 3 && head.substr(head.size() - 3) == "OFF")
      c.fail_file(fmt::format("OFF variant '{}' not supported (plain OFF only)",
                              std::string(head.substr(0, 20))));
    c.fail_file("not an OFF file (no 'OFF' header)");
  }
  skip_comments(c);
  std::size_t nv = c.count("number of vertices", 6);
  std::size_t nf = c.count("number of faces", 4);
  if (!c.at_line_end()) c.integer("number of edges");
  c.line();
  MeshBuilder b(path);
  for (std::size_t i = 0; i < nv; ++i) {
    skip_comments(c);
    Vec3 p;
    p.x = c.real("vertex coordinate");
    p.y = c.real("vertex coordinate");
    p.z = c.real("vertex coordinate");
    c.line();
    b.add_node(static_cast<long long>(i), p);
  }
  for (std::size_t i = 0; i < nf; ++i) {
    skip_comments(c);
    std::size_t k = c.count("face vertex count", 2);
    long long v[4] = {0, 0, 0, 0};
    for (std::size_t j = 0; j < k; ++j) {
      long long x = c.integer("face vertex index");
      if (x < 0 || x >= static_cast<long long>(nv))
        c.fail(fmt::format("face {} refers to vertex {} of {}", i, x, nv));
      if (j < 4) v[j] = x;
    }
    if (k == 4)
      b.add_element(Shape::Quad, static_cast<long long>(i), v, 0);
    else
      b.reject(fmt::format("faces with {} vertices", k));
    c.line();
  }
  return b.finish();
}

std::string write_off(const Mesh& m, const std::string& path) {
  if (m.kind == MeshKind::Volume)
    throw InputError(path +
                     ": OFF holds quad surfaces, not hex meshes (use .msh, .vtu, .vtk or .inp)");
  std::string out = "OFF\n";
  auto o = std::back_inserter(out);
  fmt::format_to(o, "{} {} 0\n", m.nodes.size(), m.quads.size());
  for (const Vec3& p : m.nodes)
    fmt::format_to(o, "{} {} {}\n", format_real(p.x), format_real(p.y), format_real(p.z));
  for (const Quad& q : m.quads) fmt::format_to(o, "4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
  return out;
}

}  // namespace ila::io
