// The quad surface of a CAD solid that is no sweep: Gmsh's split quads on its curved faces, and
// on its planar faces ours (the issue's "ILA 2-D on planar faces; Gmsh recombination
// elsewhere"): mapped where a face has four sides whose opposite sides match, else 2-D ILA. For
// the general route of `ila hex`.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "core/cad_polycube.hpp"
#include "core/mapped_face.hpp"
#include "front3d/surface_check.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/quality.hpp"

namespace ila {

namespace {

/// A planar face's ILA mesh mapped into space: its quads on the surface's nodes (boundary kept)
/// and the nodes it adds (numbered from `first_new`).
struct FaceMesh {
  std::vector<Quad> quads;  ///< quads, on surface nodes and new nodes
  std::vector<Vec3> added;  ///< new (interior) nodes, in order
};

/// Map the 2-D mesh `m` of face `pf` into space, or nothing when it does not keep the face's
/// boundary exactly (every loop point a node, no other node on the boundary).
std::optional<FaceMesh> to_space(const Mesh& m, const CadPlanarFace& pf, Index first_new) {
  std::map<std::pair<double, double>, Index> boundary;  // loop point -> surface node
  std::size_t points = 0;
  for (std::size_t l = 0; l < pf.boundary.loops.size(); ++l)
    for (std::size_t i = 0; i < pf.boundary.loops[l].points.size(); ++i, ++points) {
      const Vec2 p = pf.boundary.loops[l].points[i];
      boundary.emplace(std::pair{p.x, p.y}, pf.loop_nodes[l][i]);
    }
  FaceMesh out;
  std::vector<Index> id(m.nodes.size());
  std::size_t matched = 0;
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    const auto it = boundary.find({m.nodes[v].x, m.nodes[v].y});
    if (it != boundary.end()) {
      id[v] = it->second;
      ++matched;
    } else {
      id[v] = first_new + Index(out.added.size());
      out.added.push_back(pf.origin + m.nodes[v].x * pf.e1 + m.nodes[v].y * pf.e2);
    }
  }
  // Exactly the boundary's segments are used once.
  std::map<std::pair<Index, Index>, int> uses;
  for (const Quad& q : m.quads)
    for (int i = 0; i < 4; ++i) {
      const Index a = q[i], b = q[(i + 1) % 4];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::size_t once = 0;
  for (const auto& [e, n] : uses)
    if (n == 1) ++once;
  if (matched != points || once != points) return std::nullopt;
  for (const Quad& q : m.quads) out.quads.push_back({id[q[0]], id[q[1]], id[q[2]], id[q[3]]});
  return out;
}

/// Quads tagged by CAD face.
using TaggedQuads = std::vector<std::pair<Quad, int>>;

/// The spherical shell `sph` made again as the central projection of the solid's other shell
/// onto the sphere: an O-grid's two shells of one grid (a box with a spherical cavity, a ball
/// with a cavity), which the two-shell sweep fills keeping every quad. The new nodes are
/// appended to `all`. False, and nothing changed, when the solid has more than two shells, the
/// other shell crosses the sphere or is not star-shaped about its centre (every quad seen
/// from the centre at more than 17 degrees from edge-on), or a projected quad would be poor
/// (scaled Jacobian below 0.2 on the sphere).
bool project_sphere(const CadSphere& sph, TaggedQuads& quads, std::vector<Vec3>& all) {
  TaggedQuads other;
  std::size_t on_sphere = 0;
  for (const auto& tq : quads) {
    if (tq.second == sph.tag)
      ++on_sphere;
    else
      other.push_back(tq);
  }
  if (on_sphere == 0 || other.empty()) return false;
  // The other quads must be one shell: connected through their nodes.
  std::map<Index, Index> parent;
  auto find = [&](Index v) {
    while (parent.at(v) != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& [q, tag] : other)
    for (Index v : q) parent.emplace(v, v);
  for (const auto& [q, tag] : other)
    for (int i = 1; i < 4; ++i) parent[find(q[i])] = find(q[0]);
  const Index root = find(other[0].first[0]);
  for (const auto& [v, unused] : parent)
    if (find(v) != root) return false;
  // Entirely outside the sphere (it is the cavity) or entirely inside (it is the skin).
  int side = 0;
  for (const auto& [v, unused] : parent) {
    const double d = norm(all[std::size_t(v)] - sph.centre);
    const int s = d > sph.radius * (1 + 1e-6) ? 1 : d < sph.radius * (1 - 1e-6) ? -1 : 0;
    if (s == 0 || (side != 0 && s != side)) return false;
    side = s;
  }
  // Which way each quad turns as seen from the centre (the faces' orientations may still
  // disagree here: prepare_hex_surface makes them coherent afterwards).
  std::vector<double> facing;
  for (const auto& [q, tag] : other) {
    const Vec3 a = all[std::size_t(q[0])], b = all[std::size_t(q[1])], c = all[std::size_t(q[2])],
               d = all[std::size_t(q[3])];
    const Vec3 n = cross(c - a, d - b), r = 0.25 * (a + b + c + d) - sph.centre;
    const double cos = dot(n, r) / (norm(n) * norm(r));
    if (!(std::fabs(cos) > 0.3)) return false;
    facing.push_back(cos > 0 ? 1.0 : -1.0);
  }
  std::map<Index, Index> image;  // node of the other shell -> its projection
  std::vector<Vec3> added;
  for (const auto& [v, unused] : parent) {
    const Vec3 r = all[std::size_t(v)] - sph.centre;
    image[v] = Index(all.size() + added.size());
    added.push_back(sph.centre + (sph.radius / norm(r)) * r);
  }
  TaggedQuads made;
  for (std::size_t k = 0; k < other.size(); ++k) {
    const Quad& q = other[k].first;
    // Reversed: the two shells of the solid face opposite ways.
    const Quad p{image[q[0]], image[q[3]], image[q[2]], image[q[1]]};
    QuadCorners x;
    for (int i = 0; i < 4; ++i) x[std::size_t(i)] = added[std::size_t(p[i]) - all.size()];
    const Vec3 centre = 0.25 * (x[0] + x[1] + x[2] + x[3]) - sph.centre;
    if (!(quad_scaled_jacobian(x, -facing[k] * centre) >= 0.2)) return false;
    made.emplace_back(p, sph.tag);
  }
  all.insert(all.end(), added.begin(), added.end());
  quads = std::move(other);
  quads.insert(quads.end(), made.begin(), made.end());
  return true;
}

}  // namespace

Mesh cad_quad_surface(const CadSurface& cad,
                      const std::function<Fields(const CadPlanarFace&)>& fields,
                      const QuadOptions& options, CadRemesh* stats) {
  const Mesh& gm = cad.surface;
  std::map<int, std::size_t> gmsh_quads;  // face -> its quads in Gmsh's mesh
  for (const int t : gm.quad_tags) ++gmsh_quads[t];
  CadRemesh st;
  st.curved_faces = gmsh_quads.size() - cad.planar.size();
  // A polycube: every face on one grid, which the grid fill then fills with boxes.
  if (std::optional<Mesh> grid = polycube_surface(cad, &st.grid)) {
    try {
      prepare_hex_surface(*grid, nullptr);
      st.grid_faces = cad.faces;
      if (stats) *stats = st;
      return *grid;
    } catch (const InputError&) {
      st.grid = {};  // not closed after all: the faces are meshed one by one
    }
  }
  // Each planar face's ILA mesh; its new nodes numbered from gm.nodes.size() on, face by face.
  const Index first_new = Index(gm.nodes.size());
  std::map<int, FaceMesh> ila;
  std::vector<int> odd;  // faces whose quad count changes parity
  for (const CadPlanarFace& pf : cad.planar) {
    std::optional<FaceMesh> fm;
    try {
      // A face of four sides whose opposite sides match is mapped (structured); the others,
      // and a mapped face that would fold, by 2-D ILA.
      if (const std::optional<Mesh> mapped = mapped_face(pf.boundary)) {
        fm = to_space(*mapped, pf, first_new);
        if (fm) ++st.mapped_faces;
      }
      if (!fm) fm = to_space(mesh_quad(pf.boundary, fields(pf), options).mesh, pf, first_new);
    } catch (const MeshingError&) {
      fm.reset();  // Gmsh's quads stay on this face
    } catch (const InputError&) {
      fm.reset();
    }
    if (!fm) {
      ++st.kept_faces;
      continue;
    }
    if ((fm->quads.size() + gmsh_quads[pf.tag]) % 2 == 1) odd.push_back(pf.tag);
    ila.emplace(pf.tag, std::move(*fm));
  }
  // Assemble: Gmsh's quads off the re-meshed faces, then each re-meshed face's quads with its
  // new nodes appended to Gmsh's; the nodes no quad uses any more are dropped below.
  std::vector<Vec3> all;
  TaggedQuads quads;
  auto assemble = [&] {
    all = gm.nodes;
    quads.clear();
    for (std::size_t q = 0; q < gm.quads.size(); ++q)
      if (!ila.count(gm.quad_tags[q])) quads.emplace_back(gm.quads[q], gm.quad_tags[q]);
    for (const CadPlanarFace& pf : cad.planar) {
      const auto it = ila.find(pf.tag);
      if (it == ila.end()) continue;
      const Index base = Index(all.size());
      all.insert(all.end(), it->second.added.begin(), it->second.added.end());
      for (Quad q : it->second.quads) {
        for (Index& v : q)
          if (v >= first_new) v = v - first_new + base;
        quads.emplace_back(q, pf.tag);
      }
    }
  };
  assemble();
  // A spherical shell projected from the other shell has as many quads as it: the total is
  // even whatever the planar faces did.
  bool projected = false;
  for (const CadSphere& sph : cad.spheres)
    if (!projected && project_sphere(sph, quads, all)) {
      projected = true;
      ++st.projected_spheres;
      --st.curved_faces;
    }
  // Gmsh's total is even; an odd number of parity changes would make it odd: the smallest such
  // face keeps Gmsh's quads.
  if (!projected && odd.size() % 2 == 1) {
    const int back = *std::min_element(odd.begin(), odd.end(), [&](int a, int b) {
      const std::size_t qa = ila.at(a).quads.size(), qb = ila.at(b).quads.size();
      return qa != qb ? qa < qb : a < b;
    });
    ila.erase(back);
    ++st.kept_faces;
    assemble();
  }
  st.ila_faces = ila.size();
  Mesh out;
  out.kind = MeshKind::Surface;
  out.names = gm.names;
  std::vector<Index> id(all.size(), kNone);
  for (auto& [q, tag] : quads)
    for (Index& v : q) {
      if (id[v] == kNone) {
        id[v] = Index(out.nodes.size());
        out.nodes.push_back(all[v]);
      }
      v = id[v];
    }
  for (const auto& [q, tag] : quads) {
    out.quads.push_back(q);
    out.quad_tags.push_back(tag);
  }
  try {
    prepare_hex_surface(out, nullptr);
  } catch (const InputError&) {
    // Quads that cross on a closed manifold surface are ours (Gmsh's coarse walls of a curved
    // face meeting a planar one), not the solid's: a meshing failure. Anything else (a solid
    // pinched at a point: not manifold) is the solid's own.
    const SurfaceTopology t = surface_topology(out.nodes, out.quads);
    const bool manifold =
        t.open_edges == 0 && t.nonmanifold_edges == 0 && t.nonmanifold_vertices == 0;
    if (const auto hit =
            manifold ? front3d::find_self_intersection(out.nodes, out.quads) : std::nullopt)
      throw MeshingError(fmt::format(
          "the quad surface made from its faces crosses itself (quads of faces {} and {}); a "
          "smaller --size may mend it",
          out.quad_tags[hit->first], out.quad_tags[hit->second]));
    throw;
  }
  if (stats) *stats = st;
  return out;
}

std::vector<Mesh> cad_polycube_volumes(const CadSurface& cad, CadRemesh* stats) {
  CadRemesh st;
  std::optional<std::vector<Mesh>> v = polycube_volumes(cad, &st.grid);
  if (!v) return {};
  try {
    for (Mesh& m : *v) prepare_hex_surface(m, nullptr);
  } catch (const InputError&) {
    return {};
  }
  st.grid_faces = cad.faces;
  if (stats) *stats = st;
  return std::move(*v);
}

}  // namespace ila
