// One function per CLI verb; each adds its subcommand and returns the action to run when chosen.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace ila::app {

/// Options every verb shares.
struct Common {
  bool quiet = false;  ///< no progress or summary on stderr/stdout beyond errors
  int threads = 0;     ///< worker threads (0 = all cores)
};

/// A subcommand and what it does; run() returns the process exit code.
struct Command {
  CLI::App* sub = nullptr;   ///< the parsed subcommand
  std::function<int()> run;  ///< executes it (may throw InputError / MeshingError)
};

Command add_check(CLI::App& root, const Common& common);
Command add_convert(CLI::App& root, const Common& common);
Command add_extrude_surface(CLI::App& root, const Common& common);
Command add_hex(CLI::App& root, const Common& common);
Command add_quad(CLI::App& root, const Common& common);
Command add_refine(CLI::App& root, const Common& common);

/// Whole text of a file (InputError "PATH: cannot open file" / "PATH: is a directory").
std::string read_text(const std::string& path);

/// True when stderr is a terminal and --quiet was not given: progress lines are wanted.
bool progress_wanted(const Common& common);

}  // namespace ila::app
