// The cursor, the mesh builder and the kind/orientation rules shared by every mesh format.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "io/format_detail.hpp"

namespace ila::io {

std::string shown(std::string_view t) {
  std::string s(t.substr(0, 40));
  if (t.size() > 40) s += "...";
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return s;
}

namespace {
/// A message on one line with no terminal control bytes (file bytes may end up in it).
std::string printable(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
  return s;
}
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
}  // namespace

void Cursor::fail(const std::string& problem) const {
  std::size_t line = 1 + static_cast<std::size_t>(std::count(
                             text_.begin(), text_.begin() + static_cast<long>(pos_), '\n'));
  throw InputError(fmt::format("{}: {} (line {})", path_, printable(problem), line));
}

void Cursor::fail_file(const std::string& problem) const {
  throw InputError(fmt::format("{}: {}", path_, printable(problem)));
}

void Cursor::truncated(const char* what) const {
  fail_file(fmt::format("truncated file: ended while reading {}", what));
}

void Cursor::skip_space() {
  while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
}

bool Cursor::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

std::string_view Cursor::token(const char* what) {
  skip_space();
  if (pos_ >= text_.size()) truncated(what);
  std::size_t b = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
  return text_.substr(b, pos_ - b);
}

bool Cursor::at_line_end() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  return pos_ >= text_.size() || text_[pos_] == '\n' || text_[pos_] == '\r' || text_[pos_] == '#';
}

std::string_view Cursor::peek() {
  skip_space();
  std::size_t e = pos_;
  while (e < text_.size() && !is_space(text_[e])) ++e;
  return text_.substr(pos_, e - pos_);
}

std::string_view Cursor::line() {
  std::size_t b = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::size_t e = pos_;
  if (pos_ < text_.size()) ++pos_;
  if (e > b && text_[e - 1] == '\r') --e;
  return text_.substr(b, e - b);
}

long long Cursor::integer(const char* what) {
  std::string_view t = token(what);
  std::string_view u = t;
  if (u.size() > 1 && u[0] == '+') u.remove_prefix(1);
  long long v = 0;
  auto [p, ec] = std::from_chars(u.data(), u.data() + u.size(), v);
  if (ec != std::errc() || p != u.data() + u.size())
    fail(fmt::format("expected an integer {}, found '{}'", what, shown(t)));
  return v;
}

double Cursor::real(const char* what) {
  std::string_view t = token(what);
  std::string_view u = t;
  if (u.size() > 1 && u[0] == '+') u.remove_prefix(1);
  double v = 0;
  auto [p, ec] = std::from_chars(u.data(), u.data() + u.size(), v);
  if (ec == std::errc::result_out_of_range)
    fail(fmt::format("{} '{}' out of range", what, shown(t)));
  if (ec != std::errc() || p != u.data() + u.size())
    fail(fmt::format("expected a number for {}, found '{}'", what, shown(t)));
  if (!std::isfinite(v)) fail(fmt::format("NaN or infinite {} '{}'", what, shown(t)));
  return v;
}

double Cursor::binary_real(bool swap, const char* what) {
  double v = binary<double>(swap, what);
  if (!std::isfinite(v)) fail(fmt::format("NaN or infinite {}", what));
  return v;
}

std::size_t Cursor::count(const char* what, std::size_t min_bytes) {
  long long n = integer(what);
  if (n < 0) fail(fmt::format("negative {} {}", what, n));
  check_count(static_cast<std::size_t>(n), min_bytes, what);
  return static_cast<std::size_t>(n);
}

void Cursor::check_count(std::size_t n, std::size_t min_bytes, const char* what) const {
  if (min_bytes == 0) min_bytes = 1;
  if (n > left() / min_bytes)
    fail(fmt::format("truncated file: {} {} is more than the rest of the file can hold", what, n));
}

void Cursor::expect(std::string_view want) {
  std::string what = fmt::format("'{}'", want);
  std::string_view t = token(what.c_str());
  if (t != want) fail(fmt::format("expected '{}', found '{}'", want, shown(t)));
}

void Cursor::skip_newline() {
  // Only a real line ending: binary data may start with a byte equal to '\r'.
  if (pos_ + 1 < text_.size() && text_[pos_] == '\r' && text_[pos_ + 1] == '\n')
    pos_ += 2;
  else if (pos_ < text_.size() && text_[pos_] == '\n')
    ++pos_;
}

bool Cursor::skip_past(std::string_view needle) {
  std::size_t f = text_.find(needle, pos_);
  if (f == std::string_view::npos) {
    pos_ = text_.size();
    return false;
  }
  pos_ = f + needle.size();
  return true;
}

void MeshBuilder::add_element(Shape shape, long long elem_tag, const long long* nodes, int tag) {
  static constexpr int kCount[3] = {2, 4, 8};
  auto s = static_cast<int>(shape);
  Element e{elem_tag, {}, tag};
  std::copy(nodes, nodes + kCount[s], e.v.begin());
  elems_[s].push_back(e);
}

Mesh MeshBuilder::finish(std::map<std::pair<int, int>, std::string> names) {
  if (!rejected_.empty()) {
    std::string list;
    std::size_t k = 0;
    for (const auto& [what, n] : rejected_) {
      if (k++) list += k == rejected_.size() ? " and " : ", ";
      list += fmt::format("{} {}", n, what);
    }
    throw InputError(
        fmt::format("{}: contains {}; ilamesh needs all-quad or all-hex", path_, list));
  }
  std::stable_sort(nodes_.begin(), nodes_.end(),
                   [](const Node& a, const Node& b) { return a.tag < b.tag; });
  for (std::size_t i = 1; i < nodes_.size(); ++i)
    if (nodes_[i].tag == nodes_[i - 1].tag)
      throw InputError(fmt::format("{}: node {} defined twice", path_, nodes_[i].tag));
  if (nodes_.size() > static_cast<std::size_t>(INT32_MAX))
    throw InputError(fmt::format("{}: too many nodes", path_));
  bool contiguous = nodes_.empty() || nodes_.back().tag - nodes_.front().tag + 1 ==
                                          static_cast<long long>(nodes_.size());
  auto index_of = [&](long long tag, long long elem) -> Index {
    if (contiguous) {
      if (!nodes_.empty() && tag >= nodes_.front().tag && tag <= nodes_.back().tag)
        return static_cast<Index>(tag - nodes_.front().tag);
    } else {
      auto it = std::lower_bound(nodes_.begin(), nodes_.end(), tag,
                                 [](const Node& n, long long t) { return n.tag < t; });
      if (it != nodes_.end() && it->tag == tag) return static_cast<Index>(it - nodes_.begin());
    }
    throw InputError(
        fmt::format("{}: element {} refers to node {}, which does not exist", path_, elem, tag));
  };
  Mesh m;
  m.nodes.reserve(nodes_.size());
  for (const Node& n : nodes_) m.nodes.push_back(n.p);
  for (auto& block : elems_)
    std::stable_sort(block.begin(), block.end(),
                     [](const Element& a, const Element& b) { return a.elem_tag < b.elem_tag; });
  auto convert = [&](const std::vector<Element>& in, auto& out, std::vector<int>& tags) {
    out.reserve(in.size());
    tags.reserve(in.size());
    for (const Element& e : in) {
      typename std::decay_t<decltype(out)>::value_type c{};
      for (std::size_t i = 0; i < c.size(); ++i) c[i] = index_of(e.v[i], e.elem_tag);
      out.push_back(c);
      tags.push_back(e.tag);
    }
  };
  convert(elems_[0], m.segs, m.seg_tags);
  convert(elems_[1], m.quads, m.quad_tags);
  convert(elems_[2], m.hexes, m.hex_tags);
  m.names = std::move(names);
  classify(m, path_);
  return m;
}

void classify(Mesh& m, const std::string& path) {
  m.normalise_tags();
  if (m.quads.empty() && m.hexes.empty())
    throw InputError(fmt::format(
        "{}: no quadrilateral or hexahedral elements; ilamesh needs all-quad or all-hex", path));
  if (!m.hexes.empty()) {
    m.kind = MeshKind::Volume;
    return;
  }
  Vec3 lo = m.nodes.empty() ? Vec3{} : m.nodes[0], hi = lo;
  for (const Vec3& p : m.nodes) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  double size = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  if (!(size > 0)) size = 1;
  double tol = 1e-9 * size;
  bool flat = std::all_of(m.nodes.begin(), m.nodes.end(),
                          [&](const Vec3& p) { return std::abs(p.z) <= tol; });
  m.kind = flat ? MeshKind::Planar : MeshKind::Surface;
  if (flat)
    for (Vec3& p : m.nodes) p.z = 0;
}

void check_for_write(const Mesh& m, const std::string& path) {
  auto n = static_cast<Index>(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const Vec3& p = m.nodes[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(
          fmt::format("{}: cannot write: node {} has a NaN or infinite coordinate", path, i));
  }
  auto check = [&](const auto& block, const std::vector<int>& tags, const char* what) {
    if (!tags.empty() && tags.size() != block.size())
      throw InputError(fmt::format("{}: cannot write: {} {} but {} tags", path, block.size(), what,
                                   tags.size()));
    for (std::size_t e = 0; e < block.size(); ++e)
      for (Index v : block[e])
        if (v < 0 || v >= n)
          throw InputError(
              fmt::format("{}: cannot write: {} {} refers to node {} of {}", path, what, e, v, n));
  };
  check(m.segs, m.seg_tags, "segment");
  check(m.quads, m.quad_tags, "quad");
  check(m.hexes, m.hex_tags, "hex");
}

std::string format_real(double v) {
  return fmt::format("{}", v);
}

}  // namespace ila::io
