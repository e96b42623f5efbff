#include "sacnav/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double trajectory_path_length(const std::vector<Pose2>& poses) {
  double length = 0.0;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const double chord = std::hypot(poses[k].x - poses[k - 1].x, poses[k].y - poses[k - 1].y);
    const double half_turn = 0.5 * wrap_angle(poses[k].yaw - poses[k - 1].yaw);
    // An arc of turn 2h has length chord * h / sin h; the series keeps it exact near h = 0.
    const double factor = std::abs(half_turn) < 1e-4 ? 1.0 + half_turn * half_turn / 6.0
                                                     : half_turn / std::sin(half_turn);
    length += chord * factor;
  }
  return length;
}

Smoothness action_smoothness(const std::vector<Action>& actions, double dt) {
  SACNAV_DEMAND(dt > 0.0);
  Smoothness result{kNaN, kNaN, kNaN, kNaN};
  const std::size_t n = actions.size();
  if (n >= 2) {
    double sum_omega = 0.0;
    double sum_v = 0.0;
    for (std::size_t k = 1; k < n; ++k) {
      sum_omega += std::abs(actions[k].omega - actions[k - 1].omega);
      sum_v += std::abs(actions[k].v - actions[k - 1].v);
    }
    result.mean_abs_delta_omega = sum_omega / static_cast<double>(n - 1);
    result.mean_abs_delta_v = sum_v / static_cast<double>(n - 1);
  }
  if (n >= 3) {
    double sum_linear = 0.0;
    double sum_angular = 0.0;
    for (std::size_t k = 2; k < n; ++k) {
      sum_linear += std::abs(actions[k].v - 2.0 * actions[k - 1].v + actions[k - 2].v);
      sum_angular += std::abs(actions[k].omega - 2.0 * actions[k - 1].omega + actions[k - 2].omega);
    }
    const double scale = 1.0 / (dt * dt * static_cast<double>(n - 2));
    result.mean_abs_linear_jerk = sum_linear * scale;
    result.mean_abs_angular_jerk = sum_angular * scale;
  }
  return result;
}

double trajectory_min_clearance(const Scenario& scenario, const Trajectory& trajectory,
                                double robot_radius, int substeps) {
  SACNAV_DEMAND(substeps >= 1);
  SACNAV_DEMAND(trajectory.poses.size() == trajectory.times.size());
  double best = std::numeric_limits<double>::infinity();
  const auto& poses = trajectory.poses;
  const auto& times = trajectory.times;
  // Moving obstacles: the recorded rows, interpolated between records.
  const auto movers = static_cast<std::size_t>(trajectory.obstacle_count);
  const bool recorded = movers > 0 && trajectory.obstacle_poses.size() == movers * poses.size();
  std::vector<Pose2> between(movers);
  auto row = [&](std::size_t k) {
    return recorded ? trajectory.obstacle_poses.data() + k * movers : nullptr;
  };
  auto interpolated = [&](std::size_t k, double f) -> const Pose2* {
    if (!recorded) return nullptr;
    const Pose2* a = row(k);
    const Pose2* b = row(k + 1);
    for (std::size_t m = 0; m < movers; ++m) {
      between[m] = {a[m].x + f * (b[m].x - a[m].x), a[m].y + f * (b[m].y - a[m].y),
                    a[m].yaw + f * wrap_angle(b[m].yaw - a[m].yaw)};
    }
    return between.data();
  };
  for (std::size_t k = 0; k < poses.size(); ++k) {
    best = std::min(best, clearance(scenario, {poses[k].x, poses[k].y}, times[k], row(k)));
    if (k + 1 == poses.size()) break;
    for (int s = 1; s < substeps; ++s) {
      const double f = static_cast<double>(s) / substeps;
      const Vec2 p{poses[k].x + f * (poses[k + 1].x - poses[k].x),
                   poses[k].y + f * (poses[k + 1].y - poses[k].y)};
      best = std::min(best, clearance(scenario, p, times[k] + f * (times[k + 1] - times[k]),
                                      interpolated(k, f)));
    }
  }
  return best - robot_radius;
}

double barn_score(bool success, double optimal_time, double actual_time) {
  if (!success || !(optimal_time > 0.0) || !std::isfinite(optimal_time)) return 0.0;
  const double clipped = std::clamp(actual_time, 2.0 * optimal_time, 8.0 * optimal_time);
  return optimal_time / clipped;
}

double success_weighted_path_length(bool success, double reference_length, double path_length) {
  if (!success || !std::isfinite(reference_length) || !(reference_length >= 0.0)) return 0.0;
  const double longer = std::max(path_length, reference_length);
  return longer > 0.0 ? reference_length / longer : 1.0;
}

EpisodeMetrics compute_episode_metrics(const Scenario& scenario, const Trajectory& trajectory,
                                       const MetricsReference& reference, double dt) {
  SACNAV_DEMAND(!trajectory.poses.empty());
  SACNAV_DEMAND(trajectory.poses.size() == trajectory.actions.size() + 1);
  EpisodeMetrics m;
  m.outcome = trajectory.outcome;
  m.collision_moving = trajectory.outcome == Outcome::kCollision && trajectory.collision_moving;
  m.steps = trajectory.steps();
  m.shield_steps = trajectory.shield_steps;
  m.shield_recoveries = trajectory.shield_recoveries;
  m.plans = trajectory.plans;
  m.path_length = trajectory_path_length(trajectory.poses);
  m.duration = trajectory.times.back();

  const Smoothness smooth = action_smoothness(trajectory.actions, dt);
  m.mean_abs_delta_omega = smooth.mean_abs_delta_omega;
  m.mean_abs_delta_v = smooth.mean_abs_delta_v;
  m.mean_abs_linear_jerk = smooth.mean_abs_linear_jerk;
  m.mean_abs_angular_jerk = smooth.mean_abs_angular_jerk;

  m.min_clearance = trajectory_min_clearance(scenario, trajectory, reference.robot_radius,
                                             reference.clearance_substeps);

  // Reference path: to the goal region, i.e. the shortest path less the goal tolerance.
  const bool success = trajectory.outcome == Outcome::kGoal;
  m.shortest_path_length = reference.shortest_path_length;
  m.drivable_path_length = reference.drivable_path_length;
  m.reference_length =
      std::isfinite(reference.shortest_path_length)
          ? std::max(0.0, reference.shortest_path_length - reference.goal_tolerance)
          : kNaN;
  m.path_length_ratio =
      success && m.reference_length > 0.0 ? m.path_length / m.reference_length : kNaN;
  m.optimal_time = m.reference_length / reference.v_max;
  m.barn_score = barn_score(success, m.optimal_time, m.duration);
  m.spl = success_weighted_path_length(success, m.reference_length, m.path_length);
  return m;
}

}  // namespace sacnav
