#pragma once
// Dynamic Window Approach (Fox, Burgard, Thrun 1997) on the learned policy's observation: sample
// (v, omega) in the window reachable within one control period, forward-simulate each arc,
// discard those that cannot stop before the nearest beam hit point, and maximize
// heading_weight * heading + clearance_weight * clearance + velocity_weight * velocity.
// Parameters are documented in docs/PLANNERS.md.
#include <string>
#include <vector>

#include "sacnav/env/policy.hpp"

namespace sacnav {

struct DynamicWindowConfig {
  double max_linear_accel{2.5};   ///< m/s^2: window half-width in v per second, and braking
  double max_angular_accel{3.2};  ///< rad/s^2: window half-width in omega per second
  int linear_samples{7};          ///< count of v samples across the window (>= 2)
  int angular_samples{21};        ///< count of omega samples across the window (>= 2)
  double horizon{2.0};            ///< seconds of forward simulation per sample
  double sim_step{0.1};           ///< seconds between simulated poses
  double heading_lookahead{1.0};  ///< seconds: heading is scored at the pose reached after this
  double heading_weight{1.0};     ///< alpha (Fox et al. 1997: 2.0)
  double clearance_weight{1.0};   ///< beta (Fox et al. 1997: 0.2)
  double velocity_weight{0.5};    ///< gamma (Fox et al. 1997: 0.2)
  double clearance_cap{0.5};      ///< metres: free distance along the arc is scored up to this
  double safety_margin{0.03};     ///< metres added to the robot radius around each hit point
  double goal_tolerance{0.2};     ///< metres: a simulated arc ends on reaching the goal region
  int memory_scans{10};           ///< past scans kept as points (dead-reckoned from own commands)

  void visit(FieldVisitor& v) {
    v.field("max_linear_accel", max_linear_accel, "m/s^2");
    v.field("max_angular_accel", max_angular_accel, "rad/s^2");
    v.field("linear_samples", linear_samples, "count");
    v.field("angular_samples", angular_samples, "count");
    v.field("horizon", horizon, "s");
    v.field("sim_step", sim_step, "s");
    v.field("heading_lookahead", heading_lookahead, "s");
    v.field("heading_weight", heading_weight, "score weight");
    v.field("clearance_weight", clearance_weight, "score weight");
    v.field("velocity_weight", velocity_weight, "score weight");
    v.field("clearance_cap", clearance_cap, "m");
    v.field("safety_margin", safety_margin, "m");
    v.field("goal_tolerance", goal_tolerance, "m");
    v.field("memory_scans", memory_scans, "count");
  }
};
/// Throws InputError naming `source` and the key for out-of-range values.
void validate_dynamic_window_config(const DynamicWindowConfig& config, const std::string& source);

class DynamicWindowPlanner : public Policy {
 public:
  /// `dt` is the control period in seconds (the scenario's sim.dt).
  DynamicWindowPlanner(const RobotConfig& robot, const LidarConfig& lidar, double dt,
                       DynamicWindowConfig config);
  void reset() override;
  Action act(const Observation& obs) override;
  std::string name() const override { return "dwa"; }
  /// A command changed after act() (the safety shield) is the current velocity of the window.
  void executed(const Action& command) override { last_ = command; }

 private:
  void remember_scan(const Observation& obs);
  /// Distance from `pose` (robot frame) to the nearest of `points`, metres (+inf if none).
  static double nearest_point_distance(const std::vector<Vec2>& points, const Pose2& pose);
  RobotConfig robot_;
  double range_max_;
  double dt_;
  DynamicWindowConfig config_;
  std::vector<double> beam_cos_, beam_sin_;
  std::vector<Vec2> points_;       ///< obstacle points in the current robot frame
  std::vector<Vec2> reachable_;    ///< points_ that some simulated pose of this step can reach
  std::vector<Vec2> memory_;       ///< ring of past points, memory_scans * beams
  std::vector<int> memory_valid_;  ///< 1 where memory_ holds a point
  int memory_next_{0};             ///< next scan slot of the ring
  Action last_{};                  ///< the command of the previous step (the current velocity)
};

}  // namespace sacnav
