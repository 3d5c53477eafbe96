// Helpers of the Gmsh adapter's solid readers (geometry_gmsh_swept.cpp: extrusions and partial
// revolutions; geometry_gmsh_ring.cpp: full turns), inside the plugin only.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/gmsh_sdk.hpp"

namespace ila::geometry::solid {

/// Points along curve `c` at n + 1 equally spaced parameters (both ends included).
std::vector<Vec3> sample_curve(int c, int n = 24);
/// Whether a curve's samples (at least one) all lie within tol of the first: a degenerate curve
/// (OpenCASCADE's at a sphere's pole or a cone's apex), which says nothing of a sweep.
bool degenerate(const std::vector<Vec3>& samples, double tol);
/// Bounding box of an entity as (low corner, high corner).
std::pair<Vec3, Vec3> entity_box(int dim, int tag);
/// Tags of the boundary entities of (dim, tag), unsigned, in Gmsh's order.
std::vector<int> boundary_tags(int dim, int tag);
/// Points of face f at a 5 x 5 grid inside its parametrisation's box (none when it has no
/// finite one; a plane's box may reach outside the face).
std::vector<Vec3> face_samples(int f);

/// A face of the solid: its curves and, when it is planar, its unit normal.
struct FaceInfo {
  int tag = 0;              ///< CAD surface tag
  std::vector<int> curves;  ///< its boundary curves
  bool planar = false;      ///< every sample lies in one plane (within the tolerance)
  Vec3 normal;              ///< unit normal of that plane (sign arbitrary) when planar
  Vec3 point;               ///< a point of the plane (the samples' mean) when planar
  Vec3 lo, hi;              ///< bounding box
};
/// Whether face f is planar: its boundary samples and a grid of points of its parametrisation
/// all lie within `tol` of the plane through their mean, normal along the least spread.
FaceInfo face_info(int f, double tol);
/// Unit vector.
Vec3 unit(Vec3 v);
/// The step of Gmsh's 1-D mesh (it must exist) on `curves`: their length over their segments;
/// 0 when they have none.
double mesh_step(const std::vector<int>& curves);
/// Whether every face is planar (face_info within tol) and faces along one of three orthogonal
/// axes: a polycube.
bool polycube(const std::vector<int>& faces, double tol);
/// Open `path` in the session and return its volumes; a file Gmsh cannot read or one without a
/// volume throws InputError naming it.
gmsh::vectorpair open_volumes(const std::string& path);

/// A solid of full revolution (a ring: flanges, grooved tubes, tori) with its profile as the cap,
/// or nothing and `why` (geometry_gmsh_ring.cpp).
std::optional<SweptSolid> full_revolution(const std::string& path, const SizeFunction3& size,
                                          int volume, const std::vector<FaceInfo>& faces,
                                          double tol, std::string& why);

}  // namespace ila::geometry::solid
