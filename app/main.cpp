// ila: the command-line front of ilamesh. Maps errors to exit codes: 2 bad input, 1 meshing
// failure.
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "ila/error.hpp"
#include "ila/io.hpp"

namespace ila::app {
bool progress_wanted(const Common& common) {
  return !common.quiet && isatty(fileno(stderr));
}

namespace {
/// stderr is a terminal (progress lines may be pending there): read once, before any signal.
volatile sig_atomic_t g_stderr_tty = 0;

/// SIGINT / SIGTERM / SIGHUP: remove in-flight temporary files, say so, exit 128 + signal.
/// Only async-signal-safe calls (unlink, write, _exit); finished outputs were renamed into
/// place whole, so nothing partial is left.
extern "C" void on_signal(int sig) {
  ila::remove_temporary_files();
  const char* msg = sig == SIGINT    ? "ila: interrupted (SIGINT); stopped, no partial file left\n"
                    : sig == SIGTERM ? "ila: terminated (SIGTERM); stopped, no partial file left\n"
                                     : "ila: hung up (SIGHUP); stopped, no partial file left\n";
  std::size_t n = 0;
  while (msg[n] != 0) ++n;
  if (g_stderr_tty) {  // end a pending "\rila quad: 40%" progress line first
    [[maybe_unused]] ssize_t w = ::write(STDERR_FILENO, "\n", 1);
  }
  [[maybe_unused]] ssize_t w = ::write(STDERR_FILENO, msg, n);
  ::_exit(128 + sig);
}

/// An error message as one line: control bytes (newlines from a file's own text) become '?'.
std::string one_line(const char* what) {
  std::string s(what);
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
  return s;
}

void install_signal_handlers() {
  g_stderr_tty = isatty(STDERR_FILENO) ? 1 : 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigfillset(&sa.sa_mask);  // no other handled signal runs inside the handler
  sa.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    // SIGHUP stays ignored under nohup. SIGINT is caught even when inherited as ignored (a
    // shell without job control starts `ila ... &` so): an explicit `kill -INT` must stop the
    // run cleanly rather than be silently dropped.
    struct sigaction old {};
    if (sig == SIGHUP && ::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN)
      continue;
    ::sigaction(sig, &sa, nullptr);
  }
}
}  // namespace
}  // namespace ila::app

int main(int argc, char** argv) {
  using namespace ila::app;
  install_signal_handlers();
  CLI::App root{"ilamesh: all-quad and all-hex meshes with the Intelligent Local Approach", "ila"};
  root.set_version_flag("--version", std::string("ila ") + ILA_VERSION);
  root.require_subcommand(1);
  Common common;
  root.add_flag("-q,--quiet", common.quiet, "No progress or summary output");
  root.add_option("--threads", common.threads, "Worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  std::vector<Command> commands = {
      add_check(root, common), add_convert(root, common), add_extrude_surface(root, common),
      add_hex(root, common),   add_quad(root, common),    add_refine(root, common)};
  // --quiet and --threads may also be given after the verb (`ila quad F -o M -q`).
  for (auto& c : commands) c.sub->fallthrough();
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here with exit code 0 (CLI11 prints them); a usage error is one
    // line like every other bad input (CLI11's own print takes two).
    if (e.get_exit_code() == 0) return root.exit(e);
    std::fprintf(stderr, "ila: error: %s (see ila --help)\n", one_line(e.what()).c_str());
    return 2;
  }
  for (auto& c : commands) {
    if (!c.sub->parsed()) continue;
    try {
      return c.run();
    } catch (const ila::InputError& e) {
      std::fprintf(stderr, "ila: error: %s\n", one_line(e.what()).c_str());
      return 2;
    } catch (const ila::MeshingError& e) {
      std::fprintf(stderr, "ila: meshing failed: %s\n", one_line(e.what()).c_str());
      return 1;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "ila: out of memory\n");
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ila: internal error: %s\n", one_line(e.what()).c_str());
      return 1;
    }
  }
  return 2;
}
