#include "sacnav/env/observation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/env/nav_env.hpp"

namespace sacnav {
namespace {

std::shared_ptr<const Scenario> scene(const std::string& obstacles = "[]") {
  return std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\nstart: {x: -1.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 1.0, y: 0.0}\nobstacles: " +
          obstacles + "\n",
      "t.yaml"));
}

Observation raw(int rays, double base) {
  Observation obs;
  for (int i = 0; i < rays; ++i) obs.ranges.push_back(base + 0.01 * i);
  obs.goal_angle = 0.5;
  obs.goal_distance = 3.0;
  return obs;
}

TEST(ObservationEncoder, PaperPresetIsTheFormerNormalization) {
  // Same floats as normalize_observation (results of paper runs must not change).
  Rng rng(3);
  const RobotConfig robot;
  ObservationEncoder encoder(ObservationConfig{}, 10, 3.5, 5.657, robot);
  ASSERT_EQ(encoder.size(), 12);
  for (int trial = 0; trial < 100; ++trial) {
    Observation obs;
    for (int i = 0; i < 10; ++i) obs.ranges.push_back(rng.uniform(0.0, 4.0));
    obs.goal_angle = rng.uniform(-kPi, kPi);
    obs.goal_distance = rng.uniform(0.0, 9.0);
    std::vector<float> expected(12), got(12);
    normalize_observation(obs, 3.5, 5.657, expected.data());
    encoder.push(obs, Action{1.0, 0.2});
    encoder.write(got.data());
    for (int i = 0; i < 12; ++i) ASSERT_EQ(got[i], expected[i]) << i;
  }
}

TEST(ObservationEncoder, GeneralistLayoutSectorsStackAndAction) {
  ObservationConfig c = observation_preset(ObservationPreset::kGeneralist);
  RobotConfig robot;  // omega [-2, 2], v [0, 0.34]
  ObservationEncoder encoder(c, 108, 3.5, 99.0, robot);
  ASSERT_EQ(encoder.scan_size(), 36);
  ASSERT_EQ(encoder.size(), 3 * 36 + 2 + 1 + 2);
  std::vector<float> x(encoder.size());
  // First push fills the whole stack with the first scan; the command is zero (-> v = -1).
  Observation a = raw(108, 1.0);
  encoder.push(a, Action{});
  encoder.write(x.data());
  EXPECT_FLOAT_EQ(x[0], static_cast<float>(1.0 / 3.5));                  // min of rays 0..2
  EXPECT_FLOAT_EQ(x[35], static_cast<float>((1.0 + 0.01 * 105) / 3.5));  // min of rays 105..107
  EXPECT_FLOAT_EQ(x[36], x[0]);
  EXPECT_FLOAT_EQ(x[72], x[0]);
  EXPECT_FLOAT_EQ(x[108], static_cast<float>(std::sin(0.5)));
  EXPECT_FLOAT_EQ(x[109], static_cast<float>(std::cos(0.5)));
  EXPECT_FLOAT_EQ(x[110], static_cast<float>(3.0 / (3.0 + 2.0)));  // own scale, not 99
  EXPECT_FLOAT_EQ(x[111], 0.0f);
  EXPECT_FLOAT_EQ(x[112], -1.0f);
  // Second push: newest scan first, the first one behind it.
  Observation b = raw(108, 2.0);
  encoder.push(b, Action{2.0, 0.34});
  encoder.write(x.data());
  EXPECT_FLOAT_EQ(x[0], static_cast<float>(2.0 / 3.5));
  EXPECT_FLOAT_EQ(x[36], static_cast<float>(1.0 / 3.5));
  EXPECT_FLOAT_EQ(x[72], static_cast<float>(1.0 / 3.5));
  EXPECT_FLOAT_EQ(x[111], 1.0f);
  EXPECT_FLOAT_EQ(x[112], 1.0f);
  // Ranges beyond range_max saturate at 1; reset forgets the memory.
  for (int k = 0; k < 3; ++k) encoder.push(raw(108, 9.0), Action{});
  encoder.write(x.data());
  EXPECT_FLOAT_EQ(x[72], 1.0f);
  encoder.reset();
  encoder.push(a, Action{});
  encoder.write(x.data());
  EXPECT_FLOAT_EQ(x[72], x[0]);
}

TEST(ObservationConfig, PresetKeyStartsFromThePresetAndLaterKeysOverride) {
  const auto c = config_from_yaml_text<ObservationConfig>("preset: generalist\nstacked_scans: 2\n",
                                                          "obs.yaml");
  EXPECT_EQ(c.preset, ObservationPreset::kGeneralist);
  EXPECT_EQ(c.sectors, 36);
  EXPECT_EQ(c.stacked_scans, 2);
  // Written and read back: the same.
  const auto again = config_from_yaml_text<ObservationConfig>(config_to_yaml(c), "again.yaml");
  EXPECT_EQ(again.stacked_scans, 2);
  EXPECT_EQ(again.lidar_beams, 108);
  EXPECT_EQ(config_to_yaml(again), config_to_yaml(c));
}

TEST(ObservationConfig, BadValuesNameTheKey) {
  ObservationConfig c = observation_preset(ObservationPreset::kGeneralist);
  c.stacked_scans = 0;
  try {
    validate_observation_config(c, "run.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("observation.stacked_scans"), std::string::npos);
  }
  c = observation_preset(ObservationPreset::kGeneralist);
  c.sectors = 200;
  EXPECT_THROW(validate_observation_config(c, "run.yaml"), InputError);
  EXPECT_THROW(config_from_yaml_text<ObservationConfig>("preset: fancy\n", "o.yaml"), InputError);
}

TEST(ObservationSensor, FullCircleHasNoDuplicateRay) {
  const LidarConfig lidar =
      observation_lidar(observation_preset(ObservationPreset::kGeneralist), LidarConfig{});
  EXPECT_EQ(lidar.beams, 108);
  EXPECT_DOUBLE_EQ(lidar.angle_min_deg, -180.0);
  EXPECT_NEAR(lidar.angle_max_deg, 180.0 - 360.0 / 108, 1e-12);
  const LidarConfig paper = observation_lidar(ObservationConfig{}, LidarConfig{});
  EXPECT_EQ(paper.beams, 10);
  EXPECT_DOUBLE_EQ(paper.angle_min_deg, -90.0);
}

TEST(NavEnvObservation, GeneralistEnvSimulatesItsOwnSensorAndSeesBehind) {
  EnvConfig config;
  config.observation = observation_preset(ObservationPreset::kGeneralist);
  // A box right behind the start: the paper's front 180 deg cannot see it, the generalist can.
  NavEnv env(scene("[{box: {x: -1.5, y: 0.0, width: 0.2, height: 0.6}}]"), config);
  const Observation& obs = env.reset(0);
  ASSERT_EQ(obs.ranges.size(), 108u);
  ASSERT_EQ(env.observation_size(), 113);
  std::vector<float> x(113);
  env.normalized_observation(x.data());
  // Sector 0 covers -180 .. -170 deg: the box face is 0.4 m behind the centre.
  EXPECT_NEAR(x[0], 0.4 / 3.5, 1e-5);
  EXPECT_NEAR(x[110], 2.0 / 4.0, 1e-6);  // D / (D + 2 m), D = 2
  EXPECT_FLOAT_EQ(x[112], -1.0f);        // v = 0 after reset
  env.step({0.0, 0.34});
  env.normalized_observation(x.data());
  EXPECT_FLOAT_EQ(x[112], 1.0f);  // the applied command
  EXPECT_FLOAT_EQ(x[111], 0.0f);
}

TEST(NavEnvObservation, SwitchingWorldsKeepsTheEncoderShape) {
  EnvConfig config;
  config.observation = observation_preset(ObservationPreset::kGeneralist);
  NavEnv env(scene(), config);
  env.reset(0);
  auto other = std::make_shared<Scenario>(*scene("[{circle: {x: 0.0, y: 1.0, radius: 0.3}}]"));
  other->arena_width = 6.0;
  other->compile();
  env.set_scenario(other);
  env.reset(1);
  EXPECT_EQ(env.observation_size(), 113);
  EXPECT_EQ(env.scenario().arena_width, 6.0);
  EXPECT_EQ(env.scenario().lidar.beams, 108);
}

TEST(NavEnvReward, GeodesicRewardFollowsThePathAroundAWall) {
  // A wall between start and goal: moving straight at it brings the robot closer in Euclidean
  // terms but not along the path around the wall (the geodesic potential barely drops).
  EnvConfig progress;
  progress.reward.preset = RewardPreset::kProgress;
  EnvConfig geodesic;
  geodesic.reward.preset = RewardPreset::kGeodesic;
  const auto wall = scene("[{box: {x: 0.0, y: 0.0, width: 0.2, height: 3.0}}]");
  NavEnv a(wall, progress), b(wall, geodesic);
  a.reset(0);
  b.reset(0);
  const double toward_wall_progress = a.step({0.0, 0.34}).reward;
  const double toward_wall_geodesic = b.step({0.0, 0.34}).reward;
  EXPECT_GT(toward_wall_progress, progress.reward.progress_gain * 0.03);
  EXPECT_LT(toward_wall_geodesic, toward_wall_progress);
  // The geodesic potential at the start is the way around the wall (> straight line 2 m).
  NavEnv c(wall, geodesic);
  c.reset(0);
  EXPECT_GT(c.goal_potential({-1.0, 0.0}), 2.6);
  EXPECT_NEAR(c.goal_potential({1.0, 0.0}), 0.0, 0.05);
}

TEST(NavEnvSampling, ReachablePairsAndFixedPairProbability) {
  // Two rooms without a door: with require_reachable every pair lies on one side.
  EnvConfig config;
  config.start_goal = StartGoalMode::kSampled;
  config.require_reachable = true;
  config.min_separation = 0.5;
  const auto split = scene("[{box: {x: 0.0, y: 0.0, width: 0.2, height: 4.0}}]");
  NavEnv env(split, config);
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    env.reset(seed);
    EXPECT_EQ(env.start().x < 0.0, env.goal().x < 0.0) << seed;
  }
  config.require_reachable = false;
  config.fixed_pair_probability = 1.0;
  NavEnv fixed(scene(), config);
  fixed.reset(5);
  EXPECT_DOUBLE_EQ(fixed.start().x, -1.0);
  EXPECT_DOUBLE_EQ(fixed.goal().x, 1.0);
  config.fixed_pair_probability = 1.5;
  EXPECT_THROW(validate_env_config(config, "env.yaml"), InputError);
}

}  // namespace
}  // namespace sacnav
