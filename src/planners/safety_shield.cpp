#include "sacnav/planners/safety_shield.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planners/beams.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/env/plan_follower.hpp"

namespace sacnav {
namespace {

/// Metres from a rotating segment's line to its surface (the tracker sees a door's face; its
/// pivot line runs through the middle of the door).
constexpr double kDoorHalfWidth = 0.05;
/// Corner points only from scans at least this dense (radians between beams, 5 degrees): the
/// paper's 10 beams over 180 degrees are 20 degrees apart, 7 cm at 0.2 m, where two hits say
/// nothing about the surface between them.
constexpr double kCornerMaxSpacing = 5.0 * kPi / 180.0;

}  // namespace

void validate_safety_shield_config(const SafetyShieldConfig& c, const std::string& source) {
  auto bad = [&](const char* key, const char* rule, double value) {
    throw InputError(source + ": shield." + key + " " + rule + ", got " + std::to_string(value));
  };
  if (!(c.horizon > 0.0 && c.horizon <= 10.0)) bad("horizon", "must be in (0, 10] s", c.horizon);
  if (!(c.margin >= 0.0 && c.margin <= 1.0)) bad("margin", "must be in [0, 1] m", c.margin);
  if (c.speed_samples < 1 || c.speed_samples > 1000) {
    bad("speed_samples", "must be in [1, 1000]", c.speed_samples);
  }
  if (c.steer_samples < 0 || c.steer_samples > 1000) {
    bad("steer_samples", "must be in [0, 1000]", c.steer_samples);
  }
  if (!(c.steer_weight >= 0.0 && c.steer_weight <= 1e6)) {
    bad("steer_weight", "must be in [0, 1e6]", c.steer_weight);
  }
  if (c.recovery_after < 0 || c.recovery_after > 100000) {
    bad("recovery_after", "must be in [0, 100000] steps", c.recovery_after);
  }
  if (c.recovery_steps < 1 || c.recovery_steps > 100000) {
    bad("recovery_steps", "must be in [1, 100000] steps", c.recovery_steps);
  }
  if (!(c.recovery_speed >= 0.0 && c.recovery_speed <= 10.0)) {
    bad("recovery_speed", "must be in [0, 10] m/s", c.recovery_speed);
  }
  if (!(c.recovery_free >= 0.0 && c.recovery_free <= 100.0)) {
    bad("recovery_free", "must be in [0, 100] m", c.recovery_free);
  }
  if (!(c.recovery_min_free >= 0.0 && c.recovery_min_free <= 100.0)) {
    bad("recovery_min_free", "must be in [0, 100] m (0: off)", c.recovery_min_free);
  }
  if (!(c.mover_horizon >= 0.0 && c.mover_horizon <= 10.0)) {
    bad("mover_horizon", "must be in [0, 10] s (0: movers off)", c.mover_horizon);
  }
  if (!(c.mover_margin >= 0.0 && c.mover_margin <= 1.0)) {
    bad("mover_margin", "must be in [0, 1] m", c.mover_margin);
  }
  validate_mover_tracker_config(c.tracker, source, "shield.tracker.");
}

void check_shield_margin(const SafetyShieldConfig& c, double robot_radius,
                         double obstacle_threshold, const std::string& source) {
  if (!c.enabled || robot_radius + c.margin >= obstacle_threshold) return;
  throw InputError(source + ": shield.margin " + std::to_string(c.margin) +
                   " keeps the robot centre closer than the collision reading obstacle_threshold " +
                   std::to_string(obstacle_threshold) +
                   " m; it must be at least obstacle_threshold - robot radius (" +
                   std::to_string(obstacle_threshold - robot_radius) + " m)");
}

SafetyShield::SafetyShield(const RobotConfig& robot, const LidarConfig& lidar, double dt,
                           SafetyShieldConfig config)
    : robot_(robot),
      range_cutoff_(planners_detail::kNoHitFraction * lidar.range_max),
      dt_(dt),
      config_(config),
      tracker_(lidar, dt, config.tracker) {
  validate_safety_shield_config(config_, "safety shield");
  SACNAV_DEMAND(dt > 0.0 && lidar.beams > 0);
  for (double angle : planners_detail::beam_angles(lidar)) {
    beam_angle_.push_back(angle);
    beam_cos_.push_back(std::cos(angle));
    beam_sin_.push_back(std::sin(angle));
  }
  const std::size_t n = beam_angle_.size();
  beam_spacing_ = n > 1 ? (beam_angle_[n - 1] - beam_angle_[0]) / static_cast<double>(n - 1) : 0.0;
  beams_round_ = n > 2 && beam_angle_[n - 1] - beam_angle_[0] + 1.5 * beam_spacing_ >= 2.0 * kPi;
  // Room for a corner point between every two neighbouring beams besides the hits.
  hit_x_.resize(2 * n);
  hit_y_.resize(2 * n);
  all_x_.resize(beam_cos_.size());
  all_y_.resize(beam_cos_.size());
}

double SafetyShield::arc_clearance(double omega, double v) const {
  // The robot holds (omega, v) for the horizon, then brakes along the same arc (curvature
  // omega / v) at its acceleration limit, if it has one: one arc, checked exactly.
  const double hold = std::max(config_.horizon, dt_);
  double length = v * hold;
  if (robot_.max_linear_accel > 0.0) length += v * v / (2.0 * robot_.max_linear_accel);
  const Arc arc(v > 0.0 ? omega / v : 0.0, length);
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < hits_; ++i) {
    nearest = std::min(nearest, point_arc_distance({hit_x_[i], hit_y_[i]}, arc));
  }
  return nearest;
}

double SafetyShield::add_corner_points(const double* ranges, double reach) {
  // The hits are points of surfaces whose parts between two beams the scan does not see, and a
  // convex corner there sticks out toward the robot beyond both hits (a box corner, a polygon's
  // spike; cellular worlds have none). For neighbouring beams k, k + 1 that hit one surface:
  // - faces seen by two beams on both sides (k - 1, k and k + 1, k + 2): the corner is where the
  //   lines through each face's two hits meet; it counts as a hit point where it lies between the
  //   two beams on the robot's side of their hits' chord (parallel lines: a flat face, nothing; a
  //   meeting point behind the chord: a concave corner, nothing);
  // - a face seen by two beams on one side only (the other side's neighbour sees something else):
  //   the face goes on toward the other beam at most until that beam's ray, where the beam would
  //   have seen it; the point of that stretch nearest the robot counts as a hit point;
  // - an edge between the beams (one sees past the other's surface, or sees nothing): the nearer
  //   surface may go on to the other beam's ray, where the corner of a spike pointing at the robot
  //   can be; the same stretch rule.
  // On a circle the added points lie within about a millimetre of the surface at the ranges the
  // shield checks; on a flat face the second rule finds the face itself between the beams.
  // Sparse scans (beams more than kCornerMaxSpacing apart) get none.
  const int n = static_cast<int>(beam_angle_.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (n < 4 || beam_spacing_ > kCornerMaxSpacing) return kInf;
  auto point = [&](int k, Vec2& p) {
    if (!beams_round_ && (k < 0 || k >= n)) return false;
    k = (k + n) % n;
    const double r = ranges[k];
    if (!(r >= 0.0) || !(r < range_cutoff_)) return false;
    p = {r * beam_cos_[k], r * beam_sin_[k]};
    return true;
  };
  // Neighbouring hits on one surface: no farther apart than an oblique face (up to ~75 degrees of
  // incidence) puts them.
  auto same_surface = [&](Vec2 a, Vec2 b) {
    return norm(b - a) <= 4.0 * std::max(norm(a), norm(b)) * beam_spacing_ + 0.01;
  };
  double nearest = kInf;
  auto add = [&](Vec2 x) {
    const double r = norm(x);
    if (r > reach) return;
    hit_x_[hits_] = x.x;
    hit_y_[hits_] = x.y;
    ++hits_;
    nearest = std::min(nearest, r);
  };
  // The face through `from` and `hit` (from beyond it) continued past `hit` to the ray `ray`
  // (unit): its point nearest the robot, if the line reaches the ray ahead of the robot.
  auto continued = [&](Vec2 from, Vec2 hit, Vec2 ray) {
    const Vec2 d = hit - from;
    const double den = cross(d, ray);
    if (std::abs(den) < 1e-12) return;
    const double t = cross(ray, hit) / den;  // hit + t d lies on the ray's line
    const Vec2 end = hit + t * d;
    if (!(t > 0.0) || !(dot(end, ray) > 0.0)) return;
    const Vec2 e = end - hit;  // the stretch's point nearest the robot
    const double u = std::clamp(-dot(hit, e) / std::max(dot(e, e), 1e-300), 0.0, 1.0);
    add(hit + u * e);
  };
  const int last = beams_round_ ? n : n - 1;
  for (int k = 0; k < last; ++k) {
    Vec2 a0, a1, b1, b0;  // a0 = beam k - 1, a1 = k, b1 = k + 1, b0 = k + 2
    const bool hit_a = point(k, a1), hit_b = point(k + 1, b1);
    if (!hit_a && !hit_b) continue;
    const double near = std::min(hit_a ? norm(a1) : kInf, hit_b ? norm(b1) : kInf);
    if (near > reach) continue;
    const bool face_a = hit_a && point(k - 1, a0) && same_surface(a0, a1);
    const bool face_b = hit_b && point(k + 2, b0) && same_surface(b1, b0);
    const bool one_surface = hit_a && hit_b && same_surface(a1, b1);
    if (one_surface && face_a && face_b) {
      const Vec2 da = a1 - a0, db = b1 - b0;
      const double den = cross(da, db);
      if (std::abs(den) < 1e-12) continue;  // parallel faces: a flat surface
      const Vec2 x = a0 + (cross(b0 - a0, db) / den) * da;
      const Vec2 chord = b1 - a1;
      const double toward_robot = cross(chord, Vec2{0.0, 0.0} - a1);
      const double side = cross(chord, x - a1);
      if (!(side * toward_robot > 0.0)) continue;              // behind the chord: a concave corner
      if (cross(a1, x) < 0.0 || cross(x, b1) < 0.0) continue;  // not between the two beams
      add(x);
      continue;
    }
    // One face seen by two beams: continued to the other beam's ray. At an edge between the beams
    // (the other beam sees past it, or nothing) only the nearer surface's face.
    const int kb = (k + 1) % n;
    if (face_a && (one_surface || norm(a1) == near)) {
      continued(a0, a1, {beam_cos_[kb], beam_sin_[kb]});
    }
    if (face_b && (one_surface || norm(b1) == near)) {
      continued(b0, b1, {beam_cos_[k], beam_sin_[k]});
    }
  }
  return nearest;
}

void SafetyShield::set_scan_motion(bool fresh, const Pose2& motion, double elapsed) {
  scan_motion_set_ = true;
  scan_fresh_ = fresh;
  scan_motion_ = motion;
  scan_elapsed_ = elapsed;
}

void SafetyShield::reset() {
  held_ = 0;
  recovering_ = 0;
  tracker_.reset();
  sent_ = Action{};
}

Action SafetyShield::filter(const Observation& obs, Action command, double current_v) {
  if (obs.ranges.size() != beam_cos_.size()) {
    throw InputError("safety shield: expected " + std::to_string(beam_cos_.size()) +
                     " range readings, got " + std::to_string(obs.ranges.size()));
  }
  if (config_.mover_horizon > 0.0) {
    if (scan_motion_set_) {
      if (scan_fresh_) {
        tracker_.update(obs.ranges.data(), static_cast<int>(obs.ranges.size()), scan_motion_,
                        scan_elapsed_);
      }
    } else {
      // The robot's motion since the last scan: the arc of the command sent then.
      tracker_.update(obs.ranges.data(), static_cast<int>(obs.ranges.size()),
                      integrate_arc(Pose2{}, sent_.v, sent_.omega, dt_));
    }
    scan_motion_set_ = false;
  }
  sent_ = filter_command(obs, command, current_v);
  return sent_;
}

Action SafetyShield::filter_command(const Observation& obs, Action command, double current_v) {
  if (config_.recovery_after == 0) return limit(obs, command, current_v);
  if (recovering_ > 0) {
    --recovering_;
    const long before = interventions_;
    const Action sent = limit(obs, recovery_command(obs), current_v);
    interventions_ = before + 1;  // a recovery step counts once, shielded further or not
    return sent;
  }
  const Action sent = limit(obs, command, current_v);
  // Held: barely moving (the shield's doing or the policy's own), however it turns.
  held_ = sent.v < 0.1 * robot_.v_max ? held_ + 1 : 0;
  if (held_ >= config_.recovery_after) {
    held_ = 0;
    recovering_ = config_.recovery_steps;
    ++recoveries_;
  }
  return sent;
}

Action SafetyShield::recovery_command(const Observation& obs) {
  // The direction nearest the goal's along which the robot disc can drive recovery_free metres
  // keeping the margin from every hit point; none: turn toward the goal in place.
  const int points = scan_hit_points({}, obs.ranges.data(), beam_cos_.data(), beam_sin_.data(),
                                     static_cast<int>(beam_cos_.size()), range_cutoff_,
                                     all_x_.data(), all_y_.data());
  const double clearance = robot_.radius + config_.margin;
  double heading = obs.goal_angle;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < beam_angle_.size(); ++k) {
    const double off = std::abs(std::remainder(beam_angle_[k] - obs.goal_angle, 2.0 * kPi));
    if (off >= best) continue;
    const Vec2 end{config_.recovery_free * beam_cos_[k], config_.recovery_free * beam_sin_[k]};
    if (line_clear_of_points({0.0, 0.0}, end, all_x_.data(), all_y_.data(), points, clearance)) {
      best = off;
      heading = beam_angle_[k];
    }
  }
  if (config_.recovery_min_free > 0.0 && best > 0.5 * kPi) {
    // Only away from the goal (or nowhere) is there that much room, as at the mouth of a passage
    // barely wider than the robot: rather the direction within 90 degrees of the goal that gains
    // the most toward it in a straight run (its clear length, capped at recovery_free, times the
    // cosine of its angle off the goal), among runs of at least recovery_min_free.
    double most = 0.0;
    for (std::size_t k = 0; k < beam_angle_.size(); ++k) {
      const double off = std::remainder(beam_angle_[k] - obs.goal_angle, 2.0 * kPi);
      if (std::abs(off) >= 0.5 * kPi) continue;
      const double run = straight_run(beam_cos_[k], beam_sin_[k], points, clearance);
      const double gain = run * std::cos(off);
      if (run < config_.recovery_min_free || !(gain > most)) continue;
      most = gain;
      heading = beam_angle_[k];
    }
  }
  heading = std::remainder(heading, 2.0 * kPi);
  const double omega = std::clamp(3.0 * heading, robot_.omega_min, robot_.omega_max);
  const double v = std::abs(heading) < 0.2 ? std::min(config_.recovery_speed, robot_.v_max) : 0.0;
  return {omega, v};
}

double SafetyShield::straight_run(double ux, double uy, int points, double clearance) const {
  // The disc meets the point at along - sqrt(clearance^2 - across^2) where the point lies less
  // than `clearance` across the line ahead.
  double run = config_.recovery_free;
  for (int i = 0; i < points; ++i) {
    const double along = all_x_[i] * ux + all_y_[i] * uy;
    const double across = all_x_[i] * uy - all_y_[i] * ux;
    if (along <= 0.0 || std::abs(across) >= clearance) continue;
    run = std::min(run, along - std::sqrt(clearance * clearance - across * across));
  }
  return std::max(run, 0.0);
}

std::pair<double, double> SafetyShield::steer_candidate(int j, int samples,
                                                        double command_omega) const {
  const double omega_range = robot_.omega_max - robot_.omega_min;
  const double omega =
      j < 0 ? command_omega
            : robot_.omega_min + (samples == 1 ? 0.5 : j / (samples - 1.0)) * omega_range;
  const double turn = omega_range > 0.0 ? (omega - command_omega) / omega_range : 0.0;
  return {omega, config_.steer_weight * turn * turn};
}

Action SafetyShield::limit(const Observation& obs, Action command, double current_v) {
  hits_ = 0;
  const bool movers = !tracker_.moving().empty() || !tracker_.rotating().empty();
  if (!(command.v > 0.0) && !movers) return command;
  // The fastest v the robot can reach within this step (with movers the shield may speed up).
  const double ceiling_v = !movers ? command.v
                           : robot_.max_linear_accel > 0.0
                               ? std::min(robot_.v_max, current_v + robot_.max_linear_accel * dt_)
                               : robot_.v_max;
  const double top_v = std::max(command.v, ceiling_v);
  // Hit points that any checked arc can come near (the longest arc is the fastest's).
  double reach = top_v * std::max(config_.horizon, dt_) + robot_.radius + config_.margin;
  if (robot_.max_linear_accel > 0.0) reach += top_v * top_v / (2.0 * robot_.max_linear_accel);
  double now = std::numeric_limits<double>::infinity();  // centre to the nearest hit point
  for (std::size_t k = 0; k < beam_cos_.size(); ++k) {
    const double r = obs.ranges[k];
    if (!(r >= 0.0) || !(r < range_cutoff_) || r > reach) continue;  // NaN, no hit, out of reach
    hit_x_[hits_] = r * beam_cos_[k];
    hit_y_[hits_] = r * beam_sin_[k];
    ++hits_;
    now = std::min(now, r);
  }
  now = std::min(now, add_corner_points(obs.ranges.data(), reach));
  // Keep the margin; where the robot is already closer, do not get closer still.
  required_ = std::min(robot_.radius + config_.margin, now) - 1e-9;
  // The slowest v the robot can reach within this step.
  const double floor_v = robot_.max_linear_accel > 0.0
                             ? std::max(0.0, current_v - robot_.max_linear_accel * dt_)
                             : 0.0;
  if (movers) return dodge(command, floor_v, ceiling_v);
  if (safe(command.omega, command.v)) return command;
  ++interventions_;
  // Candidates: speeds from the command's down to the floor, at the command's omega and, with
  // steer_samples, at evenly spaced turn rates; the cheapest safe one wins (ties: the first).
  const int n = config_.speed_samples;
  Action best{command.omega, std::min(floor_v, command.v)};
  double best_cost = std::numeric_limits<double>::infinity();
  for (int j = -1; j < config_.steer_samples; ++j) {
    const auto [omega, turn_cost] = steer_candidate(j, config_.steer_samples, command.omega);
    if (turn_cost >= best_cost) continue;
    for (int k = 0; k <= n; ++k) {
      const double v = std::max(command.v * (n - k) / n, std::min(floor_v, command.v));
      const double slow = robot_.v_max > 0.0 ? (command.v - v) / robot_.v_max : 0.0;
      const double cost = slow * slow + turn_cost;
      if (cost >= best_cost) break;  // slower only costs more
      if (v <= floor_v || safe(omega, v)) {
        best = {omega, v};
        best_cost = cost;
        break;  // the fastest safe v at this omega
      }
    }
  }
  return best;
}

Action SafetyShield::dodge(Action command, double floor_v, double ceiling_v) {
  const double horizon = config_.mover_horizon;
  if (safe(command.omega, command.v) && mover_time(command.omega, command.v) >= horizon) {
    return command;
  }
  ++interventions_;
  // Every candidate: the command's omega and the steering samples, speeds floor..ceiling.
  const int n = config_.speed_samples;
  const int steer = std::max(config_.steer_samples, 1);
  Action best{command.omega, floor_v};
  double best_time = -1.0, best_clear = -std::numeric_limits<double>::infinity();
  double best_cost = std::numeric_limits<double>::infinity();
  for (int j = -1; j < steer; ++j) {
    const auto [omega, turn_cost] = steer_candidate(j, steer, command.omega);
    for (int k = -1; k <= n; ++k) {
      const double v = k < 0 ? std::clamp(command.v, floor_v, ceiling_v)
                             : floor_v + (ceiling_v - floor_v) * k / n;
      if (v > floor_v && !safe(omega, v)) continue;
      const double dv = robot_.v_max > 0.0 ? (command.v - v) / robot_.v_max : 0.0;
      const double cost = dv * dv + turn_cost;
      double clear = 0.0;
      const double time = mover_check(omega, v, clear);
      // Clear longest; among those clear to the horizon the cheapest; among those that are not,
      // the one that comes least close (inside the margin already: the one moving away most).
      bool better = time > best_time;
      if (time == best_time) {
        better = time >= horizon ? cost < best_cost
                                 : clear > best_clear || (clear == best_clear && cost < best_cost);
      }
      if (better) {
        best = {omega, v};
        best_time = time;
        best_clear = clear;
        best_cost = cost;
      }
    }
  }
  return best;
}

double SafetyShield::mover_time(double omega, double v) const {
  double clear = 0.0;
  return mover_check(omega, v, clear);
}

double SafetyShield::mover_check(double omega, double v, double& clear) const {
  const double horizon = config_.mover_horizon;
  clear = std::numeric_limits<double>::infinity();
  double time = horizon;
  // The robot along the arc of (omega, v) held, each tracked mover at constant velocity,
  // checked every kMoverStep seconds.
  constexpr double kMoverStep = 0.05;
  const int samples = static_cast<int>(std::ceil(horizon / kMoverStep - 1e-9));
  const double reach = robot_.radius + config_.mover_margin;
  for (int j = 1; j <= samples; ++j) {
    const double t = std::min(horizon, j * kMoverStep);
    const double heading = omega * t;
    double cx = v * t, cy = 0.0;
    if (std::abs(heading) > 1e-9) {
      cx = v / omega * std::sin(heading);
      cy = v / omega * (1.0 - std::cos(heading));
    }
    for (const MovingTrack& m : tracker_.moving()) {
      const double dx = m.x + m.vx * t - cx, dy = m.y + m.vy * t - cy;
      const double gap = std::sqrt(dx * dx + dy * dy) - (reach + m.radius);
      clear = std::min(clear, gap);
      if (gap < 0.0 && time >= horizon) time = t - kMoverStep;
    }
    // Rotating segments at constant rate about their pivots (the segment's nearest point).
    for (const RotatingTrack& r : tracker_.rotating()) {
      const double a = r.angle + r.rate * t, ux = std::cos(a), uy = std::sin(a);
      const double dx = cx - r.x, dy = cy - r.y;
      const double along = std::clamp(dx * ux + dy * uy, -r.half_length, r.half_length);
      const double gap = std::hypot(dx - along * ux, dy - along * uy) - (reach + kDoorHalfWidth);
      clear = std::min(clear, gap);
      if (gap < 0.0 && time >= horizon) time = t - kMoverStep;
    }
  }
  return time;
}

bool SafetyShield::safe(double omega, double v) const {
  return hits_ == 0 || !(v > 0.0) || arc_clearance(omega, v) >= required_;
}

ShieldedPolicy::ShieldedPolicy(Policy& inner, const RobotConfig& robot, const LidarConfig& lidar,
                               double dt, SafetyShieldConfig config)
    : inner_(inner), shield_(robot, lidar, dt, config) {}

void ShieldedPolicy::reset() {
  inner_.reset();
  shield_.reset();
  last_ = Action{};
  episode_interventions_ = 0;
  episode_recoveries_ = 0;
}

Action ShieldedPolicy::act(const Observation& obs) {
  const Action proposed = inner_.act(obs);
  const long before = shield_.interventions();
  const long recoveries_before = shield_.recoveries();
  last_ = shield_.filter(obs, proposed, last_.v);
  episode_interventions_ += static_cast<int>(shield_.interventions() - before);
  episode_recoveries_ += static_cast<int>(shield_.recoveries() - recoveries_before);
  inner_.executed(last_);
  return last_;
}

}  // namespace sacnav
