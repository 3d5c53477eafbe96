// ila convert IN -o OUT: read a quad or hex mesh in one format and write it in another
// (formats by extension; orientation made consistent on the way).
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "ila/error.hpp"
#include "ila/io.hpp"

namespace ila::app {

namespace {
/// Options of `ila convert`.
struct ConvertOptions {
  std::string input;     ///< mesh to read
  std::string output;    ///< mesh to write
  int msh_version = 41;  ///< Gmsh version of .msh output
};

const char* kind_name(MeshKind k) {
  switch (k) {
    case MeshKind::Planar:
      return "planar quad mesh";
    case MeshKind::Surface:
      return "quad surface";
    default:
      return "hex mesh";
  }
}
}  // namespace

Command add_convert(CLI::App& root, const Common& common) {
  auto opt = std::make_shared<ConvertOptions>();
  Command c;
  c.sub = root.add_subcommand(
      "convert", "Convert a quad/hex mesh between .msh (2.2/4.1), .vtk, .vtu, .obj, .off, .inp");
  c.sub->add_option("input", opt->input, "Mesh to read (.msh, .vtk, .vtu, .obj, .off)")->required();
  c.sub
      ->add_option("-o,--output", opt->output,
                   "Mesh to write (.msh, .msh22, .vtk, .vtu, .obj, .off, .inp)")
      ->required();
  c.sub->add_option("--msh-version", opt->msh_version, "Gmsh format of .msh output: 41 or 22")
      ->check(CLI::IsMember({22, 41}));
  c.run = [opt, &common]() -> int {
    Mesh mesh = read_mesh(opt->input);
    WriteOptions w;
    w.msh_version = opt->msh_version;
    write_mesh(mesh, opt->output, w);
    if (!common.quiet) {
      std::string blocks = fmt::format("{} nodes", mesh.nodes.size());
      if (!mesh.hexes.empty()) blocks += fmt::format(", {} hexes", mesh.hexes.size());
      if (!mesh.quads.empty()) blocks += fmt::format(", {} quads", mesh.quads.size());
      if (!mesh.segs.empty()) blocks += fmt::format(", {} segments", mesh.segs.size());
      std::printf("%s\n", fmt::format("ila convert: {} -> {}: {}, {}", opt->input, opt->output,
                                      kind_name(mesh.kind), blocks)
                              .c_str());
    }
    return 0;
  };
  return c;
}

}  // namespace ila::app
