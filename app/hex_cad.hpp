// The parts of `ila hex` shared by the command (cmd_hex.cpp) and its CAD routes
// (cmd_hex_cad.cpp): the options, what a CAD route did, and the helpers both use.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "ila/fields.hpp"
#include "ila/hex.hpp"
#include "ila/io.hpp"

namespace ila::app {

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
  std::string write_surface;   ///< --write-surface FILE: the quad surface made from CAD input
};

/// What the CAD route did before the hex meshing (reported).
struct CadInput {
  std::vector<SweptSolid> solids;  ///< the sweeps found in the file (one per volume)
  std::size_t cap_quads = 0;       ///< quads of the source cap's 2-D mesh (general: the surface's)
  double cap_min_sj = 0;           ///< its minimum scaled Jacobian
  std::size_t cap_segments = 0;    ///< boundary segments of the cap
  int layers = 0;                  ///< quads along the sweep on the sides
  double largest_step = 0;  ///< largest gap between successive levels (fraction of the sweep)
  double axis_core = 0;     ///< a solid of revolution: radius of its core about the axis (0: none)
  std::vector<Mesh> cores;  ///< its cores' hexes (built, not filled: axis_core_mesh)
  std::size_t disk_quads = 0;  ///< quads of the core's disk
  /// A solid that is no sweep: its boundary meshed face by face (read_cad_surface), and
  /// `solids` holds one entry with only its identity (volume tag, faces, names, groups, volume).
  bool general = false;
  /// A solid made of prisms along one axis (read_layered_solid): `solids` holds one entry per
  /// prism (plan face between two levels), all with the solid's volume tag.
  bool layered = false;
  std::size_t plan_faces = 0;   ///< layered: faces of its plan
  std::size_t levels = 0;       ///< layered: its levels along the axis
  Vec3 axis;                    ///< layered: the axis its levels rise along
  std::size_t ogrid_disks = 0;  ///< layered: plan faces (disks) meshed as O-grids
  std::string not_swept;        ///< why the sweep readers refused it
  CadRemesh remesh;             ///< what 2-D ILA did on its planar faces
  double surface_min = 0;       ///< minimum scaled Jacobian of its surface quads
};

/// Bounding box of the nodes (the background grid of the size field).
Box mesh_box(const Mesh& m);
/// Fields config from --fields, then --size / --size-expr on top (the flags override the file).
FieldsConfig hex_fields_config(const HexArgs& a);
/// Nodes, quads and hexes of several meshes in one: nodes at equal coordinates (within 1e-9 of
/// the model's size) are one. A quad met twice (an interface between volumes, once from each
/// side) is kept once, as met first, or, with `drop_shared` (the closed surface of the whole),
/// not at all.
Mesh join_meshes(const std::vector<Mesh>& parts, bool drop_shared = false);

/// CAD input: refuse size rules (they name surfaces of a quad mesh), for either CAD route.
void refuse_size_rules(const HexArgs& a, const FieldsConfig& cfg);
/// The sweep route of `ila hex`: solids that are extrusions or revolutions of a planar face (or
/// several volumes extruded from one planar section), swept into closed quad surfaces, one per
/// volume, each what mesh_hex fills (cmd_hex_cad.cpp). Throws InputError when the file holds no
/// such solid.
std::vector<Mesh> cad_surfaces(const HexArgs& a, const Common& common, CadInput& cad);
/// The layered route of the CAD input: a solid made of prisms along one axis (blind holes,
/// pockets, bosses, steps) has its plan meshed by 2-D ILA and each prism's quads swept through
/// the levels it spans: one closed surface per prism, joined after with the shared quads
/// dropped. `why` is the sweep readers' refusal. Throws InputError when the solid is not such.
std::vector<Mesh> layered_surfaces(const HexArgs& a, const Common& common, CadInput& cad,
                                   const std::string& why);
/// The general route of the CAD input: a solid that is no sweep has its boundary meshed face by
/// face, and that closed quad surface goes to mesh_hex like any other. `why` is the sweep
/// readers' refusal, reported.
std::vector<Mesh> general_cad_surface(const HexArgs& a, const Common& common, CadInput& cad,
                                      const std::string& why);

}  // namespace ila::app
