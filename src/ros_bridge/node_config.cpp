#include "sacnav/ros_bridge/node_config.hpp"

#include <cmath>
#include <sstream>

#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

[[noreturn]] void reject(const std::string& source, const std::string& name,
                         const std::string& value, const std::string& why) {
  throw InputError(source + ": parameter '" + name + "' = " + value + ": " + why);
}

void require_positive(const std::string& source, const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    reject(source, name, number(value), "must be a positive number");
  }
}

void require_non_negative(const std::string& source, const char* name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    reject(source, name, number(value), "must be a non-negative number");
  }
}

void require_topic(const std::string& source, const char* name, const std::string& value) {
  if (value.empty()) reject(source, name, "''", "must not be empty");
}

}  // namespace

void validate_planner_node_config(const PlannerNodeConfig& c, const std::string& source) {
  if (c.policy.empty() && c.planner.empty()) {
    reject(source, "policy", "''", "give a policy file, or a classical planner in 'planner'");
  }
  if (!c.policy.empty() && !c.planner.empty()) {
    reject(source, "planner", "'" + c.planner + "'", "give either 'policy' or 'planner', not both");
  }
  validate_safety_shield_config(c.shield, source);
  require_topic(source, "scan_topic", c.scan_topic);
  require_topic(source, "odom_topic", c.odom_topic);
  require_topic(source, "goal_topic", c.goal_topic);
  require_topic(source, "cmd_vel_topic", c.cmd_vel_topic);
  require_topic(source, "status_topic", c.status_topic);
  require_topic(source, "path_topic", c.path_topic);
  require_topic(source, "sectors_topic", c.sectors_topic);
  require_topic(source, "odom_frame", c.odom_frame);
  require_topic(source, "base_frame", c.base_frame);
  require_positive(source, "control_rate", c.control_rate);
  require_positive(source, "path_rate", c.path_rate);
  require_non_negative(source, "path_min_spacing", c.path_min_spacing);
  require_positive(source, "plan_lookahead", c.plan_lookahead);
  if (!(c.plan_sight_margin <= 1.0)) {
    reject(source, "plan_sight_margin", std::to_string(c.plan_sight_margin),
           "must be at most 1 m (negative: off)");
  }
  if (!(c.plan_sight_narrow_margin <= 1.0)) {
    reject(source, "plan_sight_narrow_margin", std::to_string(c.plan_sight_narrow_margin),
           "must be at most 1 m (negative: off)");
  }
  if (c.global_plan != "topic" && c.global_plan != "explored") {
    reject(source, "global_plan", "'" + c.global_plan + "'", "must be topic or explored");
  }
  if (!(c.explored_map_margin > 0.0 && c.explored_map_margin <= 1000.0)) {
    reject(source, "explored_map_margin", number(c.explored_map_margin), "must be in (0, 1000] m");
  }
  require_topic(source, "explored_plan_topic", c.explored_plan_topic);
  validate_explored_plan_config(c.explored, source, "explored/");
  if (c.path_max_poses < 2) {
    reject(source, "path_max_poses", std::to_string(c.path_max_poses), "must be at least 2");
  }
  require_non_negative(source, "transform_timeout", c.transform_timeout);
  require_non_negative(source, "sector_half_width_deg", c.sector_half_width_deg);
  require_positive(source, "safety/scan_timeout", c.safety.scan_timeout);
  require_positive(source, "safety/odom_timeout", c.safety.odom_timeout);
  require_non_negative(source, "safety/goal_tolerance", c.safety.goal_tolerance);
  require_non_negative(source, "safety/collision_risk_distance", c.safety.collision_risk_distance);
  const RobotConfig& r = c.robot;
  for (const auto& [name, value] : {std::pair<const char*, double>{"robot/radius", r.radius},
                                    {"robot/omega_min", r.omega_min},
                                    {"robot/omega_max", r.omega_max},
                                    {"robot/v_min", r.v_min},
                                    {"robot/v_max", r.v_max},
                                    {"robot/max_linear_accel", r.max_linear_accel},
                                    {"robot/max_angular_accel", r.max_angular_accel}}) {
    if (!std::isfinite(value)) reject(source, name, number(value), "must be finite");
  }
  if (r.omega_min > 0.0 || r.omega_max < 0.0 || r.omega_min > r.omega_max) {
    reject(source, "robot/omega_max", number(r.omega_max),
           "need omega_min <= 0 <= omega_max (omega_min = " + number(r.omega_min) + ")");
  }
  if (r.v_min > 0.0 || r.v_max < 0.0 || r.v_min > r.v_max) {
    reject(source, "robot/v_max", number(r.v_max),
           "need v_min <= 0 <= v_max (v_min = " + number(r.v_min) + ")");
  }
  require_non_negative(source, "robot/max_linear_accel", r.max_linear_accel);
  require_non_negative(source, "robot/max_angular_accel", r.max_angular_accel);
  if (c.lidar.beams < 1) {
    reject(source, "lidar/beams", std::to_string(c.lidar.beams), "must be at least 1");
  }
  if (!(c.lidar.angle_min_deg <= c.lidar.angle_max_deg) ||
      c.lidar.angle_max_deg - c.lidar.angle_min_deg > 360.0) {
    reject(source, "lidar/angle_max_deg", number(c.lidar.angle_max_deg),
           "need angle_min_deg <= angle_max_deg <= angle_min_deg + 360 (angle_min_deg = " +
               number(c.lidar.angle_min_deg) + ")");
  }
  require_positive(source, "lidar/range_max", c.lidar.range_max);
}

void validate_sim_node_config(const SimNodeConfig& c, const std::string& source) {
  if (c.scenario.empty()) reject(source, "scenario", "''", "a scenario file is required");
  require_topic(source, "scan_topic", c.scan_topic);
  require_topic(source, "odom_topic", c.odom_topic);
  require_topic(source, "cmd_vel_topic", c.cmd_vel_topic);
  require_topic(source, "collision_topic", c.collision_topic);
  require_topic(source, "obstacles_topic", c.obstacles_topic);
  require_topic(source, "odom_frame", c.odom_frame);
  require_topic(source, "base_frame", c.base_frame);
  require_topic(source, "laser_frame", c.laser_frame);
  require_positive(source, "step_period", c.step_period);
  require_positive(source, "odom_rate", c.odom_rate);
  require_positive(source, "time_scale", c.time_scale);
  if (c.time_scale != 1.0 && !c.publish_clock) {
    reject(source, "time_scale", number(c.time_scale),
           "a time scale other than 1 needs publish_clock: true (and /use_sim_time)");
  }
  require_positive(source, "cmd_vel_timeout", c.cmd_vel_timeout);
  require_non_negative(source, "duration", c.duration);
  const SimLaserConfig& l = c.laser;
  if (l.beams < 1) reject(source, "laser/beams", std::to_string(l.beams), "must be at least 1");
  if (!(l.angle_min_deg <= l.angle_max_deg) || l.angle_max_deg - l.angle_min_deg > 360.0) {
    reject(source, "laser/angle_max_deg", number(l.angle_max_deg),
           "need angle_min_deg <= angle_max_deg <= angle_min_deg + 360");
  }
  if (l.beams > 1 && l.angle_min_deg == l.angle_max_deg) {
    reject(source, "laser/angle_max_deg", number(l.angle_max_deg),
           "several beams need angle_max_deg > angle_min_deg");
  }
  require_non_negative(source, "laser/range_min", l.range_min);
  require_positive(source, "laser/range_max", l.range_max);
  if (l.range_min >= l.range_max) {
    reject(source, "laser/range_min", number(l.range_min), "must be below laser/range_max");
  }
  require_non_negative(source, "laser/noise_stddev", l.noise_stddev);
  if (!std::isfinite(l.mounting_yaw_deg)) {
    reject(source, "laser/mounting_yaw_deg", number(l.mounting_yaw_deg), "must be finite");
  }
  require_positive(source, "laser/rate", l.rate);
}

LidarConfig robot_frame_lidar(const SimLaserConfig& laser) {
  LidarConfig lidar;
  lidar.beams = laser.beams;
  lidar.angle_min_deg = laser.angle_min_deg + laser.mounting_yaw_deg;
  lidar.angle_max_deg = laser.angle_max_deg + laser.mounting_yaw_deg;
  lidar.range_max = laser.range_max;
  lidar.noise_stddev = laser.noise_stddev;
  return lidar;
}

}  // namespace sacnav
