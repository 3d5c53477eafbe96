// ila refine (placeholder until implemented).
#include "commands.hpp"
#include "ila/error.hpp"

namespace ila::app {
Command add_refine(CLI::App& root, const Common&) {
  Command c;
  c.sub = root.add_subcommand("refine", "(not yet implemented)");
  c.run = [] () -> int { throw InputError("ila refine: not implemented yet"); };
  return c;
}
}  // namespace ila::app
