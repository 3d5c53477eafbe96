// Exact geometric predicates for the front (issue: intersection checks with exact orientation).
// orient2d is Shewchuk-style: a floating-point filter with a proven error bound, and an exact
// expansion-arithmetic fallback when the filter cannot decide, so signs are never wrong.
// orient3d (the 3-D front's hex-against-front checks, front3d/overlap.hpp) works the same way.
#pragma once
#include "ila/geometry.hpp"

namespace ila::geom {

/// Sign of the orientation of (a, b, c): +1 counter-clockwise, -1 clockwise, 0 collinear. Exact.
int orient2d(Vec2 a, Vec2 b, Vec2 c);

/// Sign of det[b - a, c - a, d - a]: +1 when d lies on the side the normal of triangle (a, b, c)
/// points to (counter-clockwise seen from d), -1 on the other side, 0 coplanar. Exact.
int orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

/// True when closed segments [p, q] and [r, s] share at least one point. Exact.
bool segments_intersect(Vec2 p, Vec2 q, Vec2 r, Vec2 s);

/// True when the segments cross or touch anywhere other than at a shared endpoint that is
/// the only common point. Endpoints given as equal node positions count as shared. Exact.
bool segments_conflict(Vec2 p, Vec2 q, Vec2 r, Vec2 s);

/// Squared distance from point p to segment [a, b].
double dist2_point_segment(Vec2 p, Vec2 a, Vec2 b);

/// True when p lies strictly inside the convex counter-clockwise quad (a, b, c, d). Exact.
bool strictly_inside_convex_quad(Vec2 p, Vec2 a, Vec2 b, Vec2 c, Vec2 d);

}  // namespace ila::geom
