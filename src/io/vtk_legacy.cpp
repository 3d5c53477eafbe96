// VTK legacy (.vtk) ASCII: unstructured grids (classic and 5.1 OFFSETS/CONNECTIVITY cells) and
// polydata; tags travel as the integer cell field "tag" (meshio's "gmsh:physical" is also read).
#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "io/format_detail.hpp"

namespace ila::io {

namespace {

/// Cells as read: flat connectivity with offsets, plus a VTK type per cell.
struct Cells {
  std::vector<long long> offsets{0};  ///< cell i uses conn[offsets[i], offsets[i+1])
  std::vector<long long> conn;        ///< point indices
  std::vector<long long> types;       ///< VTK cell types
};

/// Read "n size" then n cells "k i1 .. ik" (classic layout).
void read_classic_cells(Cursor& c, Cells& cells, long long implicit_type) {
  std::size_t n = c.count("number of cells", 4);
  std::size_t size = c.count("cell list size", 2);
  std::size_t used = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t k = c.count("cell size", 2);
    used += k + 1;
    if (used > size) c.fail("cell list longer than its declared size");
    for (std::size_t j = 0; j < k; ++j) cells.conn.push_back(c.integer("cell point index"));
    cells.offsets.push_back(static_cast<long long>(cells.conn.size()));
    if (implicit_type >= 0) {
      long long t = implicit_type;
      if (implicit_type == 7 && k == 4) t = 9;  // polygon of 4 points: a quad
      if (implicit_type == 4 && k == 2) t = 3;  // polyline of 2 points: a line
      cells.types.push_back(t);
    }
  }
  if (used != size) c.fail(fmt::format("cell list size {} but the cells use {}", size, used));
}

/// Read VTK 5.1 cells: "CELLS nOffsets nConn" OFFSETS type ... CONNECTIVITY type ...
void read_51_cells(Cursor& c, Cells& cells) {
  std::size_t no = c.count("number of offsets", 2);
  std::size_t nc = c.count("connectivity size", 2);
  c.expect("OFFSETS");
  c.token("offsets type");
  cells.offsets.clear();
  for (std::size_t i = 0; i < no; ++i) cells.offsets.push_back(c.integer("cell offset"));
  c.expect("CONNECTIVITY");
  c.token("connectivity type");
  for (std::size_t i = 0; i < nc; ++i) cells.conn.push_back(c.integer("cell point index"));
  if (cells.offsets.empty() || cells.offsets.front() != 0 ||
      cells.offsets.back() != static_cast<long long>(nc))
    c.fail("cell offsets do not match the connectivity");
  for (std::size_t i = 1; i < cells.offsets.size(); ++i)
    if (cells.offsets[i] < cells.offsets[i - 1]) c.fail("cell offsets decrease");
}

/// Values of a data array (n * ncomp numbers); kept when `keep` (as integers).
void read_values(Cursor& c, std::size_t n, std::vector<int>* keep) {
  c.check_count(n, 2, "number of data values");
  for (std::size_t i = 0; i < n; ++i) {
    double v = c.real("data value");
    if (keep) {
      if (std::abs(v) > 2e9) c.fail("tag value out of range");
      keep->push_back(static_cast<int>(std::lround(v)));
    }
  }
}

}  // namespace

Mesh read_vtk(std::string_view text, const std::string& path) {
  Cursor c(text, path);
  std::string_view first = c.line();
  if (first.substr(0, 22) != "# vtk DataFile Version")
    c.fail_file("not a VTK legacy file (no '# vtk DataFile Version' header)");
  bool v5 = first.size() > 23 && first[23] >= '5' && first[23] <= '9';
  c.line();  // title
  std::string_view fmt_tok = c.token("ASCII or BINARY");
  if (fmt_tok == "BINARY") c.fail_file("binary VTK legacy files are not supported; save as ASCII");
  if (fmt_tok != "ASCII")
    c.fail(fmt::format("expected ASCII, found '{}'", std::string(fmt_tok.substr(0, 20))));
  c.expect("DATASET");
  std::string dataset(c.token("dataset type"));
  if (dataset != "UNSTRUCTURED_GRID" && dataset != "POLYDATA")
    c.fail(fmt::format("VTK dataset {} not supported (UNSTRUCTURED_GRID or POLYDATA)",
                       dataset.substr(0, 30)));
  bool poly = dataset == "POLYDATA";
  MeshBuilder b(path);
  std::size_t npoints = 0;
  bool have_points = false;
  Cells cells;
  std::vector<int> tags;
  bool tags_are_tag = false;  // tags came from an array named "tag" (preferred)
  std::size_t section = 0;    // values per array in the current CELL_DATA / POINT_DATA
  bool in_cells = false;
  while (!c.at_end()) {
    std::string key(c.token("a keyword"));
    if (key == "POINTS") {
      npoints = c.count("number of points", 6);
      c.token("point type");
      for (std::size_t i = 0; i < npoints; ++i) {
        Vec3 p;
        p.x = c.real("point coordinate");
        p.y = c.real("point coordinate");
        p.z = c.real("point coordinate");
        b.add_node(static_cast<long long>(i), p);
      }
      have_points = true;
    } else if (key == "CELLS" && !poly) {
      v5 ? read_51_cells(c, cells) : read_classic_cells(c, cells, -1);
    } else if (key == "CELL_TYPES") {
      std::size_t n = c.count("number of cell types", 2);
      for (std::size_t i = 0; i < n; ++i) cells.types.push_back(c.integer("cell type"));
    } else if (poly && (key == "POLYGONS" || key == "LINES" || key == "VERTICES" ||
                        key == "TRIANGLE_STRIPS")) {
      long long t = key == "POLYGONS" ? 7 : key == "LINES" ? 4 : key == "VERTICES" ? 2 : 6;
      if (v5) {
        Cells part;
        read_51_cells(c, part);
        for (std::size_t i = 0; i + 1 < part.offsets.size(); ++i) {
          long long k = part.offsets[i + 1] - part.offsets[i];
          cells.types.push_back(t == 7 && k == 4 ? 9 : t == 4 && k == 2 ? 3 : t);
          for (long long j = part.offsets[i]; j < part.offsets[i + 1]; ++j)
            cells.conn.push_back(part.conn[static_cast<std::size_t>(j)]);
          cells.offsets.push_back(static_cast<long long>(cells.conn.size()));
        }
      } else {
        read_classic_cells(c, cells, t);
      }
    } else if (key == "CELL_DATA" || key == "POINT_DATA") {
      section = c.count("number of data values", 2);
      in_cells = key == "CELL_DATA";
    } else if (key == "SCALARS") {
      std::string name(c.token("array name"));
      c.token("array type");
      std::size_t ncomp = 1;
      if (!c.at_line_end()) ncomp = c.count("number of components", 1);
      if (c.peek() == "LOOKUP_TABLE") {
        c.token("LOOKUP_TABLE");
        c.token("lookup table name");
      }
      bool take =
          in_cells && ncomp == 1 && (name == "tag" || (name == "gmsh:physical" && !tags_are_tag));
      if (take) tags.clear();
      read_values(c, section * ncomp, take ? &tags : nullptr);
      tags_are_tag = tags_are_tag || (take && name == "tag");
    } else if (key == "FIELD") {
      c.token("field name");
      std::size_t arrays = c.count("number of field arrays", 4);
      for (std::size_t a = 0; a < arrays; ++a) {
        std::string name(c.token("array name"));
        std::size_t ncomp = c.count("number of components", 1);
        std::size_t ntuples = c.count("number of tuples", 1);
        c.token("array type");
        bool take =
            in_cells && ncomp == 1 && (name == "tag" || (name == "gmsh:physical" && !tags_are_tag));
        if (take) tags.clear();
        c.check_count(ntuples, 2 * ncomp, "number of tuples");
        read_values(c, ncomp * ntuples, take ? &tags : nullptr);
        tags_are_tag = tags_are_tag || (take && name == "tag");
      }
    } else if (key == "VECTORS" || key == "NORMALS") {
      c.token("array name");
      c.token("array type");
      c.check_count(section, 6, "number of data values");
      read_values(c, 3 * section, nullptr);
    } else if (key == "TENSORS") {
      c.token("array name");
      c.token("array type");
      c.check_count(section, 18, "number of data values");
      read_values(c, 9 * section, nullptr);
    } else if (key == "TEXTURE_COORDINATES" || key == "COLOR_SCALARS") {
      c.token("array name");
      std::size_t dim = c.count("number of components", 1);
      if (key == "TEXTURE_COORDINATES") c.token("array type");
      c.check_count(section, 2 * dim, "number of data values");
      read_values(c, dim * section, nullptr);
    } else if (key == "LOOKUP_TABLE") {
      c.token("lookup table name");
      std::size_t n = c.count("lookup table size", 8);
      read_values(c, 4 * n, nullptr);
    } else if (key == "METADATA") {
      // Skip until an empty line (VTK 5 metadata block).
      c.line();
      while (c.left() > 0) {
        std::string_view l = c.line();
        if (l.find_first_not_of(" \t") == std::string_view::npos) break;
      }
    } else {
      c.fail(fmt::format("unexpected VTK keyword '{}'", key.substr(0, 40)));
    }
  }
  if (!have_points) c.fail_file("no POINTS section");
  std::size_t ncells = cells.offsets.size() - 1;
  if (cells.types.size() != ncells)
    c.fail_file(fmt::format("{} cells but {} cell types", ncells, cells.types.size()));
  if (!tags.empty() && tags.size() != ncells)
    c.fail_file(fmt::format("{} cells but {} tag values", ncells, tags.size()));
  for (std::size_t i = 0; i < ncells; ++i) {
    const long long* v = cells.conn.data() + cells.offsets[i];
    long long k = cells.offsets[i + 1] - cells.offsets[i];
    for (long long j = 0; j < k; ++j)
      if (v[j] < 0 || v[j] >= static_cast<long long>(npoints))
        c.fail_file(fmt::format("cell {} refers to point {} of {}", i, v[j], npoints));
    long long t = cells.types[i];
    int tag = tags.empty() ? 0 : tags[i];
    auto e = static_cast<long long>(i);
    auto need = [&](long long want) {
      if (k != want)
        c.fail_file(fmt::format("cell {} of type {} has {} points, not {}", i, t, k, want));
    };
    switch (t) {
      case 1:
      case 2:
        break;  // vertices carry no element
      case 3:
        need(2);
        b.add_element(Shape::Line, e, v, tag);
        break;
      case 4:  // polyline: one segment per pair
        for (long long j = 0; j + 1 < k; ++j) b.add_element(Shape::Line, e, v + j, tag);
        break;
      case 9:
        need(4);
        b.add_element(Shape::Quad, e, v, tag);
        break;
      case 8: {  // pixel: quad in lexicographic order
        need(4);
        long long q[4] = {v[0], v[1], v[3], v[2]};
        b.add_element(Shape::Quad, e, q, tag);
        break;
      }
      case 12:
        need(8);
        b.add_element(Shape::Hex, e, v, tag);
        break;
      case 11: {  // voxel: hex in lexicographic order
        need(8);
        long long h[8] = {v[0], v[1], v[3], v[2], v[4], v[5], v[7], v[6]};
        b.add_element(Shape::Hex, e, h, tag);
        break;
      }
      case 5:
        b.reject("triangles");
        break;
      case 6:
        b.reject("triangle strips");
        break;
      case 7:
        b.reject(fmt::format("polygons with {} points", k));
        break;
      case 10:
        b.reject("tetrahedra");
        break;
      case 13:
        b.reject("wedges");
        break;
      case 14:
        b.reject("pyramids");
        break;
      default:
        b.reject(fmt::format("cells of VTK type {}", t));
        break;
    }
  }
  return b.finish();
}

std::string write_vtk(const Mesh& m) {
  std::string out = "# vtk DataFile Version 4.2\nilamesh mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  auto o = std::back_inserter(out);
  fmt::format_to(o, "POINTS {} double\n", m.nodes.size());
  for (const Vec3& p : m.nodes)
    fmt::format_to(o, "{} {} {}\n", format_real(p.x), format_real(p.y), format_real(p.z));
  std::size_t n = m.segs.size() + m.quads.size() + m.hexes.size();
  fmt::format_to(o, "CELLS {} {}\n", n,
                 3 * m.segs.size() + 5 * m.quads.size() + 9 * m.hexes.size());
  auto cells = [&](const auto& block) {
    for (const auto& e : block) {
      fmt::format_to(o, "{}", e.size());
      for (Index v : e) fmt::format_to(o, " {}", v);
      out += '\n';
    }
  };
  cells(m.segs);
  cells(m.quads);
  cells(m.hexes);
  fmt::format_to(o, "CELL_TYPES {}\n", n);
  for (std::size_t i = 0; i < m.segs.size(); ++i) out += "3\n";
  for (std::size_t i = 0; i < m.quads.size(); ++i) out += "9\n";
  for (std::size_t i = 0; i < m.hexes.size(); ++i) out += "12\n";
  fmt::format_to(o, "CELL_DATA {}\nSCALARS tag int 1\nLOOKUP_TABLE default\n", n);
  for (const auto* t : {&m.seg_tags, &m.quad_tags, &m.hex_tags})
    for (int v : *t) fmt::format_to(o, "{}\n", v);
  return out;
}

}  // namespace ila::io
