// ila extrude-surface MESH2D -o SURFACE: the closed quad surface of a planar quad mesh extruded
// along +z (prismatic inputs for `ila hex`, made by the project itself).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "ila/error.hpp"
#include "ila/hex.hpp"
#include "ila/io.hpp"

namespace ila::app {

Command add_extrude_surface(CLI::App& root, const Common& common) {
  struct Args {
    std::string in;     ///< planar quad mesh
    std::string out;    ///< closed quad surface
    double height = 1;  ///< --height Z
    int layers = 1;     ///< --layers N
  };
  auto a = std::make_shared<Args>();
  Command c;
  c.sub = root.add_subcommand("extrude-surface",
                              "Closed quad surface of a 2-D quad mesh extruded along +z");
  c.sub->add_option("MESH2D", a->in, "Planar quad mesh (e.g. from ila quad)")->required();
  c.sub->add_option("-o,--output", a->out, "Output surface (.msh, .vtu, .vtk, .obj, .off)")
      ->required();
  c.sub->add_option("--height", a->height, "Extrusion height (default 1)");
  c.sub->add_option("--layers", a->layers, "Quads along the height on the sides (default 1)");
  c.run = [a, &common]() -> int {
    const Mesh m = read_mesh(a->in);
    Mesh s;
    try {
      s = extrude_surface(m, a->height, a->layers);
    } catch (const InputError& e) {
      const std::string w = e.what();
      if (w.rfind("--", 0) == 0) throw;
      throw InputError(a->in + ": " + w);
    }
    write_mesh(s, a->out);
    if (!common.quiet)
      std::printf("extruded %s: %zu quads, %zu nodes -> %s\n", a->in.c_str(), s.quads.size(),
                  s.nodes.size(), a->out.c_str());
    return 0;
  };
  return c;
}

}  // namespace ila::app
