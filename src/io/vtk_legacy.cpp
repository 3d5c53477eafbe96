// VTK legacy (.vtk): reads ASCII and BINARY (big-endian) unstructured grids (classic and 5.1
// OFFSETS/CONNECTIVITY cells) and polydata; writes ASCII. Tags travel as the integer cell field
// "tag" (meshio's "gmsh:physical" is also read).
#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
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

/// Numbers of a VTK legacy file: ASCII tokens, or raw big-endian values after the header line.
struct Values {
  Cursor& c;                                               ///< the file
  bool binary = false;                                     ///< BINARY file
  bool swap = std::endian::native == std::endian::little;  ///< binary data is big-endian

  /// Bytes per value of a VTK type name (0: unknown).
  static std::size_t size_of(std::string_view t) {
    if (t == "unsigned_char" || t == "char") return 1;
    if (t == "unsigned_short" || t == "short") return 2;
    if (t == "unsigned_int" || t == "int" || t == "float") return 4;
    if (t == "unsigned_long" || t == "long" || t == "double" || t == "vtktypeint64" ||
        t == "vtktypeuint64" || t == "vtkIdType")
      return 8;
    return 0;
  }
  /// Start a data block of n values of `type`: check it fits, and in binary files move past the
  /// header line's newline (the data starts right after it).
  void begin(std::size_t n, std::string_view type, const char* what) {
    std::size_t size = size_of(type);
    if (binary && size == 0)
      c.fail(fmt::format("VTK data type '{}' not supported", std::string(type.substr(0, 20))));
    if (binary) c.skip_newline();
    c.check_count(n, binary ? size : 2, what);
  }
  /// One value as a double (finite).
  double real(std::string_view type, const char* what) {
    if (!binary) return c.real(what);
    double v = 0;
    if (type == "float")
      v = c.binary<float>(swap, what);
    else if (type == "double")
      v = c.binary<double>(swap, what);
    else
      v = static_cast<double>(integer(type, what));
    if (!std::isfinite(v)) c.fail(fmt::format("NaN or infinite {}", what));
    return v;
  }
  /// One value as an integer.
  long long integer(std::string_view type, const char* what) {
    if (!binary) return c.integer(what);
    if (type == "unsigned_char") return c.binary<std::uint8_t>(swap, what);
    if (type == "char") return c.binary<std::int8_t>(swap, what);
    if (type == "unsigned_short") return c.binary<std::uint16_t>(swap, what);
    if (type == "short") return c.binary<std::int16_t>(swap, what);
    if (type == "unsigned_int") return c.binary<std::uint32_t>(swap, what);
    if (type == "int") return c.binary<std::int32_t>(swap, what);
    if (type == "float" || type == "double") {
      double v = real(type, what);
      if (std::abs(v) > 9e18) c.fail(fmt::format("{} out of range", what));
      return std::llround(v);
    }
    auto v = c.binary<std::int64_t>(swap, what);  // 8-byte integer types
    return static_cast<long long>(v);
  }
};

/// Read "n size" then n cells "k i1 .. ik" (classic layout; binary: 4-byte ints).
void read_classic_cells(Values& d, Cells& cells, long long implicit_type) {
  Cursor& c = d.c;
  std::size_t n = c.count("number of cells", 4);
  std::size_t size = c.count("cell list size", 2);
  d.begin(size, "int", "cell list size");
  if (n > size) c.fail("more cells than cell list entries");
  std::size_t used = 0;
  for (std::size_t i = 0; i < n; ++i) {
    long long k = d.integer("int", "cell size");
    if (k < 0 || static_cast<std::size_t>(k) >= size - used)
      c.fail("cell list longer than its declared size");
    used += static_cast<std::size_t>(k) + 1;
    for (long long j = 0; j < k; ++j) cells.conn.push_back(d.integer("int", "cell point index"));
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
void read_51_cells(Values& d, Cells& cells) {
  Cursor& c = d.c;
  std::size_t no = c.count("number of offsets", 2);
  std::size_t nc = c.count("connectivity size", 2);
  c.expect("OFFSETS");
  std::string type(c.token("offsets type"));
  d.begin(no, type, "number of offsets");
  cells.offsets.clear();
  for (std::size_t i = 0; i < no; ++i) cells.offsets.push_back(d.integer(type, "cell offset"));
  c.expect("CONNECTIVITY");
  type = c.token("connectivity type");
  d.begin(nc, type, "connectivity size");
  for (std::size_t i = 0; i < nc; ++i) cells.conn.push_back(d.integer(type, "cell point index"));
  if (cells.offsets.empty() || cells.offsets.front() != 0 ||
      cells.offsets.back() != static_cast<long long>(nc))
    c.fail("cell offsets do not match the connectivity");
  for (std::size_t i = 1; i < cells.offsets.size(); ++i)
    if (cells.offsets[i] < cells.offsets[i - 1]) c.fail("cell offsets decrease");
}

/// Values of a data array (n numbers of `type`); kept when `keep` (as integers).
void read_values(Values& d, std::size_t n, std::string_view type, std::vector<int>* keep) {
  d.begin(n, type, "number of data values");
  for (std::size_t i = 0; i < n; ++i) {
    double v = d.real(type, "data value");
    if (keep) {
      if (std::abs(v) > 2e9) d.c.fail("tag value out of range");
      keep->push_back(static_cast<int>(std::lround(v)));
    }
  }
}

/// Product of two counts, failing instead of overflowing.
std::size_t times(Cursor& c, std::size_t a, std::size_t b) {
  if (b != 0 && a > c.text().size() / b) c.fail("truncated file: data larger than the file");
  return a * b;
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
  if (fmt_tok != "ASCII" && fmt_tok != "BINARY")
    c.fail(fmt::format("expected ASCII or BINARY, found '{}'", std::string(fmt_tok.substr(0, 20))));
  Values d{c, fmt_tok == "BINARY"};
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
  auto wanted = [&](const std::string& name, std::size_t ncomp) {
    return in_cells && ncomp == 1 && (name == "tag" || (name == "gmsh:physical" && !tags_are_tag));
  };
  while (!c.at_end()) {
    std::string key(c.token("a keyword"));
    if (key == "POINTS") {
      npoints = c.count("number of points", d.binary ? 12 : 6);
      std::string type(c.token("point type"));
      d.begin(times(c, npoints, 3), type, "number of points");
      for (std::size_t i = 0; i < npoints; ++i) {
        Vec3 p;
        p.x = d.real(type, "point coordinate");
        p.y = d.real(type, "point coordinate");
        p.z = d.real(type, "point coordinate");
        b.add_node(static_cast<long long>(i), p);
      }
      have_points = true;
    } else if (key == "CELLS" && !poly) {
      v5 ? read_51_cells(d, cells) : read_classic_cells(d, cells, -1);
    } else if (key == "CELL_TYPES") {
      std::size_t n = c.count("number of cell types", d.binary ? 4 : 2);
      d.begin(n, "int", "number of cell types");
      for (std::size_t i = 0; i < n; ++i) cells.types.push_back(d.integer("int", "cell type"));
    } else if (poly && (key == "POLYGONS" || key == "LINES" || key == "VERTICES" ||
                        key == "TRIANGLE_STRIPS")) {
      long long t = key == "POLYGONS" ? 7 : key == "LINES" ? 4 : key == "VERTICES" ? 2 : 6;
      if (v5) {
        Cells part;
        read_51_cells(d, part);
        for (std::size_t i = 0; i + 1 < part.offsets.size(); ++i) {
          long long k = part.offsets[i + 1] - part.offsets[i];
          cells.types.push_back(t == 7 && k == 4 ? 9 : t == 4 && k == 2 ? 3 : t);
          for (long long j = part.offsets[i]; j < part.offsets[i + 1]; ++j)
            cells.conn.push_back(part.conn[static_cast<std::size_t>(j)]);
          cells.offsets.push_back(static_cast<long long>(cells.conn.size()));
        }
      } else {
        read_classic_cells(d, cells, t);
      }
    } else if (key == "CELL_DATA" || key == "POINT_DATA") {
      section = c.count("number of data values", d.binary ? 1 : 2);
      in_cells = key == "CELL_DATA";
    } else if (key == "SCALARS") {
      std::string name(c.token("array name"));
      std::string type(c.token("array type"));
      std::size_t ncomp = 1;
      if (!c.at_line_end()) ncomp = c.count("number of components", 1);
      if (c.peek() == "LOOKUP_TABLE") {
        c.token("LOOKUP_TABLE");
        c.token("lookup table name");
      }
      bool take = wanted(name, ncomp);
      if (take) tags.clear();
      read_values(d, times(c, section, ncomp), type, take ? &tags : nullptr);
      tags_are_tag = tags_are_tag || (take && name == "tag");
    } else if (key == "FIELD") {
      c.token("field name");
      std::size_t arrays = c.count("number of field arrays", 4);
      for (std::size_t a = 0; a < arrays; ++a) {
        std::string name(c.token("array name"));
        std::size_t ncomp = c.count("number of components", 1);
        std::size_t ntuples = c.count("number of tuples", 1);
        std::string type(c.token("array type"));
        bool take = wanted(name, ncomp);
        if (take) tags.clear();
        read_values(d, times(c, ncomp, ntuples), type, take ? &tags : nullptr);
        tags_are_tag = tags_are_tag || (take && name == "tag");
        if (c.peek() == "METADATA") {
          c.token("METADATA");
          c.line();
          while (c.left() > 0) {
            std::string_view l = c.line();
            if (l.find_first_not_of(" \t\r") == std::string_view::npos) break;
          }
        }
      }
    } else if (key == "VECTORS" || key == "NORMALS" || key == "TENSORS") {
      c.token("array name");
      std::string type(c.token("array type"));
      read_values(d, times(c, section, key == "TENSORS" ? 9 : 3), type, nullptr);
    } else if (key == "TEXTURE_COORDINATES") {
      c.token("array name");
      std::size_t dim = c.count("number of components", 1);
      std::string type(c.token("array type"));
      read_values(d, times(c, section, dim), type, nullptr);
    } else if (key == "COLOR_SCALARS") {
      c.token("array name");
      std::size_t dim = c.count("number of components", 1);
      if (d.binary)
        read_values(d, times(c, section, dim), "unsigned_char", nullptr);
      else
        read_values(d, times(c, section, dim), "float", nullptr);
    } else if (key == "LOOKUP_TABLE") {
      c.token("lookup table name");
      std::size_t n = c.count("lookup table size", 4);
      read_values(d, times(c, n, 4), d.binary ? "unsigned_char" : "float", nullptr);
    } else if (key == "METADATA") {
      // Skip until an empty line (VTK 5 metadata block).
      c.line();
      while (c.left() > 0) {
        std::string_view l = c.line();
        if (l.find_first_not_of(" \t\r") == std::string_view::npos) break;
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
