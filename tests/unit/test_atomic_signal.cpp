// remove_temporary_files(): a signal arriving while write_file_atomic is writing leaves neither
// the temporary file nor a partial target. A child process writes a large file with a SIGTERM
// handler like the CLI's; the parent sends SIGTERM once the temporary file shows up.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "ila/io.hpp"

namespace {

extern "C" void remove_and_exit(int sig) {
  ila::remove_temporary_files();
  ::_exit(128 + sig);
}

namespace fs = std::filesystem;

/// Names in `dir` (no recursion).
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

}  // namespace

TEST(AtomicWrite, SignalDuringWriteLeavesNoFile) {
  const fs::path dir = fs::temp_directory_path() / ("ila-signal-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "big.txt").string();
  const std::size_t bytes = std::size_t(384) << 20;
  bool caught_in_flight = false;
  for (int attempt = 0; attempt < 3 && !caught_in_flight; ++attempt) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      struct sigaction sa {};
      sa.sa_handler = remove_and_exit;
      sigfillset(&sa.sa_mask);
      ::sigaction(SIGTERM, &sa, nullptr);
      try {
        ila::write_file_atomic(target, std::string(bytes, 'x'));
      } catch (...) {
        ::_exit(3);
      }
      ::_exit(0);
    }
    // Wait for the temporary file (".big.txt.tmp.XXXXXX") to appear, then signal.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    bool seen = false;
    while (!seen && std::chrono::steady_clock::now() < deadline) {
      for (const auto& n : listing(dir))
        if (n.rfind(".big.txt.tmp.", 0) == 0) seen = true;
      if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(200));
      int st = 0;
      if (!seen && ::waitpid(pid, &st, WNOHANG) == pid) break;  // finished before we looked
    }
    if (seen) ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (seen && WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM) {
      caught_in_flight = true;
      EXPECT_TRUE(listing(dir).empty()) << "a file is left after SIGTERM during the write";
    } else {
      // The write finished first: the target must then be whole, and no temporary file left.
      for (const auto& n : listing(dir)) EXPECT_EQ(n, "big.txt");
      if (fs::exists(target)) {
        EXPECT_EQ(fs::file_size(target), bytes);
      }
      fs::remove(target);
    }
  }
  fs::remove_all(dir);
  if (!caught_in_flight) GTEST_SKIP() << "the write always finished before the signal";
}
