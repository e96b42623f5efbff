#include "sacnav/ros_bridge/control_core.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "sacnav/core/error.hpp"

namespace sacnav {

const char* control_state_name(ControlState state) {
  switch (state) {
    case ControlState::kWaitingForInput:
      return "waiting_for_input";
    case ControlState::kStaleInput:
      return "stale_input";
    case ControlState::kNoGoal:
      return "no_goal";
    case ControlState::kDriving:
      return "driving";
    case ControlState::kGoalReached:
      return "goal_reached";
    case ControlState::kCollisionRisk:
      return "collision_risk";
    case ControlState::kInvalidCommand:
      return "invalid_command";
    case ControlState::kShutdown:
      return "shutdown";
  }
  return "unknown";
}

void check_policy_sensor(const Policy& policy, const LidarConfig& lidar,
                         const std::string& source) {
  LidarConfig trained;
  if (!policy.required_lidar(trained)) return;
  auto differs = [](double a, double b) { return std::abs(a - b) > 1e-6; };
  if (trained.beams != lidar.beams || differs(trained.angle_min_deg, lidar.angle_min_deg) ||
      differs(trained.angle_max_deg, lidar.angle_max_deg) ||
      differs(trained.range_max, lidar.range_max)) {
    char text[512];
    std::snprintf(text, sizeof text,
                  "%s: the policy (%s) was trained with %d beams from %.4g to %.4g deg capped at "
                  "%.4g m, but lidar/beams = %d, lidar/angle_min_deg = %.4g, lidar/angle_max_deg "
                  "= %.4g, lidar/range_max = %.4g: set the lidar parameters to the policy's",
                  source.c_str(), policy.name().c_str(), trained.beams, trained.angle_min_deg,
                  trained.angle_max_deg, trained.range_max, lidar.beams, lidar.angle_min_deg,
                  lidar.angle_max_deg, lidar.range_max);
    throw InputError(text);
  }
}

ControlCore::ControlCore(const PlannerNodeConfig& config, Policy& policy)
    : config_(config),
      policy_(policy),
      converter_(SectorLayout::from_lidar(config.lidar, config.sector_half_width_deg)),
      shield_(config.robot, config.lidar, 1.0 / config.control_rate, config.shield),
      explored_mode_(config.global_plan == "explored") {
  check_policy_sensor(policy, config.lidar, "planner node");
  const int sectors = converter_.layout().sectors;
  observation_.ranges.assign(static_cast<std::size_t>(sectors), converter_.layout().range_cap);
  scan_buffer_.assign(static_cast<std::size_t>(sectors), converter_.layout().range_cap);
  for (int k = 0; k < sectors; ++k) {
    const double a = converter_.layout().first_angle + k * converter_.layout().spacing;
    sector_cos_.push_back(std::cos(a));
    sector_sin_.push_back(std::sin(a));
  }
  hit_x_.assign(static_cast<std::size_t>(sectors), 0.0);
  hit_y_.assign(static_cast<std::size_t>(sectors), 0.0);
}

ScanCheck ControlCore::on_scan(const LaserScanView& scan, double mounting_yaw,
                               double receive_time) {
  double nearest = 0.0;
  const ScanCheck check = converter_.convert(scan, mounting_yaw, scan_buffer_.data(), &nearest);
  if (check != ScanCheck::kOk) return check;
  nearest_ = nearest;
  std::copy(scan_buffer_.begin(), scan_buffer_.end(), observation_.ranges.begin());
  scan_time_ = receive_time;
  scan_pose_ = pose_;
  scan_new_ = true;
  has_scan_ = true;
  if (explored_mode_ && has_goal_ && has_odom_) update_explored();
  return check;
}

void ControlCore::update_explored() {
  // Hit points in the map's frame: the scan from the odometry pose, shifted by the map origin.
  const Pose2 local{pose_.x - explored_origin_.x, pose_.y - explored_origin_.y, pose_.yaw};
  const int hits = scan_hit_points(local, observation_.ranges.data(), sector_cos_.data(),
                                   sector_sin_.data(), static_cast<int>(observation_.ranges.size()),
                                   converter_.layout().range_cap, hit_x_.data(), hit_y_.data());
  if (!explored_->observe(hit_x_.data(), hit_y_.data(), hits, {local.x, local.y})) return;
  if (explored_->plan({local.x, local.y}, explored_path_)) {
    for (Vec2& p : explored_path_) p = p + explored_origin_;
    plan_.set_plan(explored_path_);
  } else {
    plan_.clear();  // no path on what is known: the policy drives toward the goal itself
  }
}

void ControlCore::on_odom(Pose2 pose, double receive_time) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) return;
  pose_ = pose;
  odom_time_ = receive_time;
  has_odom_ = true;
}

void ControlCore::set_goal(Vec2 goal) {
  SACNAV_DEMAND(std::isfinite(goal.x) && std::isfinite(goal.y));
  if (explored_mode_) {
    // A new map for this goal: the box around the robot (or the goal alone before odometry)
    // and the goal, explored_map_margin beyond it on every side.
    const Vec2 robot = has_odom_ ? Vec2{pose_.x, pose_.y} : goal;
    const double m = config_.explored_map_margin;
    const Vec2 lo{std::min(robot.x, goal.x) - m, std::min(robot.y, goal.y) - m};
    const Vec2 hi{std::max(robot.x, goal.x) + m, std::max(robot.y, goal.y) + m};
    const double width = hi.x - lo.x, height = hi.y - lo.y;
    if (!explored_ || !explored_->made_for(width, height, config_.robot.radius, config_.explored)) {
      explored_ = std::make_unique<ExploredPlanner>(width, height, config_.robot.radius,
                                                    config_.explored);  // may throw: unchanged
    }
    explored_origin_ = (lo + hi) * 0.5;
    explored_->reset(goal - explored_origin_);
    // Room for any plan of the size a grid path takes in practice (the tick must not allocate).
    const auto room = static_cast<std::size_t>(4.0 * (width + height) / config_.explored.cell);
    explored_path_.reserve(room);
    plan_.reserve(room);
    plan_.clear();
  }
  goal_ = goal;
  has_goal_ = true;
  goal_reached_ = false;
  policy_.reset();
  shield_.reset();
}

void ControlCore::clear_goal() {
  has_goal_ = false;
  goal_reached_ = false;
  plan_.clear();
}

void ControlCore::set_plan(const std::vector<Vec2>& points) {
  if (explored_mode_) {
    throw InputError(
        "plan: global_plan is explored (the node plans on its own map); set "
        "global_plan: topic to follow a plan topic");
  }
  if (points.empty()) {
    plan_.clear();
    return;
  }
  for (const Vec2& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw InputError("plan: non-finite point (" + std::to_string(p.x) + ", " +
                       std::to_string(p.y) + ")");
    }
  }
  const Vec2 end = points.back();
  if (!has_goal_ || norm(end - goal_) > 1e-6) set_goal(end);
  plan_.set_plan(points);
}

ControlOutput ControlCore::stop(ControlOutput out, ControlState state) {
  out.command = Action{};
  out.state = state;
  previous_ = Action{};
  return out;
}

namespace {
// Age is stale when older than the timeout, or when time ran backwards by more than it
// (a restarted simulator or a looping bag).
bool stale(double now, double stamp, double timeout) {
  const double age = now - stamp;
  return !(std::abs(age) <= timeout);
}
}  // namespace

ControlOutput ControlCore::tick(double now) {
  const SafetyConfig& safety = config_.safety;
  ControlOutput out;
  out.stale_scan = !has_scan_ || stale(now, scan_time_, safety.scan_timeout);
  out.stale_odom = !has_odom_ || stale(now, odom_time_, safety.odom_timeout);
  if (has_scan_) {
    out.min_range = nearest_;
    out.collision_risk = out.min_range < safety.collision_risk_distance;
  }
  if (has_odom_ && has_goal_) {
    const Vec2 to_goal = goal_ - Vec2{pose_.x, pose_.y};
    out.goal_distance = norm(to_goal);
    // With a global plan the policy sees the sub-goal on it; the goal test uses the real goal.
    // With plan_sight_margin >= 0 the sub-goal stays where the sectors show a clear straight
    // line to it (as in the evaluator; NavEnv::set_global_plan).
    const Vec2 p{pose_.x, pose_.y};
    Vec2 target = goal_;
    if (plan_.active() && config_.plan_sight_margin >= 0.0 && has_scan_) {
      const int hits =
          scan_hit_points(pose_, observation_.ranges.data(), sector_cos_.data(), sector_sin_.data(),
                          static_cast<int>(observation_.ranges.size()),
                          converter_.layout().range_cap, hit_x_.data(), hit_y_.data());
      target = plan_.subgoal_in_sight(
          p, config_.plan_lookahead, hit_x_.data(), hit_y_.data(), hits, config_.robot.radius,
          {config_.plan_sight_margin, config_.plan_sight_narrow_margin});
    } else if (plan_.active()) {
      target = plan_.subgoal(p, config_.plan_lookahead);
    }
    const Vec2 to_target = target - Vec2{pose_.x, pose_.y};
    observation_.goal_distance = norm(to_target);
    observation_.goal_angle = wrap_angle(std::atan2(to_target.y, to_target.x) - pose_.yaw);
  }

  // Every reason not to drive, most fundamental first.
  if (shutdown_) return stop(out, ControlState::kShutdown);
  if (!has_scan_ || !has_odom_) return stop(out, ControlState::kWaitingForInput);
  if (out.stale_scan || out.stale_odom) return stop(out, ControlState::kStaleInput);
  if (!has_goal_) return stop(out, ControlState::kNoGoal);
  if (goal_reached_ || out.goal_distance <= safety.goal_tolerance) {
    goal_reached_ = true;
    return stop(out, ControlState::kGoalReached);
  }
  if (out.collision_risk && safety.stop_on_collision_risk) {
    return stop(out, ControlState::kCollisionRisk);
  }

  // The policy's command, checked and clamped to the robot limits.
  Action raw;
  try {
    raw = policy_.act(observation_);
  } catch (const std::exception&) {  // e.g. a policy's own NumericalError: stop, don't crash
    return stop(out, ControlState::kInvalidCommand);
  }
  if (!std::isfinite(raw.omega) || !std::isfinite(raw.v)) {
    return stop(out, ControlState::kInvalidCommand);
  }
  const double period = 1.0 / config_.control_rate;
  out.command = clamp_action(config_.robot, raw, previous_.v, previous_.omega, period);
  if (!std::isfinite(out.command.omega) || !std::isfinite(out.command.v)) {
    return stop(out, ControlState::kInvalidCommand);
  }
  // The shield reads the sectors the policy reads (each the minimum of its beams).
  if (config_.shield.enabled) {
    // The mover tracker sees each scan once, with the odometry motion and time since the last
    // (its first scan after a reset, at a new goal, ignores both: it has no tracks yet).
    if (scan_new_) {
      const double c = std::cos(tracked_pose_.yaw), s = std::sin(tracked_pose_.yaw);
      const double dx = scan_pose_.x - tracked_pose_.x, dy = scan_pose_.y - tracked_pose_.y;
      shield_.set_scan_motion(
          true, {c * dx + s * dy, -s * dx + c * dy, wrap_angle(scan_pose_.yaw - tracked_pose_.yaw)},
          std::max(1e-3, scan_time_ - tracked_time_));
      tracked_pose_ = scan_pose_;
      tracked_time_ = scan_time_;
      scan_new_ = false;
    } else {
      shield_.set_scan_motion(false);
    }
    const long before = shield_.interventions();
    out.command = shield_.filter(observation_, out.command, previous_.v);
    out.shielded = shield_.interventions() != before;
  }
  policy_.executed(out.command);
  out.state = ControlState::kDriving;
  previous_ = out.command;
  return out;
}

}  // namespace sacnav
