// A muparser expression in x, y, z, evaluated at points (internal to src/fields).
#pragma once
#include <memory>
#include <string>

#include "ila/geometry.hpp"

namespace ila::fields {

/// One compiled expression. Not thread-safe: evaluation writes the variables.
class Expression {
 public:
  /// Compile `text`; `what` names it in errors ("size expression"). Throws InputError with the
  /// 1-based position of the problem.
  Expression(const std::string& text, const std::string& what);
  ~Expression();
  Expression(const Expression&) = delete;
  Expression& operator=(const Expression&) = delete;
  /// Value at p; throws InputError on evaluation errors (e.g. division by zero is not one: it
  /// gives inf, which the caller checks).
  double operator()(Vec3 p);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  ///< parser and the variables it reads
};

}  // namespace ila::fields
