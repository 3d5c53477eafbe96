// write_file_atomic: a temporary file in the target folder, flushed, then renamed over the target,
// so a reader never sees a partial file and a failed write leaves the old file untouched.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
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
}  // namespace

void write_file_atomic(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("cannot write: empty output file name");
  fs::path target(path);
  if (!target.has_filename()) throw InputError(path + ": cannot write: not a file name");
  fs::path dir = target.parent_path();
  // Built by appending: GCC 12 warns (-Wrestrict, falsely) on "." + std::string.
  std::string base(1, '.');
  base.append(target.filename().string()).append(".tmp.XXXXXX");
  std::string tmpl = (dir / base).string();
  int fd = mkstemp(tmpl.data());
  if (fd < 0) fail(path, "", errno);
  auto abandon = [&](const char* what) {
    int err = errno;
    ::close(fd);
    ::unlink(tmpl.c_str());
    fail(path, what, err);
  };
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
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
