// Vectorised training environments (envs: N): lockstep collection, per-environment streams and
// episodes, the update-to-data ratio counted in transitions, checkpoints of N episodes in flight.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/rl/train/trainer.hpp"

namespace sacnav {
namespace {

TrainConfig tiny_pendulum(int episodes, int envs) {
  TrainConfig c;
  c.env = "pendulum";
  c.episodes = episodes;
  c.seed = 5;
  c.warmup_steps = 150;
  c.buffer_capacity = 5000;
  c.eval_every = 4;
  c.eval_episodes = 1;
  c.checkpoint_every = 4;
  c.sac.hidden = {16, 16};
  c.sac.batch_size = 32;
  c.envs = envs;
  return c;
}

// Two paper scenes with sampled start/goal pairs and a short time limit: episodes of the four
// environments end at different steps, in different worlds.
TrainConfig tiny_nav(int episodes, int envs) {
  TrainConfig c = tiny_pendulum(episodes, envs);
  c.env = "nav";
  const std::string paper = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/";
  c.scenario = paper + "obstacle_free.yaml," + paper + "mixed_1.yaml";
  c.nav.start_goal = StartGoalMode::kSampled;
  c.nav.max_steps = 120;
  c.warmup_steps = 200;
  c.eval_every = 5;
  c.checkpoint_every = 5;
  c.update_every = 2;
  return c;
}

std::string run_dir(const std::string& name) {
  const std::string dir = std::string(SACNAV_BINARY_DIR) + "/vector_envs_test_" + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  return dir;
}

TrainOptions options_for(const std::string& dir, bool resume = false) {
  TrainOptions o;
  o.out_dir = dir;
  o.resume = resume;
  return o;
}

std::vector<std::vector<std::string>> cells_of(const std::string& dir) {
  std::ifstream in(dir + "/episodes.csv");
  std::vector<std::vector<std::string>> rows;
  std::string line, cell;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    rows.emplace_back();
    while (std::getline(fields, cell, ',')) rows.back().push_back(cell);
  }
  return rows;
}

// episodes.csv without the wall-time column (the only column that may differ between runs).
std::vector<std::string> rows_without_wall_time(const std::string& dir) {
  std::ifstream in(dir + "/episodes.csv");
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The checkpoint without its wall-time field (offset 40) and checksum.
std::string checkpoint_without_clock(const std::string& dir) {
  std::string b = bytes_of(dir + "/checkpoint/state.bin");
  if (b.size() < 56) return b;
  std::fill(b.begin() + 40, b.begin() + 48, '\0');
  b.resize(b.size() - 8);
  return b;
}

// Columns of episodes.csv.
constexpr int kSteps = 1, kReturn = 2, kTotalSteps = 12, kTotalUpdates = 13;

TEST(VectorEnvs, RejectsEnvsOutsideOneTo256) {
  for (int bad : {0, -2, 257}) {
    TrainConfig c = tiny_pendulum(1, bad);
    try {
      validate_train_config(c, "run.yaml");
      ADD_FAILURE() << "envs " << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("run.yaml: envs = " + std::to_string(bad)),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(validate_train_config(tiny_pendulum(1, 256), "run.yaml"));
}

TEST(VectorEnvs, EveryEnvironmentHasItsOwnStreamAndTheRunIsDeterministic) {
  const std::string a = run_dir("streams_a"), b = run_dir("streams_b");
  ASSERT_EQ(train(tiny_pendulum(4, 4), options_for(a)), TrainStatus::kFinished);
  ASSERT_EQ(train(tiny_pendulum(4, 4), options_for(b)), TrainStatus::kFinished);
  EXPECT_EQ(rows_without_wall_time(a), rows_without_wall_time(b));
  // The four first episodes ran side by side (200 steps each, 800 transitions) from four
  // different initial states: four different returns.
  const auto rows = cells_of(a);
  ASSERT_EQ(rows.size(), 4u);
  std::set<std::string> returns;
  for (const auto& r : rows) {
    EXPECT_EQ(r[kSteps], "200");
    EXPECT_EQ(r[kTotalSteps], "800");
    returns.insert(r[kReturn]);
  }
  EXPECT_EQ(returns.size(), 4u);
  EXPECT_EQ(bytes_of(a + "/checkpoint/state.bin").substr(0, 8), "SACNCKP3");
  // One environment writes the single-environment checkpoint (version 2).
  const std::string one = run_dir("streams_one");
  ASSERT_EQ(train(tiny_pendulum(1, 1), options_for(one)), TrainStatus::kFinished);
  EXPECT_EQ(bytes_of(one + "/checkpoint/state.bin").substr(0, 8), "SACNCKP2");
}

TEST(VectorEnvs, TheUpdateToDataRatioIsCountedInTransitions) {
  // 1600 transitions (eight 200-step episodes), warm-up 150, an update round every 3
  // transitions from 150 on: rounds at 150, 153, ..., 1599 (484), two updates each, for one
  // environment and for four.
  for (int envs : {1, 4}) {
    TrainConfig c = tiny_pendulum(1, envs);
    c.episodes = 0;
    c.steps = 1600;
    c.update_every = 3;
    c.updates_per_step = 2;
    const std::string dir = run_dir("utd_" + std::to_string(envs));
    ASSERT_EQ(train(c, options_for(dir)), TrainStatus::kFinished);
    const auto rows = cells_of(dir);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows.size(), 8u) << envs;
    EXPECT_EQ(rows.back()[kTotalSteps], "1600") << envs;
    EXPECT_EQ(rows.back()[kTotalUpdates], "968") << envs;
  }
}

TEST(VectorEnvs, AnEpisodeBudgetStopsAtExactlyThatManyEpisodesAndCanBeExtended) {
  // Four 200-step episodes end together at 800 and 1600 transitions: the budget of 5 stops after
  // the first environment's second episode; the other three ended too and are dropped.
  const std::string dir = run_dir("episode_budget");
  ASSERT_EQ(train(tiny_pendulum(5, 4), options_for(dir)), TrainStatus::kFinished);
  auto rows = cells_of(dir);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[4][kTotalSteps], "1600");
  // A larger budget on resume starts four new episodes (none replayed past its end).
  TrainConfig more = load_run_config(dir);
  more.episodes = 9;
  ASSERT_EQ(train(more, options_for(dir, true)), TrainStatus::kFinished);
  rows = cells_of(dir);
  ASSERT_EQ(rows.size(), 9u);
  for (int i = 5; i < 9; ++i) {
    EXPECT_EQ(rows[i][kSteps], "200");
    EXPECT_EQ(rows[i][kTotalSteps], "2400");
  }
}

class VectorEnvsRun : public ::testing::TestWithParam<const char*> {};

// Four nav environments with 3-step returns, stopped after a lockstep with episodes in flight
// (their actions and n-step queues are rebuilt on resume), resumed: the same rows, evaluations
// and checkpoint bytes as the run that was never stopped.
TEST_P(VectorEnvsRun, StoppedWithFourEpisodesInFlightAndResumedEqualsTheUninterruptedRun) {
  const std::string algo = GetParam();
  TrainConfig c = tiny_nav(14, 4);
  c.algo = algo;
  c.n_step = 3;
  const std::string ref = run_dir(algo + "_reference");
  ASSERT_EQ(train(c, options_for(ref)), TrainStatus::kFinished);
  const auto ref_rows = cells_of(ref);
  ASSERT_EQ(ref_rows.size(), 14u);
  // Episodes end at different steps (rows in end order, environment order within a lockstep).
  std::set<std::string> lengths;
  for (const auto& r : ref_rows) lengths.insert(r[kSteps]);
  EXPECT_GT(lengths.size(), 2u);

  const std::string dir = run_dir(algo + "_stopped");
  TrainOptions o = options_for(dir);
  o.stop_at_step = 602;  // the lockstep of transitions 601..604
  ASSERT_EQ(train(c, o), TrainStatus::kInterrupted);
  ASSERT_LT(cells_of(dir).size(), ref_rows.size());
  ASSERT_EQ(train(load_run_config(dir), options_for(dir, true)), TrainStatus::kFinished);
  EXPECT_EQ(rows_without_wall_time(dir), rows_without_wall_time(ref));
  EXPECT_EQ(bytes_of(ref + "/evals.csv"), bytes_of(dir + "/evals.csv"));
  EXPECT_TRUE(checkpoint_without_clock(ref) == checkpoint_without_clock(dir));
  EXPECT_EQ(load_run_config(dir).envs, 4);

  // The checkpoint belongs to four environments: another count is a different run.
  TrainConfig two = load_run_config(dir);
  two.envs = 2;
  two.episodes = 20;
  EXPECT_THROW(train(two, options_for(dir, true)), InputError);
}

INSTANTIATE_TEST_SUITE_P(EveryReplay, VectorEnvsRun,
                         ::testing::Values("sac", "per-sac", "ep-per-sac"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& ch : name) {
                             if (ch == '-') ch = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace sacnav
