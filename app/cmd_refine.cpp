// ila refine MESH -o OUT: uniform 1 -> 4 (quads) / 1 -> 8 (hexes) refinement.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "ila/io.hpp"
#include "ila/refine.hpp"

namespace ila::app {

Command add_refine(CLI::App& root, const Common& common) {
  struct Args {
    std::string in;   ///< input mesh
    std::string out;  ///< output mesh
    int times = 1;    ///< refinement levels
  };
  auto a = std::make_shared<Args>();
  Command c;
  c.sub = root.add_subcommand("refine", "Split every quad into 4 / every hex into 8");
  c.sub->add_option("MESH", a->in, "Input mesh")->required();
  c.sub->add_option("-o,--output", a->out, "Output mesh (format by extension)")->required();
  c.sub->add_option("-n,--times", a->times, "Refinement levels (default 1)")
      ->check(CLI::Range(1, 6));
  c.run = [a, &common]() -> int {
    Mesh m = read_mesh(a->in);
    const std::size_t before = m.element_count();
    for (int i = 0; i < a->times; ++i) m = refine(m);
    write_mesh(m, a->out);
    if (!common.quiet)
      std::printf("refined %s: %zu -> %zu elements, %zu nodes -> %s\n", a->in.c_str(), before,
                  m.element_count(), m.nodes.size(), a->out.c_str());
    return 0;
  };
  return c;
}

}  // namespace ila::app
