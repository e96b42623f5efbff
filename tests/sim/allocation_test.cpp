// The step loop must not allocate: counts every operator new in this test program.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "sacnav/env/nav_env.hpp"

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

TEST(Allocation, CounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* p = new std::vector<int>(10);
  delete p;
  EXPECT_GE(g_allocations.load() - before, 2);  // the vector object and its storage
}

TEST(Allocation, EnvStepAndScanNeverAllocate) {
  for (const char* scene : {"mixed_1", "lab"}) {
    auto scenario = std::make_shared<const Scenario>(
        load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + scene + ".yaml"));
    EnvConfig config;
    config.start_goal = StartGoalMode::kSampled;
    NavEnv env(scenario, config);
    env.reset(3);
    std::vector<float> obs(static_cast<std::size_t>(env.observation_size()));
    Rng rng(4);
    const long before = g_allocations.load();
    for (int i = 0; i < 5000; ++i) {
      const StepResult r = env.step({rng.uniform(-2, 2), rng.uniform(0, 0.34)});
      env.normalized_observation(obs.data());
      if (r.outcome != Outcome::kRunning) env.reset();
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << scene;
  }
}

TEST(Allocation, EnvStepWithMovingObstaclesNeverAllocates) {
  auto scenario = std::make_shared<const Scenario>(parse_scenario(R"(
name: movers
arena: {width: 6.0, height: 6.0}
start: {x: -2.0, y: 2.0, yaw: 0.0}
goal: {x: 2.0, y: -2.0}
obstacles:
  - circle: {x: 0.0, y: 0.0, radius: 0.2}
    motion: {type: linear, velocity: [0.4, 0.3]}
  - circle: {x: -2.0, y: -1.0, radius: 0.15}
    motion: {type: waypoints, points: [[-1.0, -1.0], [-1.0, 0.0]], speed: 0.5, pause: 0.5}
  - box: {x: 1.5, y: 1.5, width: 0.8, height: 0.1}
    motion: {type: rotate, yaw_rate: 0.7}
  - circle: {x: 1.0, y: -1.0, radius: 0.2}
    motion: {type: random_walk, speed_min: 0.1, speed_max: 0.4, turn_rate_min: -1.0, turn_rate_max: 1.0}
  - box: {x: -1.0, y: 1.0, width: 0.3, height: 0.3}
)",
                                                                  "movers"));
  EnvConfig config;
  config.start_goal = StartGoalMode::kSampled;
  NavEnv env(scenario, config);
  env.reset(3);
  Rng rng(4);
  const long before = g_allocations.load();
  int episodes = 0;
  for (int i = 0; i < 5000; ++i) {
    const StepResult r = env.step({rng.uniform(-2, 2), rng.uniform(0, 0.34)});
    if (r.outcome != Outcome::kRunning) {
      env.reset();
      ++episodes;
    }
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(episodes, 0);
}

TEST(Allocation, DenseScanNeverAllocates) {
  Scenario s = load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/lab.yaml");
  s.lidar.beams = 720;
  s.lidar.angle_min_deg = -180;
  s.lidar.angle_max_deg = 179.5;
  s.compile();
  std::vector<double> ranges(720);
  Rng rng(1);
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i) scan(s, {0.5, -0.5, 0.1 * i}, 0.1 * i, ranges.data(), rng);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace sacnav
