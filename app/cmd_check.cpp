// ila check (placeholder until implemented).
#include "commands.hpp"
#include "ila/error.hpp"

namespace ila::app {
Command add_check(CLI::App& root, const Common&) {
  Command c;
  c.sub = root.add_subcommand("check", "(not yet implemented)");
  c.run = [] () -> int { throw InputError("ila check: not implemented yet"); };
  return c;
}
}  // namespace ila::app
