#pragma once
// Internal to src/sim: the per-shape tests of moving obstacles (a circle, or a box at a pose),
// shared by the scene queries (scenario.cpp) and the step and scan (sim.cpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "sacnav/sim/scenario.hpp"

namespace sacnav::movers {

/// True if the disc (p, radius) touches mover `m` at `pose`.
inline bool disc_touches(const MoverGeometry& m, Pose2 pose, Vec2 p, double radius) {
  const double dx = p.x - pose.x, dy = p.y - pose.y;
  const double d2 = dx * dx + dy * dy;
  if (!m.box) {
    const double reach = radius + m.radius;
    return d2 <= reach * reach;
  }
  const double reach = radius + m.bound;
  if (d2 > reach * reach) return false;
  const bool turning = m.type == Motion::Type::kRotate;
  const double c = turning ? std::cos(pose.yaw) : m.start_cos;
  const double s = turning ? std::sin(pose.yaw) : m.start_sin;
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;  // p in the box frame
  const double qx = std::max(std::abs(lx) - m.half_x, 0.0);
  const double qy = std::max(std::abs(ly) - m.half_y, 0.0);
  return qx * qx + qy * qy <= radius * radius;
}

/// Distance from p to the surface of mover `m` at `pose`; 0 inside. Metres.
inline double distance(const MoverGeometry& m, Pose2 pose, Vec2 p) {
  const double dx = p.x - pose.x, dy = p.y - pose.y;
  if (!m.box) return std::max(std::sqrt(dx * dx + dy * dy) - m.radius, 0.0);
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double qx = std::max(std::abs(lx) - m.half_x, 0.0);
  const double qy = std::max(std::abs(ly) - m.half_y, 0.0);
  return std::sqrt(qx * qx + qy * qy);
}

/// Box frame of a pose: cosine and sine of its yaw.
struct Frame {
  double c, s;
};

/// True if the point (ox, oy) is inside (or on) mover `m` at `pose`; `frame` is the pose's.
inline bool contains(const MoverGeometry& m, Pose2 pose, Frame frame, double ox, double oy) {
  const double dx = ox - pose.x, dy = oy - pose.y;
  if (!m.box) return dx * dx + dy * dy <= m.radius * m.radius;
  const double lx = frame.c * dx + frame.s * dy, ly = -frame.s * dx + frame.c * dy;
  return std::abs(lx) <= m.half_x && std::abs(ly) <= m.half_y;
}

/// Distance along the unit (dx, dy) from (ox, oy), outside the shape, to mover `m` at `pose`;
/// +infinity when the ray misses. Circle: the quadratic; box: slabs in the box frame.
inline double ray(const MoverGeometry& m, Pose2 pose, Frame frame, double ox, double oy, double dx,
                  double dy) {
  constexpr double kMiss = std::numeric_limits<double>::infinity();
  const double mx = ox - pose.x, my = oy - pose.y;
  if (!m.box) {
    const double b = mx * dx + my * dy;
    if (b >= 0.0) return kMiss;
    const double disc = b * b - (mx * mx + my * my - m.radius * m.radius);
    if (disc < 0.0) return kMiss;
    return -b - std::sqrt(disc);
  }
  const double lx = frame.c * mx + frame.s * my, ly = -frame.s * mx + frame.c * my;
  const double ux = frame.c * dx + frame.s * dy, uy = -frame.s * dx + frame.c * dy;
  double enter = 0.0, leave = kMiss;
  for (int axis = 0; axis < 2; ++axis) {
    const double o = axis == 0 ? lx : ly;
    const double u = axis == 0 ? ux : uy;
    const double h = axis == 0 ? m.half_x : m.half_y;
    if (u == 0.0) {
      if (std::abs(o) > h) return kMiss;
      continue;
    }
    double t0 = (-h - o) / u, t1 = (h - o) / u;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  return enter <= leave ? enter : kMiss;
}

inline bool active(const MoverGeometry& m, double time) {
  return m.appear <= time && time < m.vanish;
}

}  // namespace sacnav::movers
