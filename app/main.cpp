// ila: the command-line front of ilamesh. Maps errors to exit codes: 2 bad input, 1 meshing failure.
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <vector>

#include "commands.hpp"
#include "ila/error.hpp"

namespace ila::app {
bool progress_wanted(const Common& common) { return !common.quiet && isatty(fileno(stderr)); }
}  // namespace ila::app

int main(int argc, char** argv) {
  using namespace ila::app;
  CLI::App root{"ilamesh: all-quad and all-hex meshes with the Intelligent Local Approach", "ila"};
  root.set_version_flag("--version", std::string("ila ") + ILA_VERSION);
  root.require_subcommand(1);
  Common common;
  root.add_flag("-q,--quiet", common.quiet, "No progress or summary output");
  root.add_option("--threads", common.threads, "Worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  std::vector<Command> commands = {add_check(root, common), add_convert(root, common),
                                   add_quad(root, common), add_refine(root, common)};
  // --quiet and --threads may also be given after the verb (`ila quad F -o M -q`).
  for (auto& c : commands) c.sub->fallthrough();
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = root.exit(e);
    return rc == 0 ? 0 : 2;
  }
  for (auto& c : commands) {
    if (!c.sub->parsed()) continue;
    try {
      return c.run();
    } catch (const ila::InputError& e) {
      std::fprintf(stderr, "ila: error: %s\n", e.what());
      return 2;
    } catch (const ila::MeshingError& e) {
      std::fprintf(stderr, "ila: meshing failed: %s\n", e.what());
      return 1;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "ila: out of memory\n");
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ila: internal error: %s\n", e.what());
      return 1;
    }
  }
  return 2;
}
