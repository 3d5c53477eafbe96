// Mesh quality and validity: Verdict-style element metrics and conformity checks, defined exactly
// as the referee tools/meshcheck defines them (so that `ila check` and meshcheck agree). No I/O
// here.
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ila/mesh.hpp"

namespace ila {

/// The four corners of a quad, in element order.
using QuadCorners = std::array<Vec3, 4>;
/// The eight corners of a hex, in Gmsh/VTK order.
using HexCorners = std::array<Vec3, 8>;

/// Verdict metrics of one quad, measured against a given unit normal.
struct QuadMetrics {
  double scaled_jacobian = 0;  ///< min over corners of the signed sine of the corner angle
  double min_angle = 0;   ///< smallest corner angle in degrees (a reflex corner counts 360 - a)
  double max_angle = 0;   ///< largest corner angle in degrees
  double edge_ratio = 0;  ///< longest / shortest edge (+inf with a zero-length edge)
  double skew = 0;        ///< |cos| of the angle between the two principal axes (0 = none)
  double taper = 0;       ///< |cross derivative| / shorter principal axis (0 = parallelogram)
  double area = 0;        ///< signed area: half the diagonals' cross product along the normal
};

/// Verdict metrics of one hex.
struct HexMetrics {
  double scaled_jacobian = 0;  ///< min over 8 corners and the centre of det of normalised edges
  double edge_ratio = 0;       ///< longest / shortest of the 12 edges (+inf with a zero edge)
  double volume = 0;           ///< exact signed volume of the trilinear hex (2x2x2 Gauss)
};

/// Corner coordinates of quad q of mesh.
QuadCorners corners(const Mesh& mesh, const Quad& q);
/// Corner coordinates of hex h of mesh.
HexCorners corners(const Mesh& mesh, const Hex& h);

/// Unit normal of a quad from the cross product of its diagonals (zero when degenerate).
Vec3 quad_normal(const QuadCorners& x);
/// All quad metrics w.r.t. `normal` (+z for planar meshes, quad_normal(x) on surfaces).
QuadMetrics quad_metrics(const QuadCorners& x, Vec3 normal);
/// Scaled Jacobian of a quad w.r.t. `normal`: min over corners of (e_next x e_prev) . normal.
double quad_scaled_jacobian(const QuadCorners& x, Vec3 normal);
/// Verdict skew of a quad.
double quad_skew(const QuadCorners& x);
/// Verdict taper of a quad.
double quad_taper(const QuadCorners& x);
/// All hex metrics.
HexMetrics hex_metrics(const HexCorners& x);
/// Scaled Jacobian of a hex (meshcheck's HEX_CORNERS plus the centre's principal axes).
double hex_scaled_jacobian(const HexCorners& x);
/// Exact signed volume of a trilinear hex.
double hex_volume(const HexCorners& x);
/// Exact volume enclosed by bilinear quads: 1/3 of the flux of the position through them
/// (> 0 when the normals point outwards).
double enclosed_volume(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads);

/// What check_mesh treats a mesh as: a Mesh with hexes is a volume mesh, a Planar mesh that is
/// not flat (z range > 1e-9 of the model size) is a surface, as meshcheck decides.
MeshKind checked_kind(const Mesh& mesh);

/// Per-element metrics of the domain elements of a mesh (quads or hexes), in element order.
struct ElementQuality {
  MeshKind kind = MeshKind::Planar;     ///< how the elements were measured (see checked_kind)
  bool clockwise = false;               ///< planar: > 95% negative w.r.t. +z, so measured with -z
  std::vector<double> scaled_jacobian;  ///< per element
  std::vector<double> edge_ratio;       ///< per element
  std::vector<double> min_angle;        ///< per quad (empty for hexes)
  std::vector<double> max_angle;        ///< per quad (empty for hexes)
  std::vector<double> skew;             ///< per quad (empty for hexes)
  std::vector<double> taper;            ///< per quad (empty for hexes)
  std::vector<double> measure;          ///< signed area (quads) or volume (hexes)
  std::vector<double> size;             ///< sqrt(|area|) or cbrt(|volume|)
};
/// Measure every domain element of mesh (node indices must be valid: check_mesh tests them).
ElementQuality measure_elements(const Mesh& mesh);

/// Summary statistics of a sample; non-finite values are dropped first (as meshcheck does).
struct Stats {
  std::size_t count = 0;  ///< finite values summarised (0: the other fields are meaningless)
  double min = 0;         ///< smallest value
  double p01 = 0;         ///< 1st percentile (linear interpolation, as numpy.percentile)
  double mean = 0;        ///< arithmetic mean
  double median = 0;      ///< 50th percentile
  double max = 0;         ///< largest value
};
/// Statistics of values.
Stats statistics(std::vector<double> values);

/// A fixed-bin histogram over [lo, hi]; values outside go to below / above.
struct Histogram {
  double lo = 0;                    ///< left end of the first bin
  double hi = 1;                    ///< right end of the last bin (included in it)
  std::vector<std::size_t> counts;  ///< values per bin
  std::size_t below = 0;            ///< values < lo
  std::size_t above = 0;            ///< values > hi
};
/// Histogram of the finite values with `bins` equal bins over [lo, hi].
Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins);
/// Text bars, one line per bin: "[0.90, 1.00]   1234 ####...", longest bar `width` characters.
std::string histogram_text(const Histogram& h, int width = 40);

/// How well element sizes follow a target size field h.
struct SizeConformity {
  Stats ratio;        ///< statistics of size / h(centroid)
  double within = 0;  ///< fraction of elements with 0.7 < size / h(centroid) < 1.4
};
/// Compare element sizes (sqrt|area|, cbrt|volume|) with h at the element centroids.
SizeConformity size_conformity(const Mesh& mesh, const std::function<double(Vec3)>& h);

/// Topology of a quad surface (a closed surface is the input of hex meshing).
struct SurfaceTopology {
  std::size_t vertices = 0;              ///< distinct nodes used by the quads
  std::size_t edges = 0;                 ///< distinct undirected edges
  std::size_t faces = 0;                 ///< quads
  std::size_t open_edges = 0;            ///< edges used by one quad
  std::size_t nonmanifold_edges = 0;     ///< edges used by more than two quads
  std::size_t nonmanifold_vertices = 0;  ///< vertices whose quad fan is not one disc / ring
  std::size_t misoriented_edges = 0;     ///< directed edges used more than once (flipped quads)
  std::size_t components = 0;            ///< connected components (through edges)
  long euler_characteristic = 0;         ///< V - E + F
  std::optional<long> genus;             ///< total genus when closed, manifold and oriented
  double enclosed_volume = 0;            ///< exact bilinear flux volume (> 0 outward)
  /// Every edge used by exactly two quads.
  bool closed() const { return open_edges == 0 && nonmanifold_edges == 0; }
  /// Edge- and vertex-manifold.
  bool manifold() const { return nonmanifold_edges == 0 && nonmanifold_vertices == 0; }
  /// No directed edge used twice.
  bool oriented() const { return misoriented_edges == 0; }
  /// Normals point outwards.
  bool outward() const { return enclosed_volume > 0; }
  /// Even number of quads (needed for an all-hex fill).
  bool even() const { return faces % 2 == 0; }
};
/// Topology of the quads over nodes.
SurfaceTopology surface_topology(const std::vector<Vec3>& nodes, const std::vector<Quad>& quads);
/// Boundary faces of a hex mesh (faces used by one hex), oriented outwards, in hex order.
std::vector<Quad> boundary_faces(const std::vector<Hex>& hexes);
/// Interior vertices (2-D) whose valence (quads around them) is not 4, in increasing order.
std::vector<Index> irregular_vertices(const Mesh& mesh);

/// What check_mesh should verify beyond validity.
struct QualityOptions {
  std::string file;                     ///< name reported (may be empty)
  double min_sj = 0;                    ///< > 0: a smaller scaled Jacobian is a problem
  std::optional<double> expect_area;    ///< planar: total area must match (gap or overlap)
  std::optional<double> expect_volume;  ///< volume: total volume must match
  std::function<double(Vec3)> size;     ///< target size field; empty: no size conformity
  std::map<std::string, std::size_t> other_elements;  ///< non-quad/hex elements a reader saw
};

/// The result of check_mesh: validity verdict, problems and quality statistics.
struct QualityReport {
  std::string file;                                   ///< QualityOptions::file
  MeshKind kind = MeshKind::Planar;                   ///< what the mesh was checked as
  bool valid = false;                                 ///< no problem found
  std::vector<std::string> problems;                  ///< why it is invalid (meshcheck's wording)
  std::vector<std::string> warnings;                  ///< remarks that do not make it invalid
  std::map<std::string, std::size_t> other_elements;  ///< non-quad/hex elements (a problem)
  std::size_t elements = 0;                           ///< domain elements (quads or hexes)
  std::size_t nodes = 0;                              ///< nodes used by them
  std::size_t duplicate_nodes = 0;     ///< distinct nodes coinciding within 1e-9 model size
  bool measured = false;               ///< metrics below were computed (false: early stop)
  bool clockwise = false;              ///< planar: measured with -z (mesh is clockwise)
  std::size_t boundary_edges = 0;      ///< planar: edges used by one quad
  std::size_t boundary_quads = 0;      ///< volume: faces used by one hex
  std::size_t interior_vertices = 0;   ///< planar: nodes off the boundary
  std::size_t irregular_vertices = 0;  ///< planar: of them, valence != 4
  std::size_t interior_edges = 0;      ///< volume: edges off the boundary
  std::size_t irregular_edges = 0;     ///< volume: of them, not in exactly 4 hexes
  double irregular_fraction = 0;       ///< irregular_vertices / interior (or edges)
  Stats scaled_jacobian;               ///< per-element scaled Jacobian
  Stats min_angle;                     ///< quads: smallest corner angle (degrees)
  Stats max_angle;                     ///< quads: largest corner angle (degrees)
  Stats edge_ratio;                    ///< longest / shortest edge
  Stats skew;                          ///< quads: Verdict skew
  Stats taper;                         ///< quads: Verdict taper
  std::vector<std::pair<double, double>> sj_below;  ///< (t, fraction of elements with SJ < t)
  std::size_t inverted = 0;                         ///< elements with SJ <= 0
  double measure = 0;                      ///< total signed area (planar, surface) or volume
  std::optional<SurfaceTopology> surface;  ///< surfaces: the surface; volumes: their boundary
  std::optional<SizeConformity> size;      ///< when QualityOptions::size was given
  Histogram sj_histogram;                  ///< scaled Jacobian, 10 bins over [0, 1]
};

/// Check validity and measure quality of a mesh, with meshcheck's rules.
QualityReport check_mesh(const Mesh& mesh, const QualityOptions& options = {});
/// JSON with meshcheck's keys (valid, problems, elements, scaled_jacobian.min, ...) and more.
nlohmann::json to_json(const QualityReport& report);
/// Human-readable report: verdict, problems, metrics table, histogram.
std::string to_text(const QualityReport& report);

}  // namespace ila
