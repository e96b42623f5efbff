#include "sacnav/geom/shapes.hpp"

#include <algorithm>
#include <cmath>

namespace sacnav {

Polygon box_polygon(Vec2 center, double width, double height, double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double hw = 0.5 * width;
  const double hh = 0.5 * height;
  Polygon polygon;
  polygon.points.reserve(4);
  for (const Vec2 corner : {Vec2{-hw, -hh}, Vec2{hw, -hh}, Vec2{hw, hh}, Vec2{-hw, hh}}) {
    polygon.points.push_back(center + rotate(corner, c, s));
  }
  return polygon;
}

double ray_circle(Vec2 origin, Vec2 dir, const Circle& circle) {
  // Solve |origin + t dir - center|^2 = r^2 for the smallest t >= 0 (dir is unit length).
  const Vec2 m = origin - circle.center;
  const double c = dot(m, m) - circle.radius * circle.radius;
  if (c <= 0.0) return 0.0;  // origin inside or on the circle
  const double b = dot(m, dir);
  if (b >= 0.0) return kNoHit;  // moving away from a circle we are outside of
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return kNoHit;
  return -b - std::sqrt(discriminant);
}

double ray_segment(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const Vec2 w = a - origin;
  const double denominator = cross(dir, e);
  if (denominator == 0.0) {
    // Parallel. On the same line: the nearer endpoint ahead (or 0 if the origin is on it).
    if (cross(w, dir) != 0.0) return kNoHit;
    const double ta = dot(a - origin, dir);
    const double tb = dot(b - origin, dir);
    if (ta < 0.0 && tb < 0.0) return kNoHit;
    if (ta <= 0.0 || tb <= 0.0) return 0.0;  // origin lies on the segment
    return std::min(ta, tb);
  }
  const double t = cross(w, e) / denominator;    // distance along the ray
  const double u = cross(w, dir) / denominator;  // parameter along the segment
  if (t < 0.0 || u < 0.0 || u > 1.0) return kNoHit;
  return t;
}

bool point_in_polygon(Vec2 p, const Polygon& polygon) {
  // Crossing number (even-odd rule); valid for simple polygons of either winding.
  bool inside = false;
  const auto& pts = polygon.points;
  const std::size_t n = pts.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = pts[i];
    const Vec2 b = pts[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double length_sq = dot(e, e);
  double t = length_sq > 0.0 ? dot(p - a, e) / length_sq : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * e));
}

Arc::Arc(double k, double length)
    : curvature(std::abs(k)), mirror(k < 0.0), wedge(0), end{length, 0.0}, end_radial{} {
  if (curvature == 0.0) return;
  const double sweep = curvature * length;
  wedge = sweep >= 2.0 * kPi ? 3 : sweep > kPi ? 2 : 1;
  const double half = std::sin(0.5 * sweep);  // 1 - cos without cancellation
  end = {std::sin(sweep) / curvature, 2.0 * half * half / curvature};
  end_radial = {std::sin(sweep), -std::cos(sweep)};
}

double point_arc_distance(Vec2 p, const Arc& arc) {
  if (arc.wedge == 0) return point_segment_distance(p, {0.0, 0.0}, arc.end);
  if (arc.mirror) p.y = -p.y;  // a clockwise arc as the counter-clockwise one
  // Centre (0, 1/k); q = k (p - centre) and the start's radial direction (0, -1), so nothing
  // cancels as k goes to 0 (the arc of a nearly straight command). Is p's direction from the
  // centre within the arc's sweep? Then |distance to the centre - radius| =
  // |k |p|^2 - 2 y| / (1 + |q|); else the nearer end.
  const double k = arc.curvature;
  const Vec2 q{k * p.x, k * p.y - 1.0};
  const Vec2 start{0.0, -1.0};
  bool within = true;
  if (arc.wedge == 1) {
    within = cross(start, q) >= 0.0 && cross(q, arc.end_radial) >= 0.0;
  } else if (arc.wedge == 2) {  // outside the (convex) rest of the turn
    within = !(cross(arc.end_radial, q) > 0.0 && cross(q, start) > 0.0);
  }
  if (within) {
    return std::abs(k * (p.x * p.x + p.y * p.y) - 2.0 * p.y) / (1.0 + std::sqrt(dot(q, q)));
  }
  const Vec2 e = p - arc.end;
  return std::sqrt(std::min(dot(p, p), dot(e, e)));
}

double point_polygon_boundary_distance(Vec2 p, const Polygon& polygon) {
  double best = kNoHit;
  const auto& pts = polygon.points;
  for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    best = std::min(best, point_segment_distance(p, pts[j], pts[i]));
  }
  return best;
}

double ray_polygon(Vec2 origin, Vec2 dir, const Polygon& polygon) {
  if (point_in_polygon(origin, polygon)) return 0.0;
  double best = kNoHit;
  const auto& pts = polygon.points;
  for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    best = std::min(best, ray_segment(origin, dir, pts[j], pts[i]));
  }
  return best;
}

double ray_arena(Vec2 origin, Vec2 dir, double half_width, double half_height) {
  if (std::abs(origin.x) > half_width || std::abs(origin.y) > half_height) return 0.0;
  double t = kNoHit;
  if (dir.x > 0.0) t = std::min(t, (half_width - origin.x) / dir.x);
  if (dir.x < 0.0) t = std::min(t, (-half_width - origin.x) / dir.x);
  if (dir.y > 0.0) t = std::min(t, (half_height - origin.y) / dir.y);
  if (dir.y < 0.0) t = std::min(t, (-half_height - origin.y) / dir.y);
  return t;
}

bool disc_touches_circle(Vec2 center, double radius, const Circle& circle) {
  const Vec2 d = center - circle.center;
  const double reach = radius + circle.radius;
  return dot(d, d) <= reach * reach;
}

bool disc_touches_polygon(Vec2 center, double radius, const Polygon& polygon) {
  if (point_in_polygon(center, polygon)) return true;
  return point_polygon_boundary_distance(center, polygon) <= radius;
}

double signed_area(const Polygon& polygon) {
  double twice = 0.0;
  const auto& pts = polygon.points;
  for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    twice += cross(pts[j], pts[i]);
  }
  return 0.5 * twice;
}

namespace {
int orientation(Vec2 a, Vec2 b, Vec2 c) {
  const double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}
bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
bool segments_intersect(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) {
  const int o1 = orientation(p1, p2, q1);
  const int o2 = orientation(p1, p2, q2);
  const int o3 = orientation(q1, q2, p1);
  const int o4 = orientation(q1, q2, p2);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(p1, p2, q1)) return true;
  if (o2 == 0 && on_segment(p1, p2, q2)) return true;
  if (o3 == 0 && on_segment(q1, q2, p1)) return true;
  if (o4 == 0 && on_segment(q1, q2, p2)) return true;
  return false;
}
}  // namespace

bool is_simple(const Polygon& polygon) {
  const auto& pts = polygon.points;
  const std::size_t n = pts.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (pts[i].x == pts[j].x && pts[i].y == pts[j].y) return false;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a1 = pts[i];
    const Vec2 a2 = pts[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segments_intersect(a1, a2, pts[j], pts[(j + 1) % n])) return false;
    }
  }
  return std::abs(signed_area(polygon)) > 0.0;
}

}  // namespace sacnav
