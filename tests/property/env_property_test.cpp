// Property: millions of environment steps with random and extreme actions, in the paper's scenes
// and in generated worlds, never give a non-finite observation or reward, and the robot disc is
// never inside an obstacle at a step boundary beyond the simulator's documented sub-step
// tolerance (docs/RELIABILITY.md).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/sim/scenario.hpp"
#include "sacnav/worlds/generator.hpp"

namespace sacnav {
namespace {

// Total steps over all scenes: 2 x 10^6 (about 7 s of one core in Release, with the clearance
// check of every step). The 10^7 was run once with this test at 10^7 (about 32 s of CPU,
// clean; docs/RELIABILITY.md) and is too slow for the suite's 30 s per test.
constexpr std::int64_t kTotalSteps = 2000000;
// Clearance below the robot radius accepted on a step that did not end in contact (rounding).
constexpr double kContactTolerance = 1e-9;

struct Scene {
  std::shared_ptr<const Scenario> scenario;
  EnvConfig config;
  bool temporary_obstacles{false};
};

// An action drawn from a mix: inside the limits, on the limits, far outside, and infinite.
Action random_action(Rng& rng, const RobotConfig& robot) {
  const double u = rng.uniform(0.0, 1.0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (u < 0.6) {
    return {rng.uniform(robot.omega_min, robot.omega_max), rng.uniform(robot.v_min, robot.v_max)};
  }
  if (u < 0.8) {
    return {rng.uniform(0.0, 1.0) < 0.5 ? robot.omega_min : robot.omega_max,
            rng.uniform(0.0, 1.0) < 0.5 ? robot.v_min : robot.v_max};
  }
  if (u < 0.95) {
    const double big = std::pow(10.0, rng.uniform(0.0, 300.0));
    return {rng.uniform(-1.0, 1.0) * big, rng.uniform(-1.0, 1.0) * big};
  }
  return {rng.uniform(0.0, 1.0) < 0.5 ? -kInf : kInf, rng.uniform(0.0, 1.0) < 0.5 ? -kInf : kInf};
}

std::vector<Scene> scenes() {
  std::vector<Scene> out;
  for (const char* name :
       {"obstacle_free", "discrete", "one_shape", "u_shape", "mixed_1", "mixed_2", "lab"}) {
    Scene s;
    s.scenario = std::make_shared<const Scenario>(
        load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml"));
    for (const Obstacle& o : s.scenario->obstacles) s.temporary_obstacles |= o.appear_at > 0.0;
    out.push_back(s);
  }
  // One paper scene with the shaped and geodesic rewards too.
  out.push_back(out[3]);
  out.back().config.reward.preset = RewardPreset::kProgress;
  out.push_back(out[3]);
  out.back().config.reward.preset = RewardPreset::kGeodesic;
  for (const std::string& family : world_families()) {
    for (std::uint64_t seed : {11u, 12u}) {
      GeneratorConfig generator;
      generator.family = family;
      Scene s;
      s.scenario = std::make_shared<const Scenario>(generate_world(generator, seed));
      for (const Obstacle& o : s.scenario->obstacles) s.temporary_obstacles |= o.appear_at > 0.0;
      s.config.start_goal = StartGoalMode::kSampled;
      s.config.fixed_pair_probability = 0.2;
      s.config.observation =
          observation_preset(seed % 2 ? ObservationPreset::kGeneralist : ObservationPreset::kPaper);
      out.push_back(s);
    }
  }
  return out;
}

bool finite(const Observation& obs) {
  for (double r : obs.ranges) {
    if (!std::isfinite(r)) return false;
  }
  return std::isfinite(obs.goal_angle) && std::isfinite(obs.goal_distance);
}

TEST(EnvProperty, RandomAndExtremeActionsKeepEverythingFiniteAndOutsideObstacles) {
  const std::vector<Scene> all = scenes();
  const std::int64_t per_scene = kTotalSteps / static_cast<std::int64_t>(all.size());
  Rng actions(20240613);
  std::int64_t steps = 0, episodes = 0, collisions = 0, refused = 0;
  const auto started = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Scene& scene = all[k];
    NavEnv env(scene.scenario, scene.config);
    const RobotConfig& robot = scene.scenario->robot;
    const double radius = robot.radius;
    std::vector<float> network(static_cast<std::size_t>(env.observation_size()));
    env.reset(1000 + k);
    ++episodes;
    for (std::int64_t i = 0; i < per_scene; ++i) {
      const Action action = random_action(actions, robot);
      if (!std::isfinite(action.omega) || !std::isfinite(action.v)) {
        // Refused (NaN/Inf actions are numerical trouble, reported, never integrated).
        const Pose2 before = env.state().pose;
        ASSERT_THROW(env.step(action), NumericalError);
        ASSERT_EQ(env.state().pose.x, before.x);
        ASSERT_EQ(env.state().pose.y, before.y);
        ++refused;
        continue;
      }
      const StepResult result = env.step(action);
      ++steps;
      const SimState& state = env.state();
      const Vec2 p{state.pose.x, state.pose.y};
      ASSERT_TRUE(std::isfinite(result.reward)) << scene.scenario->name << " step " << i;
      ASSERT_TRUE(finite(env.observation())) << scene.scenario->name << " step " << i;
      ASSERT_TRUE(std::isfinite(state.pose.yaw) && std::isfinite(p.x) && std::isfinite(p.y));
      env.normalized_observation(network.data());
      for (float x : network) ASSERT_TRUE(std::isfinite(x)) << scene.scenario->name;
      const double free = clearance(*scene.scenario, p, state.time);
      if (!state.collided) {
        ASSERT_GE(free, radius - kContactTolerance)
            << scene.scenario->name << " step " << i << " at (" << p.x << ", " << p.y << ")";
      } else if (!scene.temporary_obstacles) {
        // Contact is checked every half radius of travel: a disc that touches has moved at most
        // that far into the obstacle since the last free check.
        ++collisions;
        ASSERT_GE(free, 0.5 * radius - kContactTolerance)
            << scene.scenario->name << " step " << i << " at (" << p.x << ", " << p.y << ")";
      }
      if (result.terminated || result.truncated) {
        env.reset();
        ++episodes;
        ASSERT_FALSE(env.state().collided) << scene.scenario->name << ": reset into contact";
        ASSERT_TRUE(finite(env.observation()));
      }
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf(
      "env property: %lld steps, %lld episodes, %lld contacts, %lld non-finite actions refused, "
      "%zu scenes, %.1f s\n",
      static_cast<long long>(steps), static_cast<long long>(episodes),
      static_cast<long long>(collisions), static_cast<long long>(refused), all.size(), seconds);
  EXPECT_GT(collisions, 0);  // the extreme actions do reach obstacles
}

}  // namespace
}  // namespace sacnav
