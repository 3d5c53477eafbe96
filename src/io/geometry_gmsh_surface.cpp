// The Gmsh SDK adapter, solids that are no sweep: the boundary of the solid meshed with quads
// face by face (Gmsh's frontal-Delaunay triangles, recombined and split into quads),
// with the planar faces' boundaries in their plane frames so that 2-D ILA can mesh them again
// (core/cad_surface.cpp). The general route of `ila hex` for CAD input. Part of the plugin
// libilamesh_gmsh.so (see geometry_gmsh.cpp).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <numeric>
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

/// The faces of a volume grouped into shells: faces joined through shared curves. A solid
/// with cavities has one shell per boundary.
std::vector<std::vector<int>> shells_of(const std::vector<int>& faces) {
  std::map<int, std::size_t> face_of_curve;  // curve -> first face seen with it
  std::vector<std::size_t> parent(faces.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (const int c : boundary_tags(2, faces[i])) {
      const auto [it, fresh] = face_of_curve.emplace(c, i);
      if (!fresh) parent[find(i)] = find(it->second);
    }
  std::map<std::size_t, std::vector<int>> by_root;
  for (std::size_t i = 0; i < faces.size(); ++i) by_root[find(i)].push_back(faces[i]);
  std::vector<std::vector<int>> out;
  for (auto& [root, fs] : by_root) out.push_back(std::move(fs));
  return out;
}

/// The three curve families of a logical cube: curves opposite each other in a face (sharing no
/// end) are of one family.
struct CurveFamilies {
  std::map<int, int> of;             ///< curve -> its family's representative curve
  std::map<int, std::size_t> count;  ///< family -> largest segment count of Gmsh's 1-D mesh
  std::map<int, Vec3> direction;     ///< family -> unit mean direction of its curves
  std::map<int, std::pair<Vec3, Vec3>> ends;  ///< curve -> its two end points
};

/// Gmsh's 1-D mesh must exist: the counts are read from it.
CurveFamilies curve_families(const std::vector<int>& faces) {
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
  auto point = [](int tag) {
    std::vector<double> xyz;
    gmsh::model::getValue(0, tag, {}, xyz);
    return Vec3{xyz[0], xyz[1], xyz[2]};
  };
  CurveFamilies out;
  for (const auto& [c, unused] : parent) {
    const int f = find(c);
    out.of[c] = f;
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elems, nodes;
    gmsh::model::mesh::getElements(types, elems, nodes, 1, c);
    std::size_t n = 0;
    for (std::size_t k = 0; k < types.size(); ++k)
      if (types[k] == 1) n += elems[k].size();
    out.count[f] = std::max({out.count[f], n, std::size_t{1}});
    out.ends[c] = {point(ends[c][0]), point(ends[c][1])};
    Vec3 d = out.ends[c].second - out.ends[c].first;
    if (norm(d) > 0) d = (1 / norm(d)) * d;
    Vec3& sum = out.direction[f];
    sum = sum + (dot(sum, d) < 0 ? -1.0 : 1.0) * d;  // opposite curves may run either way
  }
  for (auto& [f, d] : out.direction)
    if (norm(d) > 0) d = (1 / norm(d)) * d;
  return out;
}

/// Interval matching of logical cubes (as Cubit's interval assignment for the map scheme): the
/// curves of each cube fall into three families of four, each curve opposite another in a face;
/// every curve of a family takes the largest count of Gmsh's 1-D mesh in it, and every face is
/// made transfinite and recombined, so the faces are structured grids that agree. When the
/// solid has cavities that are logical cubes too (a box in a box), each cavity's families are
/// paired with the outer cube's by direction and a pair takes the larger count: the shells are
/// then the same grid, which the two-shell sweep fills.
void match_intervals(const std::vector<std::vector<int>>& cubes,
                     const std::vector<CadSphere>& spheres) {
  std::vector<CurveFamilies> fam;
  for (const std::vector<int>& faces : cubes) fam.push_back(curve_families(faces));
  // A spherical shell gets the cube's grid projected from its centre (core/cad_surface.cpp):
  // each curve's arc on the sphere must have the step Gmsh's 1-D mesh has there, or a ball's
  // skin projected from a small cube would be as coarse as the cube.
  for (const CadSphere& sph : spheres) {
    const double step = mesh_step(boundary_tags(2, sph.tag));
    if (!(step > 0)) continue;
    for (CurveFamilies& f : fam)
      for (const auto& [c, e] : f.ends) {
        const Vec3 a = e.first - sph.centre, b = e.second - sph.centre;
        const double angle = std::atan2(norm(cross(a, b)), dot(a, b));
        const double arc = sph.radius * angle;
        std::size_t& n = f.count[f.of[c]];
        n = std::max(n, std::size_t(std::ceil(arc / step - 1e-9)));
      }
  }
  // A one-to-one pairing of each cube's families with the first cube's, by direction (|cos| >
  // 0.7 each); a cube without one keeps its own counts.
  std::vector<std::map<int, int>> pair(cubes.size());  // family of cube k -> family of cube 0
  for (std::size_t k = 1; k < cubes.size(); ++k) {
    std::set<int> used;
    for (const auto& [f, d] : fam[k].direction) {
      int best = -1;
      double cos = 0.7;
      for (const auto& [g, e] : fam[0].direction)
        if (std::fabs(dot(d, e)) > cos) cos = std::fabs(dot(d, e)), best = g;
      if (best < 0 || !used.insert(best).second) {
        pair[k].clear();
        break;
      }
      pair[k][f] = best;
    }
  }
  for (std::size_t k = 1; k < cubes.size(); ++k)
    for (const auto& [f, g] : pair[k]) fam[0].count[g] = std::max(fam[0].count[g], fam[k].count[f]);
  for (std::size_t k = 1; k < cubes.size(); ++k)
    for (const auto& [f, g] : pair[k]) fam[k].count[f] = fam[0].count[g];
  gmsh::model::mesh::clear();
  for (std::size_t k = 0; k < cubes.size(); ++k) {
    for (const auto& [c, f] : fam[k].of)
      gmsh::model::mesh::setTransfiniteCurve(c, int(fam[k].count[f]) + 1);
    for (const int f : cubes[k]) {
      gmsh::model::mesh::setTransfiniteSurface(f);
      gmsh::model::mesh::setRecombine(2, f);
    }
  }
}

/// Face f as a whole sphere: its box a cube, and its boundary and parameter samples all within
/// `tol` of the sphere of the box's centre and half side. (OpenCASCADE's sphere is one face with
/// a seam and two degenerate poles.)
std::optional<CadSphere> whole_sphere(int f, double tol) {
  const auto [lo, hi] = entity_box(2, f);
  const Vec3 d = hi - lo;
  const double r = (d.x + d.y + d.z) / 6;
  if (!(r > 0) || std::fabs(d.x - 2 * r) > 2 * tol || std::fabs(d.y - 2 * r) > 2 * tol ||
      std::fabs(d.z - 2 * r) > 2 * tol)
    return std::nullopt;
  const Vec3 c = 0.5 * (lo + hi);
  std::vector<Vec3> pts = face_samples(f);
  for (const int k : boundary_tags(2, f)) {
    const std::vector<Vec3> s = sample_curve(k);
    pts.insert(pts.end(), s.begin(), s.end());
  }
  if (pts.size() < 8) return std::nullopt;
  // The radius from the samples: the kernel's box is padded by its tolerance.
  double mean = 0;
  for (const Vec3& p : pts) mean += norm(p - c) / double(pts.size());
  for (const Vec3& p : pts)
    if (std::fabs(norm(p - c) - mean) > tol) return std::nullopt;
  return CadSphere{f, c, mean};
}

CadSurface read_surface_in_session(const std::string& path, const SizingForBox& sizing) {
  const gmsh::vectorpair volumes = open_volumes(path);
  CadSurface out;
  out.volume_tag = volumes[0].second;
  std::set<int> face_set;  // every volume's faces, an interface between two once
  for (const auto& [dim, v] : volumes) {
    const std::vector<int> vf = boundary_tags(3, v);
    out.volumes.emplace_back(v, vf);
    face_set.insert(vf.begin(), vf.end());
  }
  const std::vector<int> faces(face_set.begin(), face_set.end());
  out.faces = faces.size();
  const auto [lo, hi] = entity_box(-1, -1);
  const double tol = 1e-6 * norm(hi - lo) + 1e-9;
  // Several volumes that are no sweep: only polycubes, meshed on one grid that every volume
  // shares (core/cad_polycube.cpp).
  if (volumes.size() > 1 && !polycube(faces, tol))
    throw InputError(
        fmt::format("{}: has {}; a solid that is no sweep is meshed one volume at a time, or "
                    "several when every face is planar and faces along three orthogonal axes",
                    path, count(volumes.size(), "volume")));
  std::set<int> curve_set;
  for (const int f : faces)
    for (const int c : boundary_tags(2, f)) curve_set.insert(c);
  const std::vector<int> curves(curve_set.begin(), curve_set.end());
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
  // automatically; its surface is then what the general front fills with a mapped core. So does
  // each shell of a solid that is a logical cube (a box with a box cavity, or with a spherical
  // one), the cavities' counts matched to the outer shell's for the two-shell sweep.
  const std::vector<std::vector<int>> shells = shells_of(faces);
  std::vector<CadSphere> spheres;  // shells of one spherical face
  for (const std::vector<int>& shell : shells)
    if (shell.size() == 1)
      if (auto sphere = whole_sphere(shell[0], tol)) spheres.push_back(*sphere);
  std::vector<std::vector<int>> cubes;
  std::copy_if(shells.begin(), shells.end(), std::back_inserter(cubes), logical_cube);
  if (!cubes.empty()) {
    gmsh::model::mesh::generate(1);
    // A polycube's faces are meshed again on one grid whose steps come from the 1-D mesh
    // (core/cad_polycube.cpp): a cavity refined to the outer shell's counts would refine the
    // whole grid, so its cubes are matched each on its own.
    if (polycube(faces, tol)) {
      for (const std::vector<int>& cube : cubes) match_intervals({cube}, spheres);
    } else {
      match_intervals(cubes, spheres);
    }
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
  for (const int f : faces) {
    const FaceInfo fi = face_info(f, tol);
    if (!fi.planar) continue;
    if (auto pf = planar_face(fi, out.surface, quads_of[f], curve_of)) {
      pf->boundary.source = fmt::format("{} (face {})", path, f);
      out.planar.push_back(std::move(*pf));
    }
  }
  out.spheres = spheres;
  for (const int dim : {2, 3}) {
    for (const auto& [e, name] : physical_names(dim)) out.names.emplace(std::pair{dim, e}, name);
    for (const auto& [e, ptag] : physical_groups(dim)) out.groups[{dim, e}] = ptag;
  }
  if (occ)
    for (const auto& [dim, v] : volumes) {
      double mass = 0;
      gmsh::model::occ::getMass(3, v, mass);
      out.cad_volume += mass;
    }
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
