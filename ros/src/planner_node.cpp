// sacnav_planner: a trained policy (or a classical planner) as a ROS 1 local planner.
// Subscribes scan, odom, move_base_simple/goal and (optionally) plan, a nav_msgs/Path from any
// global planner whose sub-goal the policy follows (or, with global_plan explored, plans on its own
// map of the scans and publishes that plan); publishes cmd_vel on a timer at the control rate, a
// status line, the travelled path and the sector readings. The decisions (freshness,
// goal, NaN, limits) are made by the ROS-free sacnav::ControlCore; this file only moves messages.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "ros_params.hpp"
#include "sacnav/core/error.hpp"
#ifdef SACNAV_HAVE_PLANNERS
#include "sacnav/planners/planner_factory.hpp"
#endif
#include "sacnav/ros_bridge/control_core.hpp"
#include "sacnav/ros_bridge/node_config.hpp"
#ifdef SACNAV_HAVE_POLICY_FILE
#include "sacnav/rl/mlp_policy.hpp"
#endif

namespace sacnav {
namespace {

std::atomic<bool> g_stop_requested{false};
void request_stop(int) {
  g_stop_requested = true;
}

/// The node's parameters: its own config plus the classical planners' settings.
struct PlannerNodeParams {
  PlannerNodeConfig node;
#ifdef SACNAV_HAVE_PLANNERS
  PlannerConfig planners;
#endif

  void visit(FieldVisitor& v) {
    node.visit(v);
#ifdef SACNAV_HAVE_PLANNERS
    v.section("planners", planners);
#endif
  }
};

std::unique_ptr<Policy> make_policy(const PlannerNodeParams& params, const std::string& source) {
  const PlannerNodeConfig& config = params.node;
  if (!config.policy.empty()) {
#ifdef SACNAV_HAVE_POLICY_FILE
    PolicyFile file = load_policy_file(config.policy);
    if (file.beams != config.lidar.beams || file.range_max != config.lidar.range_max) {
      throw InputError(source + ": policy file '" + config.policy + "' was trained with " +
                       std::to_string(file.beams) + " beams capped at " +
                       std::to_string(file.range_max) +
                       " m, but lidar/beams = " + std::to_string(config.lidar.beams) +
                       " and lidar/range_max = " + std::to_string(config.lidar.range_max) +
                       ": set them to match");
    }
    return std::make_unique<MlpPolicy>(std::move(file));
#else
    throw InputError(source + ": parameter 'policy': this build has no policy-file loader");
#endif
  }
#ifdef SACNAV_HAVE_PLANNERS
  validate_planner_config(params.planners, source);
  Scenario robot_setup;  // the planners read robot limits, lidar layout and control period
  robot_setup.robot = config.robot;
  robot_setup.lidar = config.lidar;
  robot_setup.sim.dt = 1.0 / config.control_rate;
  return make_planner(config.planner, robot_setup, params.planners);
#else
  throw InputError(source + ": parameter 'planner': this build has no classical planners");
#endif
}

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& handle, const PlannerNodeConfig& config,
              std::unique_ptr<Policy> policy)
      : config_(config),
        policy_(std::move(policy)),
        core_(config, *policy_),
        listener_(tf_buffer_) {
    cmd_pub_ = handle.advertise<geometry_msgs::Twist>(config.cmd_vel_topic, 1);
    status_pub_ = handle.advertise<std_msgs::String>(config.status_topic, 1);
    path_pub_ = handle.advertise<nav_msgs::Path>(config.path_topic, 1, true);
    sectors_pub_ = handle.advertise<visualization_msgs::MarkerArray>(config.sectors_topic, 1);
    scan_sub_ = handle.subscribe(config.scan_topic, 1, &PlannerNode::on_scan, this,
                                 ros::TransportHints().tcpNoDelay());
    odom_sub_ = handle.subscribe(config.odom_topic, 1, &PlannerNode::on_odom, this,
                                 ros::TransportHints().tcpNoDelay());
    goal_sub_ = handle.subscribe(config.goal_topic, 1, &PlannerNode::on_goal, this);
    if (config.global_plan == "explored") {
      explored_pub_ = handle.advertise<nav_msgs::Path>(config.explored_plan_topic, 1, true);
      ROS_INFO(
          "sacnav_planner: global plan 'explored': planning on its own map of the scans "
          "(%.3g m cells, %.3g m clearance), published on %s; %s is not read",
          config.explored.cell, config.explored.clearance, config.explored_plan_topic.c_str(),
          config.plan_topic.c_str());
    } else {
      plan_sub_ = handle.subscribe(config.plan_topic, 1, &PlannerNode::on_plan, this);
    }
    preallocate();
    control_timer_ = handle.createTimer(ros::Duration(1.0 / config.control_rate),
                                        &PlannerNode::on_control, this);
    path_timer_ =
        handle.createTimer(ros::Duration(1.0 / config.path_rate), &PlannerNode::on_visuals, this);
    ROS_INFO("sacnav_planner: %s, %d sectors, cmd_vel at %.1f Hz, scan/odom timeouts %.2f/%.2f s",
             policy_->name().c_str(), core_.converter().layout().sectors, config.control_rate,
             config.safety.scan_timeout, config.safety.odom_timeout);
  }

  /// Zero velocity, several times (the last commands before the node goes away).
  void stop_robot() {
    core_.shutdown();
    const geometry_msgs::Twist zero;
    for (int i = 0; i < 3; ++i) {
      cmd_pub_.publish(zero);
      ros::WallDuration(0.02).sleep();
    }
  }

 private:
  // Every message the callbacks fill is sized here, so the callbacks do not allocate.
  void preallocate() {
    status_msg_.data.reserve(kStatusCapacity);
    path_msg_.header.frame_id = config_.odom_frame;
    path_msg_.poses.reserve(static_cast<std::size_t>(config_.path_max_poses));
    const int sectors = core_.converter().layout().sectors;
    markers_.markers.resize(2);
    visualization_msgs::Marker& rays = markers_.markers[0];
    rays.header.frame_id = config_.base_frame;
    rays.ns = "sacnav_sectors";
    rays.id = 0;
    rays.type = visualization_msgs::Marker::LINE_LIST;
    rays.action = visualization_msgs::Marker::ADD;
    rays.pose.orientation.w = 1.0;
    rays.scale.x = 0.01;
    rays.color.a = 1.0;
    rays.points.resize(2 * static_cast<std::size_t>(sectors));
    rays.colors.resize(2 * static_cast<std::size_t>(sectors));
    visualization_msgs::Marker& goal = markers_.markers[1];
    goal.header.frame_id = config_.odom_frame;
    goal.ns = "sacnav_goal";
    goal.id = 1;
    goal.type = visualization_msgs::Marker::CYLINDER;
    goal.pose.orientation.w = 1.0;
    goal.scale.x = goal.scale.y = 2.0 * config_.safety.goal_tolerance;
    goal.scale.z = 0.02;
    goal.color.g = 1.0;
    goal.color.a = 0.5;
  }

  void on_scan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    const double now = ros::Time::now().toSec();
    // The laser's mounting yaw, looked up once per laser frame (a mount is static).
    if (msg->header.frame_id != laser_frame_ || !have_mount_) {
      laser_frame_ = msg->header.frame_id;
      have_mount_ = false;
      if (laser_frame_.empty() || laser_frame_ == config_.base_frame) {
        mounting_yaw_ = 0.0;
        have_mount_ = true;
      } else {
        try {
          const geometry_msgs::TransformStamped mount =
              tf_buffer_.lookupTransform(config_.base_frame, laser_frame_, ros::Time(0),
                                         ros::Duration(config_.transform_timeout));
          mounting_yaw_ = tf2::getYaw(mount.transform.rotation);
          have_mount_ = std::isfinite(mounting_yaw_);
          ROS_INFO("sacnav_planner: laser frame '%s' is mounted at yaw %.3f rad",
                   laser_frame_.c_str(), mounting_yaw_);
        } catch (const tf2::TransformException& e) {
          ROS_WARN_THROTTLE(2.0, "sacnav_planner: no transform %s <- %s: %s (scan dropped)",
                            config_.base_frame.c_str(), laser_frame_.c_str(), e.what());
          return;
        }
      }
    }
    LaserScanView view;
    view.angle_min = msg->angle_min;
    view.angle_increment = msg->angle_increment;
    view.range_min = msg->range_min;
    view.range_max = msg->range_max;
    view.ranges = msg->ranges.data();
    view.count = msg->ranges.size();
    const ScanCheck check = core_.on_scan(view, mounting_yaw_, now);
    if (check != ScanCheck::kOk) {
      ROS_WARN_THROTTLE(2.0, "sacnav_planner: scan rejected: %s", scan_check_name(check));
    }
  }

  void on_odom(const nav_msgs::Odometry::ConstPtr& msg) {
    if (!msg->header.frame_id.empty() && msg->header.frame_id != config_.odom_frame) {
      ROS_WARN_THROTTLE(5.0, "sacnav_planner: odometry in frame '%s', expected '%s'",
                        msg->header.frame_id.c_str(), config_.odom_frame.c_str());
    }
    const auto& p = msg->pose.pose;
    core_.on_odom({p.position.x, p.position.y, tf2::getYaw(p.orientation)},
                  ros::Time::now().toSec());
  }

  void on_goal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    geometry_msgs::PoseStamped goal = *msg;
    if (!goal.header.frame_id.empty() && goal.header.frame_id != config_.odom_frame) {
      try {
        geometry_msgs::PoseStamped latest = *msg;
        latest.header.stamp = ros::Time(0);  // latest transform: a goal is a place, not a moment
        tf_buffer_.transform(latest, goal, config_.odom_frame,
                             ros::Duration(config_.transform_timeout));
      } catch (const tf2::TransformException& e) {
        ROS_ERROR("sacnav_planner: goal ignored, no transform %s <- %s: %s",
                  config_.odom_frame.c_str(), msg->header.frame_id.c_str(), e.what());
        return;
      }
    }
    const double x = goal.pose.position.x;
    const double y = goal.pose.position.y;
    if (!std::isfinite(x) || !std::isfinite(y)) {
      ROS_ERROR("sacnav_planner: goal ignored, non-finite position (%f, %f)", x, y);
      return;
    }
    // A goal from the goal topic replaces a plan that ends elsewhere: the policy must not keep
    // following the old plan's sub-goal (a global planner re-plans and publishes a new one).
    // (With the explored plan the core starts a new map and plan itself.)
    const std::vector<Vec2>& plan = core_.plan().points();
    if (config_.global_plan != "explored" && !plan.empty() &&
        std::hypot(plan.back().x - x, plan.back().y - y) > 1e-6) {
      core_.set_plan({});
      ROS_INFO("sacnav_planner: the new goal drops the plan");
    }
    try {
      core_.set_goal({x, y});
    } catch (const InputError& e) {
      ROS_ERROR("sacnav_planner: goal ignored: %s", e.what());
      return;
    }
    published_plans_ = -1;  // the new goal's first explored plan is published
    markers_.markers[1].pose.position.x = x;
    markers_.markers[1].pose.position.y = y;
    ROS_INFO("sacnav_planner: new goal (%.3f, %.3f) in '%s'", x, y, config_.odom_frame.c_str());
  }

  // A global plan: every pose into the odometry frame with the latest transform of the path's
  // frame (a plan is a set of places), then the core follows it; an empty path clears the plan.
  void on_plan(const nav_msgs::Path::ConstPtr& msg) {
    std::vector<Vec2> points;
    points.reserve(msg->poses.size());
    for (const geometry_msgs::PoseStamped& pose : msg->poses) {
      geometry_msgs::PoseStamped in_odom = pose;
      const std::string& frame =
          pose.header.frame_id.empty() ? msg->header.frame_id : pose.header.frame_id;
      if (!frame.empty() && frame != config_.odom_frame) {
        try {
          geometry_msgs::PoseStamped latest = pose;
          latest.header.frame_id = frame;
          latest.header.stamp = ros::Time(0);
          tf_buffer_.transform(latest, in_odom, config_.odom_frame,
                               ros::Duration(config_.transform_timeout));
        } catch (const tf2::TransformException& e) {
          ROS_ERROR("sacnav_planner: plan ignored, no transform %s <- %s: %s",
                    config_.odom_frame.c_str(), frame.c_str(), e.what());
          return;
        }
      }
      points.push_back({in_odom.pose.position.x, in_odom.pose.position.y});
    }
    try {
      core_.set_plan(points);
    } catch (const InputError& e) {
      ROS_ERROR("sacnav_planner: plan ignored: %s", e.what());
      return;
    }
    if (!points.empty()) {
      markers_.markers[1].pose.position.x = points.back().x;
      markers_.markers[1].pose.position.y = points.back().y;
    }
    ROS_INFO_THROTTLE(5.0, "sacnav_planner: following a plan of %zu poses", points.size());
  }

  void on_control(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    const ControlOutput out = core_.tick(now.toSec());
    twist_.linear.x = out.command.v;
    twist_.angular.z = out.command.omega;
    cmd_pub_.publish(twist_);

    if (out.state != last_state_) {
      ROS_INFO("sacnav_planner: %s -> %s", control_state_name(last_state_),
               control_state_name(out.state));
      last_state_ = out.state;
    }
    char line[kStatusCapacity];
    const int n = std::snprintf(
        line, sizeof line,
        "state=%s goal_reached=%d stale_input=%d stale_scan=%d stale_odom=%d collision_risk=%d "
        "shielded=%d goal_distance=%.3f min_range=%.3f v=%.3f omega=%.3f",
        control_state_name(out.state), out.state == ControlState::kGoalReached,
        out.stale_scan || out.stale_odom, out.stale_scan, out.stale_odom, out.collision_risk,
        out.shielded, out.goal_distance, out.min_range, out.command.v, out.command.omega);
    status_msg_.data.assign(line, static_cast<std::size_t>(std::max(0, n)));
    status_pub_.publish(status_msg_);
    record_path(now);
  }

  void record_path(const ros::Time& now) {
    const Pose2 pose = core_.pose();
    if (!path_msg_.poses.empty()) {
      const auto& last = path_msg_.poses.back().pose.position;
      if (std::hypot(pose.x - last.x, pose.y - last.y) < config_.path_min_spacing) return;
    }
    if (path_msg_.poses.size() == path_msg_.poses.capacity()) {
      path_msg_.poses.erase(path_msg_.poses.begin());  // full: drop the oldest, no reallocation
    }
    path_msg_.poses.emplace_back();
    geometry_msgs::PoseStamped& p = path_msg_.poses.back();
    p.header.stamp = now;
    p.header.frame_id = config_.odom_frame;  // fits the small-string buffer for usual names
    p.pose.position.x = pose.x;
    p.pose.position.y = pose.y;
    p.pose.orientation.z = std::sin(0.5 * pose.yaw);
    p.pose.orientation.w = std::cos(0.5 * pose.yaw);
  }

  void on_visuals(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    path_msg_.header.stamp = now;
    path_pub_.publish(path_msg_);
    // One ray per sector, from the robot centre to its reading; red below the collision-risk
    // distance, yellow below twice it, green otherwise.
    visualization_msgs::Marker& rays = markers_.markers[0];
    rays.header.stamp = now;
    const std::vector<double>& sectors = core_.sectors();
    for (std::size_t k = 0; k < sectors.size(); ++k) {
      const double a = core_.converter().sector_angle(static_cast<int>(k));
      const double r = sectors[k];
      rays.points[2 * k].x = rays.points[2 * k].y = 0.0;
      rays.points[2 * k + 1].x = r * std::cos(a);
      rays.points[2 * k + 1].y = r * std::sin(a);
      const double risk = config_.safety.collision_risk_distance;
      std_msgs::ColorRGBA c;
      c.a = 1.0f;
      c.r = r < 2.0 * risk ? 1.0f : 0.0f;
      c.g = r < risk ? 0.0f : 1.0f;
      rays.colors[2 * k] = rays.colors[2 * k + 1] = c;
    }
    // The explored plan, whenever the core made a new one.
    if (explored_pub_ && core_.explored_plans() != published_plans_) {
      published_plans_ = core_.explored_plans();
      explored_msg_.header.frame_id = config_.odom_frame;
      explored_msg_.header.stamp = now;
      explored_msg_.poses.clear();
      for (const Vec2& q : core_.plan().points()) {
        explored_msg_.poses.emplace_back();
        geometry_msgs::PoseStamped& p = explored_msg_.poses.back();
        p.header = explored_msg_.header;
        p.pose.position.x = q.x;
        p.pose.position.y = q.y;
        p.pose.orientation.w = 1.0;
      }
      explored_pub_.publish(explored_msg_);
    }
    visualization_msgs::Marker& goal = markers_.markers[1];
    goal.header.stamp = now;
    goal.action =
        core_.has_goal() ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;
    sectors_pub_.publish(markers_);
  }

  static constexpr std::size_t kStatusCapacity = 256;
  PlannerNodeConfig config_;
  std::unique_ptr<Policy> policy_;
  ControlCore core_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener listener_;
  ros::Publisher cmd_pub_, status_pub_, path_pub_, sectors_pub_, explored_pub_;
  ros::Subscriber scan_sub_, odom_sub_, goal_sub_, plan_sub_;
  ros::Timer control_timer_, path_timer_;
  geometry_msgs::Twist twist_;
  std_msgs::String status_msg_;
  nav_msgs::Path path_msg_;
  nav_msgs::Path explored_msg_;  // the explored plan (global_plan explored)
  int published_plans_{0};
  visualization_msgs::MarkerArray markers_;
  std::string laser_frame_;
  double mounting_yaw_{0.0};
  bool have_mount_{false};
  ControlState last_state_{ControlState::kWaitingForInput};
};

int run(int argc, char** argv) {
  if (print_params_requested(argc, argv, param_table_markdown_for<PlannerNodeParams>())) return 0;
  ros::init(argc, argv, "sacnav_planner", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  ros::NodeHandle handle;
  ros::NodeHandle private_handle("~");
  std::unique_ptr<PlannerNode> node;
  try {
    const PlannerNodeParams params = config_from_ros<PlannerNodeParams>(private_handle);
    validate_planner_node_config(params.node, private_handle.getNamespace());
    node = std::make_unique<PlannerNode>(handle, params.node,
                                         make_policy(params, private_handle.getNamespace()));
  } catch (const InputError& e) {
    ROS_FATAL("sacnav_planner: %s", e.what());
    std::fprintf(stderr, "sacnav_planner: %s\n", e.what());
    return 2;
  }
  // Callbacks run here, on this thread; the TF listener has its own. Whatever ends the loop, the
  // last commands are zero.
  try {
    while (ros::ok() && !g_stop_requested) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    }
  } catch (...) {
    node->stop_robot();
    throw;
  }
  node->stop_robot();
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
    std::fprintf(stderr, "sacnav_planner: internal failure: %s\n", e.what());
    return 1;
  }
}
