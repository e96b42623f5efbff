#pragma once
// Per-episode navigation metrics computed from a recorded trajectory. Every definition (units,
// which steps are counted, what is undefined) is written out in docs/METRICS.md.
#include <vector>

#include "sacnav/env/nav_env.hpp"

namespace sacnav {

/// One episode as recorded by the evaluator. `poses` and `times` hold steps + 1 entries (the start
/// first); `actions` holds one entry per step: the velocities the robot applied (after clamping)
/// while moving from poses[k] to poses[k + 1].
struct Trajectory {
  std::vector<Pose2> poses;     ///< metres, radians; poses[0] is the start pose
  std::vector<Action> actions;  ///< rad/s, m/s; actions[k] moves poses[k] to poses[k + 1]
  std::vector<double> times;    ///< seconds since reset; times[0] = 0
  Vec2 goal;                    ///< metres
  Outcome outcome{Outcome::kRunning};
  bool collision_moving{false};  ///< outcome = collision, with a moving obstacle involved
  /// Scenes with moving obstacles: their poses (geometry.movers order) at each entry of `poses`,
  /// poses.size() rows of obstacle_count entries; empty for static scenes.
  std::vector<Pose2> obstacle_poses;
  int obstacle_count{0};
  int shield_steps{0};       ///< steps at which the safety shield lowered the policy's v
  int shield_recoveries{0};  ///< recoveries the shield started (shield.recovery_after)
  /// Global plans the episode followed (--global-plan: 1 + those made again on the way; 0: none).
  int plans{0};

  int steps() const { return static_cast<int>(actions.size()); }
};

/// Inputs of the metrics that do not come from the trajectory itself.
struct MetricsReference {
  /// Metres: shortest collision-free path from start to goal with obstacles inflated by the robot
  /// radius (see shortest_path.hpp); +infinity when the goal is unreachable.
  double shortest_path_length{0.0};
  /// Metres: the same with obstacles inflated by the collision reading (EnvConfig's
  /// obstacle_threshold, c_o) where that exceeds the radius: the shortest path along which no
  /// reading ends the episode; +infinity when none exists (a gap wider than the robot but
  /// narrower than 2 c_o is the only way), so no planner can reach the goal without a collision.
  double drivable_path_length{0.0};
  double goal_tolerance{0.2};  ///< metres: the episode ends when the centre is this close
  double v_max{0.34};          ///< m/s: the robot's top speed, for the optimal time
  double robot_radius{0.105};  ///< metres
  int clearance_substeps{4};   ///< clearance samples per step (linear interpolation of poses)
};

struct EpisodeMetrics {
  Outcome outcome{Outcome::kRunning};
  bool collision_moving{false};  ///< a collision involving a moving obstacle (SimState)
  int steps{0};                  ///< control steps until the end (path steps when outcome = goal)
  double path_length{0.0};       ///< metres travelled by the centre (arc-exact per step)
  double duration{0.0};          ///< seconds from reset to the end (time to goal on success)
  double mean_abs_delta_omega{0.0};  ///< rad/s: mean |omega_k - omega_(k-1)| over steps 1..N-1
  double mean_abs_delta_v{0.0};      ///< m/s: mean |v_k - v_(k-1)| over steps 1..N-1
  double mean_abs_linear_jerk{0.0};  ///< m/s^3: mean |v_k - 2 v_(k-1) + v_(k-2)| / dt^2
  double mean_abs_angular_jerk{
      0.0};  ///< rad/s^3: mean |omega_k - 2 omega_(k-1) + omega_(k-2)| / dt^2
  double min_clearance{
      0.0};  ///< metres from the robot's surface to the nearest surface (<= 0: contact)
  double shortest_path_length{0.0};  ///< metres, start to goal (copied from the reference)
  double drivable_path_length{0.0};  ///< metres, +inf: no path keeps c_o (from the reference)
  double reference_length{0.0};      ///< metres: max(0, shortest - goal_tolerance), the goal region
  double path_length_ratio{0.0};     ///< path_length / reference_length; NaN unless goal reached
  double optimal_time{0.0};          ///< seconds: reference_length / v_max
  double barn_score{0.0};            ///< success * OT / clip(T, 2 OT, 8 OT), in [0, 0.5]
  double spl{0.0};      ///< success * L* / max(path_length, L*), in [0, 1] (Anderson et al. 2018)
  int shield_steps{0};  ///< steps at which the safety shield lowered v (0 without a shield)
  int shield_recoveries{0};  ///< recoveries the shield started (0 without)
  int plans{0};              ///< global plans followed (Trajectory::plans)
};

/// Length of the centre's path, metres. Each step is taken as a constant-curvature arc between
/// consecutive poses: chord * (h / sin h) with h = half the heading change (exact for the
/// simulator's motion; the plain chord when the heading does not change).
double trajectory_path_length(const std::vector<Pose2>& poses);

/// Smoothness of the applied commands (NaN where fewer than 2 or 3 steps make it undefined).
struct Smoothness {
  double mean_abs_delta_omega{0.0};   ///< rad/s per step
  double mean_abs_delta_v{0.0};       ///< m/s per step
  double mean_abs_linear_jerk{0.0};   ///< m/s^3
  double mean_abs_angular_jerk{0.0};  ///< rad/s^3
};
/// Smoothness of `actions` applied for `dt` seconds each (dt > 0).
Smoothness action_smoothness(const std::vector<Action>& actions, double dt);

/// Smallest distance from the robot's surface (a disc of `robot_radius`) to any obstacle active
/// at the sample's time or wall, metres, over the poses and `substeps` - 1 linearly interpolated
/// points between consecutive poses. Negative values (down to -robot_radius) mean overlap.
/// Moving obstacles are where the trajectory recorded them (interpolated between records).
double trajectory_min_clearance(const Scenario& scenario, const Trajectory& trajectory,
                                double robot_radius, int substeps);

/// BARN Challenge navigation metric: success * optimal_time / clip(actual_time, 2 optimal_time,
/// 8 optimal_time); 0 on failure or when optimal_time is not positive and finite.
double barn_score(bool success, double optimal_time, double actual_time);

/// Success weighted by path length (Anderson et al. 2018, "On Evaluation of Embodied Navigation
/// Agents") for one episode: success * reference / max(path, reference), metres in, [0, 1] out.
/// 0 on failure or when the reference is not finite (unreachable goal); 1 for a success where
/// both lengths are 0 (started inside the goal region).
double success_weighted_path_length(bool success, double reference_length, double path_length);

/// All metrics of one episode. `dt` is the control period, seconds.
EpisodeMetrics compute_episode_metrics(const Scenario& scenario, const Trajectory& trajectory,
                                       const MetricsReference& reference, double dt);

}  // namespace sacnav
