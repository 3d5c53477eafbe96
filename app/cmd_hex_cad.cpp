// The CAD routes of `ila hex`: the sweep route (extrusions, revolutions, solids of revolution,
// several extruded volumes: the source cap meshed by 2-D ILA and swept) and the general route
// (a solid that is no sweep: its boundary meshed face by face). Each makes the closed quad
// surfaces that the command then fills (cmd_hex.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "hex_cad.hpp"
#include "ila/error.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"

namespace ila::app {

namespace {

/// CAD input: the size field in space over `box` (the size of `cfg` alone), its errors naming
/// where the size came from (--size-expr or the fields file).
Fields cad_size_field(const HexArgs& a, const FieldsConfig& cfg, const Box& box) {
  FieldsConfig only_size;
  only_size.size = cfg.size;
  only_size.grid_cells = cfg.grid_cells;
  try {
    return Fields::build(only_size, box, 3, {}, 1.0);
  } catch (const InputError& e) {
    const std::string from =
        !a.size_expr.empty() ? "--size-expr \"" + a.size_expr + "\"" : a.fields;
    throw InputError(from + ": " + e.what());
  }
}

/// CAD input: the 2-D fields of a planar domain whose point (x, y) is origin + x e1 + y e2 in
/// space: the size field `f3` seen through that plane (sampled on `cells` cells), the rest as
/// `cfg2` says, rules on the domain's curve tags.
Fields plane_fields(const Fields& f3, const FieldsConfig& cfg2, int cells, const Domain2D& d,
                    Vec3 origin, Vec3 e1, Vec3 e2) {
  const Box box2 = bounding_box(d);
  const GridField g = GridField::sample(
      box2, cells, 2, [&](Vec3 q) { return f3.size(origin + q.x * e1 + q.y * e2); });
  return Fields::build(cfg2, box2, 2, rule_geometry(d), g);
}

/// Bounding box of a swept solid: its cap's boundary points in space along the sweep (a
/// revolution's arcs bulge between the caps: 16 stations).
Box swept_box(const SweptSolid& p) {
  Mesh pts;
  const int stations = p.revolution ? 16 : 1;
  for (const BoundaryLoop& l : p.cap.loops)
    for (const Vec2 q : l.points) {
      const Vec3 x = p.origin + q.x * p.e1 + q.y * p.e2;
      for (int k = 0; k <= stations; ++k)
        pts.nodes.push_back(swept_point(p, x, double(k) / stations));
    }
  return mesh_box(pts);
}

/// Largest gap between successive sweep levels (fractions of the sweep).
double largest_step(const std::vector<double>& levels) {
  double step = 0;
  for (std::size_t k = 0; k + 1 < levels.size(); ++k)
    step = std::max(step, levels[k + 1] - levels[k]);
  return step;
}

/// A sweep's cap (or a layered solid's plan) `cap` of the domain `all`: smoothed when asked,
/// its quads, minimum and segments recorded in `cad`; returns the boundary's mean segment length
/// (the layers' size where no size field is given).
double finish_cap(const HexArgs& a, Mesh& cap, const Domain2D& all, CadInput& cad) {
  if (a.smooth > 0) smooth_quads(cap, a.smooth);
  QualityOptions q2;
  q2.file = a.surface;
  cad.cap_min_sj = check_mesh(cap, q2).scaled_jacobian.min;
  cad.cap_quads = cap.quads.size();
  cad.cap_segments = all.segment_count();
  double mean_seg = 0;
  for (const BoundaryLoop& l : all.loops)
    for (std::size_t i = 0; i < l.points.size(); ++i)
      mean_seg += norm(l.points[(i + 1) % l.points.size()] - l.points[i]);
  return mean_seg / double(std::max<std::size_t>(1, cad.cap_segments));
}

/// A solid of revolution whose profile runs along the axis (a shaft, a sphere, a cone): the core
/// about the axis and the ring around it (core/axis_core.cpp), two closed surfaces sharing the
/// cylinder of the cut, each what mesh_hex fills by a sweep; joined after.
std::vector<Mesh> axis_surfaces(const HexArgs& a, const SweptSolid& solid, const Fields& f2,
                                bool sized, const FieldsConfig& cfg2, const QuadOptions& qo,
                                const SizeFunction3& size3, CadInput& cad) {
  AxisSweep sw;
  try {
    sw = axis_sweep_surfaces(
        solid, size3,
        [&](const Domain2D& d, bool disk) {
          return sized && !disk ? f2 : Fields::from_boundary(d, cfg2);
        },
        qo);
  } catch (const MeshingError& e) {
    throw MeshingError(fmt::format("{}: solid of revolution: {}", a.surface, e.what()));
  }
  if (a.smooth > 0) smooth_quads(sw.ring_profile, a.smooth);
  QualityOptions q2;
  q2.file = a.surface;
  cad.cap_min_sj = std::min(check_mesh(sw.ring_profile, q2).scaled_jacobian.min,
                            check_mesh(sw.disk, q2).scaled_jacobian.min);
  cad.cap_quads = sw.ring_profile.quads.size();
  cad.cap_segments = sw.cut.outer.segment_count();
  cad.layers = int(sw.levels.size()) - 1;
  cad.largest_step = largest_step(sw.levels);
  cad.axis_core = sw.cut.r0;
  cad.disk_quads = sw.disk.quads.size();
  std::vector<Mesh> surfaces;
  for (const AxisCore& c : sw.cut.cores) {
    cad.cores.push_back(axis_core_mesh(sw.disk, c, solid, sw.levels));
    Mesh core_surface = cad.cores.back();
    core_surface.kind = MeshKind::Surface;
    core_surface.hexes.clear();
    core_surface.hex_tags.clear();
    surfaces.push_back(std::move(core_surface));
  }
  surfaces.push_back(swept_surface(sw.ring_profile, solid, sw.levels));
  const SweptSolid all = solid;  // `solid` is cad.solids[0]
  cad.solids.assign(surfaces.size(), all);
  return surfaces;
}

}  // namespace

/// CAD input: refuse size rules (they name surfaces of a quad mesh), for either CAD route.
void refuse_size_rules(const HexArgs& a, const FieldsConfig& cfg) {
  if (cfg.size.kind == FieldSpec::Kind::Rules)
    throw InputError(a.fields +
                     ": size rules refer to surfaces of a quad mesh; for a CAD solid give the "
                     "size as a constant or an expression (or mesh its surface first)");
}

/// The CAD route of `ila hex`: solids that are extrusions or revolutions of a planar face (or
/// several volumes extruded from one planar section). The source caps are meshed with 2-D ILA in
/// their plane (sizes from --size / --size-expr / --fields sampled in space through the plane
/// frame, or the file's own sizes; several caps face by face, joined along shared curves), swept
/// through graded levels into closed quad surfaces whose quads carry the CAD face tags: one per
/// volume, each what mesh_hex fills.
std::vector<Mesh> cad_surfaces(const HexArgs& a, const Common& common, CadInput& cad) {
  const FieldsConfig cfg = hex_fields_config(a);
  std::optional<Fields> f3;
  SizeFunction3 size3;
  if (cfg.size.kind != FieldSpec::Kind::Unset) {
    // The box of the size field comes from a first read at the file's own sizes.
    Mesh corners;
    for (const SweptSolid& probe : read_swept_solids(a.surface, {})) {
      const Box b = swept_box(probe);
      corners.nodes.push_back(b.lo);
      corners.nodes.push_back(b.hi);
    }
    f3 = cad_size_field(a, cfg, mesh_box(corners));
    size3 = [&f3](Vec3 p) { return f3->size(p); };
  }
  cad.solids = read_swept_solids(a.surface, size3);
  const SweptSolid& solid = cad.solids[0];
  // All caps' loops in one domain: the fields' geometry (one cap: that cap).
  // Stacked volumes (layers of one section) all take the first one's cap.
  const bool stacked = solid.stacked;
  Domain2D all = solid.cap;
  for (std::size_t i = 1; i < cad.solids.size() && !stacked; ++i)
    all.loops.insert(all.loops.end(), cad.solids[i].cap.loops.begin(),
                     cad.solids[i].cap.loops.end());
  // The cap's 2-D fields: the size in space seen through the plane frame (or, unset, the
  // boundary-interpolated default of `ila quad`); aspect and priority as given, in the cap's
  // plane coordinates, rules on its curve tags.
  FieldsConfig cfg2 = cfg;
  cfg2.size = {};
  Fields f2;
  try {
    if (f3) {
      f2 = plane_fields(*f3, cfg2, cfg.grid_cells, all, solid.origin, solid.e1, solid.e2);
    } else {
      f2 = Fields::from_boundary(all, cfg2);
    }
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (!a.fields.empty() && msg.rfind(a.fields, 0) != 0) throw InputError(a.fields + ": " + msg);
    throw;
  }
  QuadOptions qo;
  qo.threads = common.threads;
  // The file's own sizes: small holes of the cap may be graded (QuadOptions::boundary_fields).
  if (!f3)
    qo.boundary_fields = [&cfg2](const Domain2D& d) { return Fields::from_boundary(d, cfg2); };
  if (solid.axis_curve != 0) {
    // (axis_surfaces replaces cad.solids: `solid` is not used after it.)
    std::vector<Mesh> surfaces = axis_surfaces(a, solid, f2, bool(f3), cfg2, qo, size3, cad);
    if (!a.write_surface.empty()) {
      Mesh grouped = join_meshes(surfaces, true);
      apply_physical_groups(grouped, cad.solids[0].groups);
      write_mesh(grouped, a.write_surface);
    }
    return surfaces;
  }
  QuadResult cap;
  try {
    if (cad.solids.size() == 1 || stacked) {
      cap = mesh_quad(solid.cap, f2, qo);
    } else {
      std::vector<Domain2D> caps;
      std::vector<int> tags;
      for (const SweptSolid& s : cad.solids) {
        caps.push_back(s.cap);
        tags.push_back(s.source_tag);
      }
      cap = mesh_quad_faces(caps, tags, f2, qo);
    }
  } catch (const MeshingError& e) {
    throw MeshingError(fmt::format("{}: the 2-D mesh of the cap (face {}) failed: {}", a.surface,
                                   solid.source_tag, e.what()));
  }
  const double mean_seg = finish_cap(a, cap.mesh, all, cad);
  const std::vector<double> levels = sweep_levels(solid, size3, mean_seg);
  cad.layers = int(levels.size()) - 1;
  cad.largest_step = largest_step(levels);
  std::vector<Mesh> surfaces;
  for (const SweptSolid& s : cad.solids) {
    if (cad.solids.size() == 1) {
      surfaces.push_back(swept_surface(cap.mesh, s, levels));
      break;
    }
    if (stacked) {  // each layer through its own levels
      const std::vector<double> mine = sweep_levels(s, size3, mean_seg);
      if (&s != &solid) cad.layers += int(mine.size()) - 1;
      surfaces.push_back(swept_surface(cap.mesh, s, mine));
      continue;
    }
    Mesh mine = cap.mesh;  // this volume's cap quads (the boundary and interface segments stay)
    mine.quads.clear();
    mine.quad_tags.clear();
    for (std::size_t q = 0; q < cap.mesh.quads.size(); ++q)
      if (cap.mesh.quad_tags[q] == s.source_tag) {
        mine.quads.push_back(cap.mesh.quads[q]);
        mine.quad_tags.push_back(s.source_tag);
      }
    surfaces.push_back(swept_surface(mine, s, levels));
  }
  if (!a.write_surface.empty()) {
    Mesh grouped = surfaces.size() == 1 ? surfaces[0] : join_meshes(surfaces, true);
    apply_physical_groups(grouped, solid.groups);
    write_mesh(grouped, a.write_surface);
  }
  return surfaces;
}

namespace {

/// The general route for several volumes (read_cad_surface took them: polycubes): every face on
/// the model's one grid, one closed surface per volume for mesh_hex (its grid fill), joined
/// after along their interfaces. `why` is the sweep readers' refusal, reported.
std::vector<Mesh> polycube_volumes(const HexArgs& a, const CadSurface& cs, CadInput& cad,
                                   const std::string& why) {
  std::vector<Mesh> surfaces = cad_polycube_volumes(cs, &cad.remesh);
  if (surfaces.empty())
    throw InputError(fmt::format("{}: has {} volumes, whose faces do not close on one grid",
                                 a.surface, cs.volumes.size()));
  cad.general = true;
  cad.not_swept = why;
  cad.solids.clear();
  QualityOptions q2;
  q2.file = a.surface;
  cad.surface_min = 1;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    SweptSolid identity;
    identity.volume_tag = cs.volumes[i].first;
    identity.faces = cs.volumes[i].second.size();
    identity.names = cs.names;
    identity.groups = cs.groups;
    identity.cad_volume = cs.cad_volume;
    cad.solids.push_back(std::move(identity));
    cad.surface_min = std::min(cad.surface_min, check_mesh(surfaces[i], q2).scaled_jacobian.min);
  }
  Mesh skin = join_meshes(surfaces, true);  // the interfaces dropped: the model's skin
  cad.cap_quads = skin.quads.size();
  if (!a.write_surface.empty()) {
    apply_physical_groups(skin, cs.groups);
    write_mesh(skin, a.write_surface);
  }
  return surfaces;
}

}  // namespace

std::vector<Mesh> layered_surfaces(const HexArgs& a, const Common& common, CadInput& cad,
                                   const std::string& why) {
  const FieldsConfig cfg = hex_fields_config(a);
  std::optional<Fields> f3;
  SizeFunction3 size3;
  if (cfg.size.kind != FieldSpec::Kind::Unset) {
    // The box of the size field comes from a first read at the file's own sizes.
    const LayeredSolid probe = read_layered_solid(a.surface, {});
    Mesh corners;
    const Vec3 up = cross(probe.e1, probe.e2);
    for (const Domain2D& d : probe.plan)
      for (const BoundaryLoop& l : d.loops)
        for (const Vec2 q : l.points)
          for (const double hgt : {probe.heights.front(), probe.heights.back()})
            corners.nodes.push_back(probe.origin + q.x * probe.e1 + q.y * probe.e2 + hgt * up);
    f3 = cad_size_field(a, cfg, mesh_box(corners));
    size3 = [&f3](Vec3 p) { return f3->size(p); };
  }
  const LayeredSolid ls = read_layered_solid(a.surface, size3);
  const Vec3 up = cross(ls.e1, ls.e2);
  // The plan's 2-D fields: the size seen through its lowest level (or the boundary's own).
  Domain2D all;
  for (const Domain2D& d : ls.plan)
    all.loops.insert(all.loops.end(), d.loops.begin(), d.loops.end());
  FieldsConfig cfg2 = cfg;
  cfg2.size = {};
  const Fields f2 = f3 ? plane_fields(*f3, cfg2, cfg.grid_cells, all, ls.origin, ls.e1, ls.e2)
                       : Fields::from_boundary(all, cfg2);
  QuadOptions qo;
  qo.threads = common.threads;
  QuadResult plan;
  try {
    plan = mesh_quad_faces(ls.plan, ls.plan_tags, f2, qo);
    // A drilled hole's bottom (a disk) as an O-grid when that is better than ILA's closure.
    cad.ogrid_disks = remesh_disks_as_ogrids(plan.mesh, ls.plan, ls.plan_tags);
  } catch (const MeshingError& e) {
    throw MeshingError(
        fmt::format("{}: {}; as prisms along an axis, the 2-D mesh of its plan failed: {}",
                    a.surface, why, e.what()));
  }
  const double mean_seg = finish_cap(a, plan.mesh, all, cad);
  const Box pb = bounding_box(all);
  const Vec2 centre = 0.5 * (Vec2{pb.lo.x, pb.lo.y} + Vec2{pb.hi.x, pb.hi.y});
  std::vector<Mesh> surfaces;
  cad.solids.clear();
  cad.layers = 0;
  for (std::size_t j = 0; j + 1 < ls.heights.size(); ++j) {
    // One prism per plan face inside between levels j and j + 1, all through the same levels
    // (sized along the line through the plan's centre), so that their side quads match.
    SweptSolid level;
    level.origin = ls.origin + ls.heights[j] * up;
    level.e1 = ls.e1;
    level.e2 = ls.e2;
    level.sweep = (ls.heights[j + 1] - ls.heights[j]) * up;
    level.cap_center = level.origin + centre.x * ls.e1 + centre.y * ls.e2;
    const std::vector<double> levels = sweep_levels(level, size3, mean_seg);
    cad.layers += int(levels.size()) - 1;
    for (std::size_t i = 0; i < ls.plan.size(); ++i) {
      if (!ls.inside[i][j]) continue;
      SweptSolid s = level;
      s.volume_tag = ls.volume_tag;
      s.source_tag = ls.bottom[i][j];
      s.target_tag = ls.top[i][j];
      for (const BoundaryLoop& l : ls.plan[i].loops)
        for (const int c : l.curve_tags)
          if (const auto w = ls.wall.find({c, int(j)}); w != ls.wall.end())
            s.side_of_curve[c] = w->second;
      s.names = ls.names;
      s.groups = ls.groups;
      s.cad_volume = ls.cad_volume;
      s.faces = ls.faces;
      Mesh mine = plan.mesh;  // this plan face's quads (the segments stay)
      mine.quads.clear();
      mine.quad_tags.clear();
      for (std::size_t q = 0; q < plan.mesh.quads.size(); ++q)
        if (plan.mesh.quad_tags[q] == ls.plan_tags[i]) {
          mine.quads.push_back(plan.mesh.quads[q]);
          mine.quad_tags.push_back(ls.plan_tags[i]);
        }
      surfaces.push_back(swept_surface(mine, s, levels));
      cad.solids.push_back(std::move(s));
    }
  }
  cad.layered = true;
  cad.general = false;
  cad.not_swept = why;
  cad.plan_faces = ls.plan.size();
  cad.levels = ls.heights.size();
  cad.axis = up;
  for (double* c : {&cad.axis.x, &cad.axis.y, &cad.axis.z})
    if (std::fabs(*c) < 1e-12) *c = 0.0;  // no -0 or 1e-17 in messages
  if (!a.write_surface.empty()) {
    Mesh skin = join_meshes(surfaces, true);
    apply_physical_groups(skin, ls.groups);
    write_mesh(skin, a.write_surface);
  }
  return surfaces;
}

/// The general route of the CAD input: a solid that is no sweep has its boundary meshed face by
/// face (Gmsh's recombined quads on curved faces, 2-D ILA on planar ones; core/cad_surface.cpp),
/// and that closed quad surface goes to mesh_hex like any other. `why` is the sweep readers'
/// refusal, reported.
std::vector<Mesh> general_cad_surface(const HexArgs& a, const Common& common, CadInput& cad,
                                      const std::string& why) {
  const FieldsConfig cfg = hex_fields_config(a);
  std::optional<Fields> f3;
  SizingForBox sizing;
  if (cfg.size.kind != FieldSpec::Kind::Unset)
    sizing = [&](Vec3 lo, Vec3 hi) -> SizeFunction3 {
      f3 = cad_size_field(a, cfg, Box{lo, hi});
      return [&f3](Vec3 p) { return f3->size(p); };
    };
  const CadSurface cs = read_cad_surface(a.surface, sizing);
  if (cs.volumes.size() > 1) return polycube_volumes(a, cs, cad, why);
  // The planar faces' 2-D fields: the size in space seen through each face's plane, or the
  // boundary-interpolated default of `ila quad` (Gmsh's boundary sizes).
  FieldsConfig cfg2;
  cfg2.grid_cells = cfg.grid_cells;
  auto face_fields = [&](const CadPlanarFace& pf) {
    return f3 ? plane_fields(*f3, cfg2, cfg.grid_cells, pf.boundary, pf.origin, pf.e1, pf.e2)
              : Fields::from_boundary(pf.boundary, cfg2);
  };
  QuadOptions qo;
  qo.threads = common.threads;
  // A surface that cannot bound hexes (a solid pinched at a point: not manifold) throws
  // InputError, and the caller gives the sweep readers' reason.
  Mesh surface;
  try {
    surface = cad_quad_surface(cs, face_fields, qo, &cad.remesh);
  } catch (const MeshingError& e) {
    throw MeshingError(fmt::format("{}: {}; so its boundary was meshed face by face, but {}",
                                   a.surface, why, e.what()));
  }
  cad.general = true;
  cad.not_swept = why;
  SweptSolid identity;
  identity.volume_tag = cs.volume_tag;
  identity.faces = cs.faces;
  identity.names = cs.names;
  identity.groups = cs.groups;
  identity.cad_volume = cs.cad_volume;
  cad.solids = {identity};
  QualityOptions q2;
  q2.file = a.surface;
  cad.surface_min = check_mesh(surface, q2).scaled_jacobian.min;
  cad.cap_quads = surface.quads.size();
  if (!a.write_surface.empty()) {
    Mesh grouped = surface;
    apply_physical_groups(grouped, cs.groups);
    write_mesh(grouped, a.write_surface);
  }
  return {std::move(surface)};
}

}  // namespace ila::app
