// Regression inputs of the 2-D mesher, each named after what broke. Every case must end in a
// valid all-quad mesh covering the domain's area, or a clean MeshingError.
#include <gtest/gtest.h>

#include <cmath>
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
#include "mesh_checks.hpp"

namespace {

using namespace ila;

/// The domain of a JSON polygon text, its boundary split with `size` (as the CLI reads a file).
Domain2D read_json(const std::string& name, const std::string& json, const SizeFunction& size) {
  const auto path = std::filesystem::temp_directory_path() / (name + ".json");
  std::ofstream(path) << json;
  const Domain2D domain = read_geometry_2d(path.string(), size);
  std::filesystem::remove(path);
  return domain;
}

using ila::test_support::expect_valid_cover;

/// The last resort alone (last_resort_only) on d finishes with a valid cover above 0.3, in
/// `attempts` attempts when that is not 0.
void expect_last_resort_alone(const Domain2D& d, const Fields& f, int attempts) {
  QuadOptions alone;
  alone.last_resort_only = true;
  const QuadResult lr = mesh_quad(d, f, alone);
  EXPECT_TRUE(lr.stats.subdivision_closure);
  if (attempts > 0) {
    EXPECT_EQ(lr.stats.last_resort_attempts, attempts);
  }
  EXPECT_GT(expect_valid_cover(d, lr.mesh).scaled_jacobian.min, 0.3);
}

/// Meshes a JSON polygon at constant size h with the given options, as the CLI and the fuzz
/// target do; returns the quality report of the result (throws MeshingError on failure).
QualityReport mesh_json(const std::string& name, const std::string& json, double h,
                        const QuadOptions& opt, double* expected_area) {
  const Domain2D domain = read_json(name, json, [h](Vec2) { return h; });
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
  expect_valid_cover(d, r.mesh);
  double worst = 1;
  for (const Quad& q : r.mesh.quads)
    worst = std::min(
        worst, fuzzy::quad_scaled_jacobian(
                   {xy(r.mesh.nodes[std::size_t(q[0])]), xy(r.mesh.nodes[std::size_t(q[1])]),
                    xy(r.mesh.nodes[std::size_t(q[2])]), xy(r.mesh.nodes[std::size_t(q[3])])}));
  EXPECT_GT(worst, 0.3);
}

/// Found by QuadProperties.RandomGradedDomainsWithHolesGiveValidAllQuadMeshes (seed 3,
/// 2026-12-15): an 8-corner polygon with a 4-segment square hole and a 14-segment circular one,
/// size 1 + (x + 10) / 20. The front leaves a thin 22-segment ribbon around the square hole that
/// 12 regenerations do not clear, and the subdivision closure failed ("an open hole loop near
/// (62.7, -86.7) lies in no open region"): every other vertex of the 4-segment hole is 2 points,
/// so the coarse pass meshed over the hole and then outward. The last resort now frames such
/// holes with 8 quads first (front2d::frame_small_holes) and finishes. Still weak: the ILA front
/// itself gets stuck here (the ribbon), so the mesh is the last resort's (min SJ ~0.15).
/// Replay: `ila quad F.json -o out.vtk --size-expr "1+(x+10)/20" --no-fallback --dump-on-failure
/// D`.
TEST(QuadRegression, GradedRibbonAroundFourSegmentHole) {
  const std::string json =
      "{\"outer\":[[4.37566464179,-1.050504137352],[4.338176701783,0.170494849626],[4.300688761777,"
      "1.391493836603],[4.26320082177,2.61249282358],[2.598491138597,3.250986252585],[0.933781455"
      "424,3.889479681591],[-0.57810640172,3.650020169504],[-2.089994258864,3.410560657416],[-3.3"
      "12101028181,2.695223910586],[-4.534207797498,1.979887163756],[-5.756314566815,1.2645504169"
      "25],[-6.978421336132,0.549213670095],[-6.143960120771,-0.249348156258],[-5.30949890541,-1."
      "047909982611],[-4.475037690048,-1.846471808963],[-3.640576474687,-2.645033635316],[-3.3560"
      "07371076,-3.963529757008],[-3.071438267465,-5.282025878701],[-2.786869163854,-6.6005220003"
      "93],[-2.502300060242,-7.919018122086],[-2.217730956631,-9.237514243778],[-0.735067887977,-"
      "8.606660939982],[0.747595180678,-7.975807636187],[2.230258249332,-7.344954332391],[3.71292"
      "1317987,-6.714101028596],[5.195584386641,-6.0832477248],[4.922277805024,-4.405666528984],["
      "4.648971223407,-2.728085333168]],\"holes\":[[[0.75,-1.75],[-0.75,-1.75],[-0.75,-0.25],[0.75,"
      "-0.25]],[[3,-3],[2.950484433951,-3.216941869559],[2.811744900929,-3.390915741234],[2.61126"
      "0466978,-3.487463956091],[2.388739533022,-3.487463956091],[2.188255099071,-3.390915741234]"
      ",[2.049515566049,-3.216941869559],[2,-3],[2.049515566049,-2.783058130441],[2.188255099071,"
      "-2.609084258766],[2.388739533022,-2.512536043909],[2.611260466978,-2.512536043909],[2.8117"
      "44900929,-2.609084258766],[2.950484433951,-2.783058130441]]]}";
  const Domain2D d = read_json("graded_ribbon", json, [](Vec2 p) { return 1.0 + (p.x + 10) / 20; });
  FieldsConfig cfg;
  cfg.size.kind = FieldSpec::Kind::Expression;
  cfg.size.expression = "1+(x+10)/20";
  const Fields f = Fields::build(cfg, bounding_box(d), 2, RuleGeometry{}, 1.0);
  expect_valid_cover(d, mesh_quad(d, f, QuadOptions{}).mesh);
}

/// Found by QuadProperties.SkippingUnchangedFailuresGivesTheSameRun (case 82 of a 2000-case run,
/// 2026-12-18): an 8-corner star with two 12-segment holes at constant size 0.4. The front gets
/// stuck and the last resort (coarse pass + split) left quads with a 180-degree corner at a
/// boundary node: a coarse boundary vertex with one coarse quad, on a straight stretch of the fine
/// boundary whose bend the coarse loop cut off at the next vertex. That node is fixed, so the
/// untangling could not mend it ("the subdivision closure left an inverted quad that smoothing
/// cannot untangle"). front2d::swap_flat_boundary_corners now re-splits such a quad with its
/// neighbour so that the node gets an interior edge.
TEST(QuadRegression, SubdivisionClosureFlatBoundaryCorner) {
  const Domain2D d = shapes::star_with_holes({4, 0, 3, 6, 6, 3, 0, 3}, 2, 0.4);
  const QuadResult r = mesh_quad(d, Fields::constant(0.4, bounding_box(d), 2), QuadOptions{});
  EXPECT_TRUE(r.stats.subdivision_closure) << "this domain exercises the last resort";
  EXPECT_GT(r.stats.flat_corner_swaps, 0u);
  const QualityReport rep = expect_valid_cover(d, r.mesh);
  EXPECT_GT(rep.scaled_jacobian.min, 0.3);
}

/// Found by QuadProperties.RandomGradedDomainsWithHolesGiveValidAllQuadMeshes (seed 101, case 1296
/// of 5000, 2026-12-18; coordinates rounded to 12 digits): a 12-corner polygon with a 4-segment
/// and a 6-segment hole, size 0.8 (1 + (x + 10) / 20). The front gets stuck; in the last resort
/// the quads at a spike of the outer boundary (-7.5, 4.9) came out flat at both sides of the
/// tip, each with two boundary segments on a straight side, and the other diagonal of their
/// hexagon is flat too. swap_flat_boundary_corners now also tries the hexagon's template fills
/// (three quads around a new node). Without them: min scaled Jacobian 0.000.
TEST(QuadRegression, SubdivisionClosureFlatCornersAtASpike) {
  const std::string json =
      "{\"outer\":[[3.97808758147,0.418113853071],[3.66638492663,1.29833499657],[3.35468227178,2."
      "17855614006],[3.41587177496,3.3872267358],[3.47706127814,4.59589733155],[3.53825078132,5"
      ".80456792729],[3.5994402845,7.01323852304],[3.66062978768,8.22190911878],[2.74547234076,"
      "7.41643183909],[1.83031489384,6.61095455939],[0.915157446921,5.8054772797],[3.0616169978"
      "7e-16,5.0],[-1.22020992923,5.24063637293],[-2.44041985845,5.48127274586],[-3.46194290907"
      ",5.36536845971],[-4.48346595968,5.24946417357],[-5.50498901029,5.13355988742],[-6.526512"
      "0609,5.01765560128],[-7.54803511151,4.90175131514],[-6.95578228276,4.04990212512],[-6.36"
      "352945401,3.1980529351],[-5.77127662526,2.34620374508],[-5.17902379652,1.49435455506],[-"
      "4.58677096777,0.642505365046],[-3.99451813902,-0.209343824972],[-4.58125515727,-0.967475"
      "059977],[-5.16799217552,-1.72560629498],[-5.75472919377,-2.48373752999],[-6.34146621202,"
      "-3.24186876499],[-6.92820323028,-4.0],[-5.99256258422,-3.97942286341],[-5.05692193817,-3"
      ".95884572681],[-4.12128129211,-3.93826859022],[-3.18564064606,-3.91769145362],[-2.25,-3."
      "89711431703],[-1.6875,-5.04783573777],[-1.125,-6.19855715851],[-0.5625,-7.34927857926],["
      "-1.56142466891e-15,-8.5],[0.597279915909,-7.22263404416],[1.19455983182,-5.94526808832],"
      "[1.79183974773,-4.66790213249],[2.97657288019,-4.01991575447],[4.16130601266,-3.37192937"
      "645],[5.34603914513,-2.72394299844],[4.6620633633,-1.15291457268]],\"holes\":[[[2.5,0.5],["
      "2.0,0.0],[1.5,0.5],[2.0,1.0]],[[-0.25,-2.0],[-0.625,-2.64951905284],[-1.375,-2.649519052"
      "84],[-1.75,-2.0],[-1.375,-1.35048094716],[-0.625,-1.35048094716]]]}";
  const Domain2D d =
      read_json("flat_corners_spike", json, [](Vec2 p) { return 0.8 * (1.0 + (p.x + 10) / 20); });
  FieldsConfig cfg;
  cfg.size.kind = FieldSpec::Kind::Expression;
  cfg.size.expression = "0.8*(1+(x+10)/20)";
  const Fields f = Fields::build(cfg, bounding_box(d), 2, RuleGeometry{}, 0.8);
  // Since 2026-12-19 the front finishes it by itself (bridges before giving up); the last
  // resort, which this domain was found to exercise, is checked alone.
  const QuadResult r = mesh_quad(d, f, QuadOptions{});
  EXPECT_FALSE(r.stats.subdivision_closure);
  EXPECT_GT(expect_valid_cover(d, r.mesh).scaled_jacobian.min, 0.65);  // 0.706
  expect_last_resort_alone(d, f, 0);
}

/// Found 2026-12-15 by an early version of
/// QuadProperties.RandomGradedDomainsWithHolesGiveValidAllQuadMeshes (seed 7), known failing
/// until 2026-12-18: a 68-segment polygon at about 0.4 with a square hole of side 2.5 split into
/// only 4 segments, 1.2 from the outer boundary ("size": 1000 keeps the polygon as its own
/// discretisation). The front gets stuck in a thin strip along the hole's long edges (22
/// segments after 20 regenerations); the last resort left inverted quads: flat split quads at
/// straight stretches of the boundary (now re-split, swap_flat_boundary_corners) and split cells
/// folded over boundary vertices off their coarse segments (now Coons centres). Weak but valid:
/// min scaled Jacobian 0.30, size conformity 42 % (the hole's 2.5-long segments meet 0.4-long
/// ones 1.2 away). Since the default size field's gradation is limited (2026-12-18) the front
/// finishes it by itself (min 0.58 after the repair); the last resort is still checked alone.
TEST(QuadRegression, CoarseSquareHoleNearTheBoundary) {
  const std::string path =
      std::string(ILA_TEST_DATA) + "/geometry/regressions/coarse-square-hole.json";
  const Domain2D d = read_geometry_2d(path, {});
  const Fields f = Fields::from_boundary(d, FieldsConfig{});
  const QuadResult r = mesh_quad(d, f, QuadOptions{});
  EXPECT_FALSE(r.stats.subdivision_closure) << "the graded default field lets the front finish";
  EXPECT_GT(expect_valid_cover(d, r.mesh).scaled_jacobian.min, 0.5);
  QuadOptions alone;
  alone.last_resort_only = true;
  const QuadResult lr = mesh_quad(d, f, alone);
  EXPECT_TRUE(lr.stats.subdivision_closure);
  EXPECT_GT(expect_valid_cover(d, lr.mesh).scaled_jacobian.min, 0.2);
}

/// Found 2026-12-18 (session 8) as a new user would write it: a 10 x 10 plate (OpenCASCADE, no
/// sizes, so Gmsh's ~1.25-long edges) with holes of radius 0.05 and 0.2. The front stuck where
/// the boundary-inward rows of the plate met the hole's few fine rows (a 30 x size jump), and
/// the last resort's coarse pass folded there: exit 1 until 2026-12-19. Single holes of radius
/// 0.01-0.05 failed the same way. Now each small hole is wrapped in graded rings first
/// (grade_small_holes, used when the size field is the boundary's own).
TEST(QuadRegression, TinyHolesInACoarsePlate) {
  const std::string path =
      std::string(ILA_TEST_DATA) + "/geometry/regressions/tiny-holes-coarse-plate.geo";
  const Domain2D d = read_geometry_2d(path, {});
  const Fields f = Fields::from_boundary(d, FieldsConfig{});
  QuadOptions opt;
  opt.boundary_fields = [](const Domain2D& x) { return Fields::from_boundary(x, FieldsConfig{}); };
  const QuadResult r = mesh_quad(d, f, opt);
  EXPECT_EQ(r.stats.graded_holes, 2u);
  EXPECT_GE(r.stats.graded_rings, 6u);
  EXPECT_FALSE(r.stats.subdivision_closure);
  EXPECT_TRUE(r.framed_fields.has_value());
  EXPECT_GT(expect_valid_cover(d, r.mesh).scaled_jacobian.min, 0.75);  // 0.807
  // With sizes given (no boundary_fields), the holes stay as they are.
  QuadOptions given;
  const Domain2D d3 = read_geometry_2d(path, [](Vec2) { return 0.3; });
  const QuadResult r3 = mesh_quad(d3, Fields::from_boundary(d3, FieldsConfig{}), given);
  EXPECT_EQ(r3.stats.graded_holes, 0u);
  EXPECT_FALSE(r3.framed_fields.has_value());
  expect_valid_cover(d3, r3.mesh);
}

/// Found 2026-12-18 (session 8): a 24-point star (radii 5 and 2, tips of 9.9 degrees) as a JSON
/// polygon without sizes, so its 48 edges of 3.3 are the boundary. The front made nothing, and
/// the last resort's coarse pass (every other vertex: all tips or all notches) folded: exit 1
/// until 2026-12-19. Now the tips are cut off by quads of their own after the front sticks
/// (cut_sharp_tips) and the front meshes the 48-gon left, under the sizes of that boundary.
TEST(QuadRegression, StarWithSharpTipsAtItsOwnSegments) {
  const std::string path =
      std::string(ILA_TEST_DATA) + "/geometry/regressions/star24-sharp-tips.json";
  const Domain2D d = read_geometry_2d(path, {});
  ASSERT_EQ(d.segment_count(), 48u);
  QuadOptions opt;
  opt.boundary_fields = [](const Domain2D& x) { return Fields::from_boundary(x, FieldsConfig{}); };
  const QuadResult r = mesh_quad(d, Fields::from_boundary(d, FieldsConfig{}), opt);
  EXPECT_EQ(r.stats.cut_tips, 24u);
  EXPECT_FALSE(r.stats.subdivision_closure);
  const QualityReport q = expect_valid_cover(d, r.mesh);
  // The tip quads hold the boundary's 9.9-degree corners: sin 9.9 = 0.172 is the best any
  // mesh of this boundary can have; the rest is good.
  EXPECT_NEAR(q.scaled_jacobian.min, std::sin(9.9 * M_PI / 180), 0.01);
  EXPECT_GT(q.scaled_jacobian.mean, 0.8);  // 0.842
}

/// Found 2026-12-19 (session 10) as a new user would write it: holes of radius 0.3 only 0.2
/// apart (and one of 1.5) in a 10 x 10 plate at Gmsh's default sizes. No pattern 2 or 3 node
/// fits between the close holes and regenerating did not help: the front gave up, and the last
/// resort folded (exit 1). Now, before giving up, the front may bridge a narrow gap with a quad
/// of two facing segments (P0Bridge) and finishes by itself.
TEST(QuadRegression, CloseSmallHolesNeedABridge) {
  const std::string path =
      std::string(ILA_TEST_DATA) + "/geometry/regressions/close-small-holes-coarse-plate.geo";
  const Domain2D d = read_geometry_2d(path, {});
  QuadOptions opt;
  opt.boundary_fields = [](const Domain2D& x) { return Fields::from_boundary(x, FieldsConfig{}); };
  std::size_t bridges = 0;
  opt.trace = [&bridges](const TraceStep& s) { bridges += s.action == "pattern0-bridge"; };
  const QuadResult r = mesh_quad(d, Fields::from_boundary(d, FieldsConfig{}), opt);
  EXPECT_FALSE(r.stats.subdivision_closure);
  EXPECT_GT(bridges, 0u);
  EXPECT_GT(expect_valid_cover(d, r.mesh).scaled_jacobian.min, 0.3);  // 0.383
}

/// Found 2026-12-19 (session 10): a ring 0.2 thick (radii 5 and 4.8), 24 segments on each circle
/// (Transfinite). The front made nothing (no pattern 2 or 3 node fits across the ring) and the
/// last resort folded: exit 1. A ring of two equal loops is now mapped: one layer of 24 quads.
TEST(QuadRegression, ThinRingIsMapped) {
  const std::string path =
      std::string(ILA_TEST_DATA) + "/geometry/regressions/thin-ring-default-size.geo";
  const Domain2D d = read_geometry_2d(path, {});
  ASSERT_EQ(d.loops.size(), 2u);
  ASSERT_EQ(d.loops[0].points.size(), d.loops[1].points.size());
  const QuadResult r = mesh_quad(d, Fields::from_boundary(d, FieldsConfig{}), QuadOptions{});
  EXPECT_EQ(r.stats.mapped_layers, 1u);
  EXPECT_EQ(r.mesh.quads.size(), d.loops[0].points.size());
  EXPECT_GT(expect_valid_cover(d, r.mesh).scaled_jacobian.min, 0.95);
}

/// The full-precision version of SubdivisionClosureFlatCornersAtASpike's domain (the property
/// run RandomGradedDomainsWithHolesGiveValidAllQuadMeshes, RC_PARAMS="seed=101
/// max_success=5000", dumped with ILA_PROPERTY_DUMP): the front sticks, and the last resort's
/// first two attempts (coarse pass at twice the size) leave a sliver triangle in the coarse
/// leftover next to the small square hole that folds when split; the coarse pass at three
/// times the size (third attempt) finishes. Failed from 2026-12-18 (session 7) until then.
TEST(QuadRegression, LastResortCoarserAttempt) {
  const std::string path =
      std::string(ILA_TEST_DATA) + "/geometry/regressions/graded-spike-full-precision.json";
  auto size = [](Vec2 p) { return 0.8 * (1.0 + (p.x + 10) / 20); };
  const Domain2D d = read_geometry_2d(path, size);
  FieldsConfig cfg;
  cfg.size.kind = FieldSpec::Kind::Expression;
  cfg.size.expression = "0.8*(1+(x+10)/20)";
  const Fields f = Fields::build(cfg, bounding_box(d), 2, RuleGeometry{}, 0.8);
  // Since 2026-12-19 the front finishes it by itself (bridges before giving up); the last
  // resort's third attempt, which this domain was found to need, is checked alone.
  const QuadResult r = mesh_quad(d, f, QuadOptions{});
  EXPECT_FALSE(r.stats.subdivision_closure);
  EXPECT_GT(expect_valid_cover(d, r.mesh).scaled_jacobian.min, 0.65);  // 0.706
  expect_last_resort_alone(d, f, 3);
}

}  // namespace

/// A ring 0.2 thick (radii 5 and 4.8) at Gmsh's default sizes: the circles get 24 and 22
/// segments of ~1.3, and the front folded (exit 1) until the interval matching of thin annuli
/// (io/geometry2d.cpp, match_thin_annulus, 2026-12-19) gave the inner circle 24 as well, so
/// that the ring is mapped: one layer of 24 quads.
TEST(QuadRegression, ThinRingOfUnequalLoopsIsMatchedAndMapped) {
  const std::string path =
      std::string(ILA_TEST_DATA) + "/geometry/regressions/thin-ring-unequal.geo";
  const Domain2D d = read_geometry_2d(path, {});
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_EQ(d.loops[0].points.size(), 24u);
  EXPECT_EQ(d.loops[1].points.size(), 24u);
  const QuadResult r = mesh_quad(d, Fields::from_boundary(d, FieldsConfig{}), QuadOptions{});
  EXPECT_EQ(r.stats.mapped_layers, 1u);
  EXPECT_EQ(r.mesh.quads.size(), 24u);
  EXPECT_GT(expect_valid_cover(d, r.mesh).scaled_jacobian.min, 0.95);
}

/// Interval matching is for thin rings only: the examples' bearing ring (radii 3 and 6 at 0.6,
/// a gap of 5 segments) keeps its 64 and 32 segments, and the front meshes it.
TEST(QuadRegression, WideRingKeepsItsSegments) {
  const std::string path = std::string(ILA_EXAMPLES) + "/annulus.geo";
  const Domain2D d = read_geometry_2d(path, {});
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_EQ(d.loops[0].points.size(), 64u);
  EXPECT_EQ(d.loops[1].points.size(), 32u);
}
