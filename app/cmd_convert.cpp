// ila convert (placeholder until implemented).
#include "commands.hpp"
#include "ila/error.hpp"

namespace ila::app {
Command add_convert(CLI::App& root, const Common&) {
  Command c;
  c.sub = root.add_subcommand("convert", "(not yet implemented)");
  c.run = [] () -> int { throw InputError("ila convert: not implemented yet"); };
  return c;
}
}  // namespace ila::app
