// The two failure kinds a user can meet; the CLI maps them to exit codes (DEVELOPERS.md).
#pragma once
#include <stdexcept>
#include <string>

namespace ila {

/// Bad input (unreadable file, invalid geometry, bad option): the CLI exits with code 2.
/// what() is one line that names the file (when there is one) and the problem.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A valid input the mesher could not finish: the CLI exits with code 1.
class MeshingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ila
