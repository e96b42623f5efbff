// The planner node's control path (scan conversion, odometry, tick with the policy call) must not
// allocate once running. Counts every global operator new in this test program between marks.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

#include "sacnav/ros_bridge/control_core.hpp"
#ifdef SACNAV_TEST_PLANNERS
#include "sacnav/planners/planner_factory.hpp"
#endif
#ifdef SACNAV_TEST_MLP_POLICY
#include "sacnav/core/rng.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#endif

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace sacnav {
namespace {

class Forward final : public Policy {
 public:
  Action act(const Observation& obs) override { return {obs.goal_angle, 0.2}; }
  std::string name() const override { return "forward"; }
};

// Runs the control path for `ticks` periods and returns the allocations it made.
long allocations_while_driving(Policy& policy, int ticks, bool shield = false) {
  PlannerNodeConfig config;
  config.shield.enabled = shield;
  config.shield.steer_samples = 21;
  ControlCore core(config, policy);
  std::vector<float> ranges(360, 2.0f);
  for (int k = 170; k <= 190; ++k) ranges[k] = 0.18f;  // an obstacle ahead: the shield acts
  ranges[7] = std::numeric_limits<float>::quiet_NaN();
  ranges[9] = std::numeric_limits<float>::infinity();
  ranges[11] = -std::numeric_limits<float>::infinity();
  LaserScanView scan;
  scan.angle_min = -kPi;
  scan.angle_increment = 2.0 * kPi / 360.0;
  scan.range_min = 0.12;
  scan.range_max = 3.5;
  scan.ranges = ranges.data();
  scan.count = ranges.size();
  core.set_goal({3.0, 1.0});
  // Warm-up tick (first calls may size lazily grown buffers inside the policy).
  core.on_scan(scan, 0.1, 0.0);
  core.on_odom({}, 0.0);
  core.tick(0.0);
  const long before = g_allocations.load();
  for (int i = 1; i <= ticks; ++i) {
    const double t = 0.1 * i;
    EXPECT_EQ(core.on_scan(scan, 0.1, t), ScanCheck::kOk);
    core.on_odom({0.001 * i, 0.0, 0.0}, t);
    const ControlOutput out = core.tick(t);
    EXPECT_EQ(out.state, ControlState::kDriving);
    EXPECT_EQ(out.shielded, shield);
  }
  core.tick(100.0);  // stale
  return g_allocations.load() - before;
}

TEST(NoAllocation, ControlPathWithAScriptedPolicy) {
  Forward policy;
  EXPECT_EQ(allocations_while_driving(policy, 200), 0);
}

TEST(NoAllocation, ControlPathBehindTheSafetyShield) {
  Forward policy;
  EXPECT_EQ(allocations_while_driving(policy, 200, true), 0);
}

TEST(NoAllocation, CounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* v = new std::vector<int>(100);
  delete v;
  EXPECT_GE(g_allocations.load() - before, 2);
}

#ifdef SACNAV_TEST_PLANNERS
TEST(NoAllocation, ControlPathWithTheClassicalPlanners) {
  Scenario robot_setup;  // as the node builds it: default robot, lidar, 0.1 s period
  for (const std::string name : {"dwa", "apf"}) {
    std::unique_ptr<Policy> planner = make_planner(name, robot_setup, PlannerConfig{});
    EXPECT_EQ(allocations_while_driving(*planner, 100), 0) << name;
  }
}
#endif

#ifdef SACNAV_TEST_MLP_POLICY
TEST(NoAllocation, ControlPathWithTheLearnedPolicy) {
  // A random 12-64-64-4 actor, as the node loads from a policy file.
  PolicyFile file;
  file.actor.sizes = {12, 64, 64, 4};
  Rng rng(7);
  for (std::size_t l = 0; l + 1 < file.actor.sizes.size(); ++l) {
    const int in = file.actor.sizes[l];
    const int out = file.actor.sizes[l + 1];
    std::vector<float> w(static_cast<std::size_t>(in * out));
    for (float& x : w) x = static_cast<float>(rng.uniform(-0.3, 0.3));
    file.actor.weight.push_back(w);
    file.actor.bias.emplace_back(static_cast<std::size_t>(out), 0.0f);
  }
  file.distance_scale = 5.0;
  MlpPolicy policy(file);
  EXPECT_EQ(allocations_while_driving(policy, 200), 0);
}
#endif

}  // namespace
}  // namespace sacnav
