// ila extrude-surface MESH2D -o SURFACE: the closed quad surface of a planar quad mesh extruded
// along +z, or revolved about an axis (--revolve-axis: tori and other rings for the rotational
// sweep of `ila hex`), made by the project itself.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/io.hpp"

namespace ila::app {

Command add_extrude_surface(CLI::App& root, const Common& common) {
  struct Args {
    std::string in;              ///< planar quad mesh
    std::string out;             ///< closed quad surface
    double height = 1;           ///< --height Z
    int layers = 1;              ///< --layers N
    std::optional<double> axis;  ///< --revolve-axis X0: revolve about the line x = X0
    double angle = 360;          ///< --angle DEG of the revolution
    int slices = 24;             ///< --slices N of the revolution
  };
  auto a = std::make_shared<Args>();
  Command c;
  c.sub = root.add_subcommand("extrude-surface",
                              "Closed quad surface of a 2-D quad mesh extruded along +z or "
                              "revolved about an axis");
  c.sub->add_option("MESH2D", a->in, "Planar quad mesh (e.g. from ila quad)")->required();
  c.sub->add_option("-o,--output", a->out, "Output surface (.msh, .vtu, .vtk, .obj, .off)")
      ->required();
  c.sub->add_option("--height", a->height, "Extrusion height (default 1)");
  auto* layers =
      c.sub->add_option("--layers", a->layers, "Quads along the height on the sides (default 1)");
  auto* height = c.sub->get_option("--height");
  auto* axis = c.sub->add_option("--revolve-axis", a->axis,
                                 "Revolve about the line x = X0 (it becomes the z axis) instead of "
                                 "extruding");
  c.sub
      ->add_option("--angle", a->angle,
                   "Revolution angle in degrees (default 360: a closed ring, no caps)")
      ->needs(axis);
  c.sub->add_option("--slices", a->slices, "Slices of the revolution (default 24)")->needs(axis);
  axis->excludes(layers)->excludes(height);
  c.run = [a, &common]() -> int {
    const Mesh m = read_mesh(a->in);
    Mesh s;
    try {
      s = a->axis ? revolve_surface(m, *a->axis, a->angle, a->slices)
                  : extrude_surface(m, a->height, a->layers);
    } catch (const InputError& e) {
      const std::string w = e.what();
      if (w.rfind("--", 0) == 0) throw;
      throw InputError(a->in + ": " + w);
    }
    write_mesh(s, a->out);
    if (!common.quiet)
      std::printf("%s %s: %zu quads, %zu nodes -> %s\n", a->axis ? "revolved" : "extruded",
                  a->in.c_str(), s.quads.size(), s.nodes.size(), a->out.c_str());
    return 0;
  };
  return c;
}

}  // namespace ila::app
