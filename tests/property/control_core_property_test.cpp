// Property: the ROS control core, fed a million random scans, odometry messages (NaN, jumps, time
// going backwards) and goals, only ever commands finite velocities within the robot limits, and
// zero whenever an input is stale or missing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/ros_bridge/control_core.hpp"

namespace sacnav {
namespace {

constexpr int kEvents = 1000000;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A policy that answers with anything: in range, far out of range, infinite or NaN, or throws.
class WildPolicy final : public Policy {
 public:
  explicit WildPolicy(Rng& rng) : rng_(rng) {}
  void reset() override {}
  Action act(const Observation& obs) override {
    for (double r : obs.ranges) EXPECT_TRUE(std::isfinite(r));
    const double u = rng_.uniform();
    if (u < 0.01) throw NumericalError("wild policy: NaN");
    if (u < 0.03) return {kNaN, 0.1};
    if (u < 0.05) return {0.1, kInf};
    if (u < 0.3) return {rng_.uniform(-1e6, 1e6), rng_.uniform(-1e6, 1e6)};
    return {rng_.uniform(-2.0, 2.0), rng_.uniform(0.0, 0.34)};
  }
  std::string name() const override { return "wild"; }

 private:
  Rng& rng_;
};

// A float drawn to be awkward: ordinary, tiny, huge, negative, NaN or infinite.
float wild_range(Rng& rng) {
  const double u = rng.uniform();
  if (u < 0.05) return std::numeric_limits<float>::quiet_NaN();
  if (u < 0.08) return std::numeric_limits<float>::infinity();
  if (u < 0.10) return -std::numeric_limits<float>::infinity();
  if (u < 0.12) return -1.0f;
  if (u < 0.14) return 1e30f;
  return static_cast<float>(rng.uniform(0.0, 5.0));
}

double wild_time(Rng& rng, double clock) {
  const double u = rng.uniform();
  if (u < 0.01) return kNaN;
  if (u < 0.03) return clock - rng.uniform(0.0, 100.0);  // time going backwards
  if (u < 0.05) return clock + rng.uniform(0.0, 100.0);  // from the future
  return clock - rng.uniform(0.0, 0.6);                  // usually fresh, sometimes stale
}

TEST(ControlCoreProperty, EveryCommandFiniteWithinLimitsAndZeroWhenStale) {
  Rng rng(7);
  WildPolicy policy(rng);
  PlannerNodeConfig config;
  config.robot.max_linear_accel = 0.0;  // plain velocity limits in half the cores
  PlannerNodeConfig accel = config;
  accel.robot.max_linear_accel = 1.0;
  accel.robot.max_angular_accel = 3.0;
  accel.safety.stop_on_collision_risk = true;
  ControlCore cores[2] = {ControlCore(config, policy), ControlCore(accel, policy)};
  const RobotConfig& robot = config.robot;
  std::vector<float> ranges(20000);
  double clock = 0.0;
  double last_scan[2] = {-1e9, -1e9}, last_odom[2] = {-1e9, -1e9};
  bool scan_seen[2] = {false, false}, odom_seen[2] = {false, false};
  int driving = 0, stale = 0;
  for (int event = 0; event < kEvents; ++event) {
    const int c = event % 2;
    ControlCore& core = cores[c];
    clock += rng.uniform(0.0, 0.05);
    const double u = rng.uniform();
    if (u < 0.25) {
      // A scan: random beam count, angles, increment and range limits.
      LaserScanView scan;
      scan.count = static_cast<std::size_t>(rng.uniform() < 0.01 ? rng.uniform(0.0, 20000.0)
                                                                 : rng.uniform(0.0, 720.0));
      for (std::size_t i = 0; i < scan.count; ++i) ranges[i] = wild_range(rng);
      scan.ranges = ranges.data();
      const double v = rng.uniform();
      scan.angle_min = v < 0.05 ? kNaN : rng.uniform(-4.0, 4.0);
      scan.angle_increment = v > 0.95 ? kInf : rng.uniform(-0.05, 0.05);
      scan.range_min = rng.uniform() < 0.05 ? -1.0 : rng.uniform(0.0, 0.3);
      scan.range_max = rng.uniform() < 0.05 ? kNaN : rng.uniform(0.0, 30.0);
      const double t = wild_time(rng, clock);
      if (core.on_scan(scan, rng.uniform(-4.0, 4.0), t) == ScanCheck::kOk) {
        last_scan[c] = t;
        scan_seen[c] = true;
      }
    } else if (u < 0.5) {
      Pose2 pose{rng.uniform(-50.0, 50.0), rng.uniform(-50.0, 50.0), rng.uniform(-10.0, 10.0)};
      if (rng.uniform() < 0.05) pose.x = kNaN;
      if (rng.uniform() < 0.02) pose.yaw = kInf;
      if (rng.uniform() < 0.02) pose.y = 1e300;  // a jump
      const double t = wild_time(rng, clock);
      core.on_odom(pose, t);
      if (std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw)) {
        last_odom[c] = t;
        odom_seen[c] = true;
      }
    } else if (u < 0.55) {
      if (rng.uniform() < 0.2) {
        core.clear_goal();
      } else {
        core.set_goal({rng.uniform(-60.0, 60.0), rng.uniform(-60.0, 60.0)});
      }
    } else {
      const double now = rng.uniform() < 0.01 ? kNaN : clock;
      const ControlOutput out = core.tick(now);
      ASSERT_TRUE(std::isfinite(out.command.omega) && std::isfinite(out.command.v)) << event;
      ASSERT_GE(out.command.omega, robot.omega_min) << event;
      ASSERT_LE(out.command.omega, robot.omega_max) << event;
      ASSERT_GE(out.command.v, robot.v_min) << event;
      ASSERT_LE(out.command.v, robot.v_max) << event;
      // Stale by the core's own rule (docs/ROS.md): older than the timeout, or more than the
      // timeout in the future (time ran backwards), or never received.
      const bool scan_stale = !scan_seen[c] || !(std::abs(now - last_scan[c]) <= 0.5);
      const bool odom_stale = !odom_seen[c] || !(std::abs(now - last_odom[c]) <= 0.5);
      ASSERT_EQ(out.stale_scan, scan_stale) << event;
      ASSERT_EQ(out.stale_odom, odom_stale) << event;
      if (scan_stale || odom_stale || out.state != ControlState::kDriving) {
        ASSERT_EQ(out.command.omega, 0.0) << event << " " << control_state_name(out.state);
        ASSERT_EQ(out.command.v, 0.0) << event << " " << control_state_name(out.state);
        ASSERT_NE(out.state, ControlState::kDriving) << event;
        stale += scan_stale || odom_stale;
      } else {
        ++driving;
      }
    }
  }
  std::printf("control core property: %d events, %d driving ticks, %d stale ticks\n", kEvents,
              driving, stale);
  EXPECT_GT(driving, 1000);  // the sequence does exercise the driving path
  EXPECT_GT(stale, 1000);
}

}  // namespace
}  // namespace sacnav
