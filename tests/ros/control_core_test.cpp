#include "sacnav/ros_bridge/control_core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

// A policy that returns a fixed command and records what it saw.
class ScriptedPolicy final : public Policy {
 public:
  Action command{0.5, 0.2};
  Observation seen;
  int calls{0};
  int resets{0};
  void reset() override { ++resets; }
  Action act(const Observation& obs) override {
    seen = obs;
    ++calls;
    return command;
  }
  std::string name() const override { return "scripted"; }
};

class ControlCoreTest : public ::testing::Test {
 protected:
  ControlCoreTest() : ranges_(360, 2.0f), core_(config_, policy_) {
    scan_.angle_min = -kPi;
    scan_.angle_increment = 2.0 * kPi / 360.0;
    scan_.range_min = 0.12;
    scan_.range_max = 3.5;
    scan_.ranges = ranges_.data();
    scan_.count = ranges_.size();
  }
  // Fresh scan and odometry at time t, robot at the origin facing +x.
  void feed(double t, Pose2 pose = {}) {
    ASSERT_EQ(core_.on_scan(scan_, 0.0, t), ScanCheck::kOk);
    core_.on_odom(pose, t);
  }

  PlannerNodeConfig config_;
  ScriptedPolicy policy_;
  std::vector<float> ranges_;
  LaserScanView scan_;
  ControlCore core_;
};

TEST_F(ControlCoreTest, ZeroUntilScanAndOdometryArrive) {
  ControlOutput out = core_.tick(0.0);
  EXPECT_EQ(out.state, ControlState::kWaitingForInput);
  EXPECT_TRUE(out.stale_scan);
  EXPECT_TRUE(out.stale_odom);
  core_.set_goal({1.0, 0.0});
  ASSERT_EQ(core_.on_scan(scan_, 0.0, 0.0), ScanCheck::kOk);
  out = core_.tick(0.1);
  EXPECT_EQ(out.state, ControlState::kWaitingForInput);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_EQ(policy_.calls, 0);
}

TEST_F(ControlCoreTest, ZeroWithoutGoal) {
  feed(1.0);
  const ControlOutput out = core_.tick(1.05);
  EXPECT_EQ(out.state, ControlState::kNoGoal);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_EQ(out.command.omega, 0.0);
  EXPECT_FALSE(out.stale_scan);
}

TEST_F(ControlCoreTest, DrivesWithThePolicyAndBuildsTheObservation) {
  feed(1.0, {0.0, 0.0, kPi / 2});  // facing +y
  core_.set_goal({1.0, 1.0});
  EXPECT_EQ(policy_.resets, 1);
  const ControlOutput out = core_.tick(1.1);
  ASSERT_EQ(out.state, ControlState::kDriving);
  EXPECT_DOUBLE_EQ(out.command.omega, 0.5);
  EXPECT_DOUBLE_EQ(out.command.v, 0.2);
  ASSERT_EQ(policy_.seen.ranges.size(), 10u);
  for (double r : policy_.seen.ranges) EXPECT_NEAR(r, 2.0, 1e-6);
  EXPECT_NEAR(policy_.seen.goal_distance, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(policy_.seen.goal_angle, -kPi / 4, 1e-12);  // goal 45 degrees to the right
  EXPECT_NEAR(out.goal_distance, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(out.min_range, 2.0, 1e-6);
  EXPECT_FALSE(out.collision_risk);
}

TEST_F(ControlCoreTest, ClampsToTheRobotLimits) {
  feed(0.0);
  core_.set_goal({2.0, 0.0});
  policy_.command = {10.0, 5.0};
  ControlOutput out = core_.tick(0.1);
  EXPECT_DOUBLE_EQ(out.command.omega, RobotConfig{}.omega_max);
  EXPECT_DOUBLE_EQ(out.command.v, RobotConfig{}.v_max);
  policy_.command = {-10.0, -1.0};
  out = core_.tick(0.2);
  EXPECT_DOUBLE_EQ(out.command.omega, RobotConfig{}.omega_min);
  EXPECT_DOUBLE_EQ(out.command.v, RobotConfig{}.v_min);
}

TEST_F(ControlCoreTest, AccelerationLimitsUseTheControlPeriod) {
  PlannerNodeConfig config;
  config.robot.max_linear_accel = 0.5;  // m/s^2: at 10 Hz at most 0.05 m/s more per tick
  ScriptedPolicy policy;
  policy.command = {0.0, 0.34};
  ControlCore core(config, policy);
  ASSERT_EQ(core.on_scan(scan_, 0.0, 0.0), ScanCheck::kOk);
  core.on_odom({}, 0.0);
  core.set_goal({2.0, 0.0});
  EXPECT_NEAR(core.tick(0.1).command.v, 0.05, 1e-9);
  EXPECT_NEAR(core.tick(0.2).command.v, 0.10, 1e-9);
}

TEST_F(ControlCoreTest, ShieldLowersSpeedBeforeAnObstacleAndTellsThePolicy) {
  class Recording final : public Policy {
   public:
    Action act(const Observation&) override { return {0.0, 0.34}; }
    void executed(const Action& command) override { sent = command; }
    std::string name() const override { return "recording"; }
    Action sent{-1.0, -1.0};
  };
  for (int k = 160; k <= 200; ++k) ranges_[k] = 0.2f;  // an obstacle 0.2 m ahead
  for (const bool enabled : {false, true}) {
    PlannerNodeConfig config;
    config.shield.enabled = enabled;
    Recording policy;
    ControlCore core(config, policy);
    ASSERT_EQ(core.on_scan(scan_, 0.0, 0.0), ScanCheck::kOk);
    core.on_odom({}, 0.0);
    core.set_goal({2.0, 0.0});
    const ControlOutput out = core.tick(0.1);
    ASSERT_EQ(out.state, ControlState::kDriving);
    EXPECT_EQ(out.shielded, enabled);
    // 0.2 m ahead, the 0.145 m the default margin keeps: at most 0.055 m in the 0.3 s horizon.
    if (enabled) EXPECT_LE(out.command.v * 0.3, 0.055 + 1e-3);
    if (!enabled) EXPECT_DOUBLE_EQ(out.command.v, 0.34);
    EXPECT_DOUBLE_EQ(policy.sent.v, out.command.v);
  }
  PlannerNodeConfig bad;
  bad.planner = "dwa";
  bad.shield.horizon = -1.0;
  try {
    validate_planner_node_config(bad, "node.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shield.horizon"), std::string::npos) << e.what();
  }
}

TEST_F(ControlCoreTest, NonFiniteCommandsAreNeverPublished) {
  feed(0.0);
  core_.set_goal({2.0, 0.0});
  for (const Action bad : {Action{std::nan(""), 0.1}, Action{0.1, std::nan("")},
                           Action{std::numeric_limits<double>::infinity(), 0.1}}) {
    policy_.command = bad;
    const ControlOutput out = core_.tick(0.1);
    EXPECT_EQ(out.state, ControlState::kInvalidCommand);
    EXPECT_EQ(out.command.omega, 0.0);
    EXPECT_EQ(out.command.v, 0.0);
  }
}

TEST_F(ControlCoreTest, APolicyThatThrowsStopsTheRobot) {
  class Throwing final : public Policy {
   public:
    Action act(const Observation&) override { throw NumericalError("NaN in the actor"); }
    std::string name() const override { return "throwing"; }
  } policy;
  ControlCore core(config_, policy);
  ASSERT_EQ(core.on_scan(scan_, 0.0, 0.0), ScanCheck::kOk);
  core.on_odom({}, 0.0);
  core.set_goal({2.0, 0.0});
  const ControlOutput out = core.tick(0.1);
  EXPECT_EQ(out.state, ControlState::kInvalidCommand);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_EQ(out.command.omega, 0.0);
}

TEST_F(ControlCoreTest, StaleScanOrOdometryStops) {
  feed(0.0);
  core_.set_goal({2.0, 0.0});
  EXPECT_EQ(core_.tick(0.5).state, ControlState::kDriving);  // exactly the timeout: still fresh
  ControlOutput out = core_.tick(0.51);
  EXPECT_EQ(out.state, ControlState::kStaleInput);
  EXPECT_TRUE(out.stale_scan);
  EXPECT_TRUE(out.stale_odom);
  EXPECT_EQ(out.command.v, 0.0);

  // Only the scan is old.
  core_.on_odom({}, 1.0);
  out = core_.tick(1.0);
  EXPECT_EQ(out.state, ControlState::kStaleInput);
  EXPECT_TRUE(out.stale_scan);
  EXPECT_FALSE(out.stale_odom);

  // Fresh again: drives again.
  ASSERT_EQ(core_.on_scan(scan_, 0.0, 1.0), ScanCheck::kOk);
  EXPECT_EQ(core_.tick(1.1).state, ControlState::kDriving);
}

TEST_F(ControlCoreTest, TimeRunningBackwardsIsStale) {
  feed(10.0);
  core_.set_goal({2.0, 0.0});
  EXPECT_EQ(core_.tick(2.0).state, ControlState::kStaleInput);
}

TEST_F(ControlCoreTest, RejectedScansDoNotRefreshTheWatchdog) {
  feed(0.0);
  core_.set_goal({2.0, 0.0});
  std::vector<float> nan_ranges(360, std::numeric_limits<float>::quiet_NaN());
  LaserScanView all_nan = scan_;
  all_nan.ranges = nan_ranges.data();
  EXPECT_EQ(core_.on_scan(all_nan, 0.0, 0.4), ScanCheck::kNoUsableBeams);
  core_.on_odom({}, 0.6);
  const ControlOutput out = core_.tick(0.6);
  EXPECT_EQ(out.state, ControlState::kStaleInput);
  EXPECT_TRUE(out.stale_scan);
  EXPECT_FALSE(out.stale_odom);
  // The rejected scan did not overwrite the sectors the policy sees.
  for (double r : core_.sectors()) EXPECT_NEAR(r, 2.0, 1e-6);
}

TEST_F(ControlCoreTest, NonFiniteOdometryIsIgnored) {
  feed(0.0);
  core_.on_odom({std::nan(""), 0.0, 0.0}, 0.4);
  core_.set_goal({2.0, 0.0});
  EXPECT_EQ(core_.tick(0.6).state, ControlState::kStaleInput);
  EXPECT_TRUE(std::isfinite(core_.pose().x));
}

TEST_F(ControlCoreTest, GoalReachedLatchesUntilANewGoal) {
  feed(0.0, {1.9, 0.0, 0.0});
  core_.set_goal({2.0, 0.0});
  ControlOutput out = core_.tick(0.1);
  EXPECT_EQ(out.state, ControlState::kGoalReached);
  EXPECT_EQ(out.command.v, 0.0);
  // Pushed away from the goal: still reached, still zero (no oscillation around the goal).
  feed(0.2, {1.0, 0.0, 0.0});
  EXPECT_EQ(core_.tick(0.3).state, ControlState::kGoalReached);
  EXPECT_EQ(policy_.calls, 0);
  core_.set_goal({3.0, 0.0});
  EXPECT_EQ(core_.tick(0.3).state, ControlState::kDriving);
  core_.clear_goal();
  EXPECT_EQ(core_.tick(0.3).state, ControlState::kNoGoal);
}

TEST_F(ControlCoreTest, CollisionRiskIsReportedAndOptionallyStops) {
  for (std::size_t i = 170; i < 190; ++i) ranges_[i] = 0.1f;  // right in front, < 0.13 m
  feed(0.0);
  core_.set_goal({2.0, 0.0});
  ControlOutput out = core_.tick(0.1);
  EXPECT_TRUE(out.collision_risk);
  EXPECT_EQ(out.state, ControlState::kDriving);  // the policy decides by default

  PlannerNodeConfig cautious;
  cautious.safety.stop_on_collision_risk = true;
  ScriptedPolicy policy;
  ControlCore core(cautious, policy);
  ASSERT_EQ(core.on_scan(scan_, 0.0, 0.0), ScanCheck::kOk);
  core.on_odom({}, 0.0);
  core.set_goal({2.0, 0.0});
  out = core.tick(0.1);
  EXPECT_EQ(out.state, ControlState::kCollisionRisk);
  EXPECT_EQ(out.command.v, 0.0);
}

TEST_F(ControlCoreTest, CollisionRiskSeesBetweenNarrowSectors) {
  // One beam per sector (sector_half_width_deg 0.5, as for policies trained on single rays): an
  // obstacle straight ahead, between the sector centres at -10 and +10 degrees, is not in the
  // policy's observation but is still a collision risk.
  for (std::size_t i = 175; i < 186; ++i) ranges_[i] = -std::numeric_limits<float>::infinity();
  PlannerNodeConfig narrow;
  narrow.sector_half_width_deg = 0.5;
  ScriptedPolicy policy;
  ControlCore core(narrow, policy);
  ASSERT_EQ(core.on_scan(scan_, 0.0, 0.0), ScanCheck::kOk);
  core.on_odom({}, 0.0);
  core.set_goal({2.0, 0.0});
  const ControlOutput out = core.tick(0.1);
  for (double r : core.sectors()) EXPECT_NEAR(r, 2.0, 1e-6);
  EXPECT_TRUE(out.collision_risk);
  EXPECT_NEAR(out.min_range, 0.12, 1e-6);
}

TEST_F(ControlCoreTest, ShutdownStopsForGood) {
  feed(0.0);
  core_.set_goal({2.0, 0.0});
  core_.shutdown();
  const ControlOutput out = core_.tick(0.1);
  EXPECT_EQ(out.state, ControlState::kShutdown);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_STREQ(control_state_name(out.state), "shutdown");
}

}  // namespace
}  // namespace sacnav

namespace sacnav {
namespace {

// A policy that names the sensor it was trained with (as version-2 policy files do).
class SensorPolicy final : public Policy {
 public:
  LidarConfig trained;
  Action act(const Observation&) override { return {}; }
  std::string name() const override { return "sensor-policy"; }
  bool required_lidar(LidarConfig& lidar) const override {
    lidar = trained;
    return true;
  }
};

TEST(ControlCoreSensor, RefusesALidarThatDiffersFromThePolicys) {
  PlannerNodeConfig config;  // the paper's 10 beams over the front 180 deg
  SensorPolicy policy;
  policy.trained = config.lidar;
  EXPECT_NO_THROW(ControlCore(config, policy));
  policy.trained.beams = 108;
  policy.trained.angle_min_deg = -180.0;
  policy.trained.angle_max_deg = 180.0 - 360.0 / 108;
  try {
    ControlCore core(config, policy);
    FAIL() << "mismatched sensor accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("lidar/beams = 10"), std::string::npos) << what;
    EXPECT_NE(what.find("108 beams"), std::string::npos) << what;
  }
  config.lidar = policy.trained;
  EXPECT_NO_THROW(ControlCore(config, policy));
  config.lidar.range_max = 5.0;
  EXPECT_THROW(ControlCore(config, policy), InputError);
}

}  // namespace
}  // namespace sacnav

namespace sacnav {
namespace {

class RecordingPolicy final : public Policy {
 public:
  Observation seen;
  int resets{0};
  void reset() override { ++resets; }
  Action act(const Observation& obs) override {
    seen = obs;
    return {0.0, 0.1};
  }
  std::string name() const override { return "recording"; }
};

/// A 360-beam scan, 1 deg apart from -180 deg, over `ranges` (which must outlive it).
LaserScanView full_circle_scan(const std::vector<float>& ranges) {
  LaserScanView scan;
  scan.angle_min = -kPi;
  scan.angle_increment = 2.0 * kPi / 360.0;
  scan.range_min = 0.12;
  scan.range_max = 3.5;
  scan.ranges = ranges.data();
  scan.count = ranges.size();
  return scan;
}

TEST(ControlCorePlan, PolicySeesTheSubgoalAndTheGoalIsThePlansEnd) {
  PlannerNodeConfig config;
  config.plan_lookahead = 0.5;
  RecordingPolicy policy;
  ControlCore core(config, policy);
  std::vector<float> ranges(360, 2.0f);
  const LaserScanView scan = full_circle_scan(ranges);
  ASSERT_EQ(core.on_scan(scan, 0.0, 0.0), ScanCheck::kOk);
  core.on_odom({0.0, 0.0, 0.0}, 0.0);
  // A detour: up 1 m, then across to (2, 1), then down to the goal (2, 0).
  core.set_plan({{0, 0}, {0, 1}, {2, 1}, {2, 0}});
  EXPECT_TRUE(core.has_goal());
  EXPECT_DOUBLE_EQ(core.goal().x, 2.0);
  const int resets = policy.resets;
  const ControlOutput out = core.tick(0.01);
  EXPECT_EQ(out.state, ControlState::kDriving);
  EXPECT_NEAR(policy.seen.goal_distance, 0.5, 1e-9);   // the sub-goal (0, 0.5)
  EXPECT_NEAR(policy.seen.goal_angle, kPi / 2, 1e-9);  // to the left
  EXPECT_NEAR(out.goal_distance, 2.0, 1e-9);           // the real goal
  // The same plan again keeps the policy's memory; a plan to a new goal resets it.
  core.set_plan({{0, 0}, {0, 1}, {2, 1}, {2, 0}});
  EXPECT_EQ(policy.resets, resets);
  core.set_plan({{0, 0}, {1, 1}});
  EXPECT_EQ(policy.resets, resets + 1);
  // Bad plans change nothing; an empty one clears the plan but keeps the goal.
  EXPECT_THROW(core.set_plan({{0, 0}, {NAN, 1}}), InputError);
  EXPECT_TRUE(core.plan().active());
  core.set_plan({});
  EXPECT_FALSE(core.plan().active());
  EXPECT_TRUE(core.has_goal());
}

TEST(ControlCorePlan, LineOfSightSubgoalStaysWhereTheScanShowsAClearLine) {
  // The plan turns left at (1, 0); an obstacle 0.8 m away at 35-60 deg hides the point 1.5 m
  // along it, (1, 0.5), from a straight drive.
  std::vector<float> ranges(360, 3.0f);
  for (int i = 180 + 35; i <= 180 + 60; ++i) ranges[static_cast<std::size_t>(i)] = 0.8f;
  const LaserScanView scan = full_circle_scan(ranges);
  const auto seen_with = [&](double margin) {
    PlannerNodeConfig config;
    config.plan_lookahead = 1.5;
    config.plan_sight_margin = margin;
    RecordingPolicy policy;
    ControlCore core(config, policy);
    EXPECT_EQ(core.on_scan(scan, 0.0, 0.0), ScanCheck::kOk);
    core.on_odom({0.0, 0.0, 0.0}, 0.0);
    core.set_plan({{0, 0}, {1, 0}, {1, 1.5}});
    EXPECT_EQ(core.tick(0.01).state, ControlState::kDriving);
    return policy.seen;
  };
  const Observation off = seen_with(-1.0);
  EXPECT_NEAR(off.goal_distance, std::hypot(1.0, 0.5), 1e-9);
  const Observation on = seen_with(0.05);
  EXPECT_LT(on.goal_distance, std::hypot(1.0, 0.5) - 0.01);  // pulled back along the plan
  EXPECT_GE(on.goal_distance, 1.0 - 1e-9);                   // no further than the corner
  EXPECT_LT(on.goal_angle, off.goal_angle);
  EXPECT_THROW(validate_planner_node_config(
                   [] {
                     PlannerNodeConfig c;
                     c.plan_sight_margin = 2.0;
                     return c;
                   }(),
                   "node.yaml"),
               InputError);
  EXPECT_THROW(validate_planner_node_config(
                   [] {
                     PlannerNodeConfig c;
                     c.plan_sight_narrow_margin = std::nan("");
                     return c;
                   }(),
                   "node.yaml"),
               InputError);
}

}  // namespace
}  // namespace sacnav

namespace sacnav {
namespace {

/// The node's explored plan: a 0.2 m thick wall 1 m ahead, 1.2 m wide, between the robot at the
/// origin and the goal 3 m ahead, seen by a 360-beam scan (108 rays as for the generalist).
struct WallAhead {
  std::vector<float> ranges = std::vector<float>(360, std::numeric_limits<float>::infinity());
  WallAhead() {
    for (int i = 0; i < 360; ++i) {
      const double a = -kPi + i * 2.0 * kPi / 360.0;
      if (std::cos(a) > 0.0 && std::abs(std::tan(a)) <= 0.6) {
        ranges[static_cast<std::size_t>(i)] = static_cast<float>(1.0 / std::cos(a));
      }
    }
  }
};

PlannerNodeConfig explored_config() {
  PlannerNodeConfig config;
  config.global_plan = "explored";
  config.lidar.beams = 108;
  config.lidar.angle_min_deg = -180.0;
  config.lidar.angle_max_deg = -180.0 + 107 * 360.0 / 108;
  return config;
}

TEST(ControlCoreExplored, PlansAroundWhatTheScanShowsAndReplansOnlyWhenBlocked) {
  const PlannerNodeConfig config = explored_config();
  RecordingPolicy policy;
  ControlCore core(config, policy);
  const WallAhead wall;
  const LaserScanView scan = full_circle_scan(wall.ranges);
  core.on_odom({0.0, 0.0, 0.0}, 0.0);
  core.set_goal({3.0, 0.0});
  EXPECT_FALSE(core.plan().active());  // nothing seen yet
  ASSERT_EQ(core.on_scan(scan, 0.0, 0.0), ScanCheck::kOk);
  ASSERT_TRUE(core.plan().active());
  EXPECT_EQ(core.explored_plans(), 1);
  // The plan goes around the wall's end (|y| > 0.6 m + radius) and ends at the goal.
  double widest = 0.0;
  for (const Vec2& p : core.plan().points()) {
    if (p.x > 0.8 && p.x < 1.2) widest = std::max(widest, std::abs(p.y));
  }
  EXPECT_GT(widest, 0.6 + config.robot.radius);
  EXPECT_NEAR(core.plan().points().back().x, 3.0, 1e-9);
  EXPECT_NEAR(core.plan().points().back().y, 0.0, 1e-9);
  // The policy sees the sub-goal on it, off to a side; the goal test uses the real goal.
  const ControlOutput out = core.tick(0.01);
  EXPECT_EQ(out.state, ControlState::kDriving);
  EXPECT_GT(std::abs(policy.seen.goal_angle), 0.3);
  EXPECT_NEAR(out.goal_distance, 3.0, 1e-9);
  // The same scan again shows nothing new: no new plan.
  ASSERT_EQ(core.on_scan(scan, 0.0, 0.1), ScanCheck::kOk);
  EXPECT_EQ(core.explored_plans(), 1);
  // The node plans itself: a plan from a topic is refused and changes nothing.
  EXPECT_THROW(core.set_plan({{0, 0}, {1, 1}}), InputError);
  EXPECT_NEAR(core.goal().x, 3.0, 1e-9);
  // A new goal starts a new map: no plan until the next scan.
  core.set_goal({0.0, 3.0});
  EXPECT_FALSE(core.plan().active());
  EXPECT_EQ(core.explored_plans(), 0);
  ASSERT_EQ(core.on_scan(scan, 0.0, 0.2), ScanCheck::kOk);
  EXPECT_EQ(core.explored_plans(), 1);
  EXPECT_NEAR(core.plan().points().back().y, 3.0, 1e-9);
}

TEST(ControlCoreExplored, ANewlySeenObstacleOnThePlanMakesANewPlan) {
  RecordingPolicy policy;
  ControlCore core(explored_config(), policy);
  const std::vector<float> open(360, std::numeric_limits<float>::infinity());
  core.on_odom({0.0, 0.0, 0.0}, 0.0);
  core.set_goal({3.0, 0.0});
  ASSERT_EQ(core.on_scan(full_circle_scan(open), 0.0, 0.0), ScanCheck::kOk);
  ASSERT_EQ(core.explored_plans(), 1);  // straight: nothing seen
  double widest = 0.0;
  for (const Vec2& p : core.plan().points()) widest = std::max(widest, std::abs(p.y));
  EXPECT_LT(widest, 0.05);
  const WallAhead wall;
  ASSERT_EQ(core.on_scan(full_circle_scan(wall.ranges), 0.0, 0.1), ScanCheck::kOk);
  EXPECT_EQ(core.explored_plans(), 2);
  widest = 0.0;
  for (const Vec2& p : core.plan().points()) widest = std::max(widest, std::abs(p.y));
  EXPECT_GT(widest, 0.6);
}

// explored/stuck_steps: scans without progress along the plan (the robot stands) make a new plan
// around the passage ahead; without it the same scans never do.
TEST(ControlCoreExplored, ARobotWithoutProgressGetsANewPlanWithStuckSteps) {
  const std::vector<float> open(360, std::numeric_limits<float>::infinity());
  for (int stuck : {0, 5}) {
    PlannerNodeConfig config = explored_config();
    config.explored.stuck_steps = stuck;
    RecordingPolicy policy;
    ControlCore core(config, policy);
    core.on_odom({0.0, 0.0, 0.0}, 0.0);
    core.set_goal({3.0, 0.0});
    for (int k = 0; k < 13; ++k) {
      ASSERT_EQ(core.on_scan(full_circle_scan(open), 0.0, 0.1 * k), ScanCheck::kOk);
    }
    double widest = 0.0;
    for (const Vec2& p : core.plan().points()) widest = std::max(widest, std::abs(p.y));
    if (stuck == 0) {
      EXPECT_EQ(core.explored_plans(), 1);
      EXPECT_LT(widest, 0.05);
    } else {
      // The first plan; the next scan sets the progress mark, 5 more without progress replan.
      EXPECT_EQ(core.explored_plans(), 3);
      EXPECT_GT(widest, 0.1);
    }
  }
}

TEST(ControlCoreExplored, BadSettingsAndGoalsAreRefusedNamingTheParameter) {
  const auto message = [](void (*edit)(PlannerNodeConfig&)) {
    PlannerNodeConfig c = explored_config();
    c.policy = "p.sacnav";
    edit(c);
    try {
      validate_planner_node_config(c, "node.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message([](PlannerNodeConfig& c) { c.global_plan = "map"; }).find("'global_plan'"),
            std::string::npos);
  EXPECT_NE(message([](PlannerNodeConfig& c) { c.explored.cell = 0.0; }).find("explored/cell"),
            std::string::npos);
  EXPECT_NE(message([](PlannerNodeConfig& c) { c.explored.narrow = 0.5; }).find("explored/narrow"),
            std::string::npos);
  EXPECT_NE(message([](PlannerNodeConfig& c) {
              c.explored_map_margin = -1.0;
            }).find("'explored_map_margin'"),
            std::string::npos);
  EXPECT_EQ(message([](PlannerNodeConfig&) {}), "accepted");
  // A goal whose map would pass the grid limit is refused; the current goal and plan stay.
  RecordingPolicy policy;
  ControlCore core(explored_config(), policy);
  const WallAhead wall;
  core.on_odom({0.0, 0.0, 0.0}, 0.0);
  core.set_goal({3.0, 0.0});
  ASSERT_EQ(core.on_scan(full_circle_scan(wall.ranges), 0.0, 0.0), ScanCheck::kOk);
  EXPECT_THROW(core.set_goal({1e5, 0.0}), InputError);
  EXPECT_NEAR(core.goal().x, 3.0, 1e-9);
  EXPECT_TRUE(core.plan().active());
  EXPECT_EQ(core.explored_plans(), 1);
}

}  // namespace
}  // namespace sacnav
