// n-step returns: the queue of the collect step (rl/train/n_step.hpp), the agent's gamma^n, and
// training runs with n_step > 1 (resume mid-episode, every replay).
#include "rl/train/n_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/rl/train/algorithms.hpp"
#include "sacnav/rl/train/trainer.hpp"

namespace sacnav {
namespace {

using training::NStepQueue;

// Records every add (obs and next_obs reduced to their first entry).
class RecordingReplay : public ExperienceReplay {
 public:
  struct Row {
    float obs, action, reward, next_obs;
    bool terminal;
  };
  void add(const float* obs, const float* action, float reward, const float* next_obs,
           bool terminal) override {
    rows.push_back({obs[0], action[0], reward, next_obs[0], terminal});
  }
  std::int64_t size() const override { return static_cast<std::int64_t>(rows.size()); }
  void sample(Batch&, Rng&, double) override {}
  void save(std::vector<char>&) const override {}
  void load(const char*, std::size_t, const std::string&) override {}
  std::vector<Row> rows;
};

// Pushes steps t = 0..rewards.size()-1 with obs s_t = t, action a_t = 10 + t, next obs t + 1; the
// last step terminates or truncates as asked.
void push_episode(NStepQueue& q, const std::vector<double>& rewards, bool terminated,
                  bool truncated, ExperienceReplay* replay) {
  for (std::size_t t = 0; t < rewards.size(); ++t) {
    const float obs[2] = {float(t), 0.0f}, next[2] = {float(t + 1), 0.0f};
    const float action[1] = {float(10 + t)};
    const bool last = t + 1 == rewards.size();
    q.push(obs, action, rewards[t], next, last && terminated, last && truncated, replay);
  }
}

TEST(NStepQueue, SumsTheDiscountedRewardsOfNStepsAndBootstrapsFromTheNthNextState) {
  NStepQueue q(3, 0.5, 2, 1);
  RecordingReplay replay;
  push_episode(q, {1, 2, 3, 4}, false, false, &replay);
  ASSERT_EQ(replay.rows.size(), 2u);
  EXPECT_EQ(q.size(), 2);
  // t = 0: 1 + 0.5 * 2 + 0.25 * 3, s_3; t = 1: 2 + 0.5 * 3 + 0.25 * 4, s_4.
  EXPECT_FLOAT_EQ(replay.rows[0].reward, 2.75f);
  EXPECT_EQ(replay.rows[0].obs, 0.0f);
  EXPECT_EQ(replay.rows[0].action, 10.0f);
  EXPECT_EQ(replay.rows[0].next_obs, 3.0f);
  EXPECT_FALSE(replay.rows[0].terminal);
  EXPECT_FLOAT_EQ(replay.rows[1].reward, 4.5f);
  EXPECT_EQ(replay.rows[1].obs, 1.0f);
  EXPECT_EQ(replay.rows[1].next_obs, 4.0f);
}

TEST(NStepQueue, FlushesTheShorterTailsAsTerminalOnTermination) {
  NStepQueue q(3, 0.5, 2, 1);
  RecordingReplay replay;
  push_episode(q, {1, 2, 3, 4, 5}, true, false, &replay);
  ASSERT_EQ(replay.rows.size(), 5u);  // every step, none dropped
  EXPECT_EQ(q.size(), 0);
  const float expected[5] = {2.75f, 4.5f, 3 + 2 + 1.25f, 4 + 2.5f, 5};
  const float next[5] = {3, 4, 5, 5, 5};
  const bool terminal[5] = {false, false, true, true, true};
  for (int t = 0; t < 5; ++t) {
    EXPECT_FLOAT_EQ(replay.rows[t].reward, expected[t]) << t;
    EXPECT_EQ(replay.rows[t].obs, float(t)) << t;
    EXPECT_EQ(replay.rows[t].next_obs, next[t]) << t;
    EXPECT_EQ(replay.rows[t].terminal, terminal[t]) << t;
  }
  EXPECT_EQ(q.dropped(), 0);
}

TEST(NStepQueue, TerminationWithinTheFirstNStepsFlushesEveryStep) {
  NStepQueue q(5, 0.9, 2, 1);
  RecordingReplay replay;
  push_episode(q, {1, 1}, true, false, &replay);
  ASSERT_EQ(replay.rows.size(), 2u);
  EXPECT_FLOAT_EQ(replay.rows[0].reward, 1.9f);
  EXPECT_FLOAT_EQ(replay.rows[1].reward, 1.0f);
  EXPECT_TRUE(replay.rows[0].terminal && replay.rows[1].terminal);
}

TEST(NStepQueue, DropsTheIncompleteTailsOnTruncation) {
  NStepQueue q(3, 0.5, 2, 1);
  RecordingReplay replay;
  push_episode(q, {1, 2, 3, 4, 5}, false, true, &replay);
  // t = 0, 1, 2 have their three steps (t = 2 ends in s_5, bootstrapped); t = 3, 4 are dropped.
  ASSERT_EQ(replay.rows.size(), 3u);
  EXPECT_FLOAT_EQ(replay.rows[2].reward, 3 + 2 + 1.25f);
  EXPECT_EQ(replay.rows[2].next_obs, 5.0f);
  EXPECT_FALSE(replay.rows[2].terminal);
  EXPECT_EQ(q.dropped(), 2);
  EXPECT_EQ(q.size(), 0);
  // The next episode starts from an empty queue.
  push_episode(q, {7, 7, 7}, false, false, &replay);
  ASSERT_EQ(replay.rows.size(), 4u);
  EXPECT_EQ(replay.rows[3].obs, 0.0f);
  EXPECT_FLOAT_EQ(replay.rows[3].reward, 7 * 1.75f);
}

TEST(NStepQueue, OneStepAddsEveryStepAsItIs) {
  NStepQueue q(1, 0.99, 2, 1);
  RecordingReplay replay;
  const std::vector<double> rewards = {-0.0, 0.1, -3.25, 1e-9};
  push_episode(q, rewards, false, true, &replay);
  ASSERT_EQ(replay.rows.size(), 4u);
  for (std::size_t t = 0; t < rewards.size(); ++t) {
    const float r = static_cast<float>(rewards[t]);
    EXPECT_EQ(std::memcmp(&replay.rows[t].reward, &r, sizeof r), 0) << t;  // bit for bit
    EXPECT_EQ(replay.rows[t].next_obs, float(t + 1));
  }
  EXPECT_EQ(q.dropped(), 0);
}

TEST(NStepQueue, RebuildingWithoutAReplayLeavesTheSameQueue) {
  // What resume does: the episode's steps pushed again with no replay, then the run goes on.
  NStepQueue live(3, 0.5, 2, 1), rebuilt(3, 0.5, 2, 1);
  RecordingReplay a, b;
  push_episode(live, {1, 2}, false, false, &a);  // an earlier episode, left in the queue
  live.clear();
  push_episode(live, {4, 5, 6, 7}, false, false, &a);
  push_episode(rebuilt, {4, 5, 6, 7}, false, false, nullptr);
  EXPECT_TRUE(b.rows.empty());
  const std::size_t before = a.rows.size();
  const float obs[2] = {9, 0}, next[2] = {10, 0}, action[1] = {3};
  live.push(obs, action, 8, next, true, false, &a);
  rebuilt.push(obs, action, 8, next, true, false, &b);
  ASSERT_EQ(a.rows.size() - before, b.rows.size());
  for (std::size_t i = 0; i < b.rows.size(); ++i) {
    EXPECT_EQ(a.rows[before + i].reward, b.rows[i].reward);
    EXPECT_EQ(a.rows[before + i].obs, b.rows[i].obs);
  }
}

// ---- The agent bootstraps with gamma^n.

TrainConfig tiny_pendulum(int episodes) {
  TrainConfig c;
  c.env = "pendulum";
  c.episodes = episodes;
  c.seed = 5;
  c.warmup_steps = 150;
  c.buffer_capacity = 5000;
  c.eval_every = 2;
  c.eval_episodes = 1;
  c.checkpoint_every = 2;
  c.sac.hidden = {16, 16};
  c.sac.batch_size = 32;
  return c;
}

std::vector<float> targets_of_one_update(const TrainConfig& c) {
  Rng init(3), rng(4);
  auto agent = make_agent(c, 3, 1, false, init);
  Batch batch(c.sac.batch_size, 3, 1);
  Rng fill(9);
  for (auto* v : {&batch.obs, &batch.next_obs, &batch.action, &batch.reward}) {
    for (float& x : *v) x = static_cast<float>(fill.uniform(-1.0, 1.0));
  }
  std::fill(batch.terminal.begin(), batch.terminal.end(), 0.0f);
  std::fill(batch.weight.begin(), batch.weight.end(), 1.0f);
  agent->update(batch, rng);
  return agent->per_sample().target;
}

TEST(NStepTraining, TheAgentBootstrapsWithGammaToTheN) {
  TrainConfig n3 = tiny_pendulum(1);
  n3.sac.gamma = 0.9;
  n3.n_step = 3;
  TrainConfig cubed = n3;
  cubed.n_step = 1;
  cubed.sac.gamma = std::pow(0.9, 3);
  TrainConfig one = n3;
  one.n_step = 1;
  const std::vector<float> t3 = targets_of_one_update(n3);
  ASSERT_EQ(t3.size(), 32u);
  EXPECT_EQ(t3, targets_of_one_update(cubed));
  EXPECT_NE(t3, targets_of_one_update(one));
}

TEST(NStepTraining, RejectsNStepOutsideOneToOneHundred) {
  for (int bad : {0, -1, 101}) {
    TrainConfig c = tiny_pendulum(1);
    c.n_step = bad;
    try {
      validate_train_config(c, "run.yaml");
      ADD_FAILURE() << "n_step " << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("run.yaml: n_step = " + std::to_string(bad)),
                std::string::npos)
          << e.what();
    }
  }
  TrainConfig c = tiny_pendulum(1);
  c.n_step = 100;
  EXPECT_NO_THROW(validate_train_config(c, "run.yaml"));
  EXPECT_NE(config_to_yaml(c).find("n_step: 100"), std::string::npos);
}

// ---- Training runs.

std::string run_dir(const std::string& name) {
  const std::string dir = std::string(SACNAV_BINARY_DIR) + "/n_step_test_" + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  return dir;
}

TrainOptions options_for(const std::string& dir, bool resume = false) {
  TrainOptions o;
  o.out_dir = dir;
  o.resume = resume;
  return o;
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

class NStepRun : public ::testing::TestWithParam<const char*> {};

// Stopped in the middle of episode 2 (step 350 of 200-step episodes, after warm-up: the queue
// holds n - 1 steps), resumed: the same rows, evaluations and checkpoint bytes as the run that
// was never stopped. A queue that was not rebuilt would lose the transitions of its steps.
TEST_P(NStepRun, StoppedMidEpisodeAndResumedEqualsTheUninterruptedRun) {
  const std::string algo = GetParam();
  TrainConfig c = tiny_pendulum(4);
  c.algo = algo;
  c.n_step = 3;
  const std::string ref = run_dir(algo + "_reference");
  ASSERT_EQ(train(c, options_for(ref)), TrainStatus::kFinished);
  EXPECT_EQ(load_run_config(ref).n_step, 3);

  const std::string dir = run_dir(algo + "_stopped");
  TrainOptions o = options_for(dir);
  o.stop_at_step = 350;
  ASSERT_EQ(train(c, o), TrainStatus::kInterrupted);
  EXPECT_EQ(rows_without_wall_time(dir).size(), 2u);  // header + episode 1
  ASSERT_EQ(train(load_run_config(dir), options_for(dir, true)), TrainStatus::kFinished);
  EXPECT_EQ(rows_without_wall_time(dir), rows_without_wall_time(ref));
  EXPECT_EQ(bytes_of(ref + "/evals.csv"), bytes_of(dir + "/evals.csv"));
  EXPECT_TRUE(checkpoint_without_clock(ref) == checkpoint_without_clock(dir));

  // n_step takes effect: the one-step run differs (returns of the same first episode aside).
  TrainConfig one = c;
  one.n_step = 1;
  const std::string one_dir = run_dir(algo + "_one_step");
  ASSERT_EQ(train(one, options_for(one_dir)), TrainStatus::kFinished);
  EXPECT_NE(rows_without_wall_time(one_dir), rows_without_wall_time(ref));
}

INSTANTIATE_TEST_SUITE_P(EveryReplay, NStepRun, ::testing::Values("sac", "per-sac", "ep-per-sac"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& ch : name) {
                             if (ch == '-') ch = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace sacnav
