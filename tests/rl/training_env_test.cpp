// The navigation training env over worlds: training with sub-goals (nav.plan_probability).
#include "sacnav/rl/train/training_env.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {
namespace {

// A wall between start and goal: the shortest path goes around its end, so the first sub-goal
// of the plan is off the straight line to the goal.
std::shared_ptr<const Scenario> wall_world() {
  return std::make_shared<const Scenario>(parse_scenario(
      "name: wall\narena: {width: 6.0, height: 6.0}\nstart: {x: -2.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 2.0, y: 0.0}\nobstacles:\n"
      "  - {box: {x: 0.0, y: -0.8, width: 0.2, height: 4.4}}\n",
      "wall.yaml"));
}

struct Trace {
  std::vector<float> observations;
  std::vector<double> rewards;
};

Trace drive(const EnvConfig& config, std::uint64_t seed, int episodes) {
  NavTrainingEnv env(wall_world(), config, seed);
  Trace r;
  std::vector<float> obs(static_cast<std::size_t>(env.obs_dim()));
  const float action[2] = {0.3f, 0.8f};
  for (int e = 0; e < episodes; ++e) {
    env.reset();
    for (int k = 0; k < 20; ++k) {
      env.observe(obs.data());
      r.observations.insert(r.observations.end(), obs.begin(), obs.end());
      const TrainingEnv::Step s = env.step(action);
      r.rewards.push_back(s.reward);
      if (s.terminated || s.truncated) break;
    }
  }
  return r;
}

EnvConfig generalist_config() {
  EnvConfig c;
  c.reward.preset = RewardPreset::kGeodesic;
  c.observation = observation_preset(ObservationPreset::kGeneralist);
  return c;
}

TEST(NavTrainingEnvPlan, EveryEpisodeFollowsTheShortestPathAtProbabilityOne) {
  EnvConfig c = generalist_config();
  c.plan_probability = 1.0;
  c.plan_lookahead = 1.0;
  NavTrainingEnv env(wall_world(), c, 7);
  for (int e = 0; e < 3; ++e) {
    env.reset();
    ASSERT_TRUE(env.env().plan().active());
    // The observation's goal is the sub-goal 1 m along the plan (around the wall's free end at
    // y = 1.4), the real goal stays 4 m away and ends the episode.
    const Observation& o = env.env().observation();
    EXPECT_LE(o.goal_distance, 1.0 + 1e-9);
    EXPECT_GT(o.goal_angle, 0.1);  // left of the straight line (towards the gap)
    EXPECT_NEAR(env.env().goal_distance(), 4.0, 1e-9);
  }
}

TEST(NavTrainingEnvPlan, ProbabilityZeroKeepsTheStreamAndTheRealGoal) {
  EnvConfig c = generalist_config();
  NavTrainingEnv env(wall_world(), c, 7);
  env.reset();
  EXPECT_FALSE(env.env().plan().active());
  EXPECT_NEAR(env.env().observation().goal_distance, 4.0, 1e-9);
  // Same seed, same episodes; and a plan changes what the policy sees, not the reward's goal.
  const Trace a = drive(c, 11, 3);
  const Trace b = drive(c, 11, 3);
  EXPECT_EQ(a.observations, b.observations);
  c.plan_probability = 1.0;
  const Trace planned = drive(c, 11, 3);
  EXPECT_NE(planned.observations, a.observations);
}

TEST(NavTrainingEnvPlan, HalfTheEpisodesFollowAPlanDeterministically) {
  EnvConfig c = generalist_config();
  c.start_goal = StartGoalMode::kSampled;
  c.plan_probability = 0.5;
  auto count = [&](std::uint64_t seed) {
    NavTrainingEnv env(wall_world(), c, seed);
    int planned = 0;
    std::vector<int> pattern;
    for (int e = 0; e < 200; ++e) {
      env.reset();
      pattern.push_back(env.env().plan().active() ? 1 : 0);
      planned += pattern.back();
    }
    return std::make_pair(planned, pattern);
  };
  const auto [n, pattern] = count(3);
  EXPECT_GT(n, 70);
  EXPECT_LT(n, 130);
  EXPECT_EQ(count(3).second, pattern);
}

TEST(NavTrainingEnvPlan, BadPlanSettingsNameTheKey) {
  EnvConfig c = generalist_config();
  c.plan_probability = 1.5;
  try {
    validate_env_config(c, "cfg.yaml");
    FAIL() << "accepted plan_probability 1.5";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plan_probability"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cfg.yaml"), std::string::npos) << e.what();
  }
  c.plan_probability = 0.5;
  c.plan_lookahead = 0.0;
  EXPECT_THROW(validate_env_config(c, "cfg.yaml"), InputError);
  c.plan_lookahead = 1.0;
  c.plan_clearance = -0.1;
  EXPECT_THROW(validate_env_config(c, "cfg.yaml"), InputError);
}

}  // namespace
}  // namespace sacnav

namespace sacnav {
namespace {

// Full speed straight into the wall (start facing it, fixed pair): a collision without the
// shield; with it the robot is held at the wall until the time limit.
TEST(NavTrainingEnvShield, TheShieldIsPartOfTheEnvironment) {
  EnvConfig c;
  c.max_steps = 300;
  const float full_ahead[2] = {0.0f, 1.0f};  // omega 0, v = v_max
  for (const bool enabled : {false, true}) {
    SafetyShieldConfig shield;
    shield.enabled = enabled;
    shield.steer_samples = 11;
    NavTrainingEnv env({wall_world(), wall_world()}, c, 3, shield);
    env.reset();
    TrainingEnv::Step s;
    int steps = 0;
    do {
      s = env.step(full_ahead);
      ++steps;
    } while (!s.terminated && !s.truncated);
    if (!enabled) {
      EXPECT_STREQ(s.outcome, "collision");
    } else {
      EXPECT_STRNE(s.outcome, "collision") << "after " << steps << " steps";
      // Head-on, no arc forward keeps the margin: it holds the robot at the wall.
      EXPECT_STREQ(s.outcome, "timeout");
      EXPECT_EQ(env.env().state().v, 0.0);
    }
  }
  SafetyShieldConfig tight;
  tight.enabled = true;
  tight.margin = 0.01;  // 0.115 m < obstacle_threshold 0.13 m
  try {
    NavTrainingEnv env(std::vector<std::shared_ptr<const Scenario>>{wall_world()}, c, 1, tight);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shield.margin"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sacnav
