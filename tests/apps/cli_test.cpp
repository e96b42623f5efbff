// Runs the sacnav program as a user would: exit codes and messages for good and bad input.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_sacnav.hpp"
#include "sacnav/experiment/paper_scenes.hpp"

namespace {

using sacnav::test_util::CommandResult;
using sacnav::test_util::slurp;

CommandResult run_sacnav(const std::string& args) {
  return sacnav::test_util::run_sacnav(args, "cli");
}

std::string scene(const std::string& name) {
  return std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml";
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Cli, CheckAcceptsThePaperScenes) {
  const CommandResult r =
      run_sacnav("scenario check " + scene("obstacle_free") + " " + scene("lab"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ok"), std::string::npos);
}

TEST(Cli, CheckMissingFileExits2NamingIt) {
  const CommandResult r = run_sacnav("scenario check /nonexistent/scene.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scene.yaml"), std::string::npos) << r.err;
}

TEST(Cli, CheckUnknownKeyExits2NamingKeyAndValue) {
  const std::string path =
      write_temp("typo.yaml",
                 "name: t\narena: {width: 4, height: 4}\nstart: {x: -1, y: 0}\n"
                 "goal: {x: 1, y: 0}\nobstacles:\n  - circle: {x: 0, y: 1, radus: 0.2}\n");
  const CommandResult r = run_sacnav("scenario check " + path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("typo.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("obstacles[0].circle"), std::string::npos) << r.err;
}

TEST(Cli, CheckImpossibleStartExits2) {
  const std::string path =
      write_temp("blocked.yaml",
                 "name: t\narena: {width: 4, height: 4}\nstart: {x: 0, y: 0}\n"
                 "goal: {x: 1, y: 0}\nobstacles:\n  - circle: {x: 0, y: 0, radius: 0.5}\n");
  const CommandResult r = run_sacnav("scenario check " + path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("start"), std::string::npos) << r.err;
}

TEST(Cli, SensePrintsTheDocumentedJson) {
  const CommandResult a = run_sacnav("sense --scenario " + scene("u_shape") + " --pose -1,0,0.5");
  const CommandResult b = run_sacnav("sense --scenario " + scene("u_shape") + " --pose=-1,0,0.5");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const auto json = nlohmann::json::parse(a.out);
  ASSERT_EQ(json["ranges"].size(), 10u);
  EXPECT_FALSE(json["collision"].get<bool>());
  EXPECT_NEAR(json["goal_distance"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(json["goal_angle"].get<double>(), -0.5, 1e-12);
  // The -90 degree beam (first) from (-1, 0) with yaw 0.5 points down-right to the wall y = -2.
  EXPECT_NEAR(json["ranges"][0].get<double>(), 2.0 / std::cos(0.5), 1e-9);
}

TEST(Cli, SenseReportsCollisionInsideAnObstacle) {
  const CommandResult r = run_sacnav("sense --scenario " + scene("discrete") + " --pose 0,0,0");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_TRUE(json["collision"].get<bool>());
  EXPECT_EQ(json["ranges"][0].get<double>(), 0.0);
}

TEST(Cli, SenseBadPoseExits2) {
  for (const char* pose : {"1,2", "a,b,c", "1,2,nan", "1,,2"}) {
    const CommandResult r = run_sacnav("sense --scenario " + scene("u_shape") + " --pose " + pose);
    EXPECT_EQ(r.code, 2) << pose;
    EXPECT_NE(r.err.find("--pose"), std::string::npos) << r.err;
  }
}

TEST(Cli, UnknownSubcommandExits2) {
  EXPECT_EQ(run_sacnav("frobnicate").code, 2);
  EXPECT_EQ(run_sacnav("").code, 2);
}

TEST(Cli, HelpExits0) {
  EXPECT_EQ(run_sacnav("--help").code, 0);
  EXPECT_EQ(run_sacnav("scenario render --help").code, 0);
}

TEST(Cli, RenderWritesPng) {
  const std::string out = ::testing::TempDir() + "/u.png";
  const CommandResult r = run_sacnav("scenario render " + scene("u_shape") + " -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string png = slurp(out);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

// The README's main job without its training part: every paper scene (the registry,
// scenarios/paper/SCENES) drawn, and each driven by its committed policy models/<scene>.sacnav to
// the goal from the fixed start. Fails if a policy file is missing (the demo would drive DWA
// instead) or stops reaching its goal.
TEST(Cli, DemoWithoutTrainingDrivesEveryScene) {
  const std::vector<std::string> scenes =
      sacnav::paper_scene_names(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper");
  ASSERT_EQ(scenes.size(), 7u);  // the paper's seven scenes
  for (const std::string& name : scenes) {
    EXPECT_TRUE(
        sacnav::test_util::exists(std::string(SACNAV_SOURCE_DIR) + "/models/" + name + ".sacnav"))
        << "models/" << name << ".sacnav is missing";
  }
  const std::string out = ::testing::TempDir() + "/demo";
  const CommandResult r = run_sacnav("demo --no-train --out " + out);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  for (const std::string& name : scenes) {
    // The scene's line of part 2: "  <scene>  policy <scene>.sacnav  goal  N steps, ...".
    bool driven = false;
    std::istringstream lines(r.out);
    std::string line;
    while (std::getline(lines, line)) {
      if (line.rfind("  " + name + " ", 0) != 0 || line.find(" steps") == std::string::npos ||
          line.find("policy " + name + ".sacnav") == std::string::npos) {
        continue;
      }
      driven = true;
      EXPECT_NE(line.find(" goal "), std::string::npos) << line;
    }
    EXPECT_TRUE(driven) << name << ": not driven by models/" << name << ".sacnav\n" << r.out;
    EXPECT_GT(slurp(out + "/scenes/" + name + ".png").size(), 8u) << name;
  }
}

TEST(Cli, DriveWritesTrajectoryAndPicture) {
  const std::string folder = ::testing::TempDir() + "/drive";
  const CommandResult r = run_sacnav("drive --scenario " + scene("obstacle_free") +
                                     " --script 0,0.34,2 --out " + folder);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(folder + "/trajectory.csv");
  EXPECT_EQ(csv.rfind("step,time,x,y", 0), 0u);
  // Header, the start row, and 20 steps of 0.1 s.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 22);
  EXPECT_FALSE(slurp(folder + "/path.png").empty());
}

TEST(Cli, DriveGoToGoalReachesFreeGoal) {
  const CommandResult r = run_sacnav("drive --scenario " + scene("obstacle_free") + " --out " +
                                     ::testing::TempDir() + "/d2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("outcome goal"), std::string::npos) << r.out;
}

TEST(Cli, DriveBadScriptExits2) {
  const CommandResult r =
      run_sacnav("drive --scenario " + scene("obstacle_free") + " --script 0,0.3,-1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--script"), std::string::npos) << r.err;
}

}  // namespace

namespace {

TEST(CliEval, PlannerReachesTheFreeGoalAndWritesEvalJson) {
  const std::string folder = ::testing::TempDir() + "/eval_dwa_" + std::to_string(::getpid());
  const CommandResult r = run_sacnav("eval --planner dwa --scenario " + scene("obstacle_free") +
                                     " --sampled 2 --seed 3 --out " + folder);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto json = nlohmann::json::parse(slurp(folder + "/eval.json"));
  EXPECT_EQ(json["format"], "sacnav-eval-1");
  EXPECT_EQ(json["episodes"].size(), 3u);
  EXPECT_EQ(json["episodes"][0]["metrics"]["outcome"], "goal");
}

TEST(CliEval, BadInputExits2) {
  EXPECT_EQ(run_sacnav("eval --planner rrt --scenario " + scene("obstacle_free")).code, 2);
  const CommandResult missing =
      run_sacnav("eval --policy /nonexistent/policy.sacnav --scenario " + scene("obstacle_free"));
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/policy.sacnav"), std::string::npos) << missing.err;
  const std::string garbage = write_temp("garbage.sacnav", "not a policy");
  const CommandResult bad =
      run_sacnav("eval --policy " + garbage + " --scenario " + scene("obstacle_free"));
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("garbage.sacnav"), std::string::npos) << bad.err;
}

}  // namespace
