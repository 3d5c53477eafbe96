// Meshes a unit square through the installed library and checks the result.
#include <cstdio>
#include <ila/quad.hpp>
#include <ila/quality.hpp>

int main() {
  ila::Domain2D d;
  d.source = "consumer";
  ila::BoundaryLoop loop;
  for (int i = 0; i < 16; ++i) {
    const int side = i / 4, k = i % 4;
    const double t = k / 4.0;
    const ila::Vec2 p = side == 0   ? ila::Vec2{t, 0}
                        : side == 1 ? ila::Vec2{1, t}
                        : side == 2 ? ila::Vec2{1 - t, 1}
                                    : ila::Vec2{0, 1 - t};
    loop.points.push_back(p);
    loop.curve_tags.push_back(side + 1);
  }
  d.loops.push_back(loop);
  const auto fields = ila::Fields::constant(0.25, ila::bounding_box(d), 2);
  const auto r = ila::mesh_quad(d, fields, {});
  const auto q = ila::check_mesh(r.mesh);
  std::printf("consumer: %zu quads, valid %d\n", r.mesh.quads.size(), int(q.valid));
  return q.valid && r.mesh.quads.size() == 16 ? 0 : 1;
}
