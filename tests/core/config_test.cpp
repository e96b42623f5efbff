#include "sacnav/core/config.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "sacnav/env/nav_env.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, RoundTripKeepsEveryField) {
  EnvConfig config;
  config.reward.preset = RewardPreset::kProgress;
  config.reward.goal_reward = 12.5;
  config.start_goal = StartGoalMode::kSampled;
  config.max_steps = 321;
  const std::string text = config_to_yaml(config);
  const EnvConfig back = config_from_yaml_text<EnvConfig>(text, "roundtrip");
  EXPECT_EQ(back.reward.preset, RewardPreset::kProgress);
  EXPECT_DOUBLE_EQ(back.reward.goal_reward, 12.5);
  EXPECT_EQ(back.start_goal, StartGoalMode::kSampled);
  EXPECT_EQ(back.max_steps, 321);
  EXPECT_EQ(config_to_yaml(back), text);
}

TEST(Config, JsonHoldsEveryFieldAndNestedSections) {
  EnvConfig config;
  config.reward.preset = RewardPreset::kGeodesic;
  config.reward.goal_reward = 12.5;
  config.start_goal = StartGoalMode::kSampled;
  config.max_steps = 321;
  config.require_reachable = true;
  const std::string json = config_to_json(config);
  EXPECT_EQ(json.front(), '{');
  EXPECT_NE(json.find("\"reward\":{"), std::string::npos) << json;
  EXPECT_NE(json.find("\"preset\":\"geodesic\""), std::string::npos) << json;
  // JSON is YAML: it reads back as the same config, field for field.
  const EnvConfig back = config_from_yaml_text<EnvConfig>(json, "json");
  EXPECT_EQ(config_to_yaml(back), config_to_yaml(config));
}

TEST(Config, EmptyDocumentKeepsDefaults) {
  const RobotConfig robot = config_from_yaml_text<RobotConfig>("", "empty");
  EXPECT_DOUBLE_EQ(robot.radius, RobotConfig{}.radius);
  EXPECT_DOUBLE_EQ(robot.v_max, 0.34);
  EXPECT_DOUBLE_EQ(robot.omega_max, 2.0);
}

TEST(Config, UnknownKeyIsRejectedWithPath) {
  const std::string message =
      error_of([] { config_from_yaml_text<EnvConfig>("reward: {goal_rewrd: 3}\n", "env.yaml"); });
  EXPECT_NE(message.find("env.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("reward.goal_rewrd"), std::string::npos) << message;
}

TEST(Config, WrongTypeNamesKeyAndValue) {
  const std::string message =
      error_of([] { config_from_yaml_text<RobotConfig>("radius: abc\n", "robot.yaml"); });
  EXPECT_NE(message.find("radius"), std::string::npos) << message;
  EXPECT_NE(message.find("'abc'"), std::string::npos) << message;
}

TEST(Config, NonFiniteNumberIsRejected) {
  EXPECT_NE(error_of([] {
              config_from_yaml_text<RobotConfig>("radius: .nan\n", "r.yaml");
            }).find("finite"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              config_from_yaml_text<RobotConfig>("v_max: .inf\n", "r.yaml");
            }).find("finite"),
            std::string::npos);
}

TEST(Config, UnknownEnumValueListsChoices) {
  const std::string message =
      error_of([] { config_from_yaml_text<EnvConfig>("reward: {preset: fancy}\n", "e.yaml"); });
  EXPECT_NE(message.find("fancy"), std::string::npos);
  EXPECT_NE(message.find("paper, progress"), std::string::npos) << message;
}

TEST(Config, ParseErrorNamesLine) {
  const std::string message =
      error_of([] { config_from_yaml_text<RobotConfig>("radius: 1\n  bad: [\n", "broken.yaml"); });
  EXPECT_NE(message.find("broken.yaml"), std::string::npos);
  EXPECT_NE(message.find("line"), std::string::npos) << message;
}

TEST(Config, MissingFileIsInputError) {
  EXPECT_THROW(config_from_yaml_file<RobotConfig>("/nonexistent/robot.yaml"), InputError);
}

TEST(Config, AtomicWriteReplacesFile) {
  const std::string path = ::testing::TempDir() + "/atomic.txt";
  write_file_atomic(path, "first");
  write_file_atomic(path, "second");
  EXPECT_EQ(read_text_file(path), "second");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace sacnav
