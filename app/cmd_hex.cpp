// ila hex SURFACE -o OUT: all-hex mesh of the volume bounded by a closed all-quad surface (3-D
// ILA: directional sweeps of prismatic and two-shell surfaces, else the general front of
// inward layers + a mapped core; see README), or inside a CAD solid (swept, or its boundary
// meshed face by face first: cmd_hex_cad.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "commands.hpp"
#include "hex_cad.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/hex.hpp"
#include "ila/io.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"

namespace ila::app {
namespace {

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
  const FieldsConfig cfg = hex_fields_config(a);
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

/// Fields config from --fields, then --size / --size-expr on top (the flags override the file).
FieldsConfig hex_fields_config(const HexArgs& a) {
  FieldsConfig cfg;
  if (!a.fields.empty()) cfg = parse_fields_json(read_text(a.fields), a.fields);
  if (a.size)
    cfg.size = {FieldSpec::Kind::Constant, *a.size, {}, {}};
  else if (!a.size_expr.empty()) {
    validate_expression(a.size_expr, "--size-expr");
    cfg.size = {FieldSpec::Kind::Expression, 0, a.size_expr, {}};
  }
  return cfg;
}

/// Nodes, quads and hexes of several meshes in one: nodes at equal coordinates (within 1e-9 of
/// the model's size) are one. A quad met twice (an
/// interface between volumes, once from each side) is kept once, as met first, or, with
/// `drop_shared` (the closed surface of the whole), not at all.
Mesh join_meshes(const std::vector<Mesh>& parts, bool drop_shared) {
  Mesh out;
  out.kind = parts.empty() ? MeshKind::Surface : parts[0].kind;
  // Nodes within 1e-9 of the model's size are one: stacked layers place their shared cap from
  // either side by different sums (origin + x e1 + y e2 + 1 x sweep, and the next origin).
  Mesh every;
  for (const Mesh& m : parts) every.nodes.insert(every.nodes.end(), m.nodes.begin(), m.nodes.end());
  const Box box = mesh_box(every);
  const double eps = 1e-9 * std::max(1e-300, norm(box.hi - box.lo));
  std::map<std::array<long long, 3>, std::vector<Index>> cells;
  auto find_or_add = [&](Vec3 p) {
    const std::array<long long, 3> c{std::llround(p.x / eps), std::llround(p.y / eps),
                                     std::llround(p.z / eps)};
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (const Index q : it->second)
            if (norm(out.nodes[q] - p) <= eps) return q;
        }
    cells[c].push_back(Index(out.nodes.size()));
    out.nodes.push_back(p);
    return Index(out.nodes.size() - 1);
  };
  std::map<std::array<Index, 4>, int> uses;
  std::vector<std::pair<Quad, int>> quads;
  for (const Mesh& m : parts) {
    std::vector<Index> id(m.nodes.size());
    for (std::size_t v = 0; v < m.nodes.size(); ++v) id[v] = find_or_add(m.nodes[v]);
    for (std::size_t q = 0; q < m.quads.size(); ++q) {
      Quad g;
      for (int i = 0; i < 4; ++i) g[i] = id[m.quads[q][i]];
      quads.emplace_back(g, q < m.quad_tags.size() ? m.quad_tags[q] : 0);
    }
    for (std::size_t h = 0; h < m.hexes.size(); ++h) {
      Hex g;
      for (int i = 0; i < 8; ++i) g[i] = id[m.hexes[h][i]];
      out.hexes.push_back(g);
      out.hex_tags.push_back(h < m.hex_tags.size() ? m.hex_tags[h] : 0);
    }
    out.names.insert(m.names.begin(), m.names.end());
  }
  auto key = [](const Quad& g) {
    std::array<Index, 4> k{g[0], g[1], g[2], g[3]};
    std::sort(k.begin(), k.end());
    return k;
  };
  for (const auto& [g, tag] : quads) ++uses[key(g)];
  for (const auto& [g, tag] : quads) {
    int& n = uses[key(g)];
    if (n == 0 || (drop_shared && n > 1)) continue;
    n = 0;  // emitted: a second copy is skipped
    out.quads.push_back(g);
    out.quad_tags.push_back(tag);
  }
  return out;
}

Command add_hex(CLI::App& root, const Common& common) {
  auto a = std::make_shared<HexArgs>();
  Command c;
  c.sub = root.add_subcommand("hex", "All-hexahedral mesh inside a closed all-quad surface (3-D)");
  c.sub
      ->add_option("INPUT", a->surface,
                   "Closed quad surface (.msh, .vtk, .vtu, .obj, .off), or a CAD / .geo solid "
                   "(.geo, .step, .iges, .brep): swept when it is an extrusion or a revolution, "
                   "as prisms along an axis when every face is a level or a wall, else its "
                   "boundary meshed face by face (a polycube's on one grid)")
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
  c.sub->add_option("--write-surface", a->write_surface,
                    "CAD input: also write the closed quad surface made from the solid");
  c.sub->add_flag("--validate", a->validate,
                  "Replay every hex against the front: no crossing, no node inside (slow)");
  c.sub->add_flag("--allow-boundary-change", a->allow_change,
                  "Last resort when no strategy keeps the input quads: tetrahedralise and split "
                  "each tet into 4 hexes; each input quad becomes 6 (stated in the report)");
  c.run = [a, &common]() -> int {
    const auto t0 = std::chrono::steady_clock::now();
    check_volume_output(a->out);
    if (a->size && (!(*a->size > 0) || !std::isfinite(*a->size)))
      throw InputError(fmt::format("--size: must be a finite number > 0, got {:g}", *a->size));
    std::optional<CadInput> cad;
    if (!a->write_surface.empty() && !is_cad_file(a->surface))
      throw InputError("--write-surface: only for CAD / .geo input (" + a->surface +
                       " is already a surface)");
    std::vector<Mesh> surfaces;  // one per volume (CAD: one per swept volume)
    if (is_cad_file(a->surface)) {
      cad.emplace();
      refuse_size_rules(*a, hex_fields_config(*a));
      try {
        surfaces = cad_surfaces(*a, common, *cad);
      } catch (const InputError& sweep) {
        // No sweep: the general route. Where it cannot read the file either (no volume,
        // several, a bad size), the sweep readers' reason is the one to give.
        std::string why = sweep.what();
        if (why.rfind(a->surface + ": ", 0) == 0) why.erase(0, a->surface.size() + 2);
        // A bad size is the user's to hear whichever route met it (a size <= 0 where the solid
        // is); any other refusal of these routes leaves the sweep readers' reason.
        auto size_error = [](const InputError& e) {
          const std::string m = e.what();
          return m.find(": size is ") != std::string::npos ||
                 m.find("the size is too small") != std::string::npos ||
                 m.rfind("--size-expr", 0) == 0;
        };
        try {
          // Prisms along one axis first (blind holes, pockets, steps), then face by face.
          try {
            cad.emplace();
            surfaces = layered_surfaces(*a, common, *cad, why);
          } catch (const InputError& e) {
            if (size_error(e)) throw;
            cad.emplace();
            surfaces = general_cad_surface(*a, common, *cad, why);
          }
        } catch (const InputError& e) {
          if (size_error(e)) throw;
          throw sweep;
        }
      }
    } else {
      surfaces.push_back(read_mesh(a->surface));
    }
    // Warnings name the file: one line each.
    const auto warn = [&a](const std::string& w) {
      std::fprintf(stderr, "ila: warning: %s: %s\n", a->surface.c_str(), w.c_str());
    };
    // The surface is checked here once so that its problems name the file.
    try {
      for (Mesh& surface : surfaces) prepare_hex_surface(surface, warn);
    } catch (const InputError& e) {
      throw InputError(a->surface + ": " + e.what());
    }
    const Fields fields =
        hex_fields(*a, surfaces.size() == 1 ? surfaces[0] : join_meshes(surfaces, true));
    HexOptions opt;
    opt.threads = common.threads;
    opt.allow_boundary_change = a->allow_change;
    opt.smooth_iterations = a->smooth;
    opt.inward_layers = a->inward_layers;
    opt.validate = a->validate;
    opt.warn = warn;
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
    std::vector<HexResult> parts;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      // CAD: the sweep's source cap is known.
      if (cad) opt.source_tag = cad->solids[i].source_tag;
      try {
        if (cad && i < cad->cores.size()) {  // a core is built (axis_core_mesh)
          HexResult core;
          core.mesh = cad->cores[i];
          core.stats.layers =
              int(core.mesh.hexes.size() / std::max<std::size_t>(1, cad->disk_quads));
          core.stats.strategy = fmt::format("its disk ({} quads) swept along the axis, {} layers",
                                            cad->disk_quads, core.stats.layers);
          parts.push_back(std::move(core));
        } else {
          parts.push_back(mesh_hex(surfaces[i], fields, opt));
        }
      } catch (const MeshingError& e) {
        throw MeshingError(
            a->surface + ": " +
            (cad && cad->general ? fmt::format("{}; so its boundary was meshed face by face ({} "
                                               "quads), and: ",
                                               cad->not_swept, surfaces[i].quads.size())
             : cad && cad->axis_core > 0
                 ? std::string(i == cad->cores.size() ? "the ring around the core: "
                                                      : "a core about the axis: ")
             : surfaces.size() > 1 ? fmt::format("volume {}: ", cad->solids[i].volume_tag)
                                   : std::string()) +
            e.what() +
            (a->allow_change ? ""
                             : "; --allow-boundary-change would finish it by "
                               "changing the quads"));
      }
      if (cad && parts.back().stats.changed_quads > 0 && surfaces.size() > 1)
        // The volumes are joined along their shared quads, which the last resort replaced.
        throw MeshingError(
            fmt::format("{}: volume {}: the last resort changed its quads, so it "
                        "cannot be joined to the other volumes",
                        a->surface, cad->solids[i].volume_tag));
      if (cad) {
        // The hexes belong to the CAD volume: its tag and physical name.
        const SweptSolid& solid = cad->solids[i];
        Mesh& m = parts.back().mesh;
        m.hex_tags.assign(m.hexes.size(), solid.volume_tag);
        const auto name = solid.names.find({3, solid.volume_tag});
        m.names.erase({3, 1});
        m.names[{3, solid.volume_tag}] = name != solid.names.end() ? name->second : "volume";
      }
    }
    if (opt.progress) std::fprintf(stderr, "\r              \r");
    HexResult result = std::move(parts[0]);
    if (parts.size() > 1) {
      // Volumes extruded from one section: joined along their shared side faces.
      std::vector<Mesh> meshes;
      std::string strategy;
      for (std::size_t i = 0; i < parts.size(); ++i) {
        meshes.push_back(i == 0 ? result.mesh : parts[i].mesh);
        const HexStats& p = i == 0 ? result.stats : parts[i].stats;
        if (cad->axis_core > 0)
          strategy +=
              fmt::format("{}{}: {}", i ? "; " : "",
                          i == cad->cores.size()
                              ? std::string(i > 1 ? "ring around them" : "ring around it")
                              : fmt::format("core {}about the axis (radius {:.4g})",
                                            cad->cores.size() > 1 ? fmt::format("{} ", i + 1) : "",
                                            cad->axis_core),
                          p.strategy);
        else
          strategy +=
              fmt::format("{}volume {}: {}", i ? "; " : "", cad->solids[i].volume_tag, p.strategy);
        if (i == 0) continue;
        for (int k = 0; k < 9; ++k) result.stats.pattern[k] += p.pattern[k];
        result.stats.source_faces += p.source_faces;
        result.stats.flipped_faces += p.flipped_faces;
        result.stats.smoothed_nodes += p.smoothed_nodes;
        result.stats.changed_quads += p.changed_quads;
        result.stats.layers = std::max(result.stats.layers, p.layers);
      }
      // A solid of revolution's core and ring share the cut's quads: inside the solid (so do a
      // layered solid's prisms).
      result.mesh = join_meshes(meshes, cad->axis_core > 0 || cad->layered);
      if (cad->layered)
        strategy = fmt::format(
            "layered along ({:.3g}, {:.3g}, {:.3g}): {} prisms of its plan ({} faces) swept "
            "through {} levels, {} layers",
            cad->axis.x, cad->axis.y, cad->axis.z, parts.size(), cad->plan_faces, cad->levels,
            cad->layers);
      result.mesh.kind = MeshKind::Volume;
      result.stats.strategy = strategy;
    }
    // Output tags are the file's physical groups (the sweep worked on CAD face tags).
    if (cad) apply_physical_groups(result.mesh, cad->solids[0].groups);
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
                          {"boundary_changed_quads", st.changed_quads},
                          {"patterns", patterns},
                          {"quality",
                           {{"valid", q.valid},
                            {"scaled_jacobian", qj["scaled_jacobian"]},
                            {"edge_ratio", qj.value("edge_ratio", nlohmann::json())},
                            {"volume", q.measure}}}};
      if (cad && cad->layered) {
        const SweptSolid& p = cad->solids[0];
        j["cad"] = {
            {"kind", "layered"},
            {"volumes", 1},
            {"volume_tag", p.volume_tag},
            {"faces", p.faces},
            {"not_a_sweep", cad->not_swept},
            {"axis", {cad->axis.x, cad->axis.y, cad->axis.z}},
            {"levels", cad->levels},
            {"plan_faces", cad->plan_faces},
            {"prisms", cad->solids.size()},
            {"plan_quads", cad->cap_quads},
            {"plan_min_scaled_jacobian", cad->cap_min_sj},
            {"plan_ogrid_disks", cad->ogrid_disks},
            {"layers", cad->layers},
            {"cad_volume", p.cad_volume > 0 ? nlohmann::json(p.cad_volume) : nlohmann::json()}};
      } else if (cad && cad->general) {
        const SweptSolid& p = cad->solids[0];
        j["cad"] = {
            {"kind", "general"},
            {"volumes", cad->solids.size()},
            {"volume_tag", p.volume_tag},
            {"faces", p.faces},
            {"not_a_sweep", cad->not_swept},
            {"surface_quads", cad->cap_quads},
            {"surface_min_scaled_jacobian", cad->surface_min},
            {"planar_faces_ila", cad->remesh.ila_faces - cad->remesh.mapped_faces},
            {"planar_faces_mapped", cad->remesh.mapped_faces},
            {"planar_faces_gmsh", cad->remesh.kept_faces},
            {"curved_faces", cad->remesh.curved_faces},
            {"spheres_projected", cad->remesh.projected_spheres},
            {"grid_faces", cad->remesh.grid_faces},
            {"grid", cad->remesh.grid_faces ? nlohmann::json(cad->remesh.grid) : nlohmann::json()},
            {"cad_volume", p.cad_volume > 0 ? nlohmann::json(p.cad_volume) : nlohmann::json()}};
      } else if (cad) {
        const SweptSolid& p = cad->solids[0];
        j["cad"] = {
            {"kind", p.revolution ? "revolution" : "extrusion"},
            {"volumes", cad->axis_core > 0 ? std::size_t(1) : cad->solids.size()},
            {"volume_tag", p.volume_tag},
            {"source_face", p.source_tag ? nlohmann::json(p.source_tag) : nlohmann::json()},
            {"target_face", p.target_tag ? nlohmann::json(p.target_tag) : nlohmann::json()},
            {"faces", p.faces},
            {"sweep", {p.sweep.x, p.sweep.y, p.sweep.z}},
            {"cap_segments", cad->cap_segments},
            {"cap_quads", cad->cap_quads},
            {"cap_min_scaled_jacobian", cad->cap_min_sj},
            {"layers", cad->layers},
            {"cad_volume", p.cad_volume > 0 ? nlohmann::json(p.cad_volume) : nlohmann::json()},
            {"axis_core_radius",
             cad->axis_core > 0 ? nlohmann::json(cad->axis_core) : nlohmann::json()}};
        if (p.revolution) {
          j["cad"]["axis_point"] = {p.axis_point.x, p.axis_point.y, p.axis_point.z};
          j["cad"]["axis"] = {p.axis.x, p.axis.y, p.axis.z};
          j["cad"]["angle_degrees"] = p.angle * 180 / std::acos(-1.0);
          // A layer's hexes lean by half its angle from the cap's normal.
          j["cad"]["sweep_cosine"] = std::cos(0.5 * p.angle * cad->largest_step);
        } else {
          j["cad"]["sweep_cosine"] = dot(p.sweep, cross(p.e1, p.e2)) / norm(p.sweep);
        }
      }
      write_file_atomic(a->report, j.dump(1) + "\n");
    }
    if (!common.quiet) {
      std::printf("ila hex %s -> %s\n", a->surface.c_str(), a->out.c_str());
      if (cad && cad->layered)
        std::printf(
            "  CAD solid: no sweep (%zu faces), but prisms along (%.3g, %.3g, %.3g): its plan "
            "(%zu faces, %zu quads, min scaled Jacobian %.3f) swept through its %zu levels\n",
            cad->solids[0].faces, cad->axis.x, cad->axis.y, cad->axis.z, cad->plan_faces,
            cad->cap_quads, cad->cap_min_sj, cad->levels);
      else if (cad && cad->general && cad->remesh.grid_faces)
        std::printf(
            "  CAD solid: no sweep (%s), a polycube: its faces meshed on one %zu x %zu x %zu grid, "
            "%zu quads\n",
            cad->solids.size() > 1
                ? fmt::format("{} volumes, {} faces", cad->solids.size(), cad->remesh.grid_faces)
                      .c_str()
                : fmt::format("{} faces", cad->solids[0].faces).c_str(),
            cad->remesh.grid[0], cad->remesh.grid[1], cad->remesh.grid[2], cad->cap_quads);
      else if (cad && cad->general)
        std::printf(
            "  CAD solid: no sweep (%zu faces); its boundary meshed face by face: %zu quads (%zu "
            "planar faces mapped, %zu by 2-D ILA, %zu curved faces by Gmsh%s%s), min scaled "
            "Jacobian %.3f\n",
            cad->solids[0].faces, cad->cap_quads, cad->remesh.mapped_faces,
            cad->remesh.ila_faces - cad->remesh.mapped_faces, cad->remesh.curved_faces,
            cad->remesh.kept_faces
                ? fmt::format(", {} planar kept Gmsh's", cad->remesh.kept_faces).c_str()
                : "",
            cad->remesh.projected_spheres ? ", the sphere projected from the other shell" : "",
            cad->surface_min);
      else if (cad && cad->axis_core > 0)
        std::printf(
            "  CAD solid: revolution of its profile about an axis it runs along (%zu faces): %s "
            "of radius %.4g about the axis and the ring around; ring profile %zu quads, min "
            "scaled Jacobian %.3f; %d slices\n",
            cad->solids[0].faces,
            cad->cores.size() > 1 ? fmt::format("{} cores", cad->cores.size()).c_str() : "a core",
            cad->axis_core, cad->cap_quads, cad->cap_min_sj, cad->layers);
      else if (cad && cad->solids.size() > 1)
        std::printf(
            "  CAD solids: %zu volumes extruded from one section (caps %zu quads, min scaled "
            "Jacobian %.3f); %d layers\n",
            cad->solids.size(), cad->cap_quads, cad->cap_min_sj, cad->layers);
      else if (cad && cad->solids[0].source_tag == 0)  // a full turn: no cap faces
        std::printf(
            "  CAD solid: revolution of its profile by a full turn (%zu faces); profile %zu "
            "quads, min scaled Jacobian %.3f; %d slices\n",
            cad->solids[0].faces, cad->cap_quads, cad->cap_min_sj, cad->layers);
      else if (cad)
        std::printf(
            "  CAD solid: %s of face %d to face %d (%zu faces); cap %zu quads, min "
            "scaled Jacobian %.3f; %d layers\n",
            cad->solids[0].revolution ? fmt::format("revolution by {:.4g} degrees",
                                                    cad->solids[0].angle * 180 / std::acos(-1.0))
                                            .c_str()
                                      : "extrusion",
            cad->solids[0].source_tag, cad->solids[0].target_tag, cad->solids[0].faces,
            cad->cap_quads, cad->cap_min_sj, cad->layers);
      std::printf("  %s\n", st.strategy.c_str());
      if (st.changed_quads > 0)
        std::printf("  boundary CHANGED: %zu input quads replaced (--allow-boundary-change)\n",
                    st.changed_quads);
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
