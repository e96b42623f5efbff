#pragma once
// Exact ray casts and disc overlap tests against circles, segments and simple polygons.
// Ray casts return the distance along a unit direction to the first surface point, or +infinity.
// A ray that starts inside a circle or polygon hits at distance 0 (the sensor is inside an
// obstacle).
#include <limits>
#include <vector>

#include "sacnav/geom/vec2.hpp"

namespace sacnav {

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

struct Circle {
  Vec2 center;
  double radius{0.0};  ///< metres, > 0
};

/// A simple polygon (no self-intersections), either winding, at least 3 vertices.
struct Polygon {
  std::vector<Vec2> points;
};

/// Corners of a box of `width` (along its local x) and `height` centred at `center`, rotated by
/// `yaw` radians, counter-clockwise.
Polygon box_polygon(Vec2 center, double width, double height, double yaw);

/// Distance along the unit direction `dir` from `origin` to circle `c`; 0 if origin is inside.
double ray_circle(Vec2 origin, Vec2 dir, const Circle& c);
/// Distance along unit `dir` from `origin` to segment [a, b]. A ray parallel to the segment and
/// on its line hits the nearer endpoint ahead; parallel and off the line never hits.
double ray_segment(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b);
/// Ray against a polygon: 0 if origin is inside or on the boundary, else the first edge hit.
double ray_polygon(Vec2 origin, Vec2 dir, const Polygon& polygon);
/// Distance along unit `dir` from `origin` (inside the box) to the border of the axis-aligned box
/// [-half_width, half_width] x [-half_height, half_height]; 0 if origin is outside.
double ray_arena(Vec2 origin, Vec2 dir, double half_width, double half_height);

bool point_in_polygon(Vec2 p, const Polygon& polygon);
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b);
/// The path of a point that starts at the origin heading +x and moves `length` metres (>= 0) at
/// constant `curvature` (1/m, counter-clockwise positive, 0 straight): a circular arc or a
/// segment, worked out once for many point_arc_distance() calls.
struct Arc {
  Arc(double curvature, double length);
  double curvature;  ///< >= 0 (a clockwise arc is kept mirrored: `mirror`)
  bool mirror;
  int wedge;        ///< 0 straight, 1 sweep <= pi, 2 pi < sweep < 2 pi, 3 a full turn or more
  Vec2 end;         ///< the end point (mirrored)
  Vec2 end_radial;  ///< from the centre to the end, times the curvature (a unit vector)
};
/// Distance from p to the arc or segment itself, both ends included. Exact (the safety shield's
/// arc check); no trigonometry per call.
double point_arc_distance(Vec2 p, const Arc& arc);
inline double point_arc_distance(Vec2 p, double curvature, double length) {
  return point_arc_distance(p, Arc(curvature, length));
}
/// Distance from p to the polygon's boundary (0 on it); independent of inside/outside.
double point_polygon_boundary_distance(Vec2 p, const Polygon& polygon);

/// True if the closed disc (center, radius) touches or overlaps the shape.
bool disc_touches_circle(Vec2 center, double radius, const Circle& c);
bool disc_touches_polygon(Vec2 center, double radius, const Polygon& polygon);

/// Signed area (positive for counter-clockwise winding), square metres.
double signed_area(const Polygon& polygon);
/// True if no two non-adjacent edges intersect and no vertices repeat.
bool is_simple(const Polygon& polygon);

}  // namespace sacnav
