// ila quad GEOMETRY -o OUT: all-quad meshing of a planar domain with 2-D ILA.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/io.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"
#include "ila/svg.hpp"

namespace ila::app {
namespace {

/// Options of `ila quad`.
struct QuadArgs {
  std::string geometry;                   ///< input geometry (.geo, .step, .brep, .iges, .json)
  std::string out;                        ///< output mesh
  std::optional<double> size;             ///< --size H
  std::string size_expr;                  ///< --size-expr EXPR
  std::string fields;                     ///< --fields FILE
  int smooth = 0;                         ///< --smooth N
  std::string svg;                        ///< --svg FILE
  std::string report;                     ///< --report FILE (JSON)
  std::string trace;                      ///< --trace FILE (JSON lines)
  std::string dump;                       ///< --dump-on-failure DIR
  std::size_t max_elements = 20'000'000;  ///< --max-elements N
  bool validate = false;                  ///< --validate: run validators between steps
  bool no_cleanup = false;                ///< --no-cleanup: skip the topological cleanup
  double repair_below = 0.8;              ///< --repair-below X: repair quads below X (0 = off)
  int grid_points = QuadOptions{}.grid_points;            ///< --grid-points N (section 3.5 (3a))
  int grid_refinements = QuadOptions{}.grid_refinements;  ///< --grid-refinements N
  bool no_fallback = false;  ///< --no-fallback: fail where the ILA front sticks
};

}  // namespace

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

/// Refuse an output that write_mesh would refuse after the whole run: an unknown extension or
/// a folder that does not exist (same messages as the writers).
void check_output(const std::string& out) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(out).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  static const char* const kWritable[] = {".msh", ".msh22", ".msh41", ".vtk",
                                          ".vtu", ".obj",   ".off",   ".inp"};
  if (std::find(std::begin(kWritable), std::end(kWritable), ext) == std::end(kWritable))
    throw InputError(
        fmt::format("{}: unknown mesh extension '{}' (writable: .msh, .msh22, .vtk, "
                    ".vtu, .obj, .off, .inp)",
                    out, ext));
  const fs::path dir = fs::path(out).parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw InputError(out + ": cannot write: No such file or directory");
}

/// Fields config from --fields, then --size / --size-expr on top (the flags override the file).
FieldsConfig fields_config(const QuadArgs& a) {
  FieldsConfig cfg;
  if (!a.fields.empty()) cfg = parse_fields_json(read_text(a.fields), a.fields);
  if (a.size) {
    if (!(*a.size > 0) || !std::isfinite(*a.size))
      throw InputError(fmt::format("--size: must be a finite number > 0, got {:g}", *a.size));
    cfg.size = {FieldSpec::Kind::Constant, *a.size, {}, {}};
  } else if (!a.size_expr.empty()) {
    validate_expression(a.size_expr, "--size-expr");
    cfg.size = {FieldSpec::Kind::Expression, 0, a.size_expr, {}};
  }
  return cfg;
}

/// Fields::from_boundary with its messages naming where the bad field came from: the
/// --size-expr flag, the --fields file, or the geometry.
Fields build_fields(const Domain2D& domain, const FieldsConfig& cfg, const QuadArgs& a) {
  try {
    return Fields::from_boundary(domain, cfg);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    std::string from = a.geometry;
    if (!a.size_expr.empty() && msg.rfind("size", 0) == 0)
      from = "--size-expr \"" + a.size_expr + "\"";
    else if (!a.fields.empty())
      from = a.fields;
    if (msg.rfind(from + ": ", 0) == 0 || msg.rfind(a.geometry + ": ", 0) == 0) throw;
    throw InputError(from + ": " + msg);
  }
}

/// Refuse a run whose element count, estimated like the mesher does (domain area times the
/// mean of 1/h^2 over a 32x32 lattice on the bounding box), exceeds --max-elements. Done on
/// the boundary as written in the file, before the boundary is split with a tiny size.
void check_element_budget(const PlanarFaces& probe, const Fields& fields, const QuadArgs& a) {
  double estimate = 0;
  for (const Domain2D& f : probe.faces) estimate += estimate_quad_count(f, fields);
  if (!(estimate <= static_cast<double>(a.max_elements)))
    throw InputError(
        fmt::format("{}: {} elements would be made (limit {}); use a "
                    "larger size or raise --max-elements",
                    a.geometry,
                    std::isfinite(estimate) ? fmt::format("about {:.3g}", estimate)
                                            : std::string("more than 1e+308"),
                    a.max_elements));
}

/// Every loop of every face in one domain (face 0's loops first): the fields' geometry. With one
/// face it is that face.
Domain2D all_loops(const PlanarFaces& faces) {
  if (faces.faces.size() == 1) return faces.faces[0];
  Domain2D d;
  d.source = faces.faces[0].source;
  for (const Domain2D& f : faces.faces) {
    d.loops.insert(d.loops.end(), f.loops.begin(), f.loops.end());
    d.curve_names.insert(f.curve_names.begin(), f.curve_names.end());
  }
  return d;
}

nlohmann::json quality_json(const QualityReport& r) {
  nlohmann::json j = to_json(r);
  return {{"valid", j["valid"]},
          {"scaled_jacobian", j["scaled_jacobian"]},
          {"min_angle", j.value("min_angle", nlohmann::json())},
          {"max_angle", j.value("max_angle", nlohmann::json())},
          {"edge_ratio", j.value("edge_ratio", nlohmann::json())},
          {"irregular_interior_vertices", r.irregular_fraction},
          {"size_within_0.7_1.4", r.size ? nlohmann::json(r.size->within) : nlohmann::json()}};
}

void write_state(const std::string& dir, const Mesh& partial,
                 const std::vector<std::vector<Vec2>>& front) {
  // A user names a folder to inspect; making it is what they expect (like `mkdir -p`).
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the dump folder: " + ec.message());
  write_mesh(partial, dir + "/partial.vtu");
  Mesh f;
  f.kind = MeshKind::Planar;
  for (const auto& loop : front) {
    const Index first = Index(f.nodes.size());
    for (const Vec2& p : loop) f.add_node(lift(p));
    for (std::size_t i = 0; i < loop.size(); ++i)
      f.segs.push_back({first + Index(i), first + Index((i + 1) % loop.size())});
  }
  f.normalise_tags();
  write_mesh(f, dir + "/front.vtk");
}

}  // namespace

Command add_quad(CLI::App& root, const Common& common) {
  auto a = std::make_shared<QuadArgs>();
  Command c;
  c.sub = root.add_subcommand("quad", "All-quadrilateral mesh of a planar domain (2-D ILA)");
  c.sub->add_option("GEOMETRY", a->geometry, ".geo, .step/.stp, .iges/.igs, .brep or .json")
      ->required();
  c.sub->add_option("-o,--output", a->out, "Output mesh (format by extension)")->required();
  auto* size = c.sub->add_option("--size", a->size, "Constant target element size");
  auto* expr = c.sub->add_option("--size-expr", a->size_expr, "Size as an expression in x, y, z");
  size->excludes(expr);
  c.sub->add_option("--fields", a->fields, "JSON file of size / aspect / priority fields");
  c.sub->add_option("--smooth", a->smooth, "Quality-guarded smoothing passes (default 0)")
      ->check(CLI::Range(0, 1000));
  c.sub->add_option("--svg", a->svg, "Picture of the mesh coloured by scaled Jacobian");
  c.sub->add_option("--report", a->report, "Write the run report as JSON");
  c.sub->add_option("--trace", a->trace, "Write every step (JSON lines) for replay/animation");
  c.sub->add_option("--dump-on-failure", a->dump, "Folder for the state of a run that fails");
  c.sub->add_option("--max-elements", a->max_elements, "Refuse runs estimated above this");
  c.sub->add_flag("--no-fallback", a->no_fallback,
                  "Fail where the ILA front gets stuck instead of finishing by the last-resort "
                  "subdivision closure (to inspect the stuck state with --dump-on-failure)");
  c.sub->add_flag("--no-cleanup", a->no_cleanup,
                  "Skip the topological cleanup (doublets, collapses, splits, edge swaps)");
  c.sub
      ->add_option("--repair-below", a->repair_below,
                   "After the cleanup, move the free nodes of quads whose scaled Jacobian is "
                   "below X to raise the worst quad around them (guarded, local; 0 = off)")
      ->default_val(0.8)
      ->check(CLI::Range(0.0, 1.0));
  c.sub
      ->add_option("--grid-points", a->grid_points,
                   "Points per axis of the fuzzy placement's xi-eta grid (odd)")
      ->capture_default_str()
      ->check(CLI::Range(3, 201) & CLI::Validator(
                                       [](std::string& s) {
                                         // Runs after the range check passed (so s is a small
                                         // integer); the last digit decides, nothing throws.
                                         const char d = s.empty() ? '0' : s.back();
                                         return (d - '0') % 2 ? std::string() : "must be odd";
                                       },
                                       "ODD"));
  c.sub
      ->add_option("--grid-refinements", a->grid_refinements,
                   "Zoom-ins of the grid around its best point (each to the neighbouring cells)")
      ->capture_default_str()
      ->check(CLI::Range(0, 8));
  c.sub->add_flag("--validate", a->validate, "Check the front and mesh after every step (slow)");
  c.run = [a, &common]() -> int {
    const auto t0 = std::chrono::steady_clock::now();
    check_output(a->out);
    const FieldsConfig cfg = fields_config(*a);
    // Boundary discretisation follows the size field when one is given (constants and
    // expressions directly; rules need the curves, so the boundary is read once to build them).
    SizeFunction boundary_size;
    std::optional<Fields> pre;
    if (cfg.size.kind != FieldSpec::Kind::Unset) {
      const PlanarFaces probe = read_planar_faces(a->geometry, {});
      pre = build_fields(all_loops(probe), cfg, *a);
      check_element_budget(probe, *pre, *a);
      boundary_size = [&pre](Vec2 p) { return pre->size(lift(p)); };
    }
    const PlanarFaces faces = read_planar_faces(a->geometry, boundary_size);
    // One domain of every face's loops: what the fields are built on (box, boundary sizes, the
    // curves rules name); the faces are meshed one by one under them.
    const Domain2D domain = all_loops(faces);
    const Fields fields = build_fields(domain, cfg, *a);
    QuadOptions opt;
    opt.threads = common.threads;
    opt.validate = a->validate;
    opt.cleanup = !a->no_cleanup;
    opt.repair_below = a->repair_below;
    opt.grid_points = a->grid_points;
    opt.grid_refinements = a->grid_refinements;
    opt.fallback = !a->no_fallback;
    opt.max_elements = a->max_elements;
    // No size given: the size field is the boundary's own, and mesh_quad may rebuild it for the
    // domain with its small holes framed (QuadOptions::boundary_fields).
    if (cfg.size.kind == FieldSpec::Kind::Unset)
      opt.boundary_fields = [&cfg, &a](const Domain2D& d) { return build_fields(d, cfg, *a); };
    std::string trace_text;
    if (!a->trace.empty())
      opt.trace = [&trace_text](const TraceStep& s) {
        nlohmann::json j = {{"step", s.step},
                            {"action", s.action},
                            {"category", s.category},
                            {"angle", s.angle_deg},
                            {"place", {s.place.x, s.place.y}},
                            {"new_nodes", s.new_nodes},
                            {"score", s.score},
                            {"quad", s.quad},
                            {"front", s.front_size}};
        if (s.new_nodes) j["node"] = {s.node.x, s.node.y};
        trace_text += j.dump() + "\n";
      };
    if (progress_wanted(common))
      opt.progress = [](double f) { std::fprintf(stderr, "\rila quad: %3.0f%%", 100 * f); };
    if (!a->dump.empty())
      opt.on_failure = [dir = a->dump, &trace_text, traced = !a->trace.empty()](
                           const Mesh& m, const std::vector<std::vector<Vec2>>& f) {
        write_state(dir, m, f);
        // The steps up to the failure are what one replays to see it: kept beside the state
        // (the --trace file itself is written only by a run that succeeds).
        if (traced) write_file_atomic(dir + "/trace.jsonl", trace_text);
        std::fprintf(stderr, "ila: state written to %s/partial.vtu and %s/front.vtk%s\n",
                     dir.c_str(), dir.c_str(), traced ? " (steps in trace.jsonl)" : "");
      };
    // Quads carry their surface's tag (a JSON polygon: 1), which the physical names refer to.
    QuadResult result;
    try {
      result = mesh_quad_faces(faces.faces, faces.tags, fields, opt);
    } catch (const MeshingError& e) {
      if (cfg.size.kind != FieldSpec::Kind::Unset) throw;
      // The sizes were the file's own (or, for a polygon, its edges): say so, and what to try.
      double length = 0;
      std::size_t n = 0;
      for (const Domain2D& f : faces.faces)
        for (const auto& l : f.loops)
          for (std::size_t i = 0; i < l.points.size(); ++i, ++n)
            length += norm(l.points[(i + 1) % l.points.size()] - l.points[i]);
      throw MeshingError(fmt::format(
          "{} (no size was given, so the geometry's own was used: boundary segments of {:.3g} "
          "on average; a smaller --size may let it finish)",
          e.what(), n ? length / double(n) : 0.0));
    }
    for (const auto& [tag, name] : faces.face_names) result.mesh.names[{2, tag}] = name;
    // Output tags are the file's physical groups (entity tags served the fields until here).
    apply_physical_groups(result.mesh, faces.groups);
    if (opt.progress) std::fprintf(stderr, "\r               \r");
    QualityOptions qo;
    qo.file = a->out;
    // Sizes are judged against the field the mesh followed (the framed domain's, see
    // QuadOptions::boundary_fields, when small holes were graded).
    const Fields& followed = result.framed_fields ? *result.framed_fields : fields;
    qo.size = [&followed](Vec3 p) { return followed.size(p); };
    const QualityReport raw = check_mesh(result.mesh, qo);
    std::optional<QualityReport> smoothed;
    if (a->smooth > 0) {
      result.stats.smoothed_nodes = smooth_quads(result.mesh, a->smooth);
      smoothed = check_mesh(result.mesh, qo);
    }
    const QualityReport& final_q = smoothed ? *smoothed : raw;
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!final_q.valid)
      throw MeshingError(a->geometry + ": produced an invalid mesh: " +
                         (final_q.problems.empty() ? "?" : final_q.problems.front()));
    write_mesh(result.mesh, a->out);
    if (!a->svg.empty()) {
      SvgOptions so;
      so.title = a->geometry;
      write_file_atomic(a->svg, mesh_to_svg(result.mesh, so));
    }
    if (!a->trace.empty()) write_file_atomic(a->trace, trace_text);
    const auto& st = result.stats;
    if (!a->report.empty()) {
      nlohmann::json j = {
          {"geometry", a->geometry},
          {"output", a->out},
          {"nodes", result.mesh.nodes.size()},
          {"elements", result.mesh.quads.size()},
          {"boundary_segments", result.mesh.segs.size() - st.interface_segments},
          {"interface_segments", st.interface_segments},
          {"faces", faces.faces.size()},
          {"seconds", secs},
          {"patterns", {st.pattern[0], st.pattern[1], st.pattern[2], st.pattern[3]}},
          {"seams", st.seams},
          {"collapses", st.collapses},
          {"closures", st.closures},
          {"regenerations", st.regenerations},
          {"subdivision_closure", st.subdivision_closure},
          {"flat_corner_swaps", st.flat_corner_swaps},
          {"last_resort_attempts", st.last_resort_attempts},
          {"removed_by_regeneration", st.removed},
          {"graded_holes", {{"holes", st.graded_holes}, {"rings", st.graded_rings}}},
          {"cut_tips", st.cut_tips},
          {"mapped_annulus_layers", st.mapped_layers},
          {"cleanup",
           {{"enabled", !a->no_cleanup},
            {"doublets", st.cleanup_doublets},
            {"collapses", st.cleanup_collapses},
            {"swaps", st.cleanup_swaps},
            {"splits", st.cleanup_splits},
            {"repair_below", opt.cleanup ? a->repair_below : 0.0},
            {"repair_moves", st.repaired_nodes},
            {"refilled_pairs", st.refilled_pairs},
            {"remeshed_flat_corner_patches", st.remeshed_patches},
            {"min_scaled_jacobian_before_repair", st.min_sj_before_repair}}},
          {"quality", quality_json(raw)}};
      if (smoothed) {
        j["quality_smoothed"] = quality_json(*smoothed);
        j["smoothed_moves"] = st.smoothed_nodes;
      }
      write_file_atomic(a->report, j.dump(1) + "\n");
    }
    if (!common.quiet) {
      std::printf("ila quad %s -> %s\n", a->geometry.c_str(), a->out.c_str());
      std::printf("  nodes %zu, quads %zu, boundary segments %zu, %.3f s\n",
                  result.mesh.nodes.size(), result.mesh.quads.size(),
                  result.mesh.segs.size() - st.interface_segments, secs);
      if (faces.faces.size() > 1)
        std::printf("  %zu faces meshed one by one, joined along %zu interface segments\n",
                    faces.faces.size(), st.interface_segments);
      std::printf(
          "  patterns 0/1/2/3: %zu/%zu/%zu/%zu, seams %zu, collapses %zu, closures %zu, "
          "regenerations %zu%s\n",
          st.pattern[0], st.pattern[1], st.pattern[2], st.pattern[3], st.seams, st.collapses,
          st.closures, st.regenerations,
          st.subdivision_closure
              ? fmt::format(", finished by the subdivision closure (attempt {} of 4)",
                            st.last_resort_attempts)
                    .c_str()
              : "");
      if (st.graded_holes > 0)
        std::printf("  small holes: %zu wrapped in %zu graded rings before the front\n",
                    st.graded_holes, st.graded_rings);
      if (st.mapped_layers > 0)
        std::printf("  scheme: mapped annulus, %zu layer%s (two loops of %zu segments)\n",
                    st.mapped_layers, st.mapped_layers == 1 ? "" : "s", domain.segment_count() / 2);
      if (st.cut_tips > 0)
        std::printf("  sharp corners: %zu cut off by quads of their own after the front stuck\n",
                    st.cut_tips);
      if (!a->no_cleanup) {
        std::printf("  cleanup: %zu doublets, %zu collapses, %zu swaps, %zu splits\n",
                    st.cleanup_doublets, st.cleanup_collapses, st.cleanup_swaps, st.cleanup_splits);
        if (st.repaired_nodes > 0 || st.refilled_pairs > 0 || st.remeshed_patches > 0)
          std::printf(
              "  repair of quads below %.2f: %zu node moves, %zu pairs re-filled, %zu "
              "flat-corner patches re-meshed (min scaled Jacobian %.3f before)\n",
              a->repair_below, st.repaired_nodes, st.refilled_pairs, st.remeshed_patches,
              st.min_sj_before_repair);
      }
      auto line = [](const char* what, const QualityReport& r) {
        std::printf("  %s: scaled Jacobian min %.3f mean %.3f, irregular %.1f%%, size ok %.1f%%\n",
                    what, r.scaled_jacobian.min, r.scaled_jacobian.mean, 100 * r.irregular_fraction,
                    r.size ? 100 * r.size->within : 0.0);
      };
      line("quality", raw);
      if (smoothed) line("smoothed", *smoothed);
    }
    return 0;
  };
  return c;
}

}  // namespace ila::app
