#pragma once
// Configuration of the two ROS nodes as plain structs. Their defaults come from the structs the
// trainer uses (RobotConfig, LidarConfig, SimConfig, RewardConfig), so a node started with no
// parameters matches the training setup. The nodes read every field from their private namespace
// (nested sections become "section/field").
#include <string>

#include "sacnav/core/config.hpp"
#include "sacnav/env/explored_plan.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/planners/safety_shield.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

/// When the planner must not drive.
struct SafetyConfig {
  double scan_timeout{0.5};  ///< seconds; an older scan stops the robot
  double odom_timeout{0.5};  ///< seconds; older odometry stops the robot
  double goal_tolerance{RewardConfig{}.goal_tolerance};  ///< metres, robot centre to goal
  /// metres; a sector reading below it raises the collision-risk flag (training's c_o)
  double collision_risk_distance{RewardConfig{}.obstacle_threshold};
  bool stop_on_collision_risk{false};  ///< also stop (not only report) on collision risk

  void visit(FieldVisitor& v) {
    v.field("scan_timeout", scan_timeout, "s");
    v.field("odom_timeout", odom_timeout, "s");
    v.field("goal_tolerance", goal_tolerance, "m");
    v.field("collision_risk_distance", collision_risk_distance, "m");
    v.field("stop_on_collision_risk", stop_on_collision_risk);
  }
};

/// Parameters of the sacnav_planner node.
struct PlannerNodeConfig {
  std::string policy;   ///< policy file (see docs/ROS.md); empty: use `planner`
  std::string planner;  ///< classical planner name (dwa, apf) used when `policy` is empty
  std::string scan_topic{"scan"};
  std::string odom_topic{"odom"};
  std::string goal_topic{"move_base_simple/goal"};
  std::string plan_topic{"plan"};  ///< optional nav_msgs/Path from a global planner
  double plan_lookahead{1.0};      ///< metres along the plan to the policy's sub-goal
  /// Metres beyond the robot radius; >= 0: the sub-goal stays in the scan's line of sight
  /// (PlanFollower::visible_subgoal), < 0: off.
  double plan_sight_margin{-1.0};
  /// Metres beyond the robot radius; >= 0: where no sub-goal keeps plan_sight_margin, the
  /// farthest that keeps this (PlanFollower::subgoal_in_sight); < 0: off.
  double plan_sight_narrow_margin{-1.0};
  /// Where the sub-goal comes from: "topic" (a nav_msgs/Path on plan_topic when one is published,
  /// else the goal itself) or "explored" (the node's own plan on a map of its scans in the
  /// odometry frame, re-planned when a newly seen obstacle blocks it, as `sacnav eval
  /// --global-plan explored`; plan_topic is then not read).
  std::string global_plan{"topic"};
  /// metres the explored map extends beyond the box around the robot and the goal (per goal)
  double explored_map_margin{10.0};
  std::string explored_plan_topic{"sacnav/explored_plan"};  ///< the explored plan (Rviz)
  ExploredPlanConfig explored;  ///< the explored map's grid and the plan's clearance
  std::string cmd_vel_topic{"cmd_vel"};
  std::string status_topic{"sacnav/status"};
  std::string path_topic{"sacnav/path"};
  std::string sectors_topic{"sacnav/sectors"};
  std::string odom_frame{"odom"};       ///< goals are transformed into this frame
  std::string base_frame{"base_link"};  ///< robot frame; the laser's mounting yaw is read from TF
  double control_rate{1.0 / SimConfig{}.dt};  ///< Hz, cmd_vel timer (training control period)
  double path_rate{2.0};                      ///< Hz, travelled path and sector markers
  double path_min_spacing{0.02};              ///< metres between recorded path poses
  int path_max_poses{5000};                   ///< count; oldest poses are dropped beyond it
  double transform_timeout{0.2};              ///< seconds to wait for a goal or laser transform
  double sector_half_width_deg{0.0};  ///< degrees; 0 = half the spacing of the training beams
  SafetyConfig safety;
  SafetyShieldConfig shield;  ///< collision monitor after the policy (off by default)
  RobotConfig robot;          ///< velocity (and acceleration) limits every command is clamped to
  LidarConfig lidar;          ///< the training sensor: sector count, angles, range cap

  void visit(FieldVisitor& v) {
    v.field("policy", policy);
    v.field("planner", planner);
    v.field("scan_topic", scan_topic);
    v.field("odom_topic", odom_topic);
    v.field("goal_topic", goal_topic);
    v.field("plan_topic", plan_topic);
    v.field("plan_lookahead", plan_lookahead, "m");
    v.field("plan_sight_margin", plan_sight_margin, "m (< 0 = off)");
    v.field("plan_sight_narrow_margin", plan_sight_narrow_margin, "m (< 0 = off)");
    v.choice("global_plan", global_plan, {"topic", "explored"});
    v.field("explored_map_margin", explored_map_margin, "m");
    v.field("explored_plan_topic", explored_plan_topic);
    v.field("cmd_vel_topic", cmd_vel_topic);
    v.field("status_topic", status_topic);
    v.field("path_topic", path_topic);
    v.field("sectors_topic", sectors_topic);
    v.field("odom_frame", odom_frame);
    v.field("base_frame", base_frame);
    v.field("control_rate", control_rate, "Hz");
    v.field("path_rate", path_rate, "Hz");
    v.field("path_min_spacing", path_min_spacing, "m");
    v.field("path_max_poses", path_max_poses, "count");
    v.field("transform_timeout", transform_timeout, "s");
    v.field("sector_half_width_deg", sector_half_width_deg, "deg (0 = half the beam spacing)");
    v.section("explored", explored);
    v.section("safety", safety);
    v.section("shield", shield);
    v.section("robot", robot);
    v.section("lidar", lidar);
  }
};
/// Throws InputError naming `source`, the parameter and the value for an unusable setting.
void validate_planner_node_config(const PlannerNodeConfig& config, const std::string& source);

/// The simulated laser of sacnav_sim (a TurtleBot3 LDS-like 360-beam scanner by default).
struct SimLaserConfig {
  int beams{360};                ///< count
  double angle_min_deg{-180.0};  ///< degrees, first beam, laser frame
  double angle_max_deg{179.0};   ///< degrees, last beam, laser frame
  double range_min{0.12};        ///< metres; closer readings are published as -Inf
  double range_max{3.5};         ///< metres; no return is published as +Inf
  double noise_stddev{0.0};      ///< metres, Gaussian range noise
  double mounting_yaw_deg{0.0};  ///< degrees, laser frame yaw relative to the base frame
  double rate{10.0};             ///< Hz

  void visit(FieldVisitor& v) {
    v.field("beams", beams, "count");
    v.field("angle_min_deg", angle_min_deg, "deg");
    v.field("angle_max_deg", angle_max_deg, "deg");
    v.field("range_min", range_min, "m");
    v.field("range_max", range_max, "m");
    v.field("noise_stddev", noise_stddev, "m");
    v.field("mounting_yaw_deg", mounting_yaw_deg, "deg");
    v.field("rate", rate, "Hz");
  }
};

/// Parameters of the sacnav_sim node.
struct SimNodeConfig {
  std::string scenario;  ///< scenario file (required)
  std::string scan_topic{"scan"};
  std::string odom_topic{"odom"};
  std::string cmd_vel_topic{"cmd_vel"};
  std::string collision_topic{"sacnav_sim/collision"};
  std::string obstacles_topic{"sacnav_sim/obstacles"};  ///< scenario obstacles as Rviz markers
  std::string odom_frame{"odom"};
  std::string base_frame{"base_link"};
  std::string laser_frame{"base_scan"};
  double step_period{0.02};     ///< seconds of simulated time per physics step
  double odom_rate{50.0};       ///< Hz
  double time_scale{1.0};       ///< simulated seconds per wall second (> 1 needs publish_clock)
  bool publish_clock{false};    ///< publish /clock (set /use_sim_time for the other nodes)
  double cmd_vel_timeout{0.5};  ///< seconds; the robot stops without a newer cmd_vel
  double duration{0.0};         ///< seconds of simulated time, then exit; 0 = run until shutdown
  std::int64_t seed{1};         ///< range noise seed
  SimLaserConfig laser;

  void visit(FieldVisitor& v) {
    v.field("scenario", scenario);
    v.field("scan_topic", scan_topic);
    v.field("odom_topic", odom_topic);
    v.field("cmd_vel_topic", cmd_vel_topic);
    v.field("collision_topic", collision_topic);
    v.field("obstacles_topic", obstacles_topic);
    v.field("odom_frame", odom_frame);
    v.field("base_frame", base_frame);
    v.field("laser_frame", laser_frame);
    v.field("step_period", step_period, "s");
    v.field("odom_rate", odom_rate, "Hz");
    v.field("time_scale", time_scale, "sim s per wall s");
    v.field("publish_clock", publish_clock);
    v.field("cmd_vel_timeout", cmd_vel_timeout, "s");
    v.field("duration", duration, "s (0 = until shutdown)");
    v.field("seed", seed, "seed");
    v.section("laser", laser);
  }
};
void validate_sim_node_config(const SimNodeConfig& config, const std::string& source);

/// The simulated laser as the simulator's sensor: beam angles in the robot frame (laser-frame
/// angles plus the mounting yaw), range cap and noise.
LidarConfig robot_frame_lidar(const SimLaserConfig& laser);

}  // namespace sacnav
