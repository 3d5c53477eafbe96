// check_mesh: validity and quality of planar quad meshes, hex meshes and closed quad surfaces,
// following tools/meshcheck step by step (same early stops, same problem wording).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

namespace ila {

using quality_detail::edge_key;
using quality_detail::for_each_run;
using quality_detail::key_first;
using quality_detail::key_second;
using quality_detail::kHexEdges;
using quality_detail::kHexFaces;

namespace {

/// Thresholds of the "fraction of elements with SJ < t" figures (meshcheck's sj_below).
constexpr double kSjThresholds[3] = {0.2, 0.3, 0.5};

/// Python's repr of a {name: count} dict, for meshcheck's "not all-quad: {...}" message.
std::string python_dict(const std::map<std::string, std::size_t>& m) {
  std::string s = "{";
  for (const auto& [k, v] : m) s += fmt::format("{}'{}': {}", s.size() > 1 ? ", " : "", k, v);
  return s + "}";
}

/// Distinct used nodes that coincide after rounding to 1e-9 of the model size (meshcheck's
/// np.round, which rounds half to even like std::nearbyint in the default rounding mode).
std::size_t count_duplicate_nodes(const Mesh& mesh, const std::vector<Index>& used, double scale) {
  std::vector<std::array<double, 3>> q;
  q.reserve(used.size());
  const double cell = scale * 1e-9;
  for (Index i : used) {
    const Vec3 p = mesh.nodes[i];
    q.push_back(
        {std::nearbyint(p.x / cell), std::nearbyint(p.y / cell), std::nearbyint(p.z / cell)});
  }
  std::sort(q.begin(), q.end());
  return q.size() - static_cast<std::size_t>(std::unique(q.begin(), q.end()) - q.begin());
}

/// Undirected edges of the quads, sorted (one entry per use).
std::vector<std::uint64_t> quad_edge_uses(const std::vector<Quad>& quads) {
  std::vector<std::uint64_t> e;
  e.reserve(quads.size() * 4);
  for (const Quad& q : quads)
    for (int i = 0; i < 4; ++i) e.push_back(edge_key(q[i], q[(i + 1) % 4]));
  std::sort(e.begin(), e.end());
  return e;
}

/// Planar checks: conformity, boundary loops, orientation, valence, area.
void check_planar(const Mesh& mesh, const ElementQuality& eq, const QualityOptions& opt,
                  QualityReport& r) {
  r.clockwise = eq.clockwise;
  if (r.clockwise)
    r.warnings.push_back(
        "quads are clockwise (ilamesh writes counter-clockwise): measured with -z");
  std::size_t bad = 0;
  std::vector<Index> bnodes;  // endpoints of boundary edges, one entry per boundary edge end
  {
    // Scoped: freed before the directed-edge sort below, which is as large (8 bytes a corner).
    const auto uses = quad_edge_uses(mesh.quads);
    for_each_run(uses, [&](std::uint64_t k, std::size_t n) {
      if (n > 2) ++bad;
      if (n == 1) {
        ++r.boundary_edges;
        bnodes.push_back(key_first(k));
        bnodes.push_back(key_second(k));
      }
    });
  }
  if (bad) r.problems.push_back(fmt::format("{} edges shared by more than two quads", bad));
  std::sort(bnodes.begin(), bnodes.end());
  bool loops = true;
  for_each_run(bnodes, [&](Index, std::size_t n) { loops = loops && n == 2; });
  if (!loops) r.problems.push_back("boundary is not a set of closed simple loops");
  // A consistently oriented planar mesh uses each directed edge at most once.
  {
    std::vector<std::uint64_t> dir;
    dir.reserve(mesh.quads.size() * 4);
    for (const Quad& q : mesh.quads)
      for (int i = 0; i < 4; ++i) dir.push_back(quality_detail::directed_key(q[i], q[(i + 1) % 4]));
    std::sort(dir.begin(), dir.end());
    std::size_t twice = 0;
    for_each_run(dir, [&](std::uint64_t, std::size_t n) { twice += n > 1; });
    if (twice)
      r.problems.push_back(
          "orientation not consistent (an edge is used twice in the same direction)");
  }
  // Interior valence, counted like meshcheck: occurrences in quads, nodes off boundary edges.
  std::vector<Index> corner_uses;
  corner_uses.reserve(mesh.quads.size() * 4);
  for (const Quad& q : mesh.quads) corner_uses.insert(corner_uses.end(), q.begin(), q.end());
  std::sort(corner_uses.begin(), corner_uses.end());
  for_each_run(corner_uses, [&](Index v, std::size_t n) {
    if (std::binary_search(bnodes.begin(), bnodes.end(), v)) return;
    ++r.interior_vertices;
    if (n != 4) ++r.irregular_vertices;
  });
  r.irregular_fraction = r.interior_vertices ? static_cast<double>(r.irregular_vertices) /
                                                   static_cast<double>(r.interior_vertices)
                                             : 0.0;
  r.min_angle = statistics(eq.min_angle);
  r.max_angle = statistics(eq.max_angle);
  r.skew = statistics(eq.skew);
  r.taper = statistics(eq.taper);
  for (double a : eq.measure) r.measure += a;
  if (opt.expect_area) {
    const double want = *opt.expect_area;
    if (std::abs(r.measure - want) > 1e-6 * std::max(1.0, std::abs(want)) + 1e-9)
      r.problems.push_back(
          fmt::format("area {:.9g} != expected {:.9g} (gap or overlap)", r.measure, want));
  }
}

/// Volume checks: conforming faces, closed manifold boundary, interior edge valence, volume.
void check_volume(const Mesh& mesh, const ElementQuality& eq, const QualityOptions& opt,
                  QualityReport& r) {
  // Faces shared by more than two hexes (sorted corner sets).
  std::vector<std::array<Index, 4>> fkeys;
  fkeys.reserve(mesh.hexes.size() * 6);
  for (const Hex& h : mesh.hexes)
    for (const auto& f : kHexFaces) {
      std::array<Index, 4> k = {h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
      std::sort(k.begin(), k.end());
      fkeys.push_back(k);
    }
  std::sort(fkeys.begin(), fkeys.end());
  std::size_t bad = 0;
  for_each_run(fkeys, [&](const std::array<Index, 4>&, std::size_t n) { bad += n > 2; });
  if (bad) r.problems.push_back(fmt::format("{} faces shared by more than two hexes", bad));
  const std::vector<Quad> bfaces = boundary_faces(mesh.hexes);
  r.boundary_quads = bfaces.size();
  SurfaceTopology t = surface_topology(mesh.nodes, bfaces);
  if (t.open_edges || t.nonmanifold_edges)
    r.problems.push_back("boundary surface is not closed and manifold");
  if (t.nonmanifold_vertices)
    r.problems.push_back(
        fmt::format("boundary surface has {} non-manifold vertices", t.nonmanifold_vertices));
  r.surface = t;
  // Interior edges: every hex edge use whose edge is not on the boundary surface.
  const auto bedges = quad_edge_uses(bfaces);
  std::vector<std::uint64_t> all;
  all.reserve(mesh.hexes.size() * 12);
  for (const Hex& h : mesh.hexes)
    for (const auto& e : kHexEdges) all.push_back(edge_key(h[e[0]], h[e[1]]));
  std::sort(all.begin(), all.end());
  for_each_run(all, [&](std::uint64_t k, std::size_t n) {
    if (std::binary_search(bedges.begin(), bedges.end(), k)) return;
    ++r.interior_edges;
    if (n != 4) ++r.irregular_edges;
  });
  r.irregular_fraction = r.interior_edges ? static_cast<double>(r.irregular_edges) /
                                                static_cast<double>(r.interior_edges)
                                          : 0.0;
  for (double v : eq.measure) r.measure += v;
  if (opt.expect_volume) {
    const double want = *opt.expect_volume;
    if (std::abs(r.measure - want) > 1e-4 * std::max(1.0, std::abs(want)))
      r.problems.push_back(fmt::format("volume {:.9g} != expected {:.9g}", r.measure, want));
  }
}

/// Closed quad surface checks (the input of hex meshing).
void check_surface(const Mesh& mesh, const ElementQuality& eq, QualityReport& r) {
  const SurfaceTopology t = surface_topology(mesh.nodes, mesh.quads);
  if (!t.closed())
    r.problems.push_back(
        fmt::format("not closed and manifold: {} open edges, {} non-manifold edges", t.open_edges,
                    t.nonmanifold_edges));
  if (t.nonmanifold_vertices)
    r.problems.push_back(fmt::format("{} non-manifold vertices", t.nonmanifold_vertices));
  if (!t.oriented())
    r.problems.push_back(
        "orientation not consistent (an edge is used twice in the same direction)");
  if (!t.even())
    r.problems.push_back(
        fmt::format("odd number of quads ({}): no all-hex mesh can have this boundary", t.faces));
  if (!t.outward()) r.problems.push_back("normals point inwards (enclosed volume <= 0)");
  r.surface = t;
  r.min_angle = statistics(eq.min_angle);
  r.max_angle = statistics(eq.max_angle);
  r.skew = statistics(eq.skew);
  r.taper = statistics(eq.taper);
  for (double a : eq.measure) r.measure += a;
}

}  // namespace

QualityReport check_mesh(const Mesh& mesh, const QualityOptions& opt) {
  QualityReport r;
  r.file = opt.file;
  r.kind = checked_kind(mesh);
  r.other_elements = opt.other_elements;
  r.elements = r.kind == MeshKind::Volume ? mesh.hexes.size() : mesh.quads.size();
  auto finish = [&r]() -> QualityReport& {
    r.valid = r.problems.empty();
    return r;
  };
  if (!r.other_elements.empty())
    r.problems.push_back(fmt::format("not all-{}: {}", r.kind == MeshKind::Volume ? "hex" : "quad",
                                     python_dict(r.other_elements)));
  if (r.elements == 0) {
    r.problems.push_back("no quad/hex elements");
    return finish();
  }
  const auto n_nodes = static_cast<Index>(mesh.nodes.size());
  auto bad_index = [n_nodes](const auto& elements) {
    for (const auto& e : elements)
      for (Index v : e)
        if (v < 0 || v >= n_nodes) return true;
    return false;
  };
  if (r.kind == MeshKind::Volume ? bad_index(mesh.hexes) : bad_index(mesh.quads)) {
    r.problems.push_back("element refers to a node that does not exist");
    return finish();
  }
  const auto used = quality_detail::used_nodes(mesh, r.kind);
  r.nodes = used.size();
  for (Index i : used) {
    const Vec3 p = mesh.nodes[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      r.problems.push_back("non-finite node coordinates");
      return finish();
    }
  }
  const double scale = quality_detail::model_scale(mesh, used);
  r.duplicate_nodes = count_duplicate_nodes(mesh, used, scale);
  if (r.duplicate_nodes)
    r.problems.push_back(fmt::format("{} coincident distinct nodes (cracks)", r.duplicate_nodes));
  if (mesh.kind == MeshKind::Planar && r.kind == MeshKind::Surface)
    r.warnings.push_back("planar mesh is not flat: checked as a closed quad surface");

  const ElementQuality eq = measure_elements(mesh);
  r.measured = true;
  if (r.kind == MeshKind::Planar) check_planar(mesh, eq, opt, r);
  if (r.kind == MeshKind::Volume) check_volume(mesh, eq, opt, r);
  if (r.kind == MeshKind::Surface) check_surface(mesh, eq, r);

  const auto& sj = eq.scaled_jacobian;
  r.scaled_jacobian = statistics(sj);
  r.edge_ratio = statistics(eq.edge_ratio);
  r.sj_histogram = histogram(sj, 0.0, 1.0, 10);
  for (double t : kSjThresholds) {
    const auto n = std::count_if(sj.begin(), sj.end(), [t](double s) { return s < t; });
    r.sj_below.push_back({t, static_cast<double>(n) / static_cast<double>(sj.size())});
  }
  r.inverted = static_cast<std::size_t>(
      std::count_if(sj.begin(), sj.end(), [](double s) { return s <= 0; }));
  if (r.inverted) {
    const auto msg =
        fmt::format("{} inverted or degenerate elements (scaled Jacobian <= 0)", r.inverted);
    // meshcheck does not judge surface quads by their own normals; say it, do not fail.
    (r.kind == MeshKind::Surface ? r.warnings : r.problems).push_back(msg);
  }
  const double sj_min = *std::min_element(sj.begin(), sj.end());
  if (opt.min_sj > 0 && sj_min < opt.min_sj)
    r.problems.push_back(
        fmt::format("min scaled Jacobian {:.3f} < required {}", sj_min, opt.min_sj));
  if (opt.size) r.size = quality_detail::size_conformity(mesh, eq.size, opt.size);
  return finish();
}

}  // namespace ila
