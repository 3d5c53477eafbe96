// The Gmsh SDK adapter, solids that are no sweep: the boundary of the solid meshed with quads
// face by face (Gmsh's frontal-Delaunay triangles, recombined and split into quads),
// with the planar faces' boundaries in their plane frames so that 2-D ILA can mesh them again
// (core/cad_surface.cpp). The general route of `ila hex` for CAD input. Part of the plugin
// libilamesh_gmsh.so (see geometry_gmsh.cpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "io/gmsh_solid.hpp"

namespace ila::geometry {

namespace {

using namespace sdk;
using namespace solid;

/// Refuse a size that is not finite and > 0 where the curves run, or so small that the surface
/// would need absurdly many quads: the box's surface over the smallest size seen on the curves.
void check_surface_budget(const std::vector<int>& curves, const SizeFunction3& size,
                          const std::string& path) {
  double smallest = INFINITY;
  for (const int c : curves)
    for (const Vec3& p : sample_curve(c, 16)) {
      const double h = size(p);
      if (!(h > 0) || !std::isfinite(h))
        throw InputError(
            fmt::format("{}: size is {:g} at ({:g}, {:g}, {:g}); it must be finite and > 0", path,
                        h, p.x, p.y, p.z));
      smallest = std::min(smallest, h);
    }
  const auto [lo, hi] = entity_box(-1, -1);
  const Vec3 d = hi - lo;
  const double quads = 2 * (d.x * d.y + d.y * d.z + d.z * d.x) / (smallest * smallest);
  if (!(quads < 2e7))
    throw InputError(fmt::format(
        "{}: the size is too small: the surface would need about {:.3g} quads (more than 2e+07)",
        path, quads));
}

/// The boundary of planar face `f` (its quads, numbered in `surface`) as loops in the frame of its
/// plane; none when its boundary is not simple loops (two loops touching at a node).
std::optional<CadPlanarFace> planar_face(const FaceInfo& fi, const Mesh& surface,
                                         const std::vector<std::size_t>& quads,
                                         const std::map<std::pair<Index, Index>, int>& curve_of) {
  std::map<std::pair<Index, Index>, int> uses;  // undirected edge -> quads of f using it
  for (const std::size_t q : quads)
    for (int i = 0; i < 4; ++i) {
      const Index a = surface.quads[q][i], b = surface.quads[q][(i + 1) % 4];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::map<Index, Index> next;  // boundary edge a -> b, as the quads run it
  for (const std::size_t q : quads)
    for (int i = 0; i < 4; ++i) {
      const Index a = surface.quads[q][i], b = surface.quads[q][(i + 1) % 4];
      if (uses[{std::min(a, b), std::max(a, b)}] != 1) continue;
      if (!next.emplace(a, b).second) return std::nullopt;  // loops touch at a
    }
  if (next.empty()) return std::nullopt;
  // The plane's normal the quads turn about (the sign of face_info's normal is arbitrary).
  Vec3 n = fi.normal;
  double turn = 0;
  for (const std::size_t q : quads) {
    const Quad& g = surface.quads[q];
    const auto& x = surface.nodes;
    turn += dot(cross(x[g[2]] - x[g[0]], x[g[3]] - x[g[1]]), n);
  }
  if (turn < 0) n = -1.0 * n;
  CadPlanarFace pf;
  pf.tag = fi.tag;
  pf.origin = fi.point;
  const Vec3 axis = std::fabs(n.x) <= std::fabs(n.y) && std::fabs(n.x) <= std::fabs(n.z)
                        ? Vec3{1, 0, 0}
                    : std::fabs(n.y) <= std::fabs(n.z) ? Vec3{0, 1, 0}
                                                       : Vec3{0, 0, 1};
  pf.e1 = unit(cross(n, axis));
  pf.e2 = cross(n, pf.e1);
  std::set<Index> done;
  std::vector<std::pair<double, std::size_t>> areas;  // |area|, loop
  for (const auto& [start, unused] : next) {
    if (done.count(start)) continue;
    BoundaryLoop loop;
    std::vector<Index> ids;
    Index v = start;
    do {
      if (!done.insert(v).second) return std::nullopt;
      const Index w = next.at(v);
      const Vec3 p = surface.nodes[v] - pf.origin;
      loop.points.push_back({dot(p, pf.e1), dot(p, pf.e2)});
      const auto c = curve_of.find({std::min(v, w), std::max(v, w)});
      loop.curve_tags.push_back(c == curve_of.end() ? 0 : c->second);
      ids.push_back(v);
      const auto it = next.find(w);
      if (it == next.end()) return std::nullopt;  // not closed
      v = w;
    } while (v != start);
    areas.emplace_back(std::fabs(signed_area(loop.points)), pf.boundary.loops.size());
    pf.boundary.loops.push_back(std::move(loop));
    pf.loop_nodes.push_back(std::move(ids));
  }
  // The outer loop (largest area, counter-clockwise as the quads turn) first.
  const std::size_t outer = std::max_element(areas.begin(), areas.end())->second;
  std::swap(pf.boundary.loops[0], pf.boundary.loops[outer]);
  std::swap(pf.loop_nodes[0], pf.loop_nodes[outer]);
  if (!(signed_area(pf.boundary.loops[0].points) > 0)) return std::nullopt;
  for (std::size_t l = 1; l < pf.boundary.loops.size(); ++l)
    if (!(signed_area(pf.boundary.loops[l].points) < 0)) return std::nullopt;
  return pf;
}

/// Whether the solid of `faces` is a logical cube: six faces of four curves each, every curve
/// with two distinct ends.
bool logical_cube(const std::vector<int>& faces) {
  if (faces.size() != 6) return false;
  for (const int f : faces) {
    const std::vector<int> curves = boundary_tags(2, f);
    if (curves.size() != 4) return false;
    for (const int c : curves) {
      const std::vector<int> ends = boundary_tags(1, c);
      if (ends.size() != 2 || ends[0] == ends[1]) return false;
    }
  }
  return true;
}

/// Interval matching of a logical cube (as Cubit's interval assignment for the map scheme): the
/// curves fall into three families of four, each curve opposite another in a face (they share
/// no end); every curve of a family takes the largest count of Gmsh's 1-D mesh in it, and every
/// face is made transfinite and recombined, so the faces are structured grids that agree.
void match_intervals(const std::vector<int>& faces) {
  std::map<int, int> parent;
  auto find = [&](int c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  std::map<int, std::vector<int>> ends;
  for (const int f : faces)
    for (const int c : boundary_tags(2, f)) {
      parent.emplace(c, c);
      if (!ends.count(c)) ends[c] = boundary_tags(1, c);
    }
  auto share = [&](int a, int b) {
    for (const int p : ends[a])
      if (std::find(ends[b].begin(), ends[b].end(), p) != ends[b].end()) return true;
    return false;
  };
  for (const int f : faces) {
    const std::vector<int> cs = boundary_tags(2, f);
    for (std::size_t i = 0; i < cs.size(); ++i)
      for (std::size_t j = i + 1; j < cs.size(); ++j)
        if (!share(cs[i], cs[j])) parent[find(cs[i])] = find(cs[j]);
  }
  std::map<int, std::size_t> count, family;
  for (const auto& [c, unused] : parent) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elems, nodes;
    gmsh::model::mesh::getElements(types, elems, nodes, 1, c);
    std::size_t n = 0;
    for (std::size_t k = 0; k < types.size(); ++k)
      if (types[k] == 1) n += elems[k].size();
    count[c] = std::max<std::size_t>(1, n);
    family[find(c)] = std::max(family[find(c)], count[c]);
  }
  gmsh::model::mesh::clear();
  for (const auto& [c, unused] : parent)
    gmsh::model::mesh::setTransfiniteCurve(c, int(family[find(c)]) + 1);
  for (const int f : faces) {
    gmsh::model::mesh::setTransfiniteSurface(f);
    gmsh::model::mesh::setRecombine(2, f);
  }
}

CadSurface read_surface_in_session(const std::string& path, const SizingForBox& sizing) {
  const gmsh::vectorpair volumes = open_volumes(path);
  if (volumes.size() > 1)
    throw InputError(
        fmt::format("{}: has {}; a solid that is no sweep is meshed one volume at a time", path,
                    count(volumes.size(), "volume")));
  CadSurface out;
  out.volume_tag = volumes[0].second;
  const std::vector<int> faces = boundary_tags(3, out.volume_tag);
  out.faces = faces.size();
  std::set<int> curve_set;
  for (const int f : faces)
    for (const int c : boundary_tags(2, f)) curve_set.insert(c);
  const std::vector<int> curves(curve_set.begin(), curve_set.end());
  const auto [lo, hi] = entity_box(-1, -1);
  const SizeFunction3 size = sizing ? sizing(lo, hi) : SizeFunction3{};
  // Simple recombination, then every element split (a triangle into 3 quads, a quad into 4),
  // as Gmsh's full-quad meshing does; the sizes are doubled first so that the split quads have
  // the size asked for. (Gmsh 4.8's own full-quad recombination refuses periodic faces, such as
  // an OpenCASCADE cylinder; its frontal-Delaunay for quads and its Blossom recombination crashed
  // the process on brackets with holes, the gmsh program too.)
  gmsh::option::setNumber("Mesh.RecombineAll", 1);
  gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 0);
  gmsh::option::setNumber("Mesh.Algorithm", 6);
  gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 1);
  // At least 8 segments per turn before the split (16 after) on curved curves and faces: a hole
  // of two or three segments got overlapping quads on its periodic face. OpenCASCADE models
  // only: on the built-in kernel's filled surfaces Gmsh 4.8's curvature sizing recursed without
  // end (a warped block, 1-D meshing of straight lines).
  gmsh::vectorpair occ_volumes;
  gmsh::model::occ::getEntities(occ_volumes, 3);
  const bool occ = std::find(occ_volumes.begin(), occ_volumes.end(),
                             std::pair<int, int>{3, out.volume_tag}) != occ_volumes.end();
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", occ ? 8 : 0);
  if (size) {
    check_surface_budget(curves, size, path);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    gmsh::model::mesh::setSizeCallback([&size](int, int, double x, double y, double z) {
      const double h = size({x, y, z});
      return std::isfinite(h) && h > 0 ? 2 * h : 1e22;
    });
  } else {
    gmsh::option::setNumber("Mesh.MeshSizeFactor", 2);
  }
  // A solid of six faces of four curves each (a frustum, a warped block: a logical cube) gets
  // opposite curves of equal counts and structured faces, Gmsh's transfinite constraints set
  // automatically; its surface is then what the general front fills with a mapped core.
  if (logical_cube(faces)) {
    gmsh::model::mesh::generate(1);
    match_intervals(faces);
  }
  gmsh::model::mesh::generate(2);
  if (const std::string e = Session::first_error(); !e.empty())
    throw InputError(path + ": the surface mesh failed: " + without_path(e, path));
  // Nodes of the solid's faces, numbered in order of first use.
  std::vector<std::size_t> tags;
  std::vector<double> xyz, par;
  gmsh::model::mesh::getNodes(tags, xyz, par, -1, -1, true, false);
  std::map<std::size_t, std::size_t> at;  // Gmsh node tag -> position in xyz
  for (std::size_t i = 0; i < tags.size(); ++i) at[tags[i]] = i;
  std::map<std::size_t, Index> id;  // Gmsh node tag -> our node
  auto node = [&](std::size_t t) {
    const auto [it, fresh] = id.emplace(t, Index(out.surface.nodes.size()));
    if (fresh) {
      const auto p = at.find(t);
      if (p == at.end())
        throw InputError(
            fmt::format("{}: the surface mesh has a node ({}) without coordinates", path, t));
      out.surface.nodes.push_back(
          {xyz[3 * p->second], xyz[3 * p->second + 1], xyz[3 * p->second + 2]});
    }
    return it->second;
  };
  out.surface.kind = MeshKind::Surface;
  std::map<int, std::vector<std::size_t>> quads_of;  // face -> its quads
  for (const int f : faces) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elems, nodes;
    gmsh::model::mesh::getElements(types, elems, nodes, 2, f);
    for (std::size_t k = 0; k < types.size(); ++k) {
      if (types[k] != 3)
        throw InputError(
            fmt::format("{}: face {}: the surface mesh has {} elements that are not quads", path, f,
                        elems[k].size()));
      for (std::size_t e = 0; e + 3 < nodes[k].size(); e += 4) {
        quads_of[f].push_back(out.surface.quads.size());
        out.surface.quads.push_back({node(nodes[k][e]), node(nodes[k][e + 1]),
                                     node(nodes[k][e + 2]), node(nodes[k][e + 3])});
        out.surface.quad_tags.push_back(f);
      }
    }
    if (quads_of[f].empty())
      throw InputError(fmt::format("{}: face {}: Gmsh made no quads on it", path, f));
  }
  // Curve of each boundary edge (the split line elements), for the planar faces' loops.
  std::map<std::pair<Index, Index>, int> curve_of;
  for (const int c : curves) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elems, nodes;
    gmsh::model::mesh::getElements(types, elems, nodes, 1, c);
    for (std::size_t k = 0; k < types.size(); ++k)
      if (types[k] == 1)
        for (std::size_t e = 0; e + 1 < nodes[k].size(); e += 2) {
          const auto a = id.find(nodes[k][e]), b = id.find(nodes[k][e + 1]);
          if (a != id.end() && b != id.end())
            curve_of[{std::min(a->second, b->second), std::max(a->second, b->second)}] = c;
        }
  }
  const double tol = 1e-6 * norm(hi - lo) + 1e-9;
  for (const int f : faces) {
    const FaceInfo fi = face_info(f, tol);
    if (!fi.planar) continue;
    if (auto pf = planar_face(fi, out.surface, quads_of[f], curve_of)) {
      pf->boundary.source = fmt::format("{} (face {})", path, f);
      out.planar.push_back(std::move(*pf));
    }
  }
  for (const int dim : {2, 3}) {
    for (const auto& [e, name] : physical_names(dim)) out.names.emplace(std::pair{dim, e}, name);
    for (const auto& [e, ptag] : physical_groups(dim)) out.groups[{dim, e}] = ptag;
  }
  if (occ) gmsh::model::occ::getMass(3, out.volume_tag, out.cad_volume);
  return out;
}

}  // namespace

}  // namespace ila::geometry

// The plugin's entry point for the surface of a solid that is no sweep, with C linkage so that
// dlsym finds it by name.
extern "C" __attribute__((visibility("default"))) int ila_gmsh_read_cad_surface(
    const char* path, const ila::SizingForBox* sizing, ila::CadSurface* out, std::string* message) {
  return ila::geometry::sdk::guarded(message, [&] {
    *out = ila::geometry::sdk::in_session(
        path, [&] { return ila::geometry::read_surface_in_session(path, *sizing); });
  });
}
