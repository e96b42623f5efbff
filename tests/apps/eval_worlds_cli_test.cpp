// sacnav eval over many worlds: files and folders, eval.json "sacnav-eval-worlds-1", pictures,
// and bad input (a folder without scenarios, an unreadable file).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/run_sacnav.hpp"

namespace sacnav {
namespace {

using test_util::CommandResult;
using test_util::exists;
using test_util::slurp;

CommandResult run_sacnav(const std::string& args) {
  return test_util::run_sacnav(args, "eval_worlds_cli_test");
}

std::string paper(const std::string& name) {
  return std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml";
}

std::string temp_folder(const std::string& name) {
  const std::string folder =
      ::testing::TempDir() + "/eval_worlds_" + name + "_" + std::to_string(::getpid());
  std::system(("rm -rf " + folder + " && mkdir -p " + folder).c_str());
  return folder;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(CliEvalWorlds, FilesAndAFolderGivePerWorldRowsAndFamilies) {
  const std::string worlds = temp_folder("set");
  for (const char* name : {"clutter-002", "clutter-001"}) {
    write(worlds + "/" + name + ".yaml",
          std::string("name: ") + name +
              "\narena: {width: 4.0, height: 4.0}\nstart: {x: -1.0, y: 0.0, yaw: 0.0}\n"
              "goal: {x: 1.0, y: 0.0}\nobstacles: []\n");
  }
  write(worlds + "/notes.txt", "not a scenario");
  const std::string out = temp_folder("out");
  const CommandResult r = run_sacnav("eval --planner dwa --scenario " + paper("obstacle_free") +
                                     " " + worlds + " --sampled 1 --pictures --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out + "/eval.json"));
  EXPECT_EQ(j["format"], "sacnav-eval-worlds-1");
  ASSERT_EQ(j["worlds"].size(), 3u);
  EXPECT_EQ(j["worlds"][0]["name"], "obstacle_free");
  EXPECT_EQ(j["worlds"][1]["name"], "clutter-001");  // a folder's files sorted by name
  EXPECT_EQ(j["worlds"][2]["family"], "clutter");
  ASSERT_EQ(j["families"].size(), 2u);
  EXPECT_EQ(j["families"][0]["name"], "clutter");
  EXPECT_EQ(j["families"][0]["worlds"], 2);
  EXPECT_EQ(j["aggregate"]["summary"]["all"]["episodes"], 6);
  EXPECT_DOUBLE_EQ(j["aggregate"]["summary"]["all"]["success"]["rate"].get<double>(), 1.0);
  EXPECT_GT(j["aggregate"]["summary"]["all"]["spl"]["mean"].get<double>(), 0.5);
  // The per-family table names every family and the aggregate.
  EXPECT_NE(r.out.find("clutter"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SPL"), std::string::npos) << r.out;
  EXPECT_TRUE(exists(out + "/paths/clutter-001.png"));
  EXPECT_TRUE(exists(out + "/paths/obstacle_free.png"));
}

TEST(CliEvalWorlds, NoPicturesByDefault) {
  const std::string out = temp_folder("nopictures");
  const CommandResult r = run_sacnav("eval --planner apf --scenario " + paper("obstacle_free") +
                                     " " + paper("u_shape") + " --sampled 0 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(exists(out + "/eval.json"));
  EXPECT_FALSE(exists(out + "/paths"));
  EXPECT_FALSE(exists(out + "/paths.png"));
}

TEST(CliEvalWorlds, OneFileKeepsTheOneWorldFormat) {
  const std::string out = temp_folder("one");
  const CommandResult r = run_sacnav("eval --planner dwa --scenario " + paper("obstacle_free") +
                                     " --sampled 1 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out + "/eval.json"));
  EXPECT_EQ(j["format"], "sacnav-eval-1");
  EXPECT_TRUE(j["summary"]["all"].contains("spl"));
  EXPECT_TRUE(exists(out + "/paths.png"));
}

TEST(CliEvalWorlds, EpisodesWithoutADrivablePathAreCountedAndSaid) {
  // A wall at x = 0 with a 0.24 m gap: wide enough for the 0.21 m robot, narrower than twice the
  // collision reading (0.13 m), so no start/goal pair across it is drivable; the open world is.
  const std::string worlds = temp_folder("drivable");
  write(worlds + "/gap.yaml",
        "name: gap\narena: {width: 4.0, height: 4.0}\nstart: {x: -1.0, y: 0.0, yaw: 0.0}\n"
        "goal: {x: 1.0, y: 0.0}\nobstacles:\n"
        "  - {box: {x: 0.0, y: 1.06, width: 0.1, height: 1.88}}\n"
        "  - {box: {x: 0.0, y: -1.06, width: 0.1, height: 1.88}}\n");
  const std::string out = temp_folder("drivable_out");
  const CommandResult r = run_sacnav("eval --planner dwa --scenario " + paper("obstacle_free") +
                                     " " + worlds + " --sampled 0 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out + "/eval.json"));
  EXPECT_EQ(j["aggregate"]["summary"]["all"]["not_drivable"], 1);
  EXPECT_TRUE(j["worlds"][1]["episodes"][0]["metrics"]["drivable_path_length"].is_null());
  EXPECT_GT(j["worlds"][0]["episodes"][0]["metrics"]["drivable_path_length"].get<double>(), 1.9);
  EXPECT_NE(r.out.find("1 of 2 episodes are not drivable"), std::string::npos) << r.out;
}

TEST(CliEvalWorlds, FolderWithoutScenariosExits2NamingIt) {
  const std::string empty = temp_folder("empty");
  write(empty + "/readme.txt", "nothing here");
  const CommandResult r = run_sacnav("eval --planner dwa --scenario " + empty);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(empty), std::string::npos) << r.err;
}

TEST(CliEvalWorlds, UnreadableOrMissingScenarioExits2NamingIt) {
  const std::string folder = temp_folder("bad");
  const std::string broken = folder + "/broken.yaml";
  write(broken, "name: broken\narena: {width: -1.0}\n");
  const CommandResult bad =
      run_sacnav("eval --planner dwa --scenario " + paper("obstacle_free") + " " + broken);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("broken.yaml"), std::string::npos) << bad.err;
  const CommandResult missing = run_sacnav("eval --planner dwa --scenario " +
                                           paper("obstacle_free") + " " + folder + "/nope.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;
  const CommandResult pictures =
      run_sacnav("eval --planner dwa --scenario " + paper("obstacle_free") + " " +
                 paper("u_shape") + " --pictures");
  EXPECT_EQ(pictures.code, 2);
  EXPECT_NE(pictures.err.find("--pictures"), std::string::npos) << pictures.err;
}

// --sensor-of: a classical planner compared on a policy's sensor (the generalist's 108 rays over
// 360 degrees instead of each scene's 10 beams over the front 180).
TEST(CliEvalWorlds, SensorOfRunsAPlannerWithThePolicysLidar) {
  const std::string model = std::string(SACNAV_SOURCE_DIR) + "/models/generalist.sacnav";
  const std::string scenes = paper("obstacle_free") + " " + paper("discrete");
  const std::string own = temp_folder("own"), fitted = temp_folder("fitted");
  const CommandResult a =
      run_sacnav("eval --planner dwa --scenario " + scenes + " --sampled 2 --out " + own);
  ASSERT_EQ(a.code, 0) << a.err;
  const CommandResult b = run_sacnav("eval --planner dwa --sensor-of " + model + " --scenario " +
                                     scenes + " --sampled 2 --out " + fitted);
  ASSERT_EQ(b.code, 0) << b.err;
  const auto ja = nlohmann::json::parse(slurp(own + "/eval.json"));
  const auto jb = nlohmann::json::parse(slurp(fitted + "/eval.json"));
  EXPECT_EQ(ja["sensor"]["source"], "scenario");
  EXPECT_EQ(jb["sensor"]["source"], "policy");
  EXPECT_EQ(jb["sensor"]["lidar"]["beams"], 108);
  EXPECT_EQ(jb["policy"], "dwa");
  EXPECT_NE(b.out.find("108 beams"), std::string::npos) << b.out;
  // The same episodes (start/goal draws) driven with another sensor: other paths.
  EXPECT_EQ(ja["worlds"][1]["episodes"][1]["start"], jb["worlds"][1]["episodes"][1]["start"]);
  EXPECT_NE(ja["worlds"][1]["episodes"][1]["metrics"]["path_length"],
            jb["worlds"][1]["episodes"][1]["metrics"]["path_length"]);
}

TEST(CliEvalWorlds, SensorOfBadInputExits2NamingIt) {
  const std::string scene = " --scenario " + paper("obstacle_free") + " --sampled 1";
  const std::string model = std::string(SACNAV_SOURCE_DIR) + "/models/generalist.sacnav";
  const CommandResult with_policy =
      run_sacnav("eval --policy " + model + " --sensor-of " + model + scene);
  EXPECT_EQ(with_policy.code, 2);
  EXPECT_NE(with_policy.err.find("--sensor-of"), std::string::npos) << with_policy.err;
  const std::string paper_policy = std::string(SACNAV_SOURCE_DIR) + "/models/u_shape.sacnav";
  const CommandResult no_sensor =
      run_sacnav("eval --planner dwa --sensor-of " + paper_policy + scene);
  EXPECT_EQ(no_sensor.code, 2);
  EXPECT_NE(no_sensor.err.find("u_shape.sacnav"), std::string::npos) << no_sensor.err;
  const CommandResult missing =
      run_sacnav("eval --planner dwa --sensor-of /nonexistent/policy.sacnav" + scene);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("--sensor-of"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("/nonexistent/policy.sacnav"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace sacnav
