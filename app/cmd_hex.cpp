// ila hex SURFACE -o OUT: all-hex mesh of the volume bounded by a closed all-quad surface (3-D
// ILA: directional sweeps of prismatic and two-shell surfaces, else the general front of
// inward layers + a mapped core; see README).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/hex.hpp"
#include "ila/io.hpp"
#include "ila/quality.hpp"

namespace ila::app {
namespace {

/// Options of `ila hex`.
struct HexArgs {
  std::string surface;         ///< input closed quad surface
  std::string out;             ///< output hex mesh
  std::optional<double> size;  ///< --size H
  std::string size_expr;       ///< --size-expr EXPR (size as an expression in x, y, z)
  std::string fields;          ///< --fields FILE (size / aspect / priority fields, JSON)
  std::string report;          ///< --report FILE (JSON)
  std::string trace;           ///< --trace FILE (JSON lines)
  std::string dump;            ///< --dump-on-failure DIR
  bool allow_change = false;   ///< --allow-boundary-change
  int smooth = 0;              ///< --smooth N
  int inward_layers = 2;       ///< --inward-layers N (general front)
  bool validate = false;       ///< --validate: replay every hex against the front (debug)
};

/// Refuse an output that cannot hold hexes or whose folder does not exist, before meshing.
void check_volume_output(const std::string& out) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(out).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  static const char* const kWritable[] = {".msh", ".msh22", ".msh41", ".vtk", ".vtu", ".inp"};
  if (std::find(std::begin(kWritable), std::end(kWritable), ext) == std::end(kWritable))
    throw InputError(fmt::format(
        "{}: unknown hex mesh extension '{}' (writable: .msh, .msh22, .vtk, .vtu, .inp)", out,
        ext));
  const fs::path dir = fs::path(out).parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw InputError(out + ": cannot write: No such file or directory");
}

/// Mean edge length of the quads (the default target size).
double mean_edge(const Mesh& m) {
  double sum = 0;
  std::size_t n = 0;
  for (const Quad& q : m.quads)
    for (int i = 0; i < 4; ++i) {
      const Index a = q[i], b = q[(i + 1) % 4];
      if (a < 0 || b < 0 || std::size_t(a) >= m.nodes.size() || std::size_t(b) >= m.nodes.size())
        continue;
      sum += norm(m.nodes[b] - m.nodes[a]);
      ++n;
    }
  return n && sum > 0 ? sum / double(n) : 1.0;
}

/// Bounding box of the nodes (the background grid of the size field).
Box mesh_box(const Mesh& m) {
  Box b{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  for (const Vec3& p : m.nodes) {
    b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), std::min(b.lo.z, p.z)};
    b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), std::max(b.hi.z, p.z)};
  }
  if (m.nodes.empty()) b = {{0, 0, 0}, {1, 1, 1}};
  return b;
}

/// Rules of a --fields file refer to surface tags: each tag's quads as closed polylines.
RuleGeometry surface_rules(const Mesh& m) {
  std::map<int, RuleGeometry::Entity> by_tag;
  for (std::size_t f = 0; f < m.quads.size(); ++f) {
    const int tag = f < m.quad_tags.size() ? m.quad_tags[f] : 0;
    auto& e = by_tag[tag];
    e.tag = tag;
    std::vector<Vec3> line;
    for (int i = 0; i <= 4; ++i) line.push_back(m.nodes[m.quads[f][i % 4]]);
    e.lines.push_back(std::move(line));
  }
  RuleGeometry g;
  for (auto& [tag, e] : by_tag) g.entities.push_back(std::move(e));
  return g;
}

/// The fields of a run: --fields, then --size / --size-expr on top; an unset size is the
/// surface's mean edge. Messages name where a bad field came from.
Fields hex_fields(const HexArgs& a, const Mesh& surface) {
  FieldsConfig cfg;
  if (!a.fields.empty()) cfg = parse_fields_json(read_text(a.fields), a.fields);
  if (a.size)
    cfg.size = {FieldSpec::Kind::Constant, *a.size, {}, {}};
  else if (!a.size_expr.empty()) {
    validate_expression(a.size_expr, "--size-expr");
    cfg.size = {FieldSpec::Kind::Expression, 0, a.size_expr, {}};
  }
  try {
    return Fields::build(cfg, mesh_box(surface), 3, surface_rules(surface), mean_edge(surface));
  } catch (const InputError& e) {
    const std::string msg = e.what();
    const std::string from = !a.size_expr.empty() && msg.rfind("size", 0) == 0
                                 ? "--size-expr \"" + a.size_expr + "\""
                             : !a.fields.empty() ? a.fields
                                                 : a.surface;
    if (msg.rfind(from + ": ", 0) == 0) throw;
    throw InputError(from + ": " + msg);
  }
}

}  // namespace

Command add_hex(CLI::App& root, const Common& common) {
  auto a = std::make_shared<HexArgs>();
  Command c;
  c.sub = root.add_subcommand("hex", "All-hexahedral mesh inside a closed all-quad surface (3-D)");
  c.sub->add_option("SURFACE", a->surface, "Closed quad surface (.msh, .vtk, .vtu, .obj, .off)")
      ->required();
  c.sub->add_option("-o,--output", a->out, "Output hex mesh (.msh, .vtu, .vtk, .inp)")->required();
  auto* size = c.sub->add_option(
      "--size", a->size, "Target element size (two-shell sweep layers, general-front layers)");
  auto* expr = c.sub->add_option("--size-expr", a->size_expr, "Size as an expression in x, y, z");
  size->excludes(expr);
  c.sub->add_option("--fields", a->fields,
                    "JSON file of size / aspect fields (rules: surface tags)");
  c.sub->add_option("--report", a->report, "Write the run report as JSON");
  c.sub->add_option("--trace", a->trace, "Write every hex made (JSON lines)");
  c.sub->add_option("--dump-on-failure", a->dump, "Folder for the state of a run that fails");
  c.sub->add_option("--smooth", a->smooth, "Quality-guarded smoothing passes (default 0)")
      ->check(CLI::Range(0, 1000));
  c.sub
      ->add_option("--inward-layers", a->inward_layers,
                   "General front: inward ILA layers tried before the mapped core (default 2)")
      ->check(CLI::Range(0, 8));
  c.sub->add_flag("--validate", a->validate,
                  "Replay every hex against the front: no crossing, no node inside (slow)");
  c.sub->add_flag("--allow-boundary-change", a->allow_change,
                  "Allow changing input quads (accepted; this version never changes them)");
  c.run = [a, &common]() -> int {
    const auto t0 = std::chrono::steady_clock::now();
    check_volume_output(a->out);
    if (a->size && (!(*a->size > 0) || !std::isfinite(*a->size)))
      throw InputError(fmt::format("--size: must be a finite number > 0, got {:g}", *a->size));
    Mesh surface = read_mesh(a->surface);
    // The surface is checked here once so that its problems name the file.
    try {
      prepare_hex_surface(surface, [&](const std::string& w) {
        std::fprintf(stderr, "ila: warning: %s: %s\n", a->surface.c_str(), w.c_str());
      });
    } catch (const InputError& e) {
      throw InputError(a->surface + ": " + e.what());
    }
    const Fields fields = hex_fields(*a, surface);
    HexOptions opt;
    opt.threads = common.threads;
    opt.allow_boundary_change = a->allow_change;
    opt.smooth_iterations = a->smooth;
    opt.inward_layers = a->inward_layers;
    opt.validate = a->validate;
    std::string trace_text;
    if (!a->trace.empty())
      opt.trace = [&trace_text](const HexTraceStep& s) {
        nlohmann::json j = {{"step", s.step},
                            {"face", s.face},
                            {"layer", s.layer},
                            {"pattern", s.pattern},
                            {"front_faces", s.front_faces},
                            {"new_nodes", s.new_nodes},
                            {"hex", s.hex},
                            {"front", s.front_size}};
        trace_text += j.dump() + "\n";
      };
    if (progress_wanted(common))
      opt.progress = [](double f) { std::fprintf(stderr, "\rila hex: %3.0f%%", 100 * f); };
    if (!a->dump.empty())
      opt.on_failure = [dir = a->dump](const Mesh& partial, const Mesh& front) {
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        write_mesh(front, dir + "/front.vtu");
        if (!partial.hexes.empty()) write_mesh(partial, dir + "/partial.vtu");
        std::fprintf(stderr, "ila: state written to %s/front.vtu%s\n", dir.c_str(),
                     partial.hexes.empty() ? " (no hexes made)" : " and partial.vtu");
      };
    HexResult result;
    try {
      result = mesh_hex(surface, fields, opt);
    } catch (const MeshingError& e) {
      throw MeshingError(a->surface + ": " + e.what());
    }
    if (opt.progress) std::fprintf(stderr, "\r              \r");
    QualityOptions qo;
    qo.file = a->out;
    const QualityReport q = check_mesh(result.mesh, qo);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_mesh(result.mesh, a->out);
    if (!a->trace.empty()) write_file_atomic(a->trace, trace_text);
    const auto& st = result.stats;
    nlohmann::json patterns;
    for (int i = 0; i < 9; ++i) patterns[kHexPatternNames[i]] = st.pattern[i];
    if (!a->report.empty()) {
      const nlohmann::json qj = to_json(q);
      nlohmann::json j = {{"surface", a->surface},
                          {"output", a->out},
                          {"nodes", result.mesh.nodes.size()},
                          {"hexes", result.mesh.hexes.size()},
                          {"boundary_quads", result.mesh.quads.size()},
                          {"seconds", secs},
                          {"strategy", st.strategy},
                          {"layers", st.layers},
                          {"source_faces", st.source_faces},
                          {"flipped_faces", st.flipped_faces},
                          {"smoothed_moves", st.smoothed_nodes},
                          {"patterns", patterns},
                          {"quality",
                           {{"valid", q.valid},
                            {"scaled_jacobian", qj["scaled_jacobian"]},
                            {"edge_ratio", qj.value("edge_ratio", nlohmann::json())},
                            {"volume", q.measure}}}};
      write_file_atomic(a->report, j.dump(1) + "\n");
    }
    if (!common.quiet) {
      std::printf("ila hex %s -> %s\n", a->surface.c_str(), a->out.c_str());
      std::printf("  %s\n", st.strategy.c_str());
      std::printf("  nodes %zu, hexes %zu, boundary quads %zu, %.3f s\n", result.mesh.nodes.size(),
                  result.mesh.hexes.size(), result.mesh.quads.size(), secs);
      std::string pat;
      for (int i = 0; i < 9; ++i)
        if (st.pattern[i]) pat += fmt::format(" {}:{}", kHexPatternNames[i], st.pattern[i]);
      std::printf("  patterns%s\n", pat.c_str());
      std::printf("  quality: scaled Jacobian min %.3f mean %.3f, volume %.6g\n",
                  q.scaled_jacobian.min, q.scaled_jacobian.mean, q.measure);
    }
    return 0;
  };
  return c;
}

}  // namespace ila::app
