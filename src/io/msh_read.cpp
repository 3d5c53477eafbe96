// Gmsh MSH reader: versions 2.x and 4.1, ASCII and binary (either byte order, told by the "1" int
// after the format line). Physical tags become element tags, $PhysicalNames become Mesh::names.
#include <fmt/format.h>

#include <climits>
#include <string>

#include "io/format_detail.hpp"

namespace ila::io {

namespace {

/// What ilamesh does with one Gmsh element type.
struct GmshType {
  int nodes = 0;               ///< nodes per element (0: unknown type)
  Shape shape = Shape::Other;  ///< accepted shape, or Other
  const char* plural = "";     ///< name in rejection messages; empty: silently ignored (points)
};

GmshType gmsh_type(long long type) {
  switch (type) {
    case 1:
      return {2, Shape::Line, ""};
    case 2:
      return {3, Shape::Other, "triangles"};
    case 3:
      return {4, Shape::Quad, ""};
    case 4:
      return {4, Shape::Other, "tetrahedra"};
    case 5:
      return {8, Shape::Hex, ""};
    case 6:
      return {6, Shape::Other, "prisms"};
    case 7:
      return {5, Shape::Other, "pyramids"};
    case 8:
      return {3, Shape::Other, "3-node lines"};
    case 9:
      return {6, Shape::Other, "6-node triangles"};
    case 10:
      return {9, Shape::Other, "9-node quadrangles"};
    case 11:
      return {10, Shape::Other, "10-node tetrahedra"};
    case 12:
      return {27, Shape::Other, "27-node hexahedra"};
    case 13:
      return {18, Shape::Other, "18-node prisms"};
    case 14:
      return {14, Shape::Other, "14-node pyramids"};
    case 15:
      return {1, Shape::Other, nullptr};
    case 16:
      return {8, Shape::Other, "8-node quadrangles"};
    case 17:
      return {20, Shape::Other, "20-node hexahedra"};
    case 18:
      return {15, Shape::Other, "15-node prisms"};
    case 19:
      return {13, Shape::Other, "13-node pyramids"};
    case 20:
      return {9, Shape::Other, "9-node triangles"};
    case 21:
      return {10, Shape::Other, "10-node triangles"};
    case 22:
      return {12, Shape::Other, "12-node triangles"};
    case 23:
      return {15, Shape::Other, "15-node triangles"};
    case 24:
      return {15, Shape::Other, "15-node triangles"};
    case 25:
      return {21, Shape::Other, "21-node triangles"};
    case 26:
      return {4, Shape::Other, "4-node lines"};
    case 27:
      return {5, Shape::Other, "5-node lines"};
    case 28:
      return {6, Shape::Other, "6-node lines"};
    case 29:
      return {20, Shape::Other, "20-node tetrahedra"};
    case 30:
      return {35, Shape::Other, "35-node tetrahedra"};
    case 31:
      return {56, Shape::Other, "56-node tetrahedra"};
    case 92:
      return {64, Shape::Other, "64-node hexahedra"};
    case 93:
      return {125, Shape::Other, "125-node hexahedra"};
    default:
      return {};
  }
}

/// State of one MSH parse.
class MshReader {
 public:
  MshReader(std::string_view text, const std::string& path) : c_(text, path), b_(path) {}
  Mesh run();

 private:
  void header();
  void physical_names();
  void entities41();
  /// $Nodes of MSH 2 (or ASCII $ParametricNodes, whose lines end with the parametric data).
  void nodes22(bool parametric);
  void nodes41();
  void elements22();
  void elements41();
  /// An integer (ASCII) or a 4-byte int (binary).
  long long read_int(const char* what) {
    return binary_ ? c_.binary<int>(swap_, what) : c_.integer(what);
  }
  /// A size_t in binary 4.1 (8 bytes), an integer in ASCII; must be >= 0.
  long long read_size(const char* what);
  /// A coordinate (double).
  double read_real(const char* what) {
    return binary_ ? c_.binary_real(swap_, what) : c_.real(what);
  }
  /// A count checked against the bytes left (min_bytes per item).
  std::size_t read_count(const char* what, std::size_t min_bytes);
  /// Convert a file integer to an int tag.
  int to_int(long long v, const char* what) const;
  /// Gmsh type info; fails on unknown types.
  GmshType type_of(long long type) const;
  /// Add one element read with type t.
  void add(const GmshType& t, long long elem, const long long* v, int phys);

  Cursor c_;                                          ///< position in the file
  MeshBuilder b_;                                     ///< collected nodes and elements
  int version_ = 0;                                   ///< 2 or 41
  bool binary_ = false;                               ///< binary file
  bool swap_ = false;                                 ///< binary data in the other byte order
  std::map<std::pair<int, int>, int> entity_phys_;    ///< (dim, entity) -> first physical tag
  std::map<std::pair<int, int>, std::string> names_;  ///< $PhysicalNames
};

long long MshReader::read_size(const char* what) {
  if (!binary_) {
    long long v = c_.integer(what);
    if (v < 0) c_.fail(fmt::format("negative {} {}", what, v));
    return v;
  }
  if (version_ == 2) return read_int(what);
  auto v = c_.binary<std::uint64_t>(swap_, what);
  if (v > static_cast<std::uint64_t>(LLONG_MAX)) c_.fail(fmt::format("{} out of range", what));
  return static_cast<long long>(v);
}

std::size_t MshReader::read_count(const char* what, std::size_t min_bytes) {
  long long n = read_size(what);
  if (n < 0) c_.fail(fmt::format("negative {} {}", what, n));
  c_.check_count(static_cast<std::size_t>(n), min_bytes, what);
  return static_cast<std::size_t>(n);
}

int MshReader::to_int(long long v, const char* what) const {
  if (v < INT_MIN || v > INT_MAX) c_.fail(fmt::format("{} {} out of range", what, v));
  return static_cast<int>(v);
}

GmshType MshReader::type_of(long long type) const {
  GmshType t = gmsh_type(type);
  if (t.nodes == 0) c_.fail(fmt::format("unknown Gmsh element type {}", type));
  return t;
}

void MshReader::add(const GmshType& t, long long elem, const long long* v, int phys) {
  if (t.shape != Shape::Other)
    b_.add_element(t.shape, elem, v, phys);
  else if (t.plural)
    b_.reject(t.plural);
}

void MshReader::header() {
  if (c_.peek() != "$MeshFormat") c_.fail_file("not a Gmsh MSH file (no $MeshFormat header)");
  c_.token("$MeshFormat");
  std::string v(c_.token("the format version"));
  if (v == "2" || v == "2.0" || v == "2.1" || v == "2.2")
    version_ = 2;
  else if (v == "4.1")
    version_ = 41;
  else if (v == "4" || v == "4.0")
    c_.fail_file("MSH 4.0 is not supported; save as 4.1 or 2.2 (gmsh -format msh41)");
  else
    c_.fail_file(
        fmt::format("unsupported MSH version '{}' (2.2 and 4.1 are read)", v.substr(0, 20)));
  long long type = c_.integer("the file type");
  long long size = c_.integer("the data size");
  if (type != 0 && type != 1) c_.fail(fmt::format("file type {} is neither 0 nor 1", type));
  binary_ = type == 1;
  if (binary_) {
    if (size != 8) c_.fail(fmt::format("binary data size {} not supported (only 8)", size));
    c_.skip_newline();
    int one = c_.binary<int>(false, "the byte-order marker");
    if (one != 1) {
      swap_ = true;
      auto u = static_cast<std::uint32_t>(one);
      u = (u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24);
      if (u != 1) c_.fail(fmt::format("bad byte-order marker {} (expected the integer 1)", one));
    }
  }
  c_.expect("$EndMeshFormat");
}

void MshReader::physical_names() {
  std::size_t n = c_.count("number of physical names", 6);
  for (std::size_t i = 0; i < n; ++i) {
    int dim = to_int(c_.integer("physical dimension"), "physical dimension");
    int tag = to_int(c_.integer("physical tag"), "physical tag");
    std::string name(c_.line());
    auto b = name.find_first_not_of(" \t");
    auto e = name.find_last_not_of(" \t");
    name = b == std::string::npos ? "" : name.substr(b, e - b + 1);
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
      name = name.substr(1, name.size() - 2);
    if (dim < 0 || dim > 3) c_.fail(fmt::format("physical name of dimension {}", dim));
    names_[{dim, tag}] = name;
  }
}

void MshReader::entities41() {
  std::size_t n[4];
  for (auto& k : n) k = read_count("number of entities", binary_ ? 20 : 10);
  for (int dim = 0; dim < 4; ++dim)
    for (std::size_t i = 0; i < n[dim]; ++i) {
      int tag = to_int(read_int("entity tag"), "entity tag");
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) read_real("entity bounding box");
      std::size_t np = read_count("number of physical tags", binary_ ? 4 : 2);
      int first = 0;
      for (std::size_t k = 0; k < np; ++k) {
        int p = to_int(read_int("physical tag"), "physical tag");
        if (k == 0) first = p;
      }
      entity_phys_[{dim, tag}] = first;
      if (dim > 0) {
        std::size_t nb = read_count("number of bounding entities", binary_ ? 4 : 2);
        for (std::size_t k = 0; k < nb; ++k) read_int("bounding entity");
      }
    }
}

void MshReader::nodes22(bool parametric) {
  std::size_t n = c_.count("number of nodes", binary_ ? 28 : 8);
  if (binary_) c_.skip_newline();
  for (std::size_t i = 0; i < n; ++i) {
    long long tag = read_int("node tag");
    Vec3 p;
    p.x = read_real("node coordinate");
    p.y = read_real("node coordinate");
    p.z = read_real("node coordinate");
    if (parametric) c_.line();  // entity dimension, entity tag, parametric coordinates
    b_.add_node(tag, p);
  }
}

void MshReader::nodes41() {
  if (binary_) c_.skip_newline();
  std::size_t blocks = read_count("number of node blocks", binary_ ? 20 : 8);
  std::size_t total = read_count("number of nodes", binary_ ? 32 : 8);
  read_size("minimum node tag");
  read_size("maximum node tag");
  std::size_t seen = 0;
  for (std::size_t bl = 0; bl < blocks; ++bl) {
    long long dim = read_int("entity dimension");
    read_int("entity tag");
    long long parametric = read_int("parametric flag");
    std::size_t n = read_count("number of nodes in block", binary_ ? 32 : 8);
    int np = parametric && (dim == 1 || dim == 2) ? static_cast<int>(dim) : 0;
    std::vector<long long> tags;
    tags.reserve(n);
    for (std::size_t i = 0; i < n; ++i) tags.push_back(read_size("node tag"));
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 p;
      p.x = read_real("node coordinate");
      p.y = read_real("node coordinate");
      p.z = read_real("node coordinate");
      for (int k = 0; k < np; ++k) read_real("parametric coordinate");
      b_.add_node(tags[i], p);
    }
    seen += n;
  }
  if (seen != total)
    c_.fail(fmt::format("$Nodes declares {} nodes but its blocks hold {}", total, seen));
}

void MshReader::elements22() {
  std::size_t n = c_.count("number of elements", binary_ ? 12 : 8);
  long long v[125];
  if (!binary_) {
    for (std::size_t i = 0; i < n; ++i) {
      long long elem = c_.integer("element tag");
      long long type = c_.integer("element type");
      GmshType t = type_of(type);
      std::size_t ntags = c_.count("number of element tags", 2);
      int phys = 0;
      for (std::size_t k = 0; k < ntags; ++k) {
        int tag = to_int(c_.integer("element tag value"), "element tag value");
        if (k == 0) phys = tag;
      }
      for (int k = 0; k < t.nodes; ++k) v[k] = c_.integer("element node");
      add(t, elem, v, phys);
    }
    return;
  }
  c_.skip_newline();
  std::size_t done = 0;
  while (done < n) {
    long long type = read_int("element type");
    GmshType t = type_of(type);
    long long follow = read_int("number of elements in block");
    long long ntags = read_int("number of element tags");
    if (follow <= 0 || static_cast<std::size_t>(follow) > n - done)
      c_.fail(fmt::format("bad element block size {}", follow));
    if (ntags < 0 || ntags > 1000) c_.fail(fmt::format("bad number of element tags {}", ntags));
    c_.check_count(static_cast<std::size_t>(follow),
                   4 * static_cast<std::size_t>(1 + ntags + t.nodes),
                   "number of elements in block");
    for (long long i = 0; i < follow; ++i) {
      long long elem = read_int("element tag");
      int phys = 0;
      for (long long k = 0; k < ntags; ++k) {
        int tag = static_cast<int>(read_int("element tag value"));
        if (k == 0) phys = tag;
      }
      for (int k = 0; k < t.nodes; ++k) v[k] = read_int("element node");
      add(t, elem, v, phys);
    }
    done += static_cast<std::size_t>(follow);
  }
}

void MshReader::elements41() {
  if (binary_) c_.skip_newline();
  std::size_t blocks = read_count("number of element blocks", binary_ ? 20 : 8);
  std::size_t total = read_count("number of elements", binary_ ? 16 : 4);
  read_size("minimum element tag");
  read_size("maximum element tag");
  std::size_t seen = 0;
  long long v[125];
  for (std::size_t bl = 0; bl < blocks; ++bl) {
    int dim = to_int(read_int("entity dimension"), "entity dimension");
    int entity = to_int(read_int("entity tag"), "entity tag");
    long long type = read_int("element type");
    GmshType t = type_of(type);
    std::size_t n = read_count("number of elements in block",
                               (binary_ ? 8 : 2) * static_cast<std::size_t>(1 + t.nodes));
    auto it = entity_phys_.find({dim, entity});
    int phys = it == entity_phys_.end() ? 0 : it->second;
    for (std::size_t i = 0; i < n; ++i) {
      long long elem = read_size("element tag");
      for (int k = 0; k < t.nodes; ++k) v[k] = read_size("element node");
      add(t, elem, v, phys);
    }
    seen += n;
  }
  if (seen != total)
    c_.fail(fmt::format("$Elements declares {} elements but its blocks hold {}", total, seen));
}

Mesh MshReader::run() {
  header();
  bool have_nodes = false, have_elements = false;
  while (!c_.at_end()) {
    std::string tok(c_.token("a section"));
    if (tok.size() < 2 || tok[0] != '$')
      c_.fail(fmt::format("expected a $Section, found '{}'", tok.substr(0, 40)));
    std::string name = tok.substr(1);
    if (name == "PhysicalNames") {
      physical_names();
    } else if (name == "Entities" && version_ == 41) {
      if (binary_) c_.skip_newline();
      entities41();
    } else if (name == "Nodes" || (name == "ParametricNodes" && version_ == 2)) {
      if (have_nodes) c_.fail("second $Nodes section");
      if (name == "ParametricNodes" && binary_) c_.fail("binary $ParametricNodes not supported");
      version_ == 2 ? nodes22(name == "ParametricNodes") : nodes41();
      have_nodes = true;
    } else if (name == "Elements") {
      if (have_elements) c_.fail("second $Elements section");
      version_ == 2 ? elements22() : elements41();
      have_elements = true;
    } else {
      if (!c_.skip_past("$End" + name))
        c_.fail_file(fmt::format("section ${} is not closed", name));
      continue;
    }
    c_.expect("$End" + name);
  }
  if (!have_nodes) c_.fail_file("no $Nodes section");
  if (!have_elements) c_.fail_file("no $Elements section");
  return b_.finish(std::move(names_));
}

}  // namespace

Mesh read_msh(std::string_view text, const std::string& path) {
  return MshReader(text, path).run();
}

}  // namespace ila::io
