#pragma once
// The planner node's logic without ROS: input freshness, goal handling, observation building,
// the policy call, NaN checks and limits. The node feeds it messages and publishes what tick()
// returns. Nothing here allocates after construction but set_goal and set_plan, and, with
// global_plan "explored", a scan that re-plans may when the planner's search buffers grow past
// their largest search so far (the tick never does).
#include <memory>
#include <string>
#include <vector>

#include "sacnav/env/explored_plan.hpp"
#include "sacnav/env/plan_follower.hpp"
#include "sacnav/env/policy.hpp"
#include "sacnav/planners/safety_shield.hpp"
#include "sacnav/ros_bridge/node_config.hpp"
#include "sacnav/ros_bridge/scan_converter.hpp"

namespace sacnav {

/// What the controller is doing; every state but kDriving commands zero velocity.
enum class ControlState {
  kWaitingForInput,  ///< no scan or no odometry received yet
  kStaleInput,       ///< the latest scan or odometry is older than its timeout
  kNoGoal,           ///< inputs fresh, no goal set
  kDriving,          ///< the policy's command, clamped, is published
  kGoalReached,      ///< within goal_tolerance; stays until a new goal
  kCollisionRisk,    ///< stopped on collision risk (only with stop_on_collision_risk)
  kInvalidCommand,   ///< the policy returned a non-finite command or threw
  kShutdown,         ///< shutdown() was called
};
const char* control_state_name(ControlState state);

struct ControlOutput {
  Action command;  ///< rad/s, m/s; finite and within the robot limits
  ControlState state{ControlState::kWaitingForInput};
  bool stale_scan{true};
  bool stale_odom{true};
  bool collision_risk{false};  ///< min_range is below collision_risk_distance
  bool shielded{false};        ///< the safety shield changed the policy's command (shield.enabled)
  double goal_distance{-1.0};  ///< metres, -1 without goal or odometry
  /// metres, smallest reading in the policy's field of view (ScanConverter::convert's `nearest`:
  /// every beam within half a sector spacing of a sector centre, even with narrow sectors), -1
  /// without scan
  double min_range{-1.0};
};

/// Throws InputError naming `source` and every lidar parameter when the policy names the sensor
/// it was trained with (policy file version 2) and `lidar` differs from it (beams, angles within
/// 1e-6 deg, range cap). Policies that name no sensor pass.
void check_policy_sensor(const Policy& policy, const LidarConfig& lidar, const std::string& source);

class ControlCore {
 public:
  /// `policy` is not owned and must outlive the core. Its observations have
  /// config.lidar.beams ranges.
  ControlCore(const PlannerNodeConfig& config, Policy& policy);

  /// Converts a scan received at `receive_time` (seconds). A rejected scan (bad metadata, or not a
  /// single usable beam) does not refresh the scan age; the reason is returned.
  ScanCheck on_scan(const LaserScanView& scan, double mounting_yaw, double receive_time);
  /// Robot pose in the odometry frame, received at `receive_time` (seconds).
  void on_odom(Pose2 pose, double receive_time);
  /// A new goal in the odometry frame: resets the policy and the goal-reached latch. With
  /// global_plan "explored" it also starts a new map (the box around the robot and the goal,
  /// explored_map_margin beyond it) and drops the plan; a map over the grid limit throws
  /// InputError and nothing changes. Allocates (the goal callback, not the control tick).
  void set_goal(Vec2 goal);
  /// Clears the goal and the plan.
  void clear_goal();
  /// A global plan in the odometry frame (start first, goal last): the policy then drives toward
  /// the sub-goal plan_lookahead metres along it, and the plan's end becomes the goal (the policy
  /// is reset only when that goal changes, so a re-published plan keeps its memory). An empty plan
  /// clears the plan and keeps the goal. Non-finite points, or global_plan "explored" (the node
  /// plans itself): InputError, nothing changes. Allocates (the plan callback, not the control
  /// tick).
  void set_plan(const std::vector<Vec2>& points);
  const PlanFollower& plan() const { return plan_; }
  /// With global_plan "explored": the plans made since the goal was set (each scan that shows a
  /// new obstacle on the current plan makes one); 0 otherwise.
  int explored_plans() const { return explored_mode_ && has_goal_ ? explored_->plans() : 0; }
  /// After this, every tick() returns zero with kShutdown.
  void shutdown() { shutdown_ = true; }

  /// The command for time `now` (seconds).
  ControlOutput tick(double now);

  const std::vector<double>& sectors() const { return observation_.ranges; }
  const Observation& observation() const { return observation_; }
  const ScanConverter& converter() const { return converter_; }
  bool has_goal() const { return has_goal_; }
  Vec2 goal() const { return goal_; }
  Pose2 pose() const { return pose_; }

 private:
  ControlOutput stop(ControlOutput out, ControlState state);
  /// Marks the accepted scan's hit points on the explored map; plans again when they block the
  /// current plan (then plan_ follows the new one, or is cleared when there is none).
  void update_explored();
  PlannerNodeConfig config_;
  Policy& policy_;
  ScanConverter converter_;
  Observation observation_;
  std::vector<double> scan_buffer_;  // conversion target, copied on success
  double nearest_{0.0};              // field-of-view minimum of the last accepted scan
  Pose2 pose_;
  Vec2 goal_;
  double scan_time_{0.0};
  Pose2 scan_pose_;           // odometry pose when the last scan arrived
  bool scan_new_{false};      // a scan the shield's tracker has not had yet
  Pose2 tracked_pose_;        // the last scan the tracker had: its odometry pose
  double tracked_time_{0.0};  // ... and time
  double odom_time_{0.0};
  bool has_scan_{false};
  bool has_odom_{false};
  bool has_goal_{false};
  bool goal_reached_{false};
  bool shutdown_{false};
  Action previous_;  // last command, for acceleration limits
  PlanFollower plan_;
  std::vector<double> sector_cos_, sector_sin_;  // sector directions, robot frame
  std::vector<double> hit_x_, hit_y_;            // the sectors' hit points (line of sight)
  SafetyShield shield_;                          // used with config_.shield.enabled
  // global_plan "explored": the map of the current goal (made by every set_goal, so it exists
  // whenever has_goal_), centred at explored_origin_ (odometry frame; the planner's grid is
  // centred at 0), and the plan buffer (reserved with the map).
  bool explored_mode_{false};
  std::unique_ptr<ExploredPlanner> explored_;
  Vec2 explored_origin_;
  std::vector<Vec2> explored_path_;
};

}  // namespace sacnav
