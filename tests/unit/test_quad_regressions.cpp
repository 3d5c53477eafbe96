// Regression inputs of the 2-D mesher, each named after what broke. Every case must end in a
// valid all-quad mesh covering the domain's area, or a clean MeshingError.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "domains.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/domain.hpp"
#include "ila/error.hpp"
#include "ila/fields.hpp"
#include "ila/io.hpp"
#include "ila/quad.hpp"
#include "ila/quality.hpp"

namespace {

using namespace ila;

/// Meshes a JSON polygon at constant size h with the given options, as the CLI and the fuzz
/// target do; returns the quality report of the result (throws MeshingError on failure).
QualityReport mesh_json(const std::string& name, const std::string& json, double h,
                        const QuadOptions& opt, double* expected_area) {
  const auto path = std::filesystem::temp_directory_path() / (name + ".json");
  std::ofstream(path) << json;
  const Domain2D domain = read_geometry_2d(path.string(), [h](Vec2) { return h; });
  std::filesystem::remove(path);
  FieldsConfig cfg;
  cfg.size = {FieldSpec::Kind::Constant, h, {}, {}};
  const Fields fields = Fields::from_boundary(domain, cfg);
  const QuadResult r = mesh_quad(domain, fields, opt);
  QualityOptions qo;
  qo.expect_area = domain_area(domain);
  *expected_area = *qo.expect_area;
  return check_mesh(r.mesh, qo);
}

/// Found by fuzz_mesh_quad (CI, 2026-12-15): a triangle with a triangular hole on the coarse
/// placement grid; the mesh covered 13.30 of 12.98 (an overlap).
TEST(QuadRegression, FuzzTriangleWithTriangleHoleOverlap) {
  const std::string json =
      "[[[10.427050983124843,9.7633557568774201],[4.8072482084154675,8.8871936776764127],"
      "[8.3463786331810468,4.7044274447600358]],[[8.3885083624617867,8.3147399756898732],"
      "[7.5331730042351808,8.1790881236296631],[8.052264231633826,7.5027390523158637]]]";
  QuadOptions opt;
  opt.threads = 1;
  opt.max_elements = 300;
  opt.grid_points = 7;
  opt.grid_refinements = 1;
  opt.max_regenerations = 10;
  opt.validate = std::getenv("ILA_TEST_VALIDATE") != nullptr;
  double area = 0;
  try {
    const QualityReport rep = mesh_json("fuzz_tri_hole", json, 1.2627450980392156, opt, &area);
    EXPECT_TRUE(rep.valid) << (rep.problems.empty() ? "" : rep.problems.front());
  } catch (const MeshingError& e) {
    SUCCEED() << "a clean failure is allowed: " << e.what();
    std::fprintf(stderr, "meshing failed: %s\n", e.what());
  }
}

/// Found by QuadProperties.RandomDomainsGiveValidAllQuadMeshes (random seed, 2026-12-15): a
/// 5-corner star with a central hole at h = 1. Sewing a 4-segment sub-loop of a loop pinched at
/// one node left a spike (x -> v -> x) in the front; its ends read as 300 degree C4 corners and
/// pattern 3 built outward, past the outer boundary, until the step bound; the subdivision
/// closure then left an inverted quad ("...smoothing cannot untangle"). Spikes are now removed
/// as they appear (front2d::remove_spikes) and the validator refuses them.
TEST(QuadRegression, SewnSubLoopLeftSpikeInPinchedLoop) {
  const Domain2D d = shapes::star_with_holes({0, 1, 1, 2, 0}, 1, 1.0);
  QuadOptions opt;
  opt.validate = true;  // the winding and spike checks run between steps
  const QuadResult r = mesh_quad(d, Fields::constant(1.0, bounding_box(d), 2), opt);
  EXPECT_FALSE(r.stats.subdivision_closure) << "the ILA front itself must finish here";
  QualityOptions qo;
  qo.expect_area = domain_area(d);
  const QualityReport rep = check_mesh(r.mesh, qo);
  EXPECT_TRUE(rep.valid) << (rep.problems.empty() ? "" : rep.problems.front());
  double worst = 1;
  for (const Quad& q : r.mesh.quads)
    worst = std::min(
        worst, fuzzy::quad_scaled_jacobian(
                   {xy(r.mesh.nodes[std::size_t(q[0])]), xy(r.mesh.nodes[std::size_t(q[1])]),
                    xy(r.mesh.nodes[std::size_t(q[2])]), xy(r.mesh.nodes[std::size_t(q[3])])}));
  EXPECT_GT(worst, 0.3);
}

}  // namespace
