// Helpers shared by the libFuzzer targets: a per-process scratch file for readers that take a
// path, and a hard failure for broken properties (libFuzzer reports the abort with the input).
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace ila::fuzz {

/// Print why the property failed and abort (libFuzzer saves the input as a crash).
[[noreturn]] inline void broken(const std::string& why) {
  std::fprintf(stderr, "fuzz property broken: %s\n", why.c_str());
  std::abort();
}

/// A file in $TMPDIR (or /tmp) unique to this process, with the given extension; rewritten
/// for every input.
inline const std::string& scratch_path(const char* ext) {
  static const std::string path = [ext] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/ila-fuzz-" + std::to_string(::getpid()) +
           ext;
  }();
  return path;
}

/// Write the input bytes to the scratch file and return its name.
inline const std::string& write_scratch(const uint8_t* data, size_t size, const char* ext) {
  const std::string& path = scratch_path(ext);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) broken("cannot write the scratch file " + path);
  if (size && std::fwrite(data, 1, size, f) != size) broken("short write to " + path);
  std::fclose(f);
  return path;
}

}  // namespace ila::fuzz
