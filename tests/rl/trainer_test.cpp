#include "sacnav/rl/trainer.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "sacnav/rl/mlp_policy.hpp"

namespace sacnav {
namespace {

std::string run_dir(const std::string& name) {
  const std::string dir = std::string(SACNAV_BINARY_DIR) + "/trainer_test_" + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  return dir;
}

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

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

TEST(PendulumEnv, StepMatchesGymnasiumPendulumV1) {
  PendulumEnv env;
  env.set_state(1.0, 0.5);
  const float action = 0.5f;  // torque 1.0
  const auto s = env.step(&action);
  EXPECT_NEAR(s.reward, -(1.0 + 0.1 * 0.25 + 0.001 * 1.0), 1e-12);
  const double new_dot = 0.5 + (15.0 * std::sin(1.0) + 3.0 * 1.0) * 0.05;
  EXPECT_NEAR(env.theta_dot(), new_dot, 1e-12);
  EXPECT_NEAR(env.theta(), 1.0 + new_dot * 0.05, 1e-12);
  // Angle cost uses the normalized angle; speed is clipped to 8.
  env.set_state(2 * 3.14159265358979323846 + 0.1, 7.99);
  const float full = 1.0f;
  const auto s2 = env.step(&full);
  EXPECT_NEAR(s2.reward, -(0.01 + 0.1 * 7.99 * 7.99 + 0.001 * 4.0), 1e-9);
  EXPECT_DOUBLE_EQ(env.theta_dot(), 8.0);
  env.set_state(-3.0, 0.0);
  const float none = 0.0f;
  EXPECT_NEAR(env.step(&none).reward, -9.0, 1e-9);
  // 200-step time limit, truncation not termination.
  env.reset();
  TrainingEnv::Step last;
  for (int i = 0; i < 200; ++i) last = env.step(&none);
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
}

TEST(Trainer, WritesTheRunLayout) {
  const std::string dir = run_dir("layout");
  ASSERT_EQ(train(tiny_pendulum(3), options_for(dir)), TrainStatus::kFinished);
  for (const char* f : {"config.yaml", "meta.json", "episodes.csv", "evals.csv", "eval.json",
                        "policy.sacnav", "checkpoint/state.bin"}) {
    EXPECT_TRUE(exists(dir + "/" + f)) << f;
  }
  EXPECT_EQ(rows_without_wall_time(dir).size(), 4u);  // header + 3 episodes
  const TrainConfig back = load_run_config(dir);
  EXPECT_EQ(back.sac.hidden, (std::vector<int>{16, 16}));
  EXPECT_EQ(back.episodes, 3);
}

TEST(Trainer, KeepsThePolicyOfTheBestPeriodicEvaluation) {
  const std::string dir = run_dir("best");
  ASSERT_EQ(train(tiny_pendulum(8), options_for(dir)), TrainStatus::kFinished);
  ASSERT_TRUE(exists(dir + "/policy_best.sacnav"));
  // The best row of evals.csv (highest success rate, then highest return; the first on ties).
  // Columns: episode, total_steps, total_updates, episodes, success_rate, collision_rate,
  // timeout_rate, spl, mean_steps, mean_return.
  std::ifstream csv(dir + "/evals.csv");
  std::string line;
  std::getline(csv, line);
  double best_success = -1, best_return = -1e300;
  int best_episode = -1;
  while (std::getline(csv, line)) {
    std::stringstream fields(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(fields, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 10u);
    if (v[4] > best_success || (v[4] == best_success && v[9] > best_return)) {
      best_success = v[4];
      best_return = v[9];
      best_episode = static_cast<int>(v[0]);
    }
  }
  const PolicyFile best = load_policy_file(dir + "/policy_best.sacnav");
  EXPECT_EQ(nlohmann::json::parse(best.metadata_json)["episodes"].get<int>(), best_episode);
}

TEST(Trainer, InterruptedAndResumedRunWritesTheSameRows) {
  const std::string ref = run_dir("reference");
  ASSERT_EQ(train(tiny_pendulum(6), options_for(ref)), TrainStatus::kFinished);

  // Graceful stop (SIGINT after episode 3, not a checkpoint episode), then resume.
  const std::string dir = run_dir("sigint");
  TrainOptions o = options_for(dir);
  o.on_episode = [](const TrainProgress& p) {
    if (p.episodes_done == 3) raise(SIGINT);
  };
  ASSERT_EQ(train(tiny_pendulum(6), o), TrainStatus::kInterrupted);
  EXPECT_EQ(rows_without_wall_time(dir).size(), 4u);
  ASSERT_EQ(train(load_run_config(dir), options_for(dir, true)), TrainStatus::kFinished);
  EXPECT_EQ(rows_without_wall_time(dir), rows_without_wall_time(ref));
}

TEST(Trainer, UniformActorBatchTrainsAndResumesIdentically) {
  TrainConfig config = tiny_pendulum(6);
  config.algo = "per-sac";
  auto per_options = [](const std::string& dir, bool resume = false) {
    return options_for(dir, resume);
  };
  const std::string plain = run_dir("per_plain");
  ASSERT_EQ(train(config, per_options(plain)), TrainStatus::kFinished);
  config.replay.per.uniform_actor_batch = true;
  const std::string ref = run_dir("per_uniform_actor");
  ASSERT_EQ(train(config, per_options(ref)), TrainStatus::kFinished);
  EXPECT_NE(rows_without_wall_time(ref), rows_without_wall_time(plain));
  EXPECT_NE(load_run_config(ref).replay.per.uniform_actor_batch, false);  // in config.yaml
  const std::string dir = run_dir("per_uniform_actor_sigint");
  TrainOptions o = per_options(dir);
  o.on_episode = [](const TrainProgress& p) {
    if (p.episodes_done == 3) raise(SIGINT);
  };
  ASSERT_EQ(train(config, o), TrainStatus::kInterrupted);
  ASSERT_EQ(train(load_run_config(dir), per_options(dir, true)), TrainStatus::kFinished);
  EXPECT_EQ(rows_without_wall_time(dir), rows_without_wall_time(ref));
}

// A child trains and is killed (SIGKILL at a random point, or SIGTERM mid-episode) once a
// checkpoint exists; resuming must reproduce the uninterrupted rows exactly.
void kill_and_resume(int signal, const std::string& name) {
  const std::string ref = run_dir("reference_" + name);
  ASSERT_EQ(train(tiny_pendulum(8), options_for(ref)), TrainStatus::kFinished);
  const std::string dir = run_dir(name);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    TrainOptions o = options_for(dir);
    o.on_episode = [](const TrainProgress&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(60));  // widen the window
    };
    const TrainStatus s = train(tiny_pendulum(8), o);
    _exit(s == TrainStatus::kInterrupted ? 3 : 0);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!exists(dir + "/checkpoint/state.bin") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(signal == SIGKILL ? 90 : 30));
  kill(child, signal);
  int status = 0;
  waitpid(child, &status, 0);
  if (signal == SIGKILL) {
    ASSERT_TRUE(WIFSIGNALED(status));
  } else {
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 3) << "the child finished before the signal";
  }
  ASSERT_EQ(train(load_run_config(dir), options_for(dir, true)), TrainStatus::kFinished);
  EXPECT_EQ(rows_without_wall_time(dir), rows_without_wall_time(ref));
}

TEST(Trainer, KilledRunResumesReproducibly) {
  kill_and_resume(SIGKILL, "sigkill");
}
TEST(Trainer, TerminatedMidEpisodeResumesReproducibly) {
  kill_and_resume(SIGTERM, "sigterm");
}

TEST(Trainer, RejectsTruncatedForeignAndMissingCheckpoints) {
  const std::string dir = run_dir("bad_checkpoint");
  ASSERT_EQ(train(tiny_pendulum(2), options_for(dir)), TrainStatus::kFinished);
  const std::string path = dir + "/checkpoint/state.bin";
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  TrainConfig more = load_run_config(dir);
  more.episodes = 4;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  EXPECT_THROW(train(more, options_for(dir, true)), InputError);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  TrainConfig foreign = more;
  foreign.seed = 6;
  EXPECT_THROW(train(foreign, options_for(dir, true)), InputError);
  EXPECT_EQ(train(more, options_for(dir, true)), TrainStatus::kFinished);
  const std::string empty = run_dir("no_checkpoint");
  EXPECT_THROW(train(more, options_for(empty, true)), InputError);
}

TEST(Trainer, RejectsBadConfig) {
  TrainConfig c = tiny_pendulum(0);
  EXPECT_THROW(validate_train_config(c, "x"), InputError);  // no budget
  c = tiny_pendulum(2);
  c.env = "nav";
  EXPECT_THROW(validate_train_config(c, "x"), InputError);  // no scenario
  c = tiny_pendulum(2);
  c.algo = "no-such-algo";
  try {
    validate_train_config(c, "x");
    ADD_FAILURE() << "unknown algo accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ep-per-sac"), std::string::npos) << e.what();
  }
  c = tiny_pendulum(2);
  c.replay.per.alpha = -1.0;  // replay settings are validated up front too
  EXPECT_THROW(validate_train_config(c, "x"), InputError);
  c = tiny_pendulum(2);
  c.eval_sampled = -1;
  EXPECT_THROW(validate_train_config(c, "x"), InputError);
  c = tiny_pendulum(2);
  c.shield.steer_samples = -3;
  try {
    validate_train_config(c, "run.yaml");
    ADD_FAILURE() << "negative shield.steer_samples accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shield.steer_samples"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run.yaml"), std::string::npos) << e.what();
  }
}

TEST(Trainer, ValidationWorldsMustUseValidationSeeds) {
  TrainConfig c = tiny_pendulum(2);
  c.env = "nav";
  c.scenario = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/obstacle_free.yaml";
  c.eval_worlds.count = 20;
  c.eval_worlds.generator.family = "clutter";
  c.eval_worlds.seed_begin = 500000;
  EXPECT_NO_THROW(validate_train_config(c, "x"));
  for (std::int64_t bad :
       {std::int64_t{0}, std::int64_t{499999}, std::int64_t{899990}, std::int64_t{900000}}) {
    c.eval_worlds.seed_begin = bad;
    try {
      validate_train_config(c, "x");
      ADD_FAILURE() << "seed_begin " << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("eval_worlds.seed_begin"), std::string::npos);
    }
  }
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A checkpoint without its wall-time field (offset 40: magic, fingerprint, three counters) and
// its checksum, the only bytes that depend on the clock.
std::string checkpoint_without_clock(const std::string& dir) {
  std::string b = bytes_of(dir + "/checkpoint/state.bin");
  if (b.size() < 56) return b;
  std::fill(b.begin() + 40, b.begin() + 48, '\0');
  b.resize(b.size() - 8);
  return b;
}

TEST(Trainer, InterruptedAndResumedRunWritesTheSameCheckpointAndPolicyBytes) {
  const std::string ref = run_dir("bytes_reference");
  ASSERT_EQ(train(tiny_pendulum(6), options_for(ref)), TrainStatus::kFinished);
  const std::string dir = run_dir("bytes_sigint");
  TrainOptions o = options_for(dir);
  o.on_episode = [](const TrainProgress& p) {
    if (p.episodes_done == 3) raise(SIGINT);
  };
  ASSERT_EQ(train(tiny_pendulum(6), o), TrainStatus::kInterrupted);
  ASSERT_EQ(train(load_run_config(dir), options_for(dir, true)), TrainStatus::kFinished);
  const std::string a = checkpoint_without_clock(ref), b = checkpoint_without_clock(dir);
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "checkpoint bytes differ";
  for (const char* f : {"policy.sacnav", "policy_best.sacnav"}) {
    const std::string pa = bytes_of(ref + "/" + f);
    ASSERT_FALSE(pa.empty()) << f;
    EXPECT_TRUE(pa == bytes_of(dir + "/" + f)) << f;
  }
  EXPECT_EQ(bytes_of(ref + "/evals.csv"), bytes_of(dir + "/evals.csv"));
}

TEST(Trainer, NavRunEvaluatesTheExportedPolicyOnValidationWorlds) {
  TrainConfig c = tiny_pendulum(2);
  c.env = "nav";
  c.scenario = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/obstacle_free.yaml";
  c.warmup_steps = 100;
  c.eval_every = 1;
  c.eval_episodes = 1;
  c.eval_sampled = 1;
  c.eval_worlds.count = 3;
  c.eval_worlds.generator.family = "clutter";
  c.eval_worlds.seed_begin = 500000;
  const std::string dir = run_dir("nav_validation");
  ASSERT_EQ(train(c, options_for(dir)), TrainStatus::kFinished);
  // eval.json is the evaluator's (many worlds): 3 worlds x (1 fixed + 1 sampled) episodes.
  const auto eval = nlohmann::json::parse(bytes_of(dir + "/eval.json"));
  EXPECT_EQ(eval.at("format"), "sacnav-eval-worlds-1");
  std::ifstream csv(dir + "/evals.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "episode,total_steps,total_updates,episodes,success_rate,collision_rate,"
            "timeout_rate,spl,mean_steps,mean_return");
  int rows = 0;
  while (std::getline(csv, row)) {
    ++rows;
    EXPECT_EQ(row.substr(row.find(',', row.find(',', row.find(',') + 1) + 1) + 1, 2), "6,");
  }
  EXPECT_EQ(rows, 2);
}

TEST(Trainer, ShieldedRunEvaluatesShieldedAndMarksThePolicyFile) {
  TrainConfig c = tiny_pendulum(2);
  c.env = "nav";
  c.scenario = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/mixed_1.yaml";
  c.warmup_steps = 100;
  c.eval_every = 1;
  c.shield.enabled = true;
  c.shield.steer_samples = 5;
  c.shield.recovery_after = 7;  // recovery in training: held counts start again each episode
  const std::string dir = run_dir("nav_shield");
  ASSERT_EQ(train(c, options_for(dir)), TrainStatus::kFinished);
  const auto eval = nlohmann::json::parse(bytes_of(dir + "/eval.json"));
  EXPECT_TRUE(eval.at("config").at("shield").at("enabled").get<bool>());
  const PolicyFile file = load_policy_file(dir + "/policy.sacnav");
  const auto meta = nlohmann::json::parse(file.metadata_json);
  EXPECT_EQ(meta.at("shield").at("steer_samples").get<int>(), 5);
  EXPECT_EQ(meta.at("shield").at("recovery_after").get<int>(), 7);  // the whole shield config
  // Without the shield the file says nothing about one.
  c.shield = SafetyShieldConfig{};
  const std::string plain = run_dir("nav_no_shield");
  ASSERT_EQ(train(c, options_for(plain)), TrainStatus::kFinished);
  EXPECT_FALSE(nlohmann::json::parse(load_policy_file(plain + "/policy.sacnav").metadata_json)
                   .contains("shield"));
}

}  // namespace
}  // namespace sacnav
