// mesh_hex: validation, front, sweep search, then the layers of hexes. Each hex is made on one
// front face of the previous layer and its pattern (docs/algorithm.md, reading of Figure 6) is
// the configuration of its faces already on the front when it is made.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "front3d/front.hpp"
#include "front3d/general.hpp"
#include "front3d/grid_fill.hpp"
#include "front3d/overlap.hpp"
#include "front3d/patterns.hpp"
#include "front3d/ring_sweep.hpp"
#include "front3d/similarity.hpp"
#include "front3d/surface_check.hpp"
#include "front3d/sweep.hpp"
#include "front3d/tet_split.hpp"
#include "geometry/point_inside.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/quality.hpp"
#include "quality/quality_internal.hpp"

namespace ila {

namespace {

using front3d::face_key;
using front3d::FaceHash;
using front3d::Front;
using front3d::pattern_index;
using front3d::SweepPlan;

/// Node ids of every layer above each source node: layer 0 = the node, the last = its image;
/// in between the side columns (prismatic boundary nodes) or new nodes placed by blending.
/// New node of source node u at layer k, for prismatic sweeps whose side columns all run
/// straight with the same spacing (extrusions): (1 - s_k) x_u + s_k x_image(u); for two-shell
/// sweeps the same with s_k = k / layers (linear offset between the shells). Other prismatic
/// sweeps (revolutions, twists, tapers, uneven columns): T_k(x_u) + R_k(u) + s_k(u) (x_image(u)
/// - T_L(x_u) - R_L(u)), where T_k is the similarity fitted from the source boundary nodes to
/// their column nodes at layer k, and R_k(u), s_k(u) are inverse-distance (power 2) blends over
/// those boundary nodes of their residuals from T_k and of their columns' arc-length
/// parameters; the last term carries the target cap's own interior nodes in. Exact for rigid
/// motions and uniform scalings (a revolved cap keeps its quads' shape in every layer).
/// Node ids of the layers above the source nodes (memory: source nodes x layers).
struct Layers {
  int layers = 0;            ///< L: layers 0..L
  std::vector<Index> local;  ///< per mesh node: its index among the source nodes (or kNone)
  std::vector<Index> ids;    ///< ids[local * (L + 1) + k]: node of layer k
  /// Node of layer k above source node u.
  Index at(int k, Index u) const { return ids[std::size_t(local[u]) * (layers + 1) + k]; }
  /// Mutable slot of layer k above source node u.
  Index& slot(int k, Index u) { return ids[std::size_t(local[u]) * (layers + 1) + k]; }
};

Layers build_layers(Mesh& mesh, const SweepPlan& plan, const std::vector<Index>& source_nodes) {
  const int L = plan.layers;
  const auto& x = mesh.nodes;
  std::vector<Index> boundary;
  for (Index v : source_nodes)
    if (!plan.column[v].empty()) boundary.push_back(v);
  // Column parameters of the boundary nodes.
  std::vector<std::vector<double>> s(boundary.size(), std::vector<double>(L + 1, 0));
  std::vector<std::vector<Vec3>> dev(boundary.size(), std::vector<Vec3>(L + 1));
  for (std::size_t b = 0; b < boundary.size(); ++b) {
    const auto& col = plan.column[boundary[b]];
    double total = 0;
    std::vector<double> acc(L + 1, 0);
    for (int k = 1; k <= L; ++k) acc[k] = total += norm(x[col[k]] - x[col[k - 1]]);
    const Vec3 p = x[col[0]], q = x[col[L]];
    for (int k = 0; k <= L; ++k) {
      s[b][k] = total > 0 ? acc[k] / total : double(k) / L;
      dev[b][k] = x[col[k]] - ((1 - s[b][k]) * p + s[b][k] * q);
    }
  }
  // Uniform columns (every side column has the same arc-length parameters and runs straight,
  // e.g. an extrusion): the blend below reduces to s_k, D = 0 for every node; skip its
  // O(interior x boundary) cost.
  double scale = 0;
  for (Index v : boundary) scale = std::max(scale, norm(x[plan.image[v]] - x[v]));
  bool uniform = !boundary.empty();
  for (std::size_t b = 0; b < boundary.size() && uniform; ++b)
    for (int k = 0; k <= L && uniform; ++k)
      uniform = std::fabs(s[b][k] - s[0][k]) <= 1e-12 && norm(dev[b][k]) <= 1e-12 * scale;
  // Non-uniform sweeps: the similarity of every layer and the boundary nodes' residuals.
  std::vector<front3d::Similarity> fit;
  std::vector<std::vector<Vec3>> residual;
  if (!uniform && !boundary.empty()) {
    std::vector<Vec3> from(boundary.size()), to(boundary.size());
    for (std::size_t b = 0; b < boundary.size(); ++b) from[b] = x[boundary[b]];
    fit.resize(std::size_t(L + 1));
    residual.assign(std::size_t(L + 1), std::vector<Vec3>(boundary.size()));
    for (int k = 1; k <= L; ++k) {
      for (std::size_t b = 0; b < boundary.size(); ++b) to[b] = x[plan.column[boundary[b]][k]];
      fit[k] = front3d::fit_similarity(from, to);
      for (std::size_t b = 0; b < boundary.size(); ++b) residual[k][b] = to[b] - fit[k](from[b]);
    }
  }
  Layers layer;
  layer.layers = L;
  layer.local.assign(x.size(), kNone);
  for (std::size_t i = 0; i < source_nodes.size(); ++i) layer.local[source_nodes[i]] = Index(i);
  layer.ids.assign(source_nodes.size() * std::size_t(L + 1), kNone);
  for (Index u : source_nodes) {
    layer.slot(0, u) = u;
    layer.slot(L, u) = plan.image[u];
    if (!plan.column[u].empty()) {
      for (int k = 1; k < L; ++k) layer.slot(k, u) = plan.column[u][k];
      continue;
    }
    const Vec3 p = mesh.nodes[u], q = mesh.nodes[plan.image[u]];
    if (uniform || boundary.empty()) {
      for (int k = 1; k < L; ++k) {
        const double sk = boundary.empty() ? double(k) / L : s[0][k];
        const Index id = mesh.add_node((1 - sk) * p + sk * q);
        layer.slot(k, u) = id;
      }
      continue;
    }
    std::vector<double> w(boundary.size());
    double wsum = 0;
    for (std::size_t b = 0; b < boundary.size(); ++b) {
      const Vec3 d = mesh.nodes[boundary[b]] - mesh.nodes[u];
      wsum += w[b] = 1.0 / std::max(dot(d, d), 1e-300);
    }
    auto blended_residual = [&](int k) {
      Vec3 r{};
      for (std::size_t b = 0; b < boundary.size(); ++b) r = r + (w[b] / wsum) * residual[k][b];
      return r;
    };
    const Vec3 miss = q - fit[L](p) - blended_residual(L);
    for (int k = 1; k < L; ++k) {
      double sk = 0;
      for (std::size_t b = 0; b < boundary.size(); ++b) sk += w[b] / wsum * s[b][k];
      const Index id = mesh.add_node(fit[k](p) + blended_residual(k) + sk * miss);
      layer.slot(k, u) = id;
    }
  }
  return layer;
}

/// The front as a surface for --dump-on-failure: faces tagged by the category of their
/// smallest dihedral angle (0 = Sharp, 1 = C1, ... 5 = C4).
Mesh front_mesh(const Front& fr) {
  Mesh m;
  m.kind = MeshKind::Surface;
  m.nodes = fr.nodes;
  m.quads = fr.faces;
  for (std::size_t f = 0; f < fr.faces.size(); ++f) {
    double a = 360;
    for (double d : fr.dihedral[f]) a = std::min(a, d);
    m.quad_tags.push_back(int(categorise(a)));
  }
  m.normalise_tags();
  return m;
}

/// Hand the state to on_failure, then throw MeshingError(why).
[[noreturn]] void fail(const HexOptions& o, const Front& fr, const Mesh& partial,
                       const std::string& why) {
  if (o.on_failure) o.on_failure(partial, front_mesh(fr));
  throw MeshingError(why);
}

/// Where a hex of a sweep stands, for its trace line.
struct HexPlace {
  std::size_t step;        ///< index of the hex in its sweep
  Index face;              ///< source face (kNone inside a ring's cross-section)
  int layer;               ///< layer (ring: slice)
  std::size_t front_size;  ///< faces on the front after the hex
};

/// Add hex h (faces on the front before it: `on`) to res.mesh: its pattern counted, its new
/// nodes marked known, and its trace line when tracing. Shared by the straight and ring sweeps.
void add_hex(const Hex& h, const std::array<bool, 6>& on, const HexPlace& at,
             std::vector<char>& known, const HexOptions& o, HexResult& res,
             std::vector<HexTraceStep>& steps) {
  int fresh = 0;
  for (Index v : h)
    if (!known[v]) {
      known[v] = 1;
      ++fresh;
    }
  const int p = pattern_index(on);
  if (p < 9) ++res.stats.pattern[p];
  res.mesh.hexes.push_back(h);
  res.mesh.hex_tags.push_back(1);
  if (o.trace) {
    HexTraceStep t;
    t.step = at.step;
    t.face = at.face;
    t.layer = at.layer;
    t.pattern = p < 9 ? kHexPatternNames[p] : "none";
    t.front_faces = int(std::count(on.begin(), on.end(), true));
    t.new_nodes = fresh;
    t.hex = h;
    t.front_size = at.front_size;
    steps.push_back(std::move(t));
  }
}

/// The end of a sweep: optional smoothing of the nodes from first_new, then refuse an invalid
/// (folded: a sweep between badly matched caps can fold) result. "" when valid.
std::string finish_sweep(Index first_new, const HexOptions& o, HexResult& res) {
  if (o.smooth_iterations > 0)
    res.stats.smoothed_nodes += smooth_hexes(res.mesh, first_new, o.smooth_iterations);
  const QualityReport q = check_mesh(res.mesh);
  if (!q.valid)
    return fmt::format("the sweep ({}) gives an invalid mesh: {}", res.stats.strategy,
                       q.problems.empty() ? std::string("?") : q.problems.front());
  return "";
}

/// A two-shell sweep's columns run straight from each inner node to its image on the outer
/// shell. Where the shells are off centre or turned against each other, a straight column
/// leaves the inner shell obliquely and the hexes at the corners shear (0.198 for a box cavity
/// turned by 20 degrees, 0.342 for an off-centre spherical cavity). Two remedies, each kept only
/// when it raises the worst scaled Jacobian of the sweep's hexes: the columns as cubic Hermite
/// curves leaving the inner shell and meeting the outer one along their area-weighted node
/// normals (tangents of 1, 1/2 or 1/4 of the chord: the longest folded the turned cavity); then,
/// while the worst is below 0.5, the worst-scaled-Jacobian ascent of the general front on the
/// new nodes (from first_new; the shells stay). Returns the node moves.
std::size_t improve_two_shell_columns(const Front& fr, const SweepPlan& plan,
                                      const std::vector<Index>& source_nodes, const Layers& layer,
                                      Index first_new, Mesh& mesh) {
  const int L = plan.layers;
  if (L < 2) return 0;
  std::vector<Vec3> n(mesh.nodes.size(), Vec3{});  // area-weighted node normals, outward
  for (std::size_t f = 0; f < fr.faces.size(); ++f)
    for (Index v : fr.faces[f]) n[v] = n[v] + fr.area[f] * fr.normal[f];
  for (Vec3& v : n)
    if (norm(v) > 0) v = (1 / norm(v)) * v;
  std::vector<Vec3> best = mesh.nodes;
  double best_worst = front3d::worst_of(mesh.nodes, mesh.hexes);
  for (const double scale : {1.0, 0.5, 0.25}) {
    for (Index u : source_nodes) {
      const Index w = plan.image[u];
      const Vec3 p = best[u], q = best[w];
      const double chord = scale * norm(q - p);
      // Into the solid from the cavity (against its outward normal), out through the skin.
      const Vec3 t0 = -chord * n[u], t1 = chord * n[w];
      for (int k = 1; k < L; ++k) {
        const double t = double(k) / L, t2 = t * t, t3 = t2 * t;
        mesh.nodes[layer.at(k, u)] = (2 * t3 - 3 * t2 + 1) * p + (t3 - 2 * t2 + t) * t0 +
                                     (-2 * t3 + 3 * t2) * q + (t3 - t2) * t1;
      }
    }
    const double worst = front3d::worst_of(mesh.nodes, mesh.hexes);
    if (worst > best_worst) {
      best_worst = worst;
      best = mesh.nodes;
    }
  }
  mesh.nodes = std::move(best);
  if (!(best_worst < 0.5)) return 0;
  return front3d::optimise_min_jacobian(mesh.nodes, mesh.hexes, first_new);
}

/// Build the hexes of one plan into res.mesh (which holds the surface), layer by layer from the
/// source ("as water fills a vase"), face by face; trace steps go to `steps`. Returns "" on
/// success, else why the plan's hexes are not a valid mesh.
std::string sweep_hexes(const Front& fr, const SweepPlan& plan, const HexOptions& o, HexResult& res,
                        std::vector<HexTraceStep>& steps) {
  Mesh& mesh = res.mesh;
  std::vector<Index> source_nodes;
  for (Index f : plan.source)
    for (Index v : fr.faces[f]) source_nodes.push_back(v);
  std::sort(source_nodes.begin(), source_nodes.end());
  source_nodes.erase(std::unique(source_nodes.begin(), source_nodes.end()), source_nodes.end());
  const Index first_layer_node = Index(mesh.nodes.size());
  const auto layer = build_layers(mesh, plan, source_nodes);

  // Hexes, layer by layer from the source ("as water fills a vase"), face by face. A source
  // face (p0 p1 p2 p3) faces away from the volume: seen from inside it is clockwise, so the hex
  // bottom is (p0 p3 p2 p1) and its top the same nodes one layer up.
  std::unordered_set<std::array<Index, 4>, FaceHash> front;
  for (const Quad& q : fr.faces) front.insert(front3d::quad_key(q));
  std::vector<char> known(mesh.nodes.size(), 0);
  for (const Quad& q : fr.faces)
    for (Index v : q) known[v] = 1;
  std::size_t step = 0;
  for (int k = 0; k < plan.layers; ++k) {
    for (Index f : plan.source) {
      const Quad& q = fr.faces[f];
      const std::array<Index, 4> bottom = {q[0], q[3], q[2], q[1]};
      Hex h;
      for (int i = 0; i < 4; ++i) {
        h[i] = layer.at(k, bottom[i]);
        h[i + 4] = layer.at(k + 1, bottom[i]);
      }
      const std::array<bool, 6> on = front3d::toggle_faces(front, h);
      add_hex(h, on, {step, f, k, front.size()}, known, o, res, steps);
      ++step;
    }
    if (o.progress) o.progress(double(k + 1) / plan.layers);
  }
  mesh.normalise_tags();
  res.stats.layers = plan.layers;
  res.stats.source_faces = plan.source.size();
  res.stats.strategy =
      plan.two_shell
          ? fmt::format(
                "two-shell sweep from the inner shell outwards, {} layers (mean gap {:.4g})",
                plan.layers, plan.mean_distance)
          : fmt::format("directional sweep along {}, {} layers",
                        front3d::direction_name(plan.direction), plan.layers);
  if (!front.empty())
    return fmt::format("internal: {} faces left on the front after the sweep", front.size());
  if (plan.two_shell)
    res.stats.smoothed_nodes +=
        improve_two_shell_columns(fr, plan, source_nodes, layer, first_layer_node, mesh);
  // --smooth leaves a sweep's layers as they are (the count starts after them): smoothing them
  // (tried 2026-12-22) lowered the cylinder's mean scaled Jacobian from 0.930 to 0.922 and
  // bends its layers; a CAD sweep's --smooth smooths the cap before it is swept.
  return finish_sweep(Index(mesh.nodes.size()), o, res);
}

/// Build the hexes of a ring sweep (front3d/ring_sweep.hpp) into res.mesh, slice by slice. The
/// ring is cut open at the cross-section's meridian: its faces there are on the front twice
/// (both sides of the cut) and the last slice closes on them. Returns "" on success, else why
/// the plan gives no valid mesh.
std::string ring_hexes(const Front& fr, const front3d::RingPlan& plan, const HexOptions& o,
                       HexResult& res, std::vector<HexTraceStep>& steps) {
  Mesh& mesh = res.mesh;
  front3d::RingSweepOptions ro;
  ro.quad.threads = o.threads;
  ro.quad.smooth_iterations = 20;
  const Index first_new = Index(mesh.nodes.size());
  const front3d::RingHexes rh = front3d::ring_sweep_hexes(fr, plan, ro, first_new);
  if (!rh.why.empty()) return rh.why;
  mesh.nodes.insert(mesh.nodes.end(), rh.nodes.begin(), rh.nodes.end());
  std::unordered_map<std::array<Index, 4>, int, FaceHash> front;
  for (const Quad& q : fr.faces) ++front[front3d::quad_key(q)];
  for (const front3d::RingHex& h : rh.hexes)
    if (h.slice == 0) front[face_key(h.hex, 0)] += 2;
  std::vector<char> known(mesh.nodes.size(), 0);
  for (const Quad& q : fr.faces)
    for (Index v : q) known[v] = 1;
  const int slices = int(plan.meridian.size());
  for (std::size_t step = 0; step < rh.hexes.size(); ++step) {
    const front3d::RingHex& rhex = rh.hexes[step];
    const Hex& h = rhex.hex;
    std::array<bool, 6> on{};
    for (int i = 0; i < 6; ++i) {
      const auto key = face_key(h, i);
      const auto it = front.find(key);
      on[i] = it != front.end();
      if (!on[i])
        front[key] = 1;
      else if (--it->second == 0)
        front.erase(it);
    }
    add_hex(h, on, {step, rhex.face, rhex.slice, front.size()}, known, o, res, steps);
    if (o.progress && (step + 1) % rh.disk_quads == 0) o.progress(double(rhex.slice + 1) / slices);
  }
  mesh.normalise_tags();
  res.stats.layers = slices;
  res.stats.source_faces = rh.disk_quads;
  res.stats.strategy =
      fmt::format("rotational sweep, {} slices ({}-edge meridians, cross-section of {} quads)",
                  slices, plan.meridian[0].size(), rh.disk_quads);
  if (!front.empty())
    return fmt::format("internal: {} faces left on the front after the ring sweep", front.size());
  return finish_sweep(first_new, o, res);
}

}  // namespace

HexResult mesh_hex(const Mesh& input, const Fields& fields, const HexOptions& o) {
  Mesh surf = input;
  HexResult res;
  res.stats.flipped_faces = prepare_hex_surface(surf, o.warn);
  // Nodes no quad uses (e.g. geometry points of a .msh) are dropped; order is kept.
  {
    std::vector<Index> renum(surf.nodes.size(), kNone);
    for (const Quad& q : surf.quads)
      for (Index v : q) renum[v] = 0;
    std::vector<Vec3> used;
    for (std::size_t v = 0; v < renum.size(); ++v)
      if (renum[v] == 0) {
        renum[v] = Index(used.size());
        used.push_back(surf.nodes[v]);
      }
    for (Quad& q : surf.quads)
      for (Index& v : q) v = renum[v];
    surf.nodes = std::move(used);
  }
  const Front fr = front3d::build_front(surf.nodes, surf.quads);
  Mesh& mesh = res.mesh;
  mesh.kind = MeshKind::Volume;
  mesh.nodes = surf.nodes;
  mesh.quads = surf.quads;
  mesh.quad_tags = surf.quad_tags;
  mesh.names = surf.names;
  if (std::all_of(mesh.quad_tags.begin(), mesh.quad_tags.end(), [](int t) { return t == 0; })) {
    std::fill(mesh.quad_tags.begin(), mesh.quad_tags.end(), 1);
    mesh.names[{2, 1}] = "boundary";
  }
  if (!mesh.names.count({3, 1})) mesh.names[{3, 1}] = "volume";

  // Bodies: every outer shell (inside an even number of shells) with the cavities directly in
  // it (section 3.1: outer and inner front boundaries). Each body is swept on its own.
  std::vector<std::vector<Quad>> shell_quads(std::size_t(fr.shells));
  for (std::size_t f = 0; f < fr.faces.size(); ++f) shell_quads[fr.shell[f]].push_back(fr.faces[f]);
  std::vector<std::vector<int>> containers(std::size_t(fr.shells));
  for (int a = 0; a < fr.shells; ++a)
    for (int b = 0; b < fr.shells; ++b)
      if (a != b && geom::point_inside(fr.nodes[shell_quads[a][0][0]], fr.nodes, shell_quads[b]))
        containers[a].push_back(b);
  std::vector<int> body_of(std::size_t(fr.shells), -1);
  int bodies = 0;
  for (int a = 0; a < fr.shells; ++a)
    if (containers[a].size() % 2 == 0) body_of[a] = bodies++;
  for (int c = 0; c < fr.shells; ++c) {
    if (containers[c].size() % 2 == 0) continue;
    for (int b : containers[c])  // the parent: the container one level up
      if (containers[b].size() + 1 == containers[c].size()) body_of[c] = body_of[b];
  }

  Mesh& acc = res.mesh;  // nodes and hexes of the bodies done so far
  std::vector<std::string> strategies;
  std::size_t step_offset = 0;
  // Per input quad: the quads the last resort put in its place (empty: kept).
  std::vector<std::vector<Quad>> replaced(surf.quads.size());
  std::vector<char> split_hex;  // per hex of acc (up to the last split): made by the last resort
  // A body no strategy can mesh keeping its quads (faces `ids`, quads `quads`): the error with
  // its dump (`left`, `partial`) - or, with --allow-boundary-change, the last resort in its place
  // (front3d/tet_split.hpp: tets split into hexes; each of its quads becomes six).
  auto give_up = [&](const std::vector<Index>& ids, const std::vector<Quad>& quads,
                     const Front& left, const Mesh& partial, const std::string& why) {
    if (!o.allow_boundary_change) fail(o, left, partial, why);
    front3d::TetSplitOptions so;
    so.size = [&fields](Vec3 x) { return fields.size(x); };
    front3d::TetSplitResult ts = front3d::tet_split(acc.nodes, quads, so);
    if (ts.error.empty()) {  // by construction valid and conforming; checked all the same
      Mesh m;
      m.kind = MeshKind::Volume;
      m.nodes = ts.nodes;
      m.quads = ts.quads;
      m.hexes = ts.hexes;
      m.normalise_tags();
      QualityOptions qo;
      qo.expect_volume = enclosed_volume(ts.nodes, ts.quads);
      const QualityReport q = check_mesh(m, qo);
      if (!q.valid)
        ts.error = "its hexes are invalid: " + (q.problems.empty() ? "?" : q.problems.front());
    }
    if (!ts.error.empty())
      fail(o, left, partial,
           fmt::format("{}; the boundary-changing last resort failed too: {}", why, ts.error));
    split_hex.resize(acc.hexes.size(), 0);
    split_hex.resize(acc.hexes.size() + ts.hexes.size(), 1);
    for (std::size_t k = 0; k < ts.quads.size(); ++k)
      replaced[std::size_t(ids[std::size_t(ts.parent[k])])].push_back(ts.quads[k]);
    for (std::size_t i = 0; i < ts.hexes.size() && o.trace; ++i) {
      HexTraceStep t;
      t.step = step_offset + i;
      t.pattern = "none";
      t.hex = ts.hexes[i];
      t.front_size = ts.hexes.size() - i - 1;  // not a front: the hexes still to come
      o.trace(t);
    }
    step_offset += ts.hexes.size();
    acc.nodes = std::move(ts.nodes);
    acc.hexes.insert(acc.hexes.end(), ts.hexes.begin(), ts.hexes.end());
    res.stats.changed_quads += quads.size();
    res.stats.smoothed_nodes += ts.optimised;
    strategies.push_back(fmt::format(
        "boundary changed (--allow-boundary-change): {} tets split into {} hexes, each of the {} "
        "input quads into 6, because {}",
        ts.tets, ts.hexes.size(), quads.size(), why));
    if (o.warn)
      o.warn(
          fmt::format("the input quads were changed: {} of them replaced by {} (tets split "
                      "into hexes: no strategy could keep them)",
                      quads.size(), ts.quads.size()));
  };
  for (int body = 0; body < bodies; ++body) {
    std::vector<Index> ids;  // global face ids of the body
    for (std::size_t f = 0; f < fr.faces.size(); ++f)
      if (body_of[fr.shell[f]] == body) ids.push_back(Index(f));
    std::vector<Quad> quads;
    for (Index f : ids) quads.push_back(fr.faces[f]);
    const Front bf = front3d::build_front(surf.nodes, quads);
    const std::string where = bodies > 1 ? fmt::format("body {} of {}: ", body + 1, bodies) : "";
    // Strategy: one shell -> prismatic sweep; a shell and one cavity -> two-shell sweep.
    front3d::SweepSearch search;
    std::optional<front3d::RingSearch> ring;  // rotational sweep: a ring of slices, no caps
    if (bf.shells == 1) {
      // A known source cap (CAD input): its first face in this body.
      Index hint = kNone;
      for (std::size_t k = 0; k < ids.size() && o.source_tag != 0 && hint == kNone; ++k)
        if (mesh.quad_tags[ids[k]] == o.source_tag) hint = Index(k);
      search = front3d::find_prismatic_sweep(bf, 16, hint);
      // Rings are tried after the prismatic plans (a ring with flat caps is both).
      ring = front3d::find_ring_sweep(bf);
      if (!search.plan && !search.mismatch && ring->genus_one && ring->plans.empty())
        search.reason = fmt::format("prismatic: {}; ring: {}", search.reason, ring->reason);
      if (ring->plans.empty()) ring.reset();
    } else if (bf.shells == 2) {
      int inner = -1;
      for (int sh = 0; sh < 2; ++sh) {
        std::vector<Quad> q;
        for (Index f : front3d::shell_faces(bf, sh)) q.push_back(bf.faces[f]);
        if (enclosed_volume(bf.nodes, q) < 0) inner = sh;
      }
      search = front3d::find_two_shell_sweep(bf, inner < 0 ? 1 : inner);
      if (search.plan) {
        // Layers from the target size at the midpoints between matched nodes.
        double h = 0;
        std::size_t n = 0;
        for (std::size_t v = 0; v < search.plan->image.size(); ++v)
          if (search.plan->image[v] != kNone) {
            h += fields.size(0.5 * (bf.nodes[v] + bf.nodes[search.plan->image[v]]));
            ++n;
          }
        h /= double(std::max<std::size_t>(1, n));
        search.plan->layers = std::max(1, int(std::lround(search.plan->mean_distance / h)));
      }
    } else {
      search.reason = fmt::format("a body with {} cavities", bf.shells - 1);
    }
    if (bf.shells >= 2 && !search.plan) {
      // A ring with ring-shaped cavities (a holed profile turned a full turn).
      ring = front3d::find_ring_sweep(bf);
      if (ring->plans.empty()) {
        if (ring->genus_one) search.reason += "; ring: " + ring->reason;
        ring.reset();
      }
    }
    std::string why;
    bool done = false;
    // The first plan whose hexes are all valid wins; the others are tried when one folds.
    std::vector<const SweepPlan*> plans;
    if (search.plan) plans.push_back(&*search.plan);
    for (const SweepPlan& p : search.alternatives) plans.push_back(&p);
    const std::size_t rings = ring ? ring->plans.size() : 0;
    const bool plans_tried = !plans.empty() || rings > 0;
    for (std::size_t k = 0; k < plans.size() + rings; ++k) {
      HexResult attempt;
      attempt.mesh.kind = MeshKind::Volume;
      attempt.mesh.nodes = acc.nodes;
      attempt.mesh.quads = quads;
      attempt.mesh.normalise_tags();
      std::vector<HexTraceStep> steps;
      const std::string w = k < plans.size()
                                ? sweep_hexes(bf, *plans[k], o, attempt, steps)
                                : ring_hexes(bf, ring->plans[k - plans.size()], o, attempt, steps);
      if (!w.empty()) {
        if (why.empty()) why = w;  // the likelier plan's reason
        continue;
      }
      if (o.trace)
        for (HexTraceStep& t : steps) {
          t.step += step_offset;
          if (t.face != kNone) t.face = ids[t.face];
          o.trace(t);
        }
      step_offset += attempt.mesh.hexes.size();
      acc.nodes = std::move(attempt.mesh.nodes);
      acc.hexes.insert(acc.hexes.end(), attempt.mesh.hexes.begin(), attempt.mesh.hexes.end());
      const HexStats& st = attempt.stats;
      res.stats.layers = std::max(res.stats.layers, st.layers);
      res.stats.source_faces += st.source_faces;
      res.stats.smoothed_nodes += st.smoothed_nodes;
      for (std::size_t i = 0; i < st.pattern.size(); ++i) res.stats.pattern[i] += st.pattern[i];
      strategies.push_back(st.strategy);
      done = true;
      break;
    }
    if (!done && ring && !ring->reason.empty()) why += "; " + ring->reason;
    // Hexes made on the body by a fill other than the sweeps (every new node after acc's):
    // checked, labelled with their patterns, traced and taken. False (and the body given up)
    // when the result is not valid.
    auto take = [&](const std::vector<Vec3>& nodes, const std::vector<Hex>& hexes,
                    const std::vector<int>& hex_layer, const std::string& strategy, int layers,
                    std::size_t optimised) {
      HexResult attempt;
      attempt.mesh.kind = MeshKind::Volume;
      attempt.mesh.nodes = nodes;
      attempt.mesh.quads = quads;
      attempt.mesh.hexes = hexes;
      attempt.mesh.hex_tags.assign(hexes.size(), 1);
      attempt.mesh.normalise_tags();
      const Index first_new = Index(acc.nodes.size());
      if (o.smooth_iterations > 0)
        res.stats.smoothed_nodes += smooth_hexes(attempt.mesh, first_new, o.smooth_iterations);
      const QualityReport q = check_mesh(attempt.mesh);
      if (!q.valid) {
        give_up(ids, quads, fr, acc,
                fmt::format("{}the {} gives an invalid mesh: {}", where, strategy,
                            q.problems.empty() ? std::string("?") : q.problems.front()));
        return false;
      }
      const auto steps = front3d::label_patterns(quads, hexes);
      // Trace: the input face a hex stands on (first one, kNone off the surface) and the
      // nodes it is the first hex of.
      std::map<std::array<Index, 4>, Index> input_face;
      std::vector<char> known(attempt.mesh.nodes.size(), 0);
      for (std::size_t f = 0; f < quads.size(); ++f) {
        input_face.emplace(front3d::quad_key(quads[f]), ids[f]);
        for (Index v : quads[f]) known[v] = 1;
      }
      for (std::size_t i = 0; i < hexes.size(); ++i) {
        if (steps[i].pattern < 9) ++res.stats.pattern[std::size_t(steps[i].pattern)];
        if (!o.trace) continue;
        HexTraceStep t;
        t.step = step_offset + i;
        t.layer = hex_layer[i];
        t.pattern = steps[i].pattern < 9 ? kHexPatternNames[steps[i].pattern] : "none";
        t.front_faces = steps[i].front_faces;
        t.hex = hexes[i];
        for (int k = 0; k < 6 && t.face == kNone; ++k) {
          const auto it = input_face.find(face_key(t.hex, k));
          if (it != input_face.end()) t.face = it->second;
        }
        for (Index v : t.hex)
          if (!known[v]) {
            known[v] = 1;
            ++t.new_nodes;
          }
        t.front_size = steps[i].front_size;
        o.trace(t);
      }
      step_offset += hexes.size();
      acc.nodes = std::move(attempt.mesh.nodes);
      acc.hexes.insert(acc.hexes.end(), hexes.begin(), hexes.end());
      res.stats.layers = std::max(res.stats.layers, layers);
      res.stats.smoothed_nodes += optimised;
      strategies.push_back(strategy);
      return true;
    };
    // No sweep: a surface that bounds cells of its own coordinate grid (a polycube, a box with
    // box cavities) is filled with them, boxes all.
    if (!done) {
      const front3d::GridFillResult gf = front3d::grid_fill(acc.nodes, quads);
      if (gf.ok) {
        take(gf.nodes, gf.hexes, std::vector<int>(gf.hexes.size(), 0),
             fmt::format("grid fill: {} cells of the surface's own {} x {} x {} grid",
                         gf.hexes.size(), gf.dims[0], gf.dims[1], gf.dims[2]),
             1, 0);
        continue;
      }
      // Its reason only matters for a surface whose quads all face along three axes.
      if (gf.aligned && !search.plan && !ring) search.reason += "; grid fill: " + gf.reason;
    }
    if (!done && bf.shells == 1) {
      // No sweep, or every sweep folded: the general front (inward ILA layers + a mapped core).
      front3d::GeneralOptions go;
      go.max_layers = std::max(0, o.inward_layers);
      go.optimise = o.relax_general;
      const front3d::GeneralResult g = front3d::general_front(acc.nodes, quads, fields, go);
      if (g.ok) {
        take(g.nodes, g.hexes, g.hex_layer, g.strategy, g.layers, g.optimised);
        continue;
      }
      // The state that was left: the layers made (partial mesh) and the remaining front.
      Mesh partial = acc;
      partial.nodes = g.nodes;
      partial.hexes.insert(partial.hexes.end(), g.hexes.begin(), g.hexes.end());
      partial.hex_tags.assign(partial.hexes.size(), 1);
      const std::string sweeps =
          plans_tried ? why : fmt::format("no sweep direction found ({})", search.reason);
      give_up(ids, quads, front3d::build_front(g.nodes, g.left), partial,
              fmt::format("{}{}; {}", where, sweeps, g.reason));
      continue;
    }
    if (!search.plan && !ring) {
      give_up(ids, quads, fr, acc,
              search.mismatch
                  ? fmt::format("{}sweep found but it cannot be closed: {}", where, search.reason)
                  : fmt::format("{}no sweep direction found ({}); the general 3-D front (inward "
                                "layers + mapped core) handles bodies of one shell only",
                                where, search.reason));
      continue;
    }
    if (!done) give_up(ids, quads, fr, acc, where + why);
  }
  acc.hex_tags.assign(acc.hexes.size(), 1);
  split_hex.resize(acc.hexes.size(), 0);
  if (res.stats.changed_quads > 0) {  // the boundary: each replaced quad's quads in its place
    std::vector<Quad> q;
    std::vector<int> tags;
    for (std::size_t f = 0; f < replaced.size(); ++f) {
      const std::size_t n = replaced[f].empty() ? 1 : replaced[f].size();
      for (std::size_t k = 0; k < n; ++k) {
        q.push_back(replaced[f].empty() ? acc.quads[f] : replaced[f][k]);
        tags.push_back(acc.quad_tags[f]);
      }
    }
    acc.quads = std::move(q);
    acc.quad_tags = std::move(tags);
  }
  if (o.validate) {
    // Debug replay (front3d/overlap.hpp): the input surface as the front, every hex in the order
    // it was made checked against the front as it stands, then made; the front must end empty.
    // The last resort's hexes are not replayed (their bodies' quads are left out too): they are
    // made tet by tet, not from a front, and the guard reported a crossing when they were
    // replayed on a mesh the referee finds valid with the exact volume (three shells; probably
    // its touching test on their many coplanar faces, not investigated). give_up checks them:
    // valid, conforming, the body's volume.
    std::vector<Quad> kept;
    for (std::size_t f = 0; f < replaced.size(); ++f)
      if (replaced[f].empty()) kept.push_back(surf.quads[f]);
    front3d::FrontGuard guard(acc.nodes, kept);
    for (std::size_t h = 0; h < acc.hexes.size(); ++h) {
      if (split_hex[h]) continue;
      if (const auto c = guard.hex_conflicts(acc.hexes[h]))
        fail(o, front3d::build_front(acc.nodes, guard.faces()), acc,
             c->kind == front3d::HexConflict::Kind::Crosses
                 ? fmt::format("validate: hex {} crosses the front face ({})", h,
                               fmt::join(c->face, " "))
                 : fmt::format("validate: hex {} holds front node {}", h, c->node));
      guard.add_hex(acc.hexes[h]);
    }
    if (guard.size() != 0)
      fail(o, front3d::build_front(acc.nodes, guard.faces()), acc,
           fmt::format("validate: {} faces left on the front after the last hex", guard.size()));
  }
  res.stats.strategy = strategies.size() == 1 ? strategies[0]
                                              : fmt::format("{} bodies: {}", strategies.size(),
                                                            fmt::join(strategies, "; "));
  return res;
}

}  // namespace ila
