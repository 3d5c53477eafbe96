// mesh_quad, the 2-D mesher's entry point: the ILA run of quad_mesher.cpp (run_front), the
// last-resort subdivision closure when it gets stuck, then the untangling of that closure, the
// topological cleanup, the tiling guard and the optional smoothing (docs/algorithm.md).
#include <tbb/task_arena.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "front2d/outcome.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/error.hpp"
#include "ila/quad.hpp"

namespace ila {

namespace {

using front2d::Outcome;

/// Smallest scaled Jacobian of the quads of a planar mesh (1 for none).
double min_scaled_jacobian(const Mesh& m) {
  double w = 1;
  for (const Quad& q : m.quads)
    w = std::min(w, fuzzy::quad_scaled_jacobian(
                        {xy(m.nodes[std::size_t(q[0])]), xy(m.nodes[std::size_t(q[1])]),
                         xy(m.nodes[std::size_t(q[2])]), xy(m.nodes[std::size_t(q[3])])}));
  return w;
}

/// The Mesh of an outcome: used nodes only (boundary first), quads tagged 1, boundary segments
/// tagged by curve, curve names as physical names.
Mesh assemble(const Domain2D& d, const Outcome& o) {
  Mesh m;
  m.kind = MeshKind::Planar;
  std::size_t segs = 0;
  for (const auto& b : o.boundary) segs += b.size();
  m.nodes.reserve(o.nodes.size());
  m.quads.reserve(o.quads.size());
  m.quad_tags.reserve(o.quads.size());
  m.segs.reserve(segs);
  m.seg_tags.reserve(segs);
  std::vector<Index> map(o.nodes.size(), kNone);
  auto id = [&](Index n) {
    if (map[std::size_t(n)] == kNone)
      map[std::size_t(n)] = m.add_node(lift(o.nodes[std::size_t(n)]));
    return map[std::size_t(n)];
  };
  for (const auto& b : o.boundary)
    for (Index n : b) id(n);
  for (const Quad& q : o.quads) {
    m.quads.push_back({id(q[0]), id(q[1]), id(q[2]), id(q[3])});
    m.quad_tags.push_back(1);
  }
  for (std::size_t l = 0; l < o.boundary.size(); ++l) {
    const auto& b = o.boundary[l];
    for (std::size_t i = 0; i < b.size(); ++i) {
      m.segs.push_back({id(b[i]), id(b[(i + 1) % b.size()])});
      m.seg_tags.push_back(d.loops[l].curve_tags[i]);
    }
  }
  for (const auto& [tag, nm] : d.curve_names) m.names[{1, tag}] = nm;
  return m;
}

/// One attempt of the last resort (docs/algorithm.md "Closure and regeneration"): the holes of
/// `frame_sizes` segments framed, ILA at `scale` times the size on every other boundary vertex
/// (2: the coarse boundary's segments are twice the fine ones), the
/// leftovers triangulated, everything split (subdivide_coarse), the flat boundary corners
/// re-split and the split untangled. Throws MeshingError (after `primary`, the front's own
/// failure) when a piece fails or an inverted quad is left; with `dump`, the state goes to
/// options.on_failure then (`first`, the options of the coarse pass, has none). Runs in the
/// caller's TBB arena.
QuadResult subdivision_closure(const Domain2D& domain, const Fields& fields,
                               const QuadOptions& first, const QuadOptions& options,
                               const std::string& primary,
                               const std::vector<std::size_t>& frame_sizes, double scale,
                               bool dump) {
  const front2d::FramedHoles framed = front2d::frame_small_holes(domain, frame_sizes);
  Domain2D aligned = front2d::align_for_coarsening(framed.domain);
  const Domain2D coarse = front2d::coarsen(aligned);
  // Every other vertex of a 4-segment loop is 2 points, no polygon: the coarse pass would mesh
  // over that hole (or outward from it) and fail later with a confusing message.
  for (const auto& l : coarse.loops)
    if (l.points.size() < 3)
      throw MeshingError(primary + "; the subdivision closure cannot coarsen a loop of " +
                         std::to_string(2 * l.points.size()) + " segments");
  if (const auto x = front2d::boundary_crossing(coarse))
    throw MeshingError(primary +
                       "; the subdivision closure cannot coarsen this boundary: every other "
                       "vertex makes it cross itself near " +
                       front2d::where(*x));
  // The coarse pass does not regenerate: what it cannot close is triangulated and split anyway,
  // and regenerated coarse quads fold more often after the split (the last resort alone on the
  // 300 random domains of tests/unit/test_last_resort.cpp: 22 failures with the automatic
  // regeneration limit, 17 with 3, 11 with none).
  QuadOptions coarse_opt = first;
  coarse_opt.max_regenerations = 0;
  const Outcome c = front2d::run_front(coarse, fields, coarse_opt, scale, true);
  if (std::getenv("ILA_DEBUG")) {
    double a = 0;
    for (const Quad& q : c.quads)
      a += 0.5 * cross(c.nodes[std::size_t(q[2])] - c.nodes[std::size_t(q[0])],
                       c.nodes[std::size_t(q[3])] - c.nodes[std::size_t(q[1])]);
    std::fprintf(stderr, "coarse: %zu quads area %g of %g, %zu leftover\n", c.quads.size(), a,
                 domain_area(coarse), c.leftover.size());
  }
  Outcome o;
  try {
    o = front2d::subdivide_coarse(aligned, c);
    front2d::unframe(framed, domain, o);
    for (const auto& f : framed.frames) aligned.loops[f.loop] = domain.loops[f.loop];
  } catch (const MeshingError& e2) {
    if (dump && options.on_failure) {
      Outcome partial = c;
      std::vector<std::vector<Vec2>> loops;
      for (const auto& l : c.leftover) {
        loops.emplace_back();
        for (Index n : l) loops.back().push_back(c.nodes[std::size_t(n)]);
      }
      options.on_failure(assemble(coarse, partial), loops);
    }
    throw MeshingError(primary + "; the subdivision closure failed too: " + e2.what());
  }
  QuadResult r;
  r.mesh = assemble(aligned, o);
  r.stats = o.stats;
  o = Outcome();  // the mesh holds everything now
  // Near sharp boundary bends a split quad can come out inverted: untangle by guarded
  // smoothing of the interior nodes (each accepted move raises the local minimum).
  r.stats.flat_corner_swaps = front2d::swap_flat_boundary_corners(r.mesh);
  untangle_quads(r.mesh, 20);
  if (min_scaled_jacobian(r.mesh) <= 0) {
    if (dump && options.on_failure) options.on_failure(r.mesh, {});
    throw MeshingError(domain.source +
                       ": the subdivision closure left an inverted quad that smoothing cannot "
                       "untangle (a boundary bend sharper than its segments can follow)");
  }
  return r;
}

}  // namespace

QuadResult mesh_quad(const Domain2D& domain, const Fields& fields, const QuadOptions& options) {
  if (domain.loops.empty()) throw InputError(domain.source + ": no boundary loops");
  if (domain.segment_count() % 2)
    throw InputError(domain.source + ": odd number of boundary segments (" +
                     std::to_string(domain.segment_count()) +
                     "); an all-quad mesh needs an even one");
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  QuadResult r;
  // The fields the mesh was made under: the caller's, or those of the domain with its small
  // holes framed (the flat-corner re-mesh below follows the same sizes as the front).
  const Fields* used = &fields;
  std::optional<Fields> graded_fields;
  // Graded rings, mapped annuli and rebuilt fields need a field of sizes alone (an aspect or
  // priority field asks for what only the front gives); rebuilt fields, the boundary's own.
  const bool sizes_only = !fields.has_aspect() && !fields.has_priority();
  const bool own_sizes = sizes_only && options.boundary_fields;
  arena.execute([&] {
    // The ILA run proper; on_failure is kept for the last resort, which always finishes unless
    // its own pieces fail.
    QuadOptions first = options;
    if (options.fallback) first.on_failure = nullptr;  // else the stuck front is the state to dump
    try {
      if (options.last_resort_only) throw MeshingError(domain.source + ": last resort only");
      bool done = false;
      // Scheme selection: an annulus of two equal loops is mapped (map_annulus), unless an
      // aspect or priority field asks for what only the front gives.
      if (sizes_only) {
        if (auto m = front2d::map_annulus(domain, fields)) {
          r.mesh = assemble(domain, *m);
          r.stats = m->stats;
          done = true;
        }
      }
      // Holes far finer than the default size around them: graded rings first, the front from
      // the outermost ring under the sizes of the framed boundary. Should that run fail, the
      // domain is meshed as it is (the front, then the last resort), as without the rings.
      if (!done && own_sizes) {
        const front2d::FramedHoles g = front2d::grade_small_holes(domain);
        if (!g.frames.empty()) {
          graded_fields = options.boundary_fields(g.domain);
          QuadOptions inner = first;
          inner.on_failure = nullptr;
          try {
            Outcome o = front2d::run_front(g.domain, *graded_fields, inner);
            front2d::unframe(g, domain, o);
            r.mesh = assemble(domain, o);
            r.stats = o.stats;
            r.stats.graded_holes = g.frames.size();
            for (const auto& f : g.frames) r.stats.graded_rings += f.node.size() / f.ring - 1;
            used = &*graded_fields;
            done = true;
          } catch (const MeshingError& e) {
            if (std::getenv("ILA_DEBUG"))
              std::fprintf(stderr, "graded-hole run failed: %s\n", e.what());
          }
        }
      }
      if (!done) {
        const Outcome o = front2d::run_front(domain, fields, first);
        r.mesh = assemble(domain, o);
        r.stats = o.stats;
      }
    } catch (const MeshingError& e) {
      if (!options.fallback) throw;
      if (std::getenv("ILA_DEBUG")) std::fprintf(stderr, "primary run failed: %s\n", e.what());
      // Corners sharper than the front can take: cut off by quads of their own, and the front
      // once more on what is left (front2d::cut_sharp_tips; star24's tips of 9.9 degrees).
      if (!options.last_resort_only) {
        const front2d::CutTips cut = front2d::cut_sharp_tips(domain);
        if (!cut.tips.empty()) {
          try {
            // With the boundary's own sizes, those of the cut boundary (the tips' long sides
            // are not the size of what is left).
            if (own_sizes) {
              graded_fields = options.boundary_fields(cut.domain);
              used = &*graded_fields;
            }
            Outcome o = front2d::run_front(cut.domain, *used, first);
            front2d::uncut(cut, o);
            r.mesh = assemble(domain, o);
            r.stats = o.stats;
            r.stats.cut_tips = cut.tips.size();
            return;
          } catch (const MeshingError& e2) {
            used = &fields;
            if (std::getenv("ILA_DEBUG"))
              std::fprintf(stderr, "run with cut tips failed: %s\n", e2.what());
          }
        }
      }
      // The last resort, in up to four attempts, each cheap (a coarse run): 4-segment holes
      // framed (every other vertex of 4 is no polygon); then 6-segment ones too (every other
      // vertex of 6 is a triangle whose sides cut the skipped vertices off by half a segment);
      // then the coarse pass at 3 and at 1.6 times the size instead of 2 (another coarse mesh
      // where the first ones left a sliver that folds when split). On the 300 random domains of
      // tests/unit/test_last_resort.cpp the first alone fails on 6, the first two in turn on 2,
      // all four on none; the first is kept first because the second alone fails where it
      // finishes (QuadRegression.SubdivisionClosureFlatCornersAtASpike), and the third finishes
      // the full-precision version of that domain (QuadRegression.LastResortCoarserAttempt).
      const std::vector<std::pair<std::vector<std::size_t>, double>> attempts = {
          {{4}, 2.0}, {{4, 6}, 2.0}, {{4, 6}, 3.0}, {{4, 6}, 1.6}};
      for (std::size_t k = 0; k < attempts.size(); ++k) {
        try {
          r = subdivision_closure(domain, fields, first, options, e.what(), attempts[k].first,
                                  attempts[k].second, k + 1 == attempts.size());
          r.stats.last_resort_attempts = int(k + 1);
          break;
        } catch (const MeshingError&) {
          if (k + 1 == attempts.size()) throw;
        }
      }
    }
  });
  if (options.cleanup) {
    const CleanupStats cs = cleanup_quads(r.mesh);
    r.stats.cleanup_doublets = cs.doublets;
    r.stats.cleanup_collapses = cs.collapses;
    r.stats.cleanup_swaps = cs.swaps;
    r.stats.cleanup_splits = cs.splits;
    if (options.repair_below > 0) {
      const double w = min_scaled_jacobian(r.mesh);
      r.stats.min_sj_before_repair = w;
      if (w < options.repair_below)
        r.stats.repaired_nodes = repair_quads(r.mesh, options.repair_below);
      // Quads still poor are mostly held by the boundary (a single row across a narrow gap, a
      // boundary node whose angle one interior edge splits badly): re-fill the worst of them
      // with a neighbour, repair again around the new interior nodes, and go on while the
      // minimum rises. Only the worst: re-filling every quad below the threshold changed the
      // topology of hilbert --size 0.5 in 8 places (irregular vertices 0.8 -> 1.8 %) without
      // raising its minimum.
      double worst = min_scaled_jacobian(r.mesh);
      for (int round = 0; round < 16 && worst < options.repair_below; ++round) {
        const std::size_t k =
            refill_poor_quads(r.mesh, std::min(worst + 0.01, options.repair_below));
        if (k == 0) break;
        r.stats.refilled_pairs += k;
        r.stats.repaired_nodes += repair_quads(r.mesh, options.repair_below);
        const double now = min_scaled_jacobian(r.mesh);
        if (!(now > worst)) break;
        worst = now;
      }
      // The re-filled pairs changed the topology where the cleanup had finished: a second
      // cleanup (guarded: never lowers a patch's minimum) and repair there lower the valence
      // deviation again and lift the minimum further (plate-several-holes 0.713 -> 0.752,
      // irregular 11.0 -> 10.4 %; hilbert --size 0.5 irregular 1.9 -> 1.3 %).
      if (r.stats.refilled_pairs > 0) {
        const CleanupStats again = cleanup_quads(r.mesh);
        r.stats.cleanup_doublets += again.doublets;
        r.stats.cleanup_collapses += again.collapses;
        r.stats.cleanup_swaps += again.swaps;
        r.stats.cleanup_splits += again.splits;
        r.stats.repaired_nodes += repair_quads(r.mesh, options.repair_below);
      }
      if (options.remesh_flat_corners) {
        r.stats.remeshed_patches = remesh_flat_boundary_corners(r.mesh, *used, options);
        if (r.stats.remeshed_patches > 0)
          r.stats.repaired_nodes += repair_quads(r.mesh, options.repair_below);
      }
    }
  }
  {
    // Last guard of the contract "valid all-quad mesh or a clean error": the quads must tile the
    // domain exactly (their signed areas add up to its area; an overlap or a gap - seen from the
    // subdivision closure on tiny holes, fuzz_mesh_quad - fails here instead of being written).
    double a = 0;
    for (const Quad& q : r.mesh.quads)
      a += 0.5 * cross(xy(r.mesh.nodes[std::size_t(q[2])]) - xy(r.mesh.nodes[std::size_t(q[0])]),
                       xy(r.mesh.nodes[std::size_t(q[3])]) - xy(r.mesh.nodes[std::size_t(q[1])]));
    const double want = domain_area(domain);
    if (!(std::fabs(a - want) <= 1e-9 * std::fabs(want))) {
      if (options.on_failure) options.on_failure(r.mesh, {});
      throw MeshingError(domain.source + ": the quads made do not tile the domain (area " +
                         std::to_string(a) + " of " + std::to_string(want) +
                         "); the front and the subdivision closure both failed here");
    }
  }
  if (options.smooth_iterations > 0)
    r.stats.smoothed_nodes = smooth_quads(r.mesh, options.smooth_iterations);
  if (used != &fields) r.framed_fields = std::move(graded_fields);
  return r;
}

}  // namespace ila
