// 2-D ILA mesher on domains made in code: valid all-quad, area kept, quality floors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>

#include "domains.hpp"
#include "fuzzy/quad_shape.hpp"
#include "ila/error.hpp"
#include "ila/io.hpp"
#include "ila/quad.hpp"

using namespace ila;

namespace {

struct Summary {
  double min_sj = 1, mean_sj = 0, area = 0;
  bool conforming = true;
  double irregular = 0;
};

Summary summarise(const Mesh& m) {
  Summary s;
  std::map<std::pair<Index, Index>, int> edges;
  std::vector<int> valence(m.nodes.size(), 0);
  for (const Quad& q : m.quads) {
    std::array<Vec2, 4> p;
    for (int i = 0; i < 4; ++i) p[i] = xy(m.nodes[std::size_t(q[i])]);
    const double sj = fuzzy::quad_scaled_jacobian(p);
    s.min_sj = std::min(s.min_sj, sj);
    s.mean_sj += sj;
    s.area += 0.5 * cross(p[2] - p[0], p[3] - p[1]);
    for (int i = 0; i < 4; ++i) {
      ++edges[std::minmax(q[i], q[(i + 1) % 4])];
      ++valence[std::size_t(q[i])];
    }
  }
  s.mean_sj /= double(std::max<std::size_t>(1, m.quads.size()));
  std::set<Index> bnd;
  for (const auto& [e, c] : edges) {
    if (c > 2) s.conforming = false;
    if (c == 1) bnd.insert(e.first), bnd.insert(e.second);
  }
  int interior = 0, irregular = 0;
  for (std::size_t v = 0; v < valence.size(); ++v)
    if (valence[v] && !bnd.count(Index(v))) {
      ++interior;
      irregular += valence[v] != 4;
    }
  s.irregular = interior ? double(irregular) / interior : 0;
  return s;
}

void dump_state(const Mesh& m, const std::vector<std::vector<Vec2>>& front);
Fields constant_fields(const Domain2D& d, double h) {
  return Fields::constant(h, bounding_box(d), 2);
}

}  // namespace

TEST(QuadMesher, RectangleIsStructured) {
  const Domain2D d = shapes::rectangle(4, 2, 0.25);
  QuadOptions opt;
  opt.validate = true;
  const auto r = mesh_quad(d, constant_fields(d, 0.25), opt);
  const Summary s = summarise(r.mesh);
  EXPECT_TRUE(s.conforming);
  EXPECT_NEAR(s.area, 8.0, 1e-9);
  EXPECT_GT(s.min_sj, 0.9);
  EXPECT_EQ(r.mesh.quads.size(), 128u);
}

TEST(QuadMesher, FacesSharingACurveJoinConformingly) {
  // A 4 x 2 rectangle split at x = 2 into two faces (the shared curve tag 9, the same points in
  // both, opposite directions), and a disk face in a third place touching neither.
  Domain2D left, right;
  left.source = right.source = "faces";
  left.loops.push_back(shapes::polygon_loop({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 0.25, 1));
  right.loops.push_back(shapes::polygon_loop({{2, 0}, {4, 0}, {4, 2}, {2, 2}}, 0.25, 5));
  for (auto& t : left.loops[0].curve_tags) t = t == 2 ? 9 : t;
  for (auto& t : right.loops[0].curve_tags) t = t == 8 ? 9 : t;
  Domain2D disk;
  disk.source = "faces";
  disk.loops.push_back(shapes::circle_loop({10, 1}, 1, 24, false, 20));
  const Fields f = Fields::constant(0.25, {{-1, -1, 0}, {12, 3, 0}}, 2);
  const auto r = mesh_quad_faces({left, right, disk}, {3, 4, 7}, f, QuadOptions{});
  const Summary s = summarise(r.mesh);
  EXPECT_TRUE(s.conforming);
  EXPECT_NEAR(s.area, 8.0 + domain_area(disk), 1e-9);
  EXPECT_EQ(r.mesh.quad_tags.size(), r.mesh.quads.size());
  std::map<int, std::size_t> per_tag;
  for (int t : r.mesh.quad_tags) ++per_tag[t];
  EXPECT_EQ(per_tag.at(3), 64u);
  EXPECT_EQ(per_tag.at(4), 64u);
  EXPECT_GT(per_tag.at(7), 0u);
  // The shared curve's 9 nodes are merged and its 8 segments are an interface: the boundary is
  // the rectangle's 48 segments (16 + 8 + 16 + 8) and the disk's 24, then the interface's 8.
  EXPECT_EQ(r.stats.interface_segments, 8u);
  ASSERT_EQ(r.mesh.segs.size(), 80u);
  for (std::size_t k = 0; k < 80; ++k) EXPECT_EQ(r.mesh.seg_tags[k] == 9, k >= 72) << k;
  std::size_t in_rectangle = 0;
  for (const Vec3& p : r.mesh.nodes) in_rectangle += p.x < 5;
  EXPECT_EQ(in_rectangle, 2u * 81u - 9u);  // two structured 8 x 8 squares, one shared column
  // Overlapping faces are refused.
  Domain2D over = right;
  for (auto& p : over.loops[0].points) p.x -= 1;
  EXPECT_THROW(mesh_quad_faces({left, over}, {1, 2}, f, QuadOptions{}), InputError);
}

TEST(QuadMesher, RandomFragmentsJoinConformingly) {
  // A 10 x 6 plate fragmented by 1-4 random disks (which may overlap each other and make more
  // faces), read through Gmsh as a user's .geo and meshed face by face (8 cases here; 40 passed
  // on 2026-12-19; ILA_KEEP_FRAGMENTS=1 keeps the .geo files in the temp directory): the joined
  // mesh must
  // tile the plate exactly and be conforming, i.e. its free edges are exactly the plate's
  // boundary segments (a node of a shared curve not merged would leave free edges inside).
  std::mt19937 rng(20261219);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 8; ++trial) {
    const std::string geo = shapes::fragment_plate_geo(rng, 4, 0.5);
    const double h = 0.3 + 0.3 * u(rng);
    const auto path = std::filesystem::temp_directory_path() /
                      ("ila_fragments_" + std::to_string(trial) + ".geo");
    std::ofstream(path) << geo;
    const PlanarFaces f = read_planar_faces(path.string(), [h](Vec2) { return h; });
    if (!std::getenv("ILA_KEEP_FRAGMENTS")) std::filesystem::remove(path);
    SCOPED_TRACE(geo);
    ASSERT_GE(f.faces.size(), 2u);
    for (const Domain2D& d : f.faces) EXPECT_EQ(d.segment_count() % 2, 0u);
    QuadResult r;
    try {
      r = mesh_quad_faces(f.faces, f.tags, Fields::constant(h, {{-1, -1, 0}, {11, 7, 0}}, 2), {});
    } catch (const MeshingError& e) {
      ADD_FAILURE() << "size " << h << ": " << e.what();
      continue;
    }
    const Summary s = summarise(r.mesh);
    EXPECT_TRUE(s.conforming);
    EXPECT_NEAR(s.area, 60.0, 1e-9);
    EXPECT_GT(s.min_sj, 0.0);
    std::map<std::pair<Index, Index>, int> edges;
    for (const Quad& q : r.mesh.quads)
      for (int i = 0; i < 4; ++i) ++edges[std::minmax(q[i], q[(i + 1) % 4])];
    std::size_t free = 0;
    for (const auto& [e, c] : edges) free += c == 1;
    EXPECT_EQ(free, r.mesh.segs.size() - r.stats.interface_segments);
    EXPECT_GT(r.stats.interface_segments, 0u);
  }
}

TEST(QuadMesher, PlateWithHole) {
  const Domain2D d = shapes::plate_with_hole(10, 2, 0.5);
  QuadOptions opt;
  opt.validate = true;
  opt.on_failure = dump_state;
  if (const char* r = std::getenv("ILA_MAX_REGEN")) opt.max_regenerations = std::atoi(r);
  const auto r = mesh_quad(d, constant_fields(d, 0.5), opt);
  const Summary s = summarise(r.mesh);
  EXPECT_TRUE(s.conforming);
  EXPECT_NEAR(s.area, domain_area(d), 1e-9);
  EXPECT_GT(s.min_sj, 0.0);  // valid; quality figures are reported by the CLI example tests
  RecordProperty("min_sj", std::to_string(s.min_sj));
  std::printf(
      "plate: quads %zu min %.3f mean %.3f irregular %.3f regen %zu seams %zu p=%zu/%zu/%zu/%zu\n",
      r.mesh.quads.size(), s.min_sj, s.mean_sj, s.irregular, r.stats.regenerations, r.stats.seams,
      r.stats.pattern[0], r.stats.pattern[1], r.stats.pattern[2], r.stats.pattern[3]);
}

// Debug aid: ILA_DUMP=path writes the state of a failed run as JSON (scripts/dev/plot_state.py).
#include <cstdlib>
#include <fstream>
namespace {
void dump_state(const Mesh& m, const std::vector<std::vector<Vec2>>& front) {
  const char* path = std::getenv("ILA_DUMP");
  if (!path) return;
  std::ofstream o(path);
  o << "{\"nodes\":[";
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    o << (i ? "," : "") << "[" << m.nodes[i].x << "," << m.nodes[i].y << "]";
  o << "],\"quads\":[";
  for (std::size_t i = 0; i < m.quads.size(); ++i)
    o << (i ? "," : "") << "[" << m.quads[i][0] << "," << m.quads[i][1] << "," << m.quads[i][2]
      << "," << m.quads[i][3] << "]";
  o << "],\"front\":[";
  for (std::size_t l = 0; l < front.size(); ++l) {
    o << (l ? "," : "") << "[";
    for (std::size_t i = 0; i < front[l].size(); ++i)
      o << (i ? "," : "") << "[" << front[l][i].x << "," << front[l][i].y << "]";
    o << "]";
  }
  o << "]}\n";
}
}  // namespace
