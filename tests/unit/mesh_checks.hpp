// Checks of a finished 2-D mesh shared by the regression and last-resort tests.
#pragma once
#include <gtest/gtest.h>

#include "ila/domain.hpp"
#include "ila/mesh.hpp"
#include "ila/quality.hpp"

namespace ila::test_support {

/// The quality report of a mesh of d, checked (EXPECT) to be valid and to cover d's area.
inline QualityReport expect_valid_cover(const Domain2D& d, const Mesh& mesh) {
  QualityOptions qo;
  qo.expect_area = domain_area(d);
  const QualityReport rep = check_mesh(mesh, qo);
  EXPECT_TRUE(rep.valid) << d.source << ": " << (rep.problems.empty() ? "" : rep.problems.front());
  return rep;
}

}  // namespace ila::test_support
