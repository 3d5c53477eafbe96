// VTK XML unstructured grid (.vtu): written with inline ASCII arrays; read from ASCII, inline
// base64 and appended (raw or base64) arrays, zlib-compressed or not (meshio's and ParaView's
// defaults).
#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>

#include "io/format_detail.hpp"

namespace ila::io {

namespace {

/// One XML start or end tag.
struct XmlTag {
  std::string name;                          ///< element name
  bool closing = false;                      ///< "</name>"
  bool empty = false;                        ///< "<name ... />"
  std::map<std::string, std::string> attrs;  ///< attributes
  std::size_t content = 0;                   ///< offset just after '>'
};

/// A minimal XML tag scanner over the file text (no DTDs, entities are left as they are).
class XmlScanner {
 public:
  explicit XmlScanner(Cursor& c) : c_(c) {}
  /// The next tag; false at end of file.
  bool next(XmlTag& tag) {
    std::string_view t = c_.text();
    while (true) {
      std::size_t lt = t.find('<', c_.pos());
      if (lt == std::string_view::npos) return false;
      c_.seek(lt);
      auto skip = [&](std::string_view open, std::string_view close) {
        if (t.substr(lt, open.size()) != open) return false;
        c_.seek(lt + open.size());
        if (!c_.skip_past(close)) c_.fail("unterminated XML markup");
        return true;
      };
      if (skip("<?", "?>") || skip("<!--", "-->") || skip("<![CDATA[", "]]>") || skip("<!", ">"))
        continue;
      break;
    }
    tag = XmlTag{};
    std::size_t p = c_.pos() + 1;
    if (p < t.size() && t[p] == '/') {
      tag.closing = true;
      ++p;
    }
    auto name_char = [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == ':' || ch == '-' ||
             ch == '.';
    };
    std::size_t b = p;
    while (p < t.size() && name_char(t[p])) ++p;
    if (p == b) c_.fail("malformed XML tag");
    tag.name = std::string(t.substr(b, p - b));
    while (true) {
      while (p < t.size() && std::isspace(static_cast<unsigned char>(t[p]))) ++p;
      if (p >= t.size()) c_.fail("unterminated XML tag");
      if (t[p] == '>') {
        ++p;
        break;
      }
      if (t[p] == '/' && p + 1 < t.size() && t[p + 1] == '>') {
        tag.empty = true;
        p += 2;
        break;
      }
      std::size_t ab = p;
      while (p < t.size() && name_char(t[p])) ++p;
      if (p == ab) c_.fail("malformed XML attribute");
      std::string key(t.substr(ab, p - ab));
      while (p < t.size() && std::isspace(static_cast<unsigned char>(t[p]))) ++p;
      if (p >= t.size() || t[p] != '=') c_.fail("malformed XML attribute");
      ++p;
      while (p < t.size() && std::isspace(static_cast<unsigned char>(t[p]))) ++p;
      if (p >= t.size() || (t[p] != '"' && t[p] != '\'')) c_.fail("malformed XML attribute");
      char q = t[p++];
      std::size_t vb = p;
      while (p < t.size() && t[p] != q) ++p;
      if (p >= t.size()) c_.fail("unterminated XML attribute");
      tag.attrs[key] = std::string(t.substr(vb, p - vb));
      ++p;
    }
    c_.seek(p);
    tag.content = p;
    return true;
  }

 private:
  Cursor& c_;  ///< the file
};

/// Decode base64 text (whitespace ignored); false on a bad character.
bool base64(std::string_view in, std::string& out) {
  unsigned acc = 0;
  int bits = 0;
  for (char ch : in) {
    int v;
    if (ch >= 'A' && ch <= 'Z')
      v = ch - 'A';
    else if (ch >= 'a' && ch <= 'z')
      v = ch - 'a' + 26;
    else if (ch >= '0' && ch <= '9')
      v = ch - '0' + 52;
    else if (ch == '+')
      v = 62;
    else if (ch == '/')
      v = 63;
    else if (ch == '=' || std::isspace(static_cast<unsigned char>(ch)))
      continue;
    else
      return false;
    acc = (acc << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xffu));
    }
  }
  return true;
}

/// Size in bytes of a VTK XML scalar type name (0 when unknown).
std::size_t type_size(const std::string& t) {
  if (t == "Int8" || t == "UInt8") return 1;
  if (t == "Int16" || t == "UInt16") return 2;
  if (t == "Int32" || t == "UInt32" || t == "Float32") return 4;
  if (t == "Int64" || t == "UInt64" || t == "Float64") return 8;
  return 0;
}

/// "Read every value" for ArrayReader::values.
constexpr std::size_t kAll = static_cast<std::size_t>(-1);

/// Reads the numbers of one DataArray element.
struct ArrayReader {
  Cursor& c;                           ///< the file
  const XmlTag& tag;                   ///< the DataArray tag
  std::string header_type = "UInt32";  ///< UInt32 or UInt64 (size prefix of binary blocks)
  bool compressed = false;             ///< the file declares a compressor

  std::string_view appended = {};  ///< raw bytes after the '_' of <AppendedData> (may be empty)
  bool appended_base64 = false;    ///< <AppendedData encoding="base64">
  std::uint64_t max_bytes =
      UINT64_MAX;  ///< no array of the piece can need more (decompression cap)

  /// An integer of the block header (UInt32 or UInt64, little-endian) at byte i of `h`.
  std::uint64_t header_at(std::string_view h, std::size_t i) const {
    std::size_t hs = header_type == "UInt64" ? 8 : 4;
    if (h.size() < (i + 1) * hs) c.fail("binary DataArray header truncated");
    std::uint64_t v = 0;
    std::memcpy(&v, h.data() + i * hs, hs);
    return v;
  }
  /// Decode exactly `bytes` bytes of base64 from the start of `src` (fails if too short).
  std::string decode(std::string_view src, std::uint64_t bytes) const {
    std::uint64_t chars = (bytes + 2) / 3 * 4;
    if (chars > src.size()) c.fail("binary DataArray shorter than its declared size");
    std::string out;
    if (!base64(src.substr(0, static_cast<std::size_t>(chars)), out))
      c.fail("bad base64 data in DataArray");
    return out;
  }
  /// The array's raw bytes: inline base64 or appended (raw or base64), optionally zlib-compressed
  /// in VTK's blocked layout (header: blocks, block size, last block size, compressed sizes).
  std::string payload(bool in_appended) const {
    std::size_t hs = header_type == "UInt64" ? 8 : 4;
    std::string_view src;
    bool encoded = true;
    if (in_appended) {
      if (appended.empty()) c.fail("appended DataArray without <AppendedData>");
      auto it = tag.attrs.find("offset");
      if (it == tag.attrs.end()) c.fail("appended DataArray without offset");
      Cursor num(it->second, c.path());
      long long off = num.integer("offset");
      if (off < 0 || static_cast<std::size_t>(off) >= appended.size())
        c.fail(fmt::format("appended DataArray offset {} outside the data", off));
      src = appended.substr(static_cast<std::size_t>(off));
      encoded = appended_base64;
    } else {
      std::size_t end = c.text().find('<', tag.content);
      if (end == std::string_view::npos) c.fail("unterminated DataArray");
      src = c.text().substr(tag.content, end - tag.content);
      std::size_t b = 0;
      while (b < src.size() && std::isspace(static_cast<unsigned char>(src[b]))) ++b;
      src.remove_prefix(b);
    }
    // Raw (appended) data is read in place; base64 is decoded span by span.
    auto take = [&](std::size_t from, std::uint64_t bytes) -> std::string {
      if (!encoded) {
        if (from > src.size() || bytes > src.size() - from)
          c.fail("binary DataArray shorter than its declared size");
        return std::string(src.substr(from, static_cast<std::size_t>(bytes)));
      }
      return decode(src, from + bytes).substr(from);
    };
    if (!compressed) {
      std::uint64_t nbytes = header_at(take(0, hs), 0);
      return take(hs, nbytes);
    }
    std::uint64_t blocks = header_at(take(0, hs), 0);
    if (blocks > src.size()) c.fail("bad compressed DataArray header");
    std::size_t head = static_cast<std::size_t>(3 + blocks) * hs;
    std::string h = take(0, head);
    std::uint64_t block_size = header_at(h, 1), last = header_at(h, 2), total = 0;
    for (std::size_t k = 0; k < blocks; ++k) {
      std::uint64_t csize = header_at(h, 3 + k);
      if (csize > src.size() || total + csize > src.size())
        c.fail("bad compressed DataArray header");
      total += csize;
    }
    // Uncompressed size: full blocks plus the last (partial) one; capped, without overflow.
    std::uint64_t tail = blocks == 0 ? 0 : last != 0 ? last : block_size;
    if (tail > max_bytes || (blocks > 1 && block_size > (max_bytes - tail) / (blocks - 1)))
      c.fail("compressed DataArray larger than its piece can need");
    // Base64 header and blocks are encoded separately: the blocks start after the header's chars.
    std::size_t data_from = encoded ? static_cast<std::size_t>((head + 2) / 3 * 4) : head;
    std::string packed = encoded ? decode(src.substr(std::min(data_from, src.size())), total)
                                 : take(data_from, total);
    std::string out;
    std::size_t at = 0;
    for (std::size_t k = 0; k < blocks; ++k) {
      std::uint64_t want = k + 1 == blocks && last != 0 ? last : block_size;
      std::uint64_t csize = header_at(h, 3 + k);
      if (want > 1032 * csize + 64) c.fail("bad compressed DataArray block size");
      std::string block(static_cast<std::size_t>(want), '\0');
      uLongf got = static_cast<uLongf>(want);
      if (uncompress(reinterpret_cast<Bytef*>(block.data()), &got,
                     reinterpret_cast<const Bytef*>(packed.data() + at),
                     static_cast<uLong>(csize)) != Z_OK ||
          got != want)
        c.fail("corrupt compressed DataArray");
      out += block;
      at += static_cast<std::size_t>(csize);
    }
    return out;
  }

  /// Exactly n values as doubles (finite); every value of the array when n is kAll.
  std::vector<double> values(std::size_t n) const {
    auto it = tag.attrs.find("format");
    std::string format = it == tag.attrs.end() ? "ascii" : it->second;
    std::string type = tag.attrs.count("type") ? tag.attrs.at("type") : "";
    std::vector<double> v;
    if (format == "ascii") {
      // Numbers run up to the next tag: a cursor over the text that ends there.
      std::size_t end = std::min(c.text().find('<', tag.content), c.text().size());
      Cursor a(c.text().substr(0, end), c.path());
      a.seek(tag.content);
      if (n == kAll) {
        while (!a.at_end()) v.push_back(a.real("array value"));
        return v;
      }
      v.reserve(std::min<std::size_t>(n, a.left() / 2 + 1));
      for (std::size_t i = 0; i < n; ++i) {
        if (a.at_end()) a.fail(fmt::format("DataArray holds {} values, {} expected", i, n));
        v.push_back(a.real("array value"));
      }
      if (!a.at_end()) a.fail(fmt::format("DataArray holds more than {} values", n));
      return v;
    }
    if (format != "binary" && format != "appended")
      c.fail(fmt::format("unknown DataArray format '{}'", format.substr(0, 20)));
    std::size_t size = type_size(type);
    if (size == 0) c.fail(fmt::format("unsupported DataArray type '{}'", type.substr(0, 20)));
    std::string bytes = payload(format == "appended");
    if (n == kAll) n = bytes.size() / size;
    if (n > bytes.size() / size) c.fail("binary DataArray shorter than its declared size");
    const char* p = bytes.data();
    v.reserve(n);
    for (std::size_t i = 0; i < n; ++i, p += size) {
      double x = 0;
      auto get = [&](auto z) {
        std::memcpy(&z, p, sizeof z);
        x = static_cast<double>(z);
      };
      if (type == "Int8")
        get(std::int8_t{});
      else if (type == "UInt8")
        get(std::uint8_t{});
      else if (type == "Int16")
        get(std::int16_t{});
      else if (type == "UInt16")
        get(std::uint16_t{});
      else if (type == "Int32")
        get(std::int32_t{});
      else if (type == "UInt32")
        get(std::uint32_t{});
      else if (type == "Int64")
        get(std::int64_t{});
      else if (type == "UInt64")
        get(std::uint64_t{});
      else if (type == "Float32")
        get(float{});
      else
        get(double{});
      if (!std::isfinite(x)) c.fail("NaN or infinite value in DataArray");
      v.push_back(x);
    }
    return v;
  }
};

std::size_t attr_count(Cursor& c, const XmlTag& t, const char* key, std::size_t min_bytes) {
  auto it = t.attrs.find(key);
  if (it == t.attrs.end()) c.fail(fmt::format("<{}> without {}", t.name, key));
  Cursor num(it->second, c.path());
  long long n = num.integer(key);
  if (n < 0) c.fail(fmt::format("negative {}", key));
  c.check_count(static_cast<std::size_t>(n), min_bytes, key);
  return static_cast<std::size_t>(n);
}

}  // namespace

Mesh read_vtu(std::string_view text, const std::string& path) {
  Cursor c(text, path);
  XmlScanner xml(c);
  XmlTag t;
  if (!xml.next(t) || t.name != "VTKFile") c.fail_file("not a VTK XML file (no <VTKFile>)");
  if (t.attrs["type"] != "UnstructuredGrid")
    c.fail_file(fmt::format("VTK XML type '{}' not supported (UnstructuredGrid)",
                            t.attrs["type"].substr(0, 30)));
  if (t.attrs.count("byte_order") && t.attrs["byte_order"] != "LittleEndian")
    c.fail_file("big-endian VTU data is not supported");
  std::string compressor = t.attrs.count("compressor") ? t.attrs["compressor"] : "";
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    c.fail_file(
        fmt::format("VTU compressor '{}' not supported (zlib only)", compressor.substr(0, 40)));
  ArrayReader proto{c, t};
  proto.header_type = t.attrs.count("header_type") ? t.attrs["header_type"] : "UInt32";
  proto.compressed = !compressor.empty();
  // Appended data: the bytes after the '_' that follows <AppendedData ...>.
  if (std::size_t ap = text.find("<AppendedData"); ap != std::string_view::npos) {
    std::size_t gt = text.find('>', ap),
                us = text.find('_', gt == std::string_view::npos ? ap : gt);
    if (gt == std::string_view::npos || us == std::string_view::npos)
      c.fail_file("malformed <AppendedData>");
    std::string_view head = text.substr(ap, gt - ap);
    proto.appended_base64 = head.find("base64") != std::string_view::npos;
    proto.appended = text.substr(us + 1);
  }
  std::size_t npoints = 0, ncells = 0;
  bool piece = false;
  std::vector<double> points, conn, offsets, types, tags;
  bool tag_named = false;
  std::vector<std::string> stack;
  while (xml.next(t)) {
    if (t.closing) {
      if (!stack.empty() && stack.back() == t.name) stack.pop_back();
      if (t.name == "Piece") break;  // only the first piece is read
      continue;
    }
    if (t.name == "Piece") {
      if (piece) break;
      piece = true;
      // Compressed data can be far smaller than 6 bytes per point: then only 1 byte each.
      npoints = attr_count(c, t, "NumberOfPoints", proto.compressed ? 1 : 6);
      ncells = attr_count(c, t, "NumberOfCells", proto.compressed ? 1 : 4);
    }
    if (t.name != "DataArray") {
      if (!t.empty) stack.push_back(t.name);
      continue;
    }
    std::string parent = stack.empty() ? "" : stack.back();
    std::string name = t.attrs.count("Name") ? t.attrs["Name"] : "";
    const XmlTag here = t;
    ArrayReader ar{c,
                   here,
                   proto.header_type,
                   proto.compressed,
                   proto.appended,
                   proto.appended_base64,
                   8 * (3 * static_cast<std::uint64_t>(npoints) + 8 * ncells) + 64};
    if (parent == "Points") {
      points = ar.values(3 * npoints);
    } else if (parent == "Cells" && name == "connectivity") {
      conn = ar.values(kAll);
    } else if (parent == "Cells" && name == "offsets") {
      offsets = ar.values(ncells);
    } else if (parent == "Cells" && name == "types") {
      types = ar.values(ncells);
    } else if (parent == "CellData" && (name == "tag" || (name == "gmsh:physical" && !tag_named))) {
      tags = ar.values(ncells);
      tag_named = name == "tag";
    }
    if (!here.empty && !c.skip_past("</DataArray>")) c.fail("unterminated DataArray");
  }
  if (!piece) c.fail_file("no <Piece> in the file");
  if (points.size() != 3 * npoints) c.fail_file("no <Points> array");
  if (types.size() != ncells || offsets.size() != ncells)
    c.fail_file("missing cell offsets or types");
  MeshBuilder b(path);
  for (std::size_t i = 0; i < npoints; ++i)
    b.add_node(static_cast<long long>(i), {points[3 * i], points[3 * i + 1], points[3 * i + 2]});
  std::size_t start = 0;
  for (std::size_t i = 0; i < ncells; ++i) {
    double end = offsets[i];
    if (end < static_cast<double>(start) || end > static_cast<double>(conn.size()))
      c.fail_file(fmt::format("cell {} has bad offset {}", i, end));
    auto e = static_cast<std::size_t>(end);
    std::size_t k = e - start;
    long long v[8];
    auto t_ = static_cast<long long>(types[i]);
    auto need = [&](std::size_t want) {
      if (k != want)
        c.fail_file(fmt::format("cell {} of type {} has {} points, not {}", i, t_, k, want));
      for (std::size_t j = 0; j < k; ++j) {
        double x = conn[start + j];
        if (x < 0 || x >= static_cast<double>(npoints))
          c.fail_file(fmt::format("cell {} refers to point {} of {}", i, x, npoints));
        v[j] = static_cast<long long>(x);
      }
    };
    int tag = tags.empty() ? 0 : static_cast<int>(std::lround(std::clamp(tags[i], -2e9, 2e9)));
    auto id = static_cast<long long>(i);
    switch (t_) {
      case 1:
      case 2:
        break;
      case 3:
        need(2);
        b.add_element(Shape::Line, id, v, tag);
        break;
      case 9:
        need(4);
        b.add_element(Shape::Quad, id, v, tag);
        break;
      case 12:
        need(8);
        b.add_element(Shape::Hex, id, v, tag);
        break;
      case 5:
        b.reject("triangles");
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
        b.reject(fmt::format("cells of VTK type {}", t_));
        break;
    }
    start = e;
  }
  return b.finish();
}

std::string write_vtu(const Mesh& m) {
  std::size_t n = m.segs.size() + m.quads.size() + m.hexes.size();
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
      "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n";
  auto o = std::back_inserter(out);
  fmt::format_to(o, "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", m.nodes.size(), n);
  out += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : m.nodes)
    fmt::format_to(o, "{} {} {}\n", format_real(p.x), format_real(p.y), format_real(p.z));
  out += "</DataArray>\n</Points>\n<Cells>\n";
  out += "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  auto cells = [&](const auto& block) {
    for (const auto& e : block) {
      for (std::size_t i = 0; i < e.size(); ++i) {
        if (i) out += ' ';
        fmt::format_to(o, "{}", e[i]);
      }
      out += '\n';
    }
  };
  cells(m.segs);
  cells(m.quads);
  cells(m.hexes);
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t off = 0;
  for (std::size_t i = 0; i < m.segs.size(); ++i) fmt::format_to(o, "{}\n", off += 2);
  for (std::size_t i = 0; i < m.quads.size(); ++i) fmt::format_to(o, "{}\n", off += 4);
  for (std::size_t i = 0; i < m.hexes.size(); ++i) fmt::format_to(o, "{}\n", off += 8);
  out += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < m.segs.size(); ++i) out += "3\n";
  for (std::size_t i = 0; i < m.quads.size(); ++i) out += "9\n";
  for (std::size_t i = 0; i < m.hexes.size(); ++i) out += "12\n";
  out += "</DataArray>\n</Cells>\n<CellData Scalars=\"tag\">\n";
  out += "<DataArray type=\"Int32\" Name=\"tag\" format=\"ascii\">\n";
  for (const auto* t : {&m.seg_tags, &m.quad_tags, &m.hex_tags})
    for (int v : *t) fmt::format_to(o, "{}\n", v);
  out += "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

}  // namespace ila::io
