// sacnav scenario generate: files, CSV, determinism across runs, exit codes for bad input.
#include <gtest/gtest.h>

#include <unistd.h>

#include <sstream>
#include <string>
#include <vector>

#include "apps/run_sacnav.hpp"
#include "sacnav/sim/scenario.hpp"

namespace {

using sacnav::test_util::CommandResult;
using sacnav::test_util::exists;
using sacnav::test_util::slurp;

CommandResult run_sacnav(const std::string& args) {
  return sacnav::test_util::run_sacnav(args, "generate");
}

std::string out_dir(const std::string& name) {
  return ::testing::TempDir() + "/generate_" + std::to_string(::getpid()) + "_" + name;
}

const std::string kSmall =
    " --set clutter.width=5 --set clutter.height=4 --set cellular.columns=20 --set "
    "cellular.rows=16 --set rooms.width=6 --set rooms.height=5 --set traps.width=5 --set "
    "traps.height=4";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(GenerateCli, WritesWorldsAndCsv) {
  const std::string dir = out_dir("a");
  const CommandResult r =
      run_sacnav("scenario generate --family clutter --count 3 --seed 41 --out " + dir + kSmall);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"clutter-000041", "clutter-000042", "clutter-000043"}) {
    const std::string path = dir + "/" + name + ".yaml";
    ASSERT_TRUE(exists(path)) << path;
    const sacnav::Scenario s = sacnav::load_scenario(path);  // valid
    EXPECT_EQ(s.name, name);
  }
  const std::vector<std::string> csv = lines(slurp(dir + "/worlds.csv"));
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(csv[0].rfind("name,family,seed,shortest_path_m,ratio,narrowest_m,density", 0), 0u);
  EXPECT_EQ(csv[1].rfind("clutter-000041,clutter,41,", 0), 0u) << csv[1];
  EXPECT_TRUE(exists(dir + "/generator.yaml"));
}

TEST(GenerateCli, SameCommandSameFilesAndConfigFileAgrees) {
  const std::string a = out_dir("b1"), b = out_dir("b2");
  ASSERT_EQ(
      run_sacnav("scenario generate --family mixed --count 2 --seed 5 --out " + a + kSmall).code,
      0);
  // The written generator.yaml reproduces the run through --config.
  ASSERT_EQ(run_sacnav("scenario generate --config " + a +
                       "/generator.yaml --count 2 --seed 5 --out " + b)
                .code,
            0);
  for (const char* name : {"mixed-000005", "mixed-000006"}) {
    const std::string text = slurp(a + "/" + name + ".yaml");
    EXPECT_FALSE(text.empty());
    EXPECT_EQ(text, slurp(b + "/" + name + ".yaml")) << name;
  }
  EXPECT_EQ(slurp(a + "/worlds.csv"), slurp(b + "/worlds.csv"));
}

TEST(GenerateCli, UnknownFamilyExits2NamingIt) {
  const CommandResult r =
      run_sacnav("scenario generate --family forest --count 1 --seed 1 --out " + out_dir("c"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("forest"), std::string::npos) << r.err;
}

TEST(GenerateCli, BadParameterExits2NamingKeyAndValue) {
  CommandResult r = run_sacnav("scenario generate --family clutter --count 1 --seed 1 --out " +
                               out_dir("d") + " --set clutter.density=0.95");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("clutter.density"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0.95"), std::string::npos) << r.err;
  r = run_sacnav("scenario generate --family clutter --count 1 --seed 1 --out " + out_dir("e") +
                 " --set clutter.dense=0.2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("clutter.dense"), std::string::npos) << r.err;
}

TEST(GenerateCli, ImpossibleWorldExits2) {
  const CommandResult r = run_sacnav(
      "scenario generate --family clutter --count 1 --seed 1 --out " + out_dir("f") +
      " --set clutter.density=0.6 --set clutter.size_min=0.1 --set clutter.size_max=0.2 --set "
      "max_tries=3" +
      kSmall);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no solvable world in 3 tries"), std::string::npos) << r.err;
}

}  // namespace
