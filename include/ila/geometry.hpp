// Small value types for points and vectors shared by 2-D and 3-D code (paper section 5: only the
// node depends on the dimension; segments, quads and hexes are index tuples over nodes).
#pragma once
#include <cmath>

namespace ila {

/// A point or vector in the plane.
struct Vec2 {
  double x = 0;  ///< first coordinate
  double y = 0;  ///< second coordinate
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2 a, Vec2 b) = default;
};
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
/// z-component of the 3-D cross product: > 0 when b is counter-clockwise from a.
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
/// Euclidean length. sqrt rather than std::hypot: hypot guards against overflow that mesh
/// coordinates never reach, and cost a fifth of a meshing run (perf, docs/benchmarks.md).
inline double norm(Vec2 a) {
  return std::sqrt(a.x * a.x + a.y * a.y);
}
/// a rotated by +90 degrees.
inline Vec2 perp(Vec2 a) {
  return {-a.y, a.x};
}

/// A point or vector in space.
struct Vec3 {
  double x = 0;  ///< first coordinate
  double y = 0;  ///< second coordinate
  double z = 0;  ///< third coordinate
  friend Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
  friend Vec3 operator*(Vec3 a, double s) { return {s * a.x, s * a.y, s * a.z}; }
  friend bool operator==(Vec3 a, Vec3 b) = default;
};
inline double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(Vec3 a) {
  return std::sqrt(dot(a, a));
}
inline Vec2 xy(Vec3 a) {
  return {a.x, a.y};
}
inline Vec3 lift(Vec2 a, double z = 0) {
  return {a.x, a.y, z};
}

}  // namespace ila
