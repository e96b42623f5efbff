// sacnav_sim: the sacnav simulator as a ROS 1 robot. Loads a scenario (temporary obstacles
// included), consumes cmd_vel, publishes a dense LaserScan (REP 117: no return is +Inf, closer than
// range_min is -Inf), Odometry, TF odom -> base_link (and the static laser mount and map -> odom),
// and a collision flag. Runs in real time, or at time_scale with /clock.
// The odometry frame is the scenario's world frame, so the scenario's goal is a goal in "odom".
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <limits>
#include <vector>

#include "ros_params.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/ros_bridge/node_config.hpp"
#include "sacnav/ros_bridge/scan_converter.hpp"
#include "sacnav/sim/sim.hpp"

namespace sacnav {
namespace {

std::atomic<bool> g_stop_requested{false};
void request_stop(int) {
  g_stop_requested = true;
}

constexpr double kDeg = kPi / 180.0;
// With /clock the simulated clock starts here: a stamp of 0 means "latest" to tf2.
constexpr double kClockStart = 1.0;

geometry_msgs::Quaternion yaw_quaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

/// The scenario with its sensor replaced by the node's laser, beams expressed in the robot frame.
Scenario with_laser(Scenario scenario, const SimNodeConfig& config) {
  scenario.lidar = robot_frame_lidar(config.laser);
  scenario.sim.dt = config.step_period;
  scenario.compile();
  return scenario;
}

class SimNode {
 public:
  SimNode(ros::NodeHandle& handle, const SimNodeConfig& config, Scenario scenario)
      : config_(config), scenario_(with_laser(std::move(scenario), config)), rng_(config.seed) {
    scan_pub_ = handle.advertise<sensor_msgs::LaserScan>(config.scan_topic, 1);
    odom_pub_ = handle.advertise<nav_msgs::Odometry>(config.odom_topic, 1);
    collision_pub_ = handle.advertise<std_msgs::Bool>(config.collision_topic, 10);
    obstacles_pub_ =
        handle.advertise<visualization_msgs::MarkerArray>(config.obstacles_topic, 1, true);
    if (config.publish_clock) clock_pub_ = handle.advertise<rosgraph_msgs::Clock>("/clock", 1);
    cmd_sub_ = handle.subscribe(config.cmd_vel_topic, 1, &SimNode::on_cmd_vel, this,
                                ros::TransportHints().tcpNoDelay());
    reset_state(scenario_, state_, scenario_.start, rng_);
    scan_every_ = std::max(1L, std::lround(1.0 / (config.laser.rate * config.step_period)));
    odom_every_ = std::max(1L, std::lround(1.0 / (config.odom_rate * config.step_period)));
    preallocate();
    publish_static_frames();
    ROS_INFO(
        "sacnav_sim: scenario '%s' (%zu obstacles, %zu moving), %d-beam laser at %.1f Hz, step "
        "%.3f s, time scale %.2f%s",
        scenario_.name.c_str(), scenario_.obstacles.size(), scenario_.geometry.movers.size(),
        config.laser.beams, config.laser.rate, config.step_period, config.time_scale,
        config.publish_clock ? " (/clock)" : "");
  }

  /// Steps the simulator until shutdown (or `duration`), paced against the wall clock.
  void run() {
    const ros::WallTime wall_start = ros::WallTime::now();
    stamp_origin_ = config_.publish_clock ? kClockStart : ros::WallTime::now().toSec();
    publish_clock();
    publish_odom();
    publish_scan();
    publish_obstacles();
    std::int64_t steps = 0;
    const long obstacles_every = std::max(1L, std::lround(0.5 / config_.step_period));
    while (ros::ok() && !g_stop_requested) {
      if (config_.duration > 0.0 && state_.time >= config_.duration) break;
      // Wait until the wall clock reaches the next step, serving cmd_vel meanwhile.
      const double wall_due = (state_.time + config_.step_period) / config_.time_scale;
      for (;;) {
        const double wait = wall_due - (ros::WallTime::now() - wall_start).toSec();
        if (wait <= 0.0 || g_stop_requested || !ros::ok()) break;
        ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(std::min(wait, 0.005)));
      }
      ros::getGlobalCallbackQueue()->callAvailable();
      advance();
      ++steps;
      publish_clock();
      if (steps % odom_every_ == 0) publish_odom();
      if (steps % scan_every_ == 0) publish_scan();
      // Markers: moving obstacles with every scan, temporary ones twice a second.
      const bool moving = !scenario_.geometry.movers.empty() && steps % scan_every_ == 0;
      if (moving || (scenario_.geometry.has_temporary && steps % obstacles_every == 0)) {
        publish_obstacles();
      }
    }
    ROS_INFO("sacnav_sim: stopped at t=%.2f s after %ld steps, %ld collision steps", state_.time,
             static_cast<long>(steps), static_cast<long>(collision_steps_));
  }

 private:
  void preallocate() {
    const SimLaserConfig& laser = config_.laser;
    scan_msg_.header.frame_id = config_.laser_frame;
    scan_msg_.angle_min = static_cast<float>(laser.angle_min_deg * kDeg);
    scan_msg_.angle_max = static_cast<float>(laser.angle_max_deg * kDeg);
    scan_msg_.angle_increment =
        laser.beams > 1 ? static_cast<float>((laser.angle_max_deg - laser.angle_min_deg) * kDeg /
                                             (laser.beams - 1))
                        : 0.0f;
    scan_msg_.scan_time = static_cast<float>(1.0 / laser.rate);
    scan_msg_.time_increment = 0.0f;
    scan_msg_.range_min = static_cast<float>(laser.range_min);
    scan_msg_.range_max = static_cast<float>(laser.range_max);
    scan_msg_.ranges.resize(static_cast<std::size_t>(laser.beams));
    odom_msg_.header.frame_id = config_.odom_frame;
    odom_msg_.child_frame_id = config_.base_frame;
    odom_tf_.header.frame_id = config_.odom_frame;
    odom_tf_.child_frame_id = config_.base_frame;
  }

  // The scenario's obstacles for Rviz, in the odometry (world) frame: temporary ones are added
  // and deleted as they appear and vanish (refreshed twice a second); moving ones (blue) follow
  // the simulator's poses (refreshed with every scan).
  void publish_obstacles() {
    if (obstacle_markers_.markers.empty()) {
      obstacle_markers_.markers.resize(scenario_.obstacles.size());
      marker_mover_.assign(scenario_.obstacles.size(), -1);
      const auto& movers = scenario_.geometry.movers;
      for (std::size_t k = 0; k < movers.size(); ++k) {
        marker_mover_[static_cast<std::size_t>(movers[k].obstacle)] = static_cast<int>(k);
      }
      for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) {
        const Obstacle& o = scenario_.obstacles[i];
        visualization_msgs::Marker& m = obstacle_markers_.markers[i];
        m.header.frame_id = config_.odom_frame;
        m.ns = "sacnav_obstacles";
        m.id = static_cast<int>(i);
        m.pose.orientation.w = 1.0;
        m.color.r = m.color.g = o.temporary() ? 0.9f : 0.5f;
        m.color.b = o.temporary() ? 0.3f : 0.5f;
        if (o.moving()) {
          m.color.r = 0.2f;
          m.color.g = 0.4f;
          m.color.b = 0.9f;
        }
        m.color.a = 1.0f;
        m.scale.z = 0.3;
        m.pose.position.z = 0.15;
        if (o.kind == Obstacle::Kind::kCircle) {
          m.type = visualization_msgs::Marker::CYLINDER;
          m.pose.position.x = o.circle.center.x;
          m.pose.position.y = o.circle.center.y;
          m.scale.x = m.scale.y = 2.0 * o.circle.radius;
        } else if (o.kind == Obstacle::Kind::kBox) {
          m.type = visualization_msgs::Marker::CUBE;
          m.pose.position.x = o.box_center.x;
          m.pose.position.y = o.box_center.y;
          m.pose.orientation = yaw_quaternion(o.box_yaw);
          m.scale.x = o.box_width;
          m.scale.y = o.box_height;
        } else {
          m.type = visualization_msgs::Marker::LINE_STRIP;
          m.scale.x = 0.03;
          m.pose.position.z = 0.0;
          for (const Vec2& p : o.polygon.points) {
            geometry_msgs::Point q;
            q.x = p.x;
            q.y = p.y;
            m.points.push_back(q);
          }
          if (!m.points.empty()) m.points.push_back(m.points.front());
        }
      }
    }
    for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) {
      visualization_msgs::Marker& m = obstacle_markers_.markers[i];
      m.header.stamp = stamp(state_.time);
      m.action = scenario_.obstacles[i].active_at(state_.time) ? visualization_msgs::Marker::ADD
                                                               : visualization_msgs::Marker::DELETE;
      if (marker_mover_[i] >= 0) {
        const Pose2& p = state_.obstacle_poses[static_cast<std::size_t>(marker_mover_[i])];
        m.pose.position.x = p.x;
        m.pose.position.y = p.y;
        m.pose.orientation = yaw_quaternion(p.yaw);
      }
    }
    obstacles_pub_.publish(obstacle_markers_);
  }

  void publish_static_frames() {
    std::vector<geometry_msgs::TransformStamped> frames(2);
    frames[0].header.stamp = stamp(0.0);
    frames[0].header.frame_id = config_.base_frame;
    frames[0].child_frame_id = config_.laser_frame;
    frames[0].transform.rotation = yaw_quaternion(config_.laser.mounting_yaw_deg * kDeg);
    frames[1].header.stamp = stamp(0.0);
    frames[1].header.frame_id = "map";
    frames[1].child_frame_id = config_.odom_frame;
    frames[1].transform.rotation.w = 1.0;
    static_broadcaster_.sendTransform(frames);
  }

  ros::Time stamp(double sim_time) const { return ros::Time(stamp_origin_ + sim_time); }

  void on_cmd_vel(const geometry_msgs::Twist::ConstPtr& msg) {
    if (!std::isfinite(msg->linear.x) || !std::isfinite(msg->angular.z)) {
      ROS_ERROR_THROTTLE(1.0, "sacnav_sim: non-finite cmd_vel ignored");
      return;
    }
    command_ = {msg->angular.z, msg->linear.x};
    command_time_ = state_.time;
    has_command_ = true;
  }

  // One physics step. A step into contact is undone (the robot stops at the obstacle) and
  // reported.
  void advance() {
    Action action{};
    if (has_command_ && state_.time - command_time_ <= config_.cmd_vel_timeout) action = command_;
    const Pose2 before = state_.pose;
    step(scenario_, state_, action, rng_);
    if (state_.collided) {
      if (!in_contact_) {
        ROS_WARN("sacnav_sim: collision%s at (%.3f, %.3f), t=%.2f s",
                 state_.collided_moving ? " with a moving obstacle" : "", state_.pose.x,
                 state_.pose.y, state_.time);
      }
      in_contact_ = true;
      ++collision_steps_;
      collided_since_report_ = true;
      state_.pose = before;
      state_.v = state_.omega = 0.0;
      scan(scenario_, state_.pose, state_.time, state_.ranges.data(), rng_,
           state_.obstacle_poses.empty() ? nullptr : state_.obstacle_poses.data());
    } else {
      in_contact_ = false;
    }
  }

  void publish_clock() {
    if (!config_.publish_clock) return;
    clock_msg_.clock = stamp(state_.time);
    clock_pub_.publish(clock_msg_);
  }

  void publish_odom() {
    const ros::Time now = stamp(state_.time);
    odom_msg_.header.stamp = now;
    odom_msg_.pose.pose.position.x = state_.pose.x;
    odom_msg_.pose.pose.position.y = state_.pose.y;
    odom_msg_.pose.pose.orientation = yaw_quaternion(state_.pose.yaw);
    odom_msg_.twist.twist.linear.x = state_.v;
    odom_msg_.twist.twist.angular.z = state_.omega;
    odom_pub_.publish(odom_msg_);
    odom_tf_.header.stamp = now;
    odom_tf_.transform.translation.x = state_.pose.x;
    odom_tf_.transform.translation.y = state_.pose.y;
    odom_tf_.transform.rotation = odom_msg_.pose.pose.orientation;
    broadcaster_.sendTransform(odom_tf_);
    collision_msg_.data = collided_since_report_;
    collision_pub_.publish(collision_msg_);
    collided_since_report_ = false;
  }

  void publish_scan() {
    scan_msg_.header.stamp = stamp(state_.time);
    ranges_to_rep117(state_.ranges.data(), state_.ranges.size(), config_.laser.range_min,
                     config_.laser.range_max, scan_msg_.ranges.data());
    scan_pub_.publish(scan_msg_);
  }

  SimNodeConfig config_;
  Scenario scenario_;
  Rng rng_;
  SimState state_;
  ros::Publisher scan_pub_, odom_pub_, collision_pub_, clock_pub_, obstacles_pub_;
  ros::Subscriber cmd_sub_;
  tf2_ros::TransformBroadcaster broadcaster_;
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  sensor_msgs::LaserScan scan_msg_;
  nav_msgs::Odometry odom_msg_;
  geometry_msgs::TransformStamped odom_tf_;
  std_msgs::Bool collision_msg_;
  rosgraph_msgs::Clock clock_msg_;
  visualization_msgs::MarkerArray obstacle_markers_;
  std::vector<int> marker_mover_;  ///< per obstacle: its index in geometry.movers, or -1
  Action command_{};
  double command_time_{0.0};
  bool has_command_{false};
  bool in_contact_{false};
  bool collided_since_report_{false};
  std::int64_t collision_steps_{0};
  long scan_every_{1};
  long odom_every_{1};
  double stamp_origin_{0.0};
};

int run(int argc, char** argv) {
  if (print_params_requested(argc, argv, param_table_markdown_for<SimNodeConfig>())) return 0;
  ros::init(argc, argv, "sacnav_sim", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  ros::NodeHandle handle;
  ros::NodeHandle private_handle("~");
  std::unique_ptr<SimNode> node;
  try {
    const SimNodeConfig config = config_from_ros<SimNodeConfig>(private_handle);
    validate_sim_node_config(config, private_handle.getNamespace());
    node = std::make_unique<SimNode>(handle, config, load_scenario(config.scenario));
  } catch (const InputError& e) {
    ROS_FATAL("sacnav_sim: %s", e.what());
    std::fprintf(stderr, "sacnav_sim: %s\n", e.what());
    return 2;
  }
  node->run();
  node.reset();
  ros::shutdown();
  return 0;
}

}  // namespace
}  // namespace sacnav

int main(int argc, char** argv) {
  try {
    return sacnav::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sacnav_sim: internal failure: %s\n", e.what());
    return 1;
  }
}
