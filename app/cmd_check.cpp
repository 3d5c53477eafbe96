// ila check MESH: validity verdict and quality figures of a quad mesh, quad surface or hex mesh,
// with the referee's (tools/meshcheck) rules. Exit 0 valid, 1 invalid, 2 unreadable.
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "ila/error.hpp"
#include "ila/io.hpp"
#include "ila/quality.hpp"
#include "ila/svg.hpp"

namespace ila::app {

namespace {

/// Options of `ila check`.
struct CheckArgs {
  std::string mesh;                     ///< input mesh file
  std::string json;                     ///< --json FILE: write the report as JSON ("" = no)
  std::string svg;                      ///< --svg FILE: picture of a planar mesh ("" = no)
  double min_sj = 0;                    ///< --min-sj X: smallest accepted scaled Jacobian
  std::optional<double> expect_area;    ///< --expect-area A
  std::optional<double> expect_volume;  ///< --expect-volume V
};

}  // namespace

Command add_check(CLI::App& root, const Common& common) {
  auto args = std::make_shared<CheckArgs>();
  Command c;
  c.sub = root.add_subcommand("check", "Check validity and quality of a quad or hex mesh");
  c.sub->add_option("MESH", args->mesh, "Mesh file (.msh, .vtu, .vtk, .obj, .off)")->required();
  c.sub->add_option("--json", args->json, "Write the full report as JSON to FILE")
      ->type_name("FILE");
  c.sub->add_option("--svg", args->svg, "Draw a planar mesh coloured by scaled Jacobian to FILE")
      ->type_name("FILE");
  c.sub->add_option("--min-sj", args->min_sj, "Smallest accepted scaled Jacobian (default 0)")
      ->type_name("X");
  c.sub->add_option("--expect-area", args->expect_area, "Planar mesh must cover this area")
      ->type_name("A");
  c.sub->add_option("--expect-volume", args->expect_volume, "Hex mesh must fill this volume")
      ->type_name("V");
  c.run = [args, &common]() -> int {
    const Mesh mesh = read_mesh(args->mesh);
    QualityOptions opt;
    opt.file = args->mesh;
    opt.min_sj = args->min_sj;
    opt.expect_area = args->expect_area;
    opt.expect_volume = args->expect_volume;
    const QualityReport report = check_mesh(mesh, opt);
    if (!args->json.empty()) write_file_atomic(args->json, to_json(report).dump(1) + "\n");
    if (!args->svg.empty()) {
      if (report.kind == MeshKind::Planar && report.elements > 0) {
        SvgOptions so;
        so.title = args->mesh;
        write_file_atomic(args->svg, mesh_to_svg(mesh, so));
      } else {
        std::fprintf(stderr, "ila: warning: --svg draws planar quad meshes only; not written\n");
      }
    }
    if (!common.quiet) std::fputs(to_text(report).c_str(), stdout);
    return report.valid ? 0 : 1;
  };
  return c;
}

}  // namespace ila::app
