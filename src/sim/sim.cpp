#include "sacnav/sim/sim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/movers.hpp"

namespace sacnav {

Pose2 integrate_arc(Pose2 pose, double v, double omega, double dt) {
  const double dtheta = omega * dt;
  Pose2 next = pose;
  if (std::abs(dtheta) < 1e-9) {
    // Straight line (second-order term keeps the limit exact to ~1e-18).
    const double heading = pose.yaw + 0.5 * dtheta;
    next.x += v * dt * std::cos(heading);
    next.y += v * dt * std::sin(heading);
  } else {
    const double radius = v / omega;
    const double yaw1 = pose.yaw + dtheta;
    next.x += radius * (std::sin(yaw1) - std::sin(pose.yaw));
    next.y -= radius * (std::cos(yaw1) - std::cos(pose.yaw));
  }
  next.yaw = wrap_angle(pose.yaw + dtheta);
  return next;
}

Action clamp_action(const RobotConfig& robot, Action action, double v_prev, double omega_prev,
                    double dt) {
  if (!std::isfinite(action.v) || !std::isfinite(action.omega)) {
    throw NumericalError("non-finite action (omega=" + std::to_string(action.omega) +
                         ", v=" + std::to_string(action.v) + ")");
  }
  double v = std::clamp(action.v, robot.v_min, robot.v_max);
  double omega = std::clamp(action.omega, robot.omega_min, robot.omega_max);
  if (robot.max_linear_accel > 0.0) {
    const double dv = robot.max_linear_accel * dt;
    v = std::clamp(v, v_prev - dv, v_prev + dv);
  }
  if (robot.max_angular_accel > 0.0) {
    const double dw = robot.max_angular_accel * dt;
    omega = std::clamp(omega, omega_prev - dw, omega_prev + dw);
  }
  return {omega, v};
}

namespace {

/// Walks the grid cells a ray from (ox, oy) along the unit (dx, dy) crosses, nearest first
/// (Amanatides & Woo), calling visit(cell) for each until the current best reading `best()` lies
/// before the next cell's entry. A shape whose hit is nearer than the best lies in a visited cell
/// (cell boxes are padded), so the best over the visited shapes is the best over all of them.
template <class Visit, class Best>
void walk_cells(const SceneGeometry::Grid& grid, double ox, double oy, double dx, double dy,
                Visit&& visit, Best&& best) {
  int i = grid.cell_i(ox), j = grid.cell_j(oy);
  const double h = grid.cell_size;
  const double inf = std::numeric_limits<double>::infinity();
  const int step_i = dx > 0.0 ? 1 : -1;
  const int step_j = dy > 0.0 ? 1 : -1;
  double next_x = inf, next_y = inf;  // ray distance to the next vertical / horizontal border
  if (dx != 0.0) next_x = (grid.origin_x + (i + (dx > 0.0 ? 1 : 0)) * h - ox) / dx;
  if (dy != 0.0) next_y = (grid.origin_y + (j + (dy > 0.0 ? 1 : 0)) * h - oy) / dy;
  const double delta_x = dx != 0.0 ? h / std::abs(dx) : inf;
  const double delta_y = dy != 0.0 ? h / std::abs(dy) : inf;
  while (true) {
    visit(static_cast<std::size_t>(j) * grid.cells_x + i);
    const double exit = std::min(next_x, next_y);
    // Stop when the next cell starts beyond the best reading (a margin far above rounding).
    if (exit > best() + 1e-9) return;
    if (next_x < next_y) {
      i += step_i;
      next_x += delta_x;
      if (i < 0 || i >= grid.cells_x) return;
    } else {
      j += step_j;
      next_y += delta_y;
      if (j < 0 || j >= grid.cells_y) return;
    }
  }
}

}  // namespace

namespace {

/// Lowers `best` to the first hit of the ray on a moving obstacle active at `time`.
void cast_ray_movers(const Scenario& scenario, Vec2 origin, Vec2 dir, double time,
                     const Pose2* mover_poses, double& best) {
  const auto& list = scenario.geometry.movers;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const MoverGeometry& m = list[k];
    if (!movers::active(m, time)) continue;
    const Pose2 pose = mover_poses != nullptr ? mover_poses[k] : mover_pose_at(scenario, k, time);
    const movers::Frame frame{std::cos(pose.yaw), std::sin(pose.yaw)};
    if (movers::contains(m, pose, frame, origin.x, origin.y)) {
      best = std::min(best, 0.0);
      continue;
    }
    best = std::min(best, movers::ray(m, pose, frame, origin.x, origin.y, dir.x, dir.y));
  }
}

double cast_ray_static(const Scenario& scenario, Vec2 origin, Vec2 dir, double time,
                       double max_range) {
  double best =
      std::min(max_range, ray_arena(origin, dir, scenario.half_width(), scenario.half_height()));
  const SceneGeometry& g = scenario.geometry;
  if (g.grid.empty()) {
    for (const Obstacle& o : scenario.obstacles) {
      if (!o.active_at(time) || o.moving()) continue;
      const double t = o.kind == Obstacle::Kind::kCircle ? ray_circle(origin, dir, o.circle)
                                                         : ray_polygon(origin, dir, o.polygon);
      best = std::min(best, t);
    }
    return best;
  }
  if (!(best > 0.0)) return best;  // outside the arena (or max_range <= 0): nothing is nearer
  const SceneGeometry::Grid& grid = g.grid;
  auto visit = [&](std::size_t c) {
    for (int n = grid.circle_start[c]; n < grid.circle_start[c + 1]; ++n) {
      const Obstacle& o = scenario.obstacles[g.circle_obstacle[grid.circle_items[n]]];
      if (o.active_at(time)) best = std::min(best, ray_circle(origin, dir, o.circle));
    }
    for (int n = grid.polygon_start[c]; n < grid.polygon_start[c + 1]; ++n) {
      const Obstacle& o = scenario.obstacles[g.polygons[grid.polygon_items[n]].obstacle];
      if (o.active_at(time)) best = std::min(best, ray_polygon(origin, dir, o.polygon));
    }
  };
  walk_cells(grid, origin.x, origin.y, dir.x, dir.y, visit, [&] { return best; });
  return best;
}

}  // namespace

double cast_ray(const Scenario& scenario, Vec2 origin, Vec2 dir, double time, double max_range,
                const Pose2* mover_poses) {
  double best = cast_ray_static(scenario, origin, dir, time, max_range);
  if (!scenario.geometry.movers.empty() && best > 0.0) {
    cast_ray_movers(scenario, origin, dir, time, mover_poses, best);
  }
  return best;
}

namespace {

// The scan's per-shape terms. Each reading is the minimum over the shapes of a value that depends
// only on the sensor, the beam and the shape, so the brute-force search and the grid (which visits
// a subset, in another order, some shapes twice) give bit-for-bit the same readings.

/// Circle k against beam (dx, dy) from (ox, oy), sensor outside the circle: lowers `reading`.
/// The beam-independent terms are recomputed per beam (cheap; keeps the value a pure function).
inline void beam_circle(const SceneGeometry& g, std::size_t k, double ox, double oy, double dx,
                        double dy, double range_max, double& reading) {
  const double mx = ox - g.circle_x[k];
  const double my = oy - g.circle_y[k];
  const double b = mx * dx + my * dy;
  if (b >= 0.0) return;  // pointing away
  const double c = mx * mx + my * my - g.circle_r[k] * g.circle_r[k];
  const double disc = b * b - c;
  if (disc < 0.0) return;
  const double rim = std::sqrt(mx * mx + my * my) - g.circle_r[k];
  if (rim >= range_max) return;  // beyond the sensor's reach
  reading = std::min(reading, -b - std::sqrt(disc));
}

/// Edge k (counter-clockwise) against a beam: lowers `reading`. A ray from outside first enters
/// a polygon through an edge that faces the sensor, so edges facing away (cross(w, e) >= 0) are
/// skipped. t = cross(w, e) / cross(d, e), u = cross(w, d) / cross(d, e) in [0, 1].
inline void beam_edge(const SceneGeometry& g, std::size_t k, double ox, double oy, double dx,
                      double dy, double& reading) {
  const double ex = g.edge_bx[k] - g.edge_ax[k];
  const double ey = g.edge_by[k] - g.edge_ay[k];
  const double wx = g.edge_ax[k] - ox;
  const double wy = g.edge_ay[k] - oy;
  const double t_numerator = -(wx * ey - wy * ex);
  if (t_numerator <= 0.0) return;
  // Front-facing: a hit needs cross(d, e) < 0; signs flipped so the tests read positive.
  const double denominator = dy * ex - dx * ey;
  const double u_numerator = wy * dx - wx * dy;
  if (denominator > 0.0 && u_numerator >= 0.0 && u_numerator <= denominator) {
    reading = std::min(reading, t_numerator / denominator);
  }
}

bool active(bool check_time, double appear, double vanish, double time) {
  return !check_time || (appear <= time && time < vanish);
}

/// True if the sensor at (ox, oy) is inside polygon p (crossing number).
bool inside_polygon(const SceneGeometry& g, const SceneGeometry::PolygonRef& p, double ox,
                    double oy) {
  if (ox < p.min_x || ox > p.max_x || oy < p.min_y || oy > p.max_y) return false;
  bool inside = false;
  for (int e = p.first_edge; e < p.first_edge + p.edge_count; ++e) {
    const double ay = g.edge_ay[e], by = g.edge_by[e];
    if ((ay > oy) != (by > oy)) {
      const double x_cross = g.edge_ax[e] + (oy - ay) * (g.edge_bx[e] - g.edge_ax[e]) / (by - ay);
      if (ox < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool inside_circle(const SceneGeometry& g, std::size_t k, double ox, double oy) {
  const double mx = ox - g.circle_x[k];
  const double my = oy - g.circle_y[k];
  return mx * mx + my * my - g.circle_r[k] * g.circle_r[k] <= 0.0;
}

/// Readings for `n` beams with world-frame unit directions (dx[i], dy[i]) from (ox, oy).
void scan_block(const Scenario& scenario, double ox, double oy, double time, const double* dx,
                const double* dy, int n, double* out) {
  const SceneGeometry& g = scenario.geometry;
  const double range_max = scenario.lidar.range_max;
  const bool check_time = g.has_temporary;

  // Walls: distance to the arena border along each beam; 0 everywhere if outside the arena.
  const double hw = scenario.half_width();
  const double hh = scenario.half_height();
  if (std::abs(ox) > hw || std::abs(oy) > hh) {
    for (int i = 0; i < n; ++i) out[i] = 0.0;
    return;
  }
  for (int i = 0; i < n; ++i) {
    double t = range_max;
    if (dx[i] > 0.0) t = std::min(t, (hw - ox) / dx[i]);
    if (dx[i] < 0.0) t = std::min(t, (-hw - ox) / dx[i]);
    if (dy[i] > 0.0) t = std::min(t, (hh - oy) / dy[i]);
    if (dy[i] < 0.0) t = std::min(t, (-hh - oy) / dy[i]);
    out[i] = t;
  }

  const SceneGeometry::Grid& grid = g.grid;
  if (grid.empty()) {
    // Brute force. Sensor inside a circle or a polygon: every reading is 0.
    for (std::size_t k = 0; k < g.circle_x.size(); ++k) {
      if (active(check_time, g.circle_appear[k], g.circle_vanish[k], time) &&
          inside_circle(g, k, ox, oy)) {
        for (int i = 0; i < n; ++i) out[i] = 0.0;
        return;
      }
    }
    for (const auto& p : g.polygons) {
      if (active(check_time, p.appear, p.vanish, time) && inside_polygon(g, p, ox, oy)) {
        for (int i = 0; i < n; ++i) out[i] = 0.0;
        return;
      }
    }
    for (std::size_t k = 0; k < g.circle_x.size(); ++k) {
      if (!active(check_time, g.circle_appear[k], g.circle_vanish[k], time)) continue;
      for (int i = 0; i < n; ++i) beam_circle(g, k, ox, oy, dx[i], dy[i], range_max, out[i]);
    }
    for (std::size_t k = 0; k < g.edge_ax.size(); ++k) {
      if (!active(check_time, g.edge_appear[k], g.edge_vanish[k], time)) continue;
      for (int i = 0; i < n; ++i) beam_edge(g, k, ox, oy, dx[i], dy[i], out[i]);
    }
    return;
  }

  // Broad phase. Inside tests over the shapes listed in the sensor's cell (a shape containing
  // the sensor has the sensor in its box), then one grid walk per beam.
  const std::size_t home =
      static_cast<std::size_t>(grid.cell_j(oy)) * grid.cells_x + grid.cell_i(ox);
  for (int m = grid.circle_start[home]; m < grid.circle_start[home + 1]; ++m) {
    const auto k = static_cast<std::size_t>(grid.circle_items[m]);
    if (active(check_time, g.circle_appear[k], g.circle_vanish[k], time) &&
        inside_circle(g, k, ox, oy)) {
      for (int i = 0; i < n; ++i) out[i] = 0.0;
      return;
    }
  }
  for (int m = grid.polygon_start[home]; m < grid.polygon_start[home + 1]; ++m) {
    const auto& p = g.polygons[static_cast<std::size_t>(grid.polygon_items[m])];
    if (active(check_time, p.appear, p.vanish, time) && inside_polygon(g, p, ox, oy)) {
      for (int i = 0; i < n; ++i) out[i] = 0.0;
      return;
    }
  }
  for (int i = 0; i < n; ++i) {
    double& reading = out[i];
    const double bx = dx[i], by = dy[i];
    auto visit = [&](std::size_t c) {
      for (int m = grid.circle_start[c]; m < grid.circle_start[c + 1]; ++m) {
        const auto k = static_cast<std::size_t>(grid.circle_items[m]);
        if (active(check_time, g.circle_appear[k], g.circle_vanish[k], time)) {
          beam_circle(g, k, ox, oy, bx, by, range_max, reading);
        }
      }
      for (int m = grid.edge_start[c]; m < grid.edge_start[c + 1]; ++m) {
        const auto k = static_cast<std::size_t>(grid.edge_items[m]);
        if (active(check_time, g.edge_appear[k], g.edge_vanish[k], time)) {
          beam_edge(g, k, ox, oy, bx, by, reading);
        }
      }
    };
    walk_cells(grid, ox, oy, bx, by, visit, [&] { return reading; });
  }
}

}  // namespace

namespace {

/// Gaussian range noise (lidar.noise_stddev), readings clipped to [0, range_max].
void add_noise(const Scenario& scenario, double* out, int beams, Rng& rng) {
  if (scenario.lidar.noise_stddev > 0.0) {
    const double sigma = scenario.lidar.noise_stddev;
    const double range_max = scenario.lidar.range_max;
    for (int i = 0; i < beams; ++i) {
      out[i] = std::clamp(out[i] + sigma * rng.normal(), 0.0, range_max);
    }
  }
}

/// Lowers the `n` readings of a block to the moving obstacles' hits; returns the smallest reading
/// on a moving obstacle (+infinity if none lowered a reading). Each mover is skipped when its
/// bounding disc lies beyond every reading of the block.
double scan_block_movers(const Scenario& scenario, double ox, double oy, double time,
                         const Pose2* poses, const double* dx, const double* dy, int n,
                         double* out) {
  const auto& list = scenario.geometry.movers;
  double farthest = 0.0;
  for (int i = 0; i < n; ++i) farthest = std::max(farthest, out[i]);
  double nearest_moving = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < list.size(); ++k) {
    const MoverGeometry& m = list[k];
    if (!movers::active(m, time)) continue;
    const Pose2 pose = poses[k];
    const double cx = pose.x - ox, cy = pose.y - oy;
    const double reach = farthest + m.bound;
    if (cx * cx + cy * cy >= reach * reach) continue;
    movers::Frame frame{1.0, 0.0};
    if (m.box) {
      frame = m.type == Motion::Type::kRotate
                  ? movers::Frame{std::cos(pose.yaw), std::sin(pose.yaw)}
                  : movers::Frame{m.start_cos, m.start_sin};
    }
    if (movers::contains(m, pose, frame, ox, oy)) {
      // Sensor inside a moving obstacle: every reading is 0, as inside a static one.
      for (int i = 0; i < n; ++i) out[i] = 0.0;
      return 0.0;
    }
    const double bound2 = m.bound * m.bound;
    const double d2 = cx * cx + cy * cy;
    for (int i = 0; i < n; ++i) {
      // The beam misses the shape's bounding disc: pointing away, or passing beside it.
      const double along = cx * dx[i] + cy * dy[i];
      if (d2 > bound2 && (along <= 0.0 || d2 - along * along > bound2)) continue;
      const double t = movers::ray(m, pose, frame, ox, oy, dx[i], dy[i]);
      if (t < out[i]) {
        out[i] = t;
        nearest_moving = std::min(nearest_moving, t);
      }
    }
  }
  return nearest_moving;
}

/// The scan with the moving obstacles at `poses` (nullptr: scripted poses at `time`).
bool scan_at(const Scenario& scenario, Pose2 pose, double time, double* out, Rng& rng,
             const Pose2* poses) {
  const SceneGeometry& g = scenario.geometry;
  const int beams = static_cast<int>(g.beam_cos.size());
  const double cy = std::cos(pose.yaw);
  const double sy = std::sin(pose.yaw);
  // Scripted poses on the stack in blocks when none are given (no allocation).
  constexpr int kMoverBlock = 64;
  Pose2 scripted[kMoverBlock];
  const bool with_movers = !g.movers.empty();
  if (with_movers && poses == nullptr && g.movers.size() > kMoverBlock) {
    // Many movers and no poses: ray by ray (rare; sense and tests).
    for (int i = 0; i < beams; ++i) {
      const Vec2 d{cy * g.beam_cos[i] - sy * g.beam_sin[i],
                   sy * g.beam_cos[i] + cy * g.beam_sin[i]};
      out[i] = cast_ray(scenario, {pose.x, pose.y}, d, time, scenario.lidar.range_max);
    }
  } else {
    if (with_movers && poses == nullptr) {
      for (std::size_t k = 0; k < g.movers.size(); ++k)
        scripted[k] = mover_pose_at(scenario, k, time);
      poses = scripted;
    }
    // Beams in blocks with their world directions on the stack: no allocation for any beam count.
    constexpr int kBlock = 128;
    double dx[kBlock], dy[kBlock];
    double nearest_static = std::numeric_limits<double>::infinity();
    double nearest_moving = std::numeric_limits<double>::infinity();
    for (int first = 0; first < beams; first += kBlock) {
      const int n = std::min(kBlock, beams - first);
      for (int i = 0; i < n; ++i) {
        dx[i] = cy * g.beam_cos[first + i] - sy * g.beam_sin[first + i];
        dy[i] = sy * g.beam_cos[first + i] + cy * g.beam_sin[first + i];
      }
      scan_block(scenario, pose.x, pose.y, time, dx, dy, n, out + first);
      if (!with_movers) continue;
      for (int i = 0; i < n; ++i) nearest_static = std::min(nearest_static, out[first + i]);
      nearest_moving = std::min(nearest_moving, scan_block_movers(scenario, pose.x, pose.y, time,
                                                                  poses, dx, dy, n, out + first));
    }
    if (with_movers) {
      add_noise(scenario, out, beams, rng);
      return nearest_moving <= nearest_static;
    }
  }
  add_noise(scenario, out, beams, rng);
  return false;
}

}  // namespace

bool scan(const Scenario& scenario, Pose2 pose, double time, double* out, Rng& rng,
          const Pose2* mover_poses) {
  return scan_at(scenario, pose, time, out, rng, mover_poses);
}

namespace {

/// New speed and turn rate of a random walk, drawn from the episode's walk generator.
void draw_walk(const Motion& motion, double dt, RandomWalkState& walk, Rng& rng) {
  walk.speed = rng.uniform(motion.speed_min, motion.speed_max);
  const double turn = rng.uniform(motion.turn_rate_min, motion.turn_rate_max) * dt;
  walk.turn_cos = std::cos(turn);
  walk.turn_sin = std::sin(turn);
}

/// Pose of mover k at `tau` seconds into the step that starts at state.time: scripted motions
/// exactly, a random walk along its straight leg (bouncing in its region).
Pose2 pose_in_step(const Scenario& scenario, const SimState& state, std::size_t k, double tau) {
  const MoverGeometry& m = scenario.geometry.movers[k];
  if (m.type != Motion::Type::kRandomWalk) return mover_pose_at(scenario, k, state.time + tau);
  const RandomWalkState& walk = state.walks[k];
  const Pose2 from = state.obstacle_poses[k];
  const double travel = walk.speed * tau;
  bool reversed = false;
  return {bounce_into(from.x + travel * walk.heading_x, m.centre_min.x, m.centre_max.x, reversed),
          bounce_into(from.y + travel * walk.heading_y, m.centre_min.y, m.centre_max.y, reversed),
          from.yaw};
}

/// Moves every obstacle from state.time to state.time + dt (state.time itself is not changed):
/// scripted poses at the new time; a random walk along its leg, reflected at its region's border,
/// then turned, with a new speed and turn rate every change_interval.
void move_obstacles(const Scenario& scenario, SimState& state, double dt) {
  const auto& list = scenario.geometry.movers;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const MoverGeometry& m = list[k];
    if (m.type != Motion::Type::kRandomWalk) {
      state.obstacle_poses[k] = mover_pose_at(scenario, k, state.time + dt);
      continue;
    }
    RandomWalkState& walk = state.walks[k];
    Pose2& pose = state.obstacle_poses[k];
    bool flip_x = false, flip_y = false;
    pose.x = bounce_into(pose.x + walk.speed * dt * walk.heading_x, m.centre_min.x, m.centre_max.x,
                         flip_x);
    pose.y = bounce_into(pose.y + walk.speed * dt * walk.heading_y, m.centre_min.y, m.centre_max.y,
                         flip_y);
    // Reflected at the border, then turned (the direction kept a unit vector).
    const double cx = flip_x ? -walk.heading_x : walk.heading_x;
    const double cy = flip_y ? -walk.heading_y : walk.heading_y;
    const double hx = walk.turn_cos * cx - walk.turn_sin * cy;
    const double hy = walk.turn_sin * cx + walk.turn_cos * cy;
    const double unit = 1.0 / std::sqrt(hx * hx + hy * hy);
    walk.heading_x = hx * unit;
    walk.heading_y = hy * unit;
    walk.next_change -= dt;
    if (walk.next_change <= 1e-9) {
      const Motion& motion = scenario.obstacles[static_cast<std::size_t>(m.obstacle)].motion;
      draw_walk(motion, dt, walk, state.walk_rng);
      walk.next_change += motion.change_interval;
    }
  }
}

/// Earliest time in (0, horizon] (seconds into the step) at which the robot, moving from `start`
/// with (v, omega), touches a moving obstacle; +infinity if none. A mover that cannot come within
/// reach during the step is skipped; the others are checked at n equal sub-steps with n such that
/// the two approach each other by at most kMovingSubstepTravel between checks.
double first_moving_contact(const Scenario& scenario, const SimState& state, Pose2 start, Action a,
                            double dt, double horizon) {
  const auto& list = scenario.geometry.movers;
  const double radius = scenario.robot.radius;
  const double robot_travel = std::abs(a.v) * dt;
  double earliest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < list.size(); ++k) {
    const MoverGeometry& m = list[k];
    const double travel = robot_travel + m.speed_bound * dt;
    const Pose2 at = state.obstacle_poses[k];
    const double reach = travel + radius + m.bound;
    const double dx = start.x - at.x, dy = start.y - at.y;
    if (dx * dx + dy * dy > reach * reach) continue;  // cannot touch within the step
    const int n = std::max(1, static_cast<int>(std::ceil(travel / kMovingSubstepTravel)));
    for (int j = 1; j <= n; ++j) {
      const double tau = dt * j / n;
      if (tau > horizon + 1e-12 || tau >= earliest) break;
      if (!movers::active(m, state.time + tau)) continue;
      const Pose2 robot = integrate_arc(start, a.v, a.omega, tau);
      if (movers::disc_touches(m, pose_in_step(scenario, state, k, tau), {robot.x, robot.y},
                               radius)) {
        earliest = tau;
        break;
      }
    }
  }
  return earliest;
}

}  // namespace

void reset_state(const Scenario& scenario, SimState& state, Pose2 pose, Rng& rng) {
  state.pose = pose;
  state.pose.yaw = wrap_angle(pose.yaw);
  state.v = 0.0;
  state.omega = 0.0;
  state.time = 0.0;
  state.steps = 0;
  state.ranges.assign(scenario.geometry.beam_cos.size(), 0.0);
  // Moving obstacles at their t = 0 poses; random walks draw from a generator of their own,
  // seeded from the episode's (static scenes draw nothing: their streams are unchanged).
  const auto& list = scenario.geometry.movers;
  state.obstacle_poses.resize(list.size());
  state.walks.assign(list.size(), RandomWalkState{});
  for (std::size_t k = 0; k < list.size(); ++k) state.obstacle_poses[k] = list[k].start;
  if (scenario.geometry.has_random_walk) {
    state.walk_rng.reseed(rng.next_u64());
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (list[k].type != Motion::Type::kRandomWalk) continue;
      const Motion& motion = scenario.obstacles[static_cast<std::size_t>(list[k].obstacle)].motion;
      const double heading = state.walk_rng.uniform(-kPi, kPi);
      state.walks[k].heading_x = std::cos(heading);
      state.walks[k].heading_y = std::sin(heading);
      draw_walk(motion, scenario.sim.dt, state.walks[k], state.walk_rng);
      state.walks[k].next_change = motion.change_interval;
    }
  }
  const Vec2 p{pose.x, pose.y};
  const double radius = scenario.robot.radius;
  state.collided = disc_in_static_collision(scenario, p, radius, state.time);
  state.collided_moving =
      !state.collided && !list.empty() &&
      disc_hits_moving(scenario, p, radius, state.time, state.obstacle_poses.data());
  state.collided = state.collided || state.collided_moving;
  state.nearest_moving = scan(scenario, state.pose, state.time, state.ranges.data(), rng,
                              list.empty() ? nullptr : state.obstacle_poses.data());
}

void step(const Scenario& scenario, SimState& state, Action action, Rng& rng) {
  const double dt = scenario.sim.dt;
  const Action a = clamp_action(scenario.robot, action, state.v, state.omega, dt);
  const Pose2 start = state.pose;
  // Static obstacles: sub-steps so the robot moves at most half its radius between collision
  // checks: a disc cannot pass through any obstacle without one check seeing contact.
  const double travel = std::abs(a.v) * dt;
  const int substeps =
      std::max(1, static_cast<int>(std::ceil(travel / (0.5 * scenario.robot.radius))));
  const double h = dt / substeps;
  bool collided = false;
  int contact_substep = substeps;
  for (int k = 1; k <= substeps && !collided; ++k) {
    state.pose = integrate_arc(state.pose, a.v, a.omega, h);
    const double t = state.time + k * h;
    collided =
        disc_in_static_collision(scenario, {state.pose.x, state.pose.y}, scenario.robot.radius, t);
    if (collided) contact_substep = k;
  }
  // Moving obstacles: their motion and the robot's over the step, up to a static contact; the
  // robot stops where it first touches either.
  bool collided_moving = false;
  const bool with_movers = !scenario.geometry.movers.empty();
  if (with_movers) {
    const double horizon = contact_substep * h;
    const double contact = first_moving_contact(scenario, state, start, a, dt, horizon);
    if (contact <= horizon) {
      collided = true;
      collided_moving = true;
      state.pose = integrate_arc(start, a.v, a.omega, contact);
    }
    move_obstacles(scenario, state, dt);
  }
  state.v = a.v;
  state.omega = a.omega;
  state.time += dt;
  state.steps += 1;
  state.collided = collided;
  state.collided_moving = collided_moving;
  state.nearest_moving = scan(scenario, state.pose, state.time, state.ranges.data(), rng,
                              with_movers ? state.obstacle_poses.data() : nullptr);
}

void advance_obstacles(const Scenario& scenario, SimState& state) {
  move_obstacles(scenario, state, scenario.sim.dt);
  state.time += scenario.sim.dt;
}

void obstacle_poses_at(const Scenario& scenario, const SimState& state, double time, Pose2* out) {
  for (std::size_t k = 0; k < scenario.geometry.movers.size(); ++k) {
    out[k] = pose_in_step(scenario, state, k, time - state.time);
  }
}

void reduce_to_sectors(const double* ranges, int beam_count, double* sectors, int sector_count) {
  SACNAV_DEMAND(beam_count >= sector_count && sector_count > 0);
  for (int k = 0; k < sector_count; ++k) {
    const int begin = static_cast<int>(static_cast<long long>(k) * beam_count / sector_count);
    const int end = static_cast<int>(static_cast<long long>(k + 1) * beam_count / sector_count);
    double m = ranges[begin];
    for (int i = begin + 1; i < end; ++i) m = std::min(m, ranges[i]);
    sectors[k] = m;
  }
}

}  // namespace sacnav
