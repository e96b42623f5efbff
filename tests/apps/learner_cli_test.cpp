// `sacnav train` and `sacnav bench learner` as a user runs them: exit codes, files, messages.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "run_sacnav.hpp"

namespace {

using sacnav::test_util::exists;
using sacnav::test_util::slurp;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/learner_cli_" + std::to_string(::getpid()) + "_" + name;
}

sacnav::test_util::CommandResult run(const std::string& args) {
  return sacnav::test_util::run_sacnav(args, "learner_cli");
}

const std::string kTiny = "--env pendulum --hidden 16,16 --warmup 100 --eval-every 1 --quiet";

TEST(LearnerCli, TrainPendulumWritesTheRunAndPrintsEvalJson) {
  const std::string dir = temp("run");
  const auto r = run("train " + kTiny + " --episodes 2 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto eval = nlohmann::json::parse(r.out);
  EXPECT_EQ(eval.at("format"), "sacnav-eval-return-1");  // Pendulum: returns, not goals
  EXPECT_EQ(eval.at("episodes").size(), 1u);
  for (const char* f : {"config.yaml", "meta.json", "episodes.csv", "policy.sacnav"}) {
    EXPECT_TRUE(exists(dir + "/" + f)) << f;
  }
  const auto meta = nlohmann::json::parse(slurp(dir + "/meta.json"));
  EXPECT_EQ(meta.at("seed"), 1);
  EXPECT_TRUE(meta.contains("commit"));
}

TEST(LearnerCli, TruncatedCheckpointExits2) {
  const std::string dir = temp("truncated");
  ASSERT_EQ(run("train " + kTiny + " --episodes 1 --out " + dir).code, 0);
  const std::string path = dir + "/checkpoint/state.bin";
  const std::string bytes = slurp(path);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 3);
  const auto r = run("train --resume " + dir + " --episodes 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("state.bin"), std::string::npos) << r.err;
}

TEST(LearnerCli, BadInputExits2) {
  EXPECT_EQ(run("train " + kTiny + " --episodes 1 --hidden 16,x --out " + temp("x")).code, 2);
  EXPECT_EQ(run("train --scenario /no/such/scene.yaml --episodes 1 --out " + temp("y")).code, 2);
  EXPECT_EQ(run("train --resume " + temp("never_written")).code, 2);
  EXPECT_EQ(run("train --env pendulum --out " + temp("z")).code, 2);  // no budget
  EXPECT_EQ(run("bench learner --threads 0").code, 2);
}

TEST(LearnerCli, SigintWritesCheckpointAndResumeFinishes) {
  const std::string dir = temp("sigint");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string out = dir + ".log";
    execl(SACNAV_EXE, SACNAV_EXE, "train", "--env", "pendulum", "--hidden", "16,16", "--warmup",
          "100", "--episodes", "400", "--checkpoint-every", "1", "--quiet", "--out", dir.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!exists(dir + "/checkpoint/state.bin") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto r = run("train --resume " + dir + " --episodes 3 --quiet");
  EXPECT_EQ(r.code, 0) << r.err;
}

// episodes.csv without its last column (wall time).
std::string rows_without_wall_time(const std::string& dir) {
  std::stringstream in(slurp(dir + "/episodes.csv"));
  std::string line, rows;
  while (std::getline(in, line)) rows += line.substr(0, line.rfind(',')) + "\n";
  return rows;
}

// The whole chain (CLI, prioritized replay with the experience pool, checkpoint, resume): a run
// killed with SIGKILL and resumed writes the rows of an uninterrupted run.
TEST(LearnerCli, KilledEpPerSacRunResumesReproducibly) {
  const std::string args =
      "train --algo ep-per-sac " + kTiny + " --episodes 30 --checkpoint-every 2";
  const std::string ref = temp("k9_reference");
  ASSERT_EQ(run(args + " --out " + ref).code, 0);
  const std::string dir = temp("k9");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl("/bin/sh", "sh", "-c",
          (std::string("exec ") + SACNAV_EXE + " " + args + " --out " + dir + " >/dev/null 2>&1")
              .c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!exists(dir + "/checkpoint/state.bin") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const auto r = run("train --resume " + dir + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(rows_without_wall_time(dir), rows_without_wall_time(ref));
}

// The checkpoint without its wall-time field (offset 40) and its checksum, the only bytes that
// depend on the clock (as in tests/rl/trainer_test.cpp).
std::string checkpoint_without_clock(const std::string& dir) {
  std::string b = slurp(dir + "/checkpoint/state.bin");
  if (b.size() < 56) return b;
  std::fill(b.begin() + 40, b.begin() + 48, '\0');
  b.resize(b.size() - 8);
  return b;
}

// A NaN during training (a NaN reward in the batch of update 350: updates start once the replay
// holds a 256-row batch, so update 350 is at step 605, in episode 4 of 200 steps): exit 1 naming
// the problem and the last checkpoint, which is the one of episode 3, untouched by the failed step;
// resumed without the fault, the run writes the rows, checkpoint and policy bytes of a run that
// never failed.
TEST(LearnerCli, NanDuringTrainingExits1AndTheLastCheckpointResumes) {
  const std::string args = "train --algo sac " + kTiny + " --episodes 5 --checkpoint-every 1";
  const std::string ref = temp("nan_reference");
  ASSERT_EQ(run(args + " --out " + ref).code, 0);

  const std::string dir = temp("nan");
  ASSERT_EQ(::setenv("SACNAV_TESTING_NAN_AT_UPDATE", "350", 1), 0);
  const auto failed = run(args + " --out " + dir);
  ::unsetenv("SACNAV_TESTING_NAN_AT_UPDATE");
  EXPECT_EQ(failed.code, 1) << failed.err;
  EXPECT_NE(failed.err.find("numerical error"), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("non-finite"), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("episode 4"), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find(dir + "/checkpoint/state.bin"), std::string::npos) << failed.err;
  EXPECT_FALSE(exists(dir + "/eval.json"));
  // Three finished episodes, as in the checkpoint.
  std::stringstream rows(slurp(dir + "/episodes.csv"));
  std::string line;
  int count = -1;  // the header
  while (std::getline(rows, line)) ++count;
  EXPECT_EQ(count, 3);

  const auto resumed = run("train --resume " + dir + " --quiet");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(rows_without_wall_time(dir), rows_without_wall_time(ref));
  const std::string a = checkpoint_without_clock(ref), b = checkpoint_without_clock(dir);
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "checkpoint bytes differ";
  EXPECT_EQ(slurp(dir + "/policy.sacnav"), slurp(ref + "/policy.sacnav"));

  // A malformed hook value is bad input.
  ASSERT_EQ(::setenv("SACNAV_TESTING_NAN_AT_UPDATE", "soon", 1), 0);
  const auto bad = run(args + " --out " + temp("nan_bad"));
  ::unsetenv("SACNAV_TESTING_NAN_AT_UPDATE");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("SACNAV_TESTING_NAN_AT_UPDATE"), std::string::npos) << bad.err;
}

TEST(LearnerCli, BenchLearnerPrintsOneJsonObject) {
  const auto r =
      run("bench learner --hidden 16,16 --batch 32 --updates 2 --rounds 1 "
          "--inference-calls 50");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"updates_per_second", "update_gflops", "sgemm_gflops", "ratio", "actor_inference_us",
        "threading", "blas_core", "update_phases_us", "act_batch_us"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GT(j.at("updates_per_second").get<double>(), 0.0);
  // Every phase of the update is reported, and the phases add up to a positive time.
  EXPECT_EQ(j.at("update_phases_us").size(), 9u);
  double phases = 0.0;
  for (const auto& [name, us] : j.at("update_phases_us").items()) phases += us.get<double>();
  EXPECT_GT(phases, 0.0);
  EXPECT_GT(j.at("act_batch_us").at("16").get<double>(), 0.0);
}

}  // namespace
