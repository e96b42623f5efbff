// Inputs the fuzzers (fuzz/) found that crashed, hung or tripped a sanitizer; each is kept here
// (and under fuzz/regressions/) so the normal suite guards the fix. docs/RELIABILITY.md lists
// them.
#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <string>

#include "sacnav/core/config.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/ros_bridge/scan_converter.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {
namespace {

const std::string kRegressions = std::string(SACNAV_SOURCE_DIR) + "/fuzz/regressions/";

// fuzz_config, stack overflow (2026-12-17): an alias inside its own anchor (`&1 ... *1`) makes
// yaml-cpp build a cyclic node; the alias-expansion count recursed until the stack ran out. It
// now stops at kMaxYamlDepth levels with an InputError naming the file. (The harness's first byte
// picks the config type; the rest is the YAML.)
TEST(FuzzRegression, RecursiveAliasIsAnInputErrorNotAStackOverflow) {
  for (const char* name : {"config_recursive_alias.yaml", "config_recursive_alias_2.yaml"}) {
    const std::string text = read_text_file(kRegressions + name).substr(1);
    try {
      config_from_yaml_text<EnvConfig>(text, "alias.yaml");
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("alias.yaml"), std::string::npos) << e.what();
    }
  }
  // A plain recursive alias, written by hand.
  EXPECT_THROW(config_from_yaml_text<EnvConfig>("a: &x [*x]\n", "self.yaml"), InputError);
}

// fuzz_scenario, timeout: a damaged scenario (a paper scene with two lines spliced in) made
// yaml-cpp's event parser report empty documents without end; the node-count pass looped over
// them until a million nodes. The file is refused (or read) at once now.
TEST(FuzzRegression, MalformedYamlDoesNotMakeEndlessDocuments) {
  const std::string text = read_text_file(kRegressions + "scenario_endless_documents.yaml");
  const auto start = std::chrono::steady_clock::now();
  try {
    parse_scenario(text, "endless.yaml");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("nodes"), std::string::npos) << e.what();
  }
#if defined(__SANITIZE_ADDRESS__)
  constexpr double kLimit = 2.5;  // sanitizer builds parse several times slower
#else
  constexpr double kLimit = 0.5;
#endif
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            kLimit);
  // The same in a config file.
  EXPECT_NO_FATAL_FAILURE({
    try {
      config_from_yaml_text<EnvConfig>("a: 1\n---\n---\n...\n", "documents.yaml");
    } catch (const InputError&) {
    }
  });
}

// fuzz_scenario, UBSan float-cast-overflow (2026-12-24, after 10 min): a scenario with
// robot.v_max 1e47 passed the validator, and the simulator's step converted the travel in half
// radii (its count of contact checks) to int. Speeds are now limited to 10 m/s and a step to
// 10000 contact checks (a tiny radius at speed), each refused naming the key.
TEST(FuzzRegression, HugeRobotSpeedIsAnInputErrorNotAnOverflow) {
  const std::string text = read_text_file(kRegressions + "scenario_huge_speed.yaml");
  try {
    parse_scenario(text, "speed.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("speed.yaml: key 'robot.v_max'"), std::string::npos)
        << e.what();
  }
  const Scenario paper =
      load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/obstacle_free.yaml");
  auto refused_at = [&](const std::string& key, auto change) {
    Scenario s = paper;
    change(s);
    try {
      validate_scenario(s);
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("key '" + key + "'"), std::string::npos) << e.what();
    }
  };
  refused_at("robot.v_min", [](Scenario& s) { s.robot.v_min = -11.0; });
  refused_at("robot.v_max", [](Scenario& s) { s.robot.v_max = 1e300; });
  refused_at("robot.radius", [](Scenario& s) { s.robot.radius = 1e-200; });
  // At the limits it still loads and steps.
  Scenario fast = paper;
  fast.robot.v_max = 10.0;
  EXPECT_NO_THROW(validate_scenario(fast));
}

// fuzz_scan, abort: a lidar with several beams and angle_min_deg == angle_max_deg gave sectors
// of zero width, and the ScanConverter's invariant aborted the program (the ROS node would have
// died) instead of the promised InputError.
TEST(FuzzRegression, LidarWithSeveralBeamsAndNoFieldOfViewIsAnInputError) {
  LidarConfig lidar;
  lidar.beams = 10;
  lidar.angle_min_deg = -90.0;
  lidar.angle_max_deg = -90.0;
  EXPECT_THROW(SectorLayout::from_lidar(lidar), InputError);
  lidar.angle_min_deg = 0.0;
  lidar.angle_max_deg = std::numeric_limits<double>::denorm_min();  // the spacing underflows
  EXPECT_THROW(SectorLayout::from_lidar(lidar), InputError);
  lidar.beams = 1;  // one beam needs no spread
  lidar.angle_min_deg = -90.0;
  lidar.angle_max_deg = -90.0;
  EXPECT_NO_THROW(SectorLayout::from_lidar(lidar));
}

}  // namespace
}  // namespace sacnav
