// Internals shared by the mesh format readers and writers: a bounds-checked cursor over the file
// bytes, node/element collection with tag resolution, and the per-format entry points.
#pragma once
#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ila/error.hpp"
#include "ila/io.hpp"
#include "ila/mesh.hpp"

namespace ila::io {

/// Reads tokens, numbers, lines and raw binary values from a file held in memory. Every failure
/// throws InputError("PATH: problem (line N)"); nothing is read past the end of the text.
class Cursor {
 public:
  /// A cursor at the start of `text`; `path` names the file in messages.
  Cursor(std::string_view text, std::string path) : text_(text), path_(std::move(path)) {}

  /// Throw InputError naming the file and the current line.
  [[noreturn]] void fail(const std::string& problem) const;
  /// Throw InputError naming the file only (problems of the whole file).
  [[noreturn]] void fail_file(const std::string& problem) const;
  /// Skip spaces, tabs, carriage returns and newlines.
  void skip_space();
  /// True when only whitespace is left.
  bool at_end();
  /// The next whitespace-delimited token; fails at end of file ("truncated ... while reading
  /// WHAT").
  std::string_view token(const char* what);
  /// The next token without consuming it (empty at end of file).
  std::string_view peek();
  /// The rest of the current line (without the newline) and move past the newline.
  std::string_view line();
  /// A signed integer token.
  long long integer(const char* what);
  /// A finite floating-point token (NaN / Inf rejected).
  double real(const char* what);
  /// A non-negative count that cannot exceed the bytes left divided by `min_bytes` per item.
  std::size_t count(const char* what, std::size_t min_bytes);
  /// Check that a count read from the file fits in what is left (min_bytes per item).
  void check_count(std::size_t n, std::size_t min_bytes, const char* what) const;
  /// Expect the token `want` next.
  void expect(std::string_view want);
  /// Skip one line ending ("\n" or "\r\n") if present (before binary blocks).
  void skip_newline();
  /// Raw binary value of type T, byte-swapped when `swap`.
  template <class T>
  T binary(bool swap, const char* what) {
    if (text_.size() - pos_ < sizeof(T)) truncated(what);
    std::array<char, sizeof(T)> b;
    std::memcpy(b.data(), text_.data() + pos_, sizeof(T));
    if (swap)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, b.data(), sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  /// Binary double that must be finite.
  double binary_real(bool swap, const char* what);
  /// Skip spaces and tabs; true at a line end, a '#' comment or the end of the file.
  bool at_line_end();
  /// Move to the byte offset `pos` (clamped to the text).
  void seek(std::size_t pos) { pos_ = pos < text_.size() ? pos : text_.size(); }
  /// Move to just after the next occurrence of `needle`; false (and at end) when absent.
  bool skip_past(std::string_view needle);
  /// Bytes not yet consumed.
  std::size_t left() const { return text_.size() - pos_; }
  /// Current byte offset.
  std::size_t pos() const { return pos_; }
  /// The whole text.
  std::string_view text() const { return text_; }
  /// The file name used in messages.
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void truncated(const char* what) const;
  std::string_view text_;  ///< file contents
  std::string path_;       ///< file name for messages
  std::size_t pos_ = 0;    ///< read position in text_
};

/// Element shapes a reader can meet, the accepted three first.
enum class Shape { Line, Quad, Hex, Other };

/// Collects nodes (by file tag) and elements (by file tag and node tags) while a file is parsed,
/// then resolves node tags to indices and builds the Mesh in element-tag order.
class MeshBuilder {
 public:
  /// A builder for the file `path`.
  explicit MeshBuilder(std::string path) : path_(std::move(path)) {}
  /// Add a node with its file tag.
  void add_node(long long tag, Vec3 p) { nodes_.push_back({tag, p}); }
  /// Add an accepted element; `nodes` holds 2, 4 or 8 node tags by shape.
  void add_element(Shape shape, long long elem_tag, const long long* nodes, int tag);
  /// Count an unsupported element, described like "triangles" in the rejection message.
  void reject(const std::string& plural_name, std::size_t n = 1) { rejected_[plural_name] += n; }
  /// Build the mesh: throws on duplicate/missing nodes and rejected elements, detects the kind.
  Mesh finish(std::map<std::pair<int, int>, std::string> names = {});

 private:
  /// A node as read: file tag and position.
  struct Node {
    long long tag;  ///< tag in the file
    Vec3 p;         ///< coordinates
  };
  /// An element as read.
  struct Element {
    long long elem_tag;            ///< element tag in the file (sort key)
    std::array<long long, 8> v{};  ///< node tags (first 2/4/8 used)
    int tag;                       ///< physical tag
  };
  std::string path_;                             ///< file name for messages
  std::vector<Node> nodes_;                      ///< nodes in file order
  std::vector<Element> elems_[3];                ///< lines, quads, hexes
  std::map<std::string, std::size_t> rejected_;  ///< unsupported element kind -> count
};

/// Set kind from the elements and coordinates (hexes: Volume; flat quads: Planar; else Surface)
/// and snap tiny z to 0 on planar meshes. Throws InputError when there is no quad or hex.
void classify(Mesh& mesh, const std::string& path);
/// Check a mesh before writing: indices in range, tags sized, finite coordinates.
void check_for_write(const Mesh& mesh, const std::string& path);
/// A copy with consistent orientation: planar quads counter-clockwise from +z, hexes with
/// positive volume, boundary quads of volumes facing away from their hex.
Mesh oriented(const Mesh& mesh);
/// True when oriented(mesh) would equal mesh (planar meshes with sized tags only; false for the
/// other kinds): the writer then needs no copy.
bool is_oriented(const Mesh& mesh);
/// Signed volume of a trilinear hex (exact 2x2x2 Gauss).
double hex_volume(const Mesh& mesh, const Hex& h);

/// Gmsh MSH 2.x / 4.1, ASCII or binary, either endianness.
Mesh read_msh(std::string_view text, const std::string& path);
/// Gmsh MSH 4.1 (version 41) or 2.2 (version 22), ASCII.
std::string write_msh(const Mesh& mesh, int version);
/// write_msh handing the text to `sink` in pieces of about a megabyte (never held whole).
void write_msh(const Mesh& mesh, int version, const ChunkSink& sink);
/// VTK legacy ASCII unstructured grid (or polydata).
Mesh read_vtk(std::string_view text, const std::string& path);
/// VTK legacy 4.2 ASCII with a cell field "tag".
std::string write_vtk(const Mesh& mesh);
/// VTK XML unstructured grid with inline ASCII (or raw base64) arrays.
Mesh read_vtu(std::string_view text, const std::string& path);
/// VTK XML unstructured grid, inline ASCII, with a cell field "tag".
std::string write_vtu(const Mesh& mesh);
/// Wavefront OBJ: vertices, quad faces, lines, groups as tags.
Mesh read_obj(std::string_view text, const std::string& path);
/// Wavefront OBJ with "g tag_N" groups.
std::string write_obj(const Mesh& mesh, const std::string& path);
/// Object File Format: quad faces only.
Mesh read_off(std::string_view text, const std::string& path);
/// Object File Format with quads.
std::string write_off(const Mesh& mesh, const std::string& path);
/// Abaqus input deck (nodes, elements, element and node sets per tag).
std::string write_inp(const Mesh& mesh);

/// A file token for messages: at most 40 characters, bytes outside printable ASCII as '?'.
std::string shown(std::string_view token);

/// Shortest text that reads back as the same double.
std::string format_real(double v);

}  // namespace ila::io
