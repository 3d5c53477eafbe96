// write_file_atomic: a temporary file in the target folder, flushed, then renamed over the target,
// so a reader never sees a partial file and a failed write leaves the old file untouched.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>

#include "ila/error.hpp"
#include "ila/io.hpp"

namespace ila {

namespace {
/// The process umask, read once (umask() can only be read by setting it).
mode_t process_umask() {
  static const mode_t mask = [] {
    mode_t m = umask(022);
    umask(m);
    return m;
  }();
  return mask;
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw InputError(path + ": cannot write: " + what + std::strerror(err));
}

/// Temporary files in flight, for remove_temporary_files() in a signal handler: fixed static
/// slots (no allocation), each a path buffer and a lock-free state.
constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
enum SlotState : int { kFree = 0, kClaimed = 1, kActive = 2 };
struct Slot {
  std::atomic<int> state{kFree};  ///< kActive: `path` names a file that may exist
  char path[kPathMax] = {};       ///< NUL-terminated temporary file name
};
Slot g_slots[kSlots];
static_assert(std::atomic<int>::is_always_lock_free, "signal handlers need lock-free atomics");

/// A registered temporary file: mkstemp runs on the slot's own buffer, so a signal arriving at
/// any point sees either no file or the file's exact name. Unregisters on destruction.
class TempName {
 public:
  explicit TempName(const std::string& tmpl) : own_(tmpl) {
    if (tmpl.size() >= kPathMax) return;  // too long to register: still written, not tracked
    for (Slot& s : g_slots) {
      int expected = kFree;
      if (s.state.compare_exchange_strong(expected, kClaimed)) {
        std::memcpy(s.path, tmpl.c_str(), tmpl.size() + 1);
        s.state.store(kActive);
        slot_ = &s;
        return;
      }
    }
  }
  ~TempName() {
    if (slot_) slot_->state.store(kFree);
  }
  TempName(const TempName&) = delete;
  TempName& operator=(const TempName&) = delete;
  /// The buffer mkstemp fills in (the slot's, or a private one when untracked).
  char* data() { return slot_ ? slot_->path : own_.data(); }

 private:
  Slot* slot_ = nullptr;  ///< the slot holding the name, or none
  std::string own_;       ///< the name when no slot was free (mkstemp template)
};
}  // namespace

void remove_temporary_files() noexcept {
  for (Slot& s : g_slots)
    if (s.state.load() == kActive) ::unlink(s.path);
}

void write_file_atomic(const std::string& path, const std::string& text) {
  write_file_atomic(path, [&text](const ChunkSink& sink) { sink(text); });
}

void write_file_atomic(const std::string& path,
                       const std::function<void(const ChunkSink&)>& produce) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("cannot write: empty output file name");
  fs::path target(path);
  if (!target.has_filename()) throw InputError(path + ": cannot write: not a file name");
  fs::path dir = target.parent_path();
  // Built by appending: GCC 12 warns (-Wrestrict, falsely) on "." + std::string.
  std::string base(1, '.');
  base.append(target.filename().string()).append(".tmp.XXXXXX");
  const std::string pattern = (dir / base).string();
  TempName name(pattern);
  int fd = mkstemp(name.data());
  if (fd < 0) fail(path, "", errno);
  const std::string tmpl = name.data();
  bool open = true;  // false once abandon() has closed and removed the temporary file
  auto abandon = [&](const char* what) {
    int err = errno;
    ::close(fd);
    ::unlink(tmpl.c_str());
    open = false;
    fail(path, what, err);
  };
  const ChunkSink sink = [&](std::string_view piece) {
    const char* p = piece.data();
    std::size_t left = piece.size();
    while (left > 0) {
      ssize_t n = ::write(fd, p, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        abandon("");
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  };
  try {
    produce(sink);
  } catch (...) {
    if (open) {
      ::close(fd);
      ::unlink(tmpl.c_str());
    }
    throw;
  }
  if (::fchmod(fd, 0666 & ~process_umask()) != 0) abandon("");
  if (::fsync(fd) != 0) abandon("");
  if (::close(fd) != 0) {
    int err = errno;
    ::unlink(tmpl.c_str());
    fail(path, "", err);
  }
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(tmpl.c_str());
    fail(path, "", err);
  }
}

}  // namespace ila
