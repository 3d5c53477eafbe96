// ila quad (placeholder until implemented).
#include "commands.hpp"
#include "ila/error.hpp"

namespace ila::app {
Command add_quad(CLI::App& root, const Common&) {
  Command c;
  c.sub = root.add_subcommand("quad", "(not yet implemented)");
  c.run = [] () -> int { throw InputError("ila quad: not implemented yet"); };
  return c;
}
}  // namespace ila::app
