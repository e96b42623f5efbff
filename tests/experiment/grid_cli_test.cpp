// sacnav experiment as several processes sharing one results folder: shards started together,
// two whole-grid processes, a stale claim taken over (the run resumes), --task, --list, status,
// and bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/run_sacnav.hpp"

namespace {

using sacnav::test_util::exists;
using sacnav::test_util::slurp;
using Result = sacnav::test_util::CommandResult;

Result sacnav(const std::string& args) {
  return sacnav::test_util::run_sacnav(args, "grid_cli");
}

std::string unique_root(const std::string& tag) {
  const std::string root =
      ::testing::TempDir() + "/grid_cli_" + tag + "_" + std::to_string(::getpid());
  std::system(("rm -rf '" + root + "' && mkdir -p '" + root + "'").c_str());
  return root;
}

std::string write_config(const std::string& root, const std::string& text) {
  const std::string path = root + "/grid.yaml";
  std::ofstream(path) << text;
  return path;
}

// Four tiny runs (2x16 nets, 3 episodes of at most 60 steps): seconds each.
const char* kTiny =
    "name: tiny\n"
    "algorithms: [sac]\n"
    "scenes: [obstacle_free, u_shape]\n"
    "seeds: [1, 2]\n"
    "episodes: 3\n"
    "jobs: 1\n"
    "eval_sampled: 1\n"
    "train: {warmup_steps: 50, eval_every: 0, checkpoint_every: 1, sac: {hidden: [16, 16], "
    "batch_size: 16}, nav: {max_steps: 60}}\n";
const std::vector<std::string> kRuns = {"sac/obstacle_free/seed-1", "sac/obstacle_free/seed-2",
                                        "sac/u_shape/seed-1", "sac/u_shape/seed-2"};

std::string tag_of(std::string id) {
  std::string tag;
  for (const char c : id) tag += c == '/' ? std::string("__") : std::string(1, c);
  return tag;
}

/// Worker starts of a run by step (train, resume, eval), and the PIDs that started them.
struct History {
  std::map<std::string, int> steps;
  std::set<std::string> pids;
};
History history_of(const std::string& root, const std::string& id) {
  History h;
  std::istringstream in(slurp(root + "/claims/" + tag_of(id) + ".history"));
  std::string host, pid, time, step;
  while (in >> host >> pid >> time >> step) {
    ++h.steps[step];
    h.pids.insert(pid);
  }
  return h;
}

int count_lines(const std::string& path) {
  const std::string text = slurp(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

/// Starts `sacnav ARGS...` without waiting; output to `log`.
pid_t start_sacnav(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (std::freopen(log.c_str(), "w", stdout) == nullptr) std::_Exit(126);
    ::dup2(1, 2);
    std::vector<std::string> copy = args;
    copy.insert(copy.begin(), SACNAV_EXE);
    std::vector<char*> argv;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(SACNAV_EXE, argv.data());
    std::_Exit(127);
  }
  return pid;
}

int wait_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void expect_each_run_trained_once(const std::string& root, const std::string& name) {
  for (const auto& id : kRuns) {
    History h = history_of(root + "/" + name, id);
    EXPECT_EQ(h.steps["train"], 1) << id;
    EXPECT_EQ(h.steps["resume"], 0) << id;
    EXPECT_EQ(h.steps["eval"], 1) << id;
    EXPECT_EQ(h.pids.size(), 1u) << id;  // training and evaluation by the same process
    const std::string dir = root + "/" + name + "/" + id;
    EXPECT_TRUE(exists(dir + "/eval.json")) << id;
    EXPECT_TRUE(exists(dir + "/evaluation/eval.json")) << id;
    EXPECT_EQ(count_lines(dir + "/episodes.csv"), 4) << id;  // header + 3 episodes
    EXPECT_NE(slurp(dir + "/meta.json").find("\"resumed_at\": []"), std::string::npos) << id;
    EXPECT_FALSE(exists(root + "/" + name + "/claims/" + tag_of(id) + ".claim")) << id;
  }
}

TEST(ExperimentGrid, TwoShardsStartedTogetherTrainEveryRunExactlyOnce) {
  const std::string root = unique_root("shards");
  const std::string config = write_config(root, kTiny);
  const pid_t one =
      start_sacnav({"experiment", config, "--out", root, "--shard", "1/2"}, root + "/shard1.log");
  const pid_t two =
      start_sacnav({"experiment", config, "--out", root, "--shard", "2/2"}, root + "/shard2.log");
  EXPECT_EQ(wait_code(one), 0) << slurp(root + "/shard1.log");
  EXPECT_EQ(wait_code(two), 0) << slurp(root + "/shard2.log");
  expect_each_run_trained_once(root, "tiny");
  // Both shards did work, and no run was touched by both.
  std::set<std::string> pids;
  for (const auto& id : kRuns) {
    const auto h = history_of(root + "/tiny", id);
    pids.insert(h.pids.begin(), h.pids.end());
  }
  EXPECT_EQ(pids.size(), 2u);
  const Result status = sacnav("experiment status " + root + "/tiny");
  EXPECT_EQ(status.code, 0) << status.out << status.err;
  EXPECT_NE(status.out.find("total 4: 4 done, 0 running, 0 stale, 0 failed, 0 pending"),
            std::string::npos)
      << status.out;
  // The same shard again finds its runs done.
  const Result again = sacnav("experiment " + config + " --out " + root + " --shard 2/2");
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("0 of"), std::string::npos) << again.out;
}

TEST(ExperimentGrid, TwoWholeGridProcessesOnOneFolderShareTheRuns) {
  const std::string root = unique_root("whole");
  const std::string config = write_config(root, kTiny);
  const pid_t one = start_sacnav({"experiment", config, "--out", root}, root + "/a.log");
  const pid_t two = start_sacnav({"experiment", config, "--out", root}, root + "/b.log");
  EXPECT_EQ(wait_code(one), 0) << slurp(root + "/a.log");
  EXPECT_EQ(wait_code(two), 0) << slurp(root + "/b.log");
  expect_each_run_trained_once(root, "tiny");
}

TEST(ExperimentGrid, TaskListAndArrayIndexRunExactlyOneRun) {
  const std::string root = unique_root("task");
  const std::string config = write_config(root, kTiny);
  const Result list = sacnav("experiment " + config + " --out " + root + " --list");
  ASSERT_EQ(list.code, 0) << list.err;
  for (std::size_t i = 0; i < kRuns.size(); ++i) {
    EXPECT_NE(list.out.find(std::to_string(i) + " " + kRuns[i] + " pending"), std::string::npos)
        << list.out;
  }
  const Result task = sacnav("experiment " + config + " --out " + root + " --task 2");
  ASSERT_EQ(task.code, 0) << task.out << task.err;
  EXPECT_EQ(history_of(root + "/tiny", kRuns[2]).steps["train"], 1);
  for (const int other : {0, 1, 3}) {
    EXPECT_FALSE(exists(root + "/tiny/" + kRuns[static_cast<std::size_t>(other)])) << other;
  }
  // Under Slurm, the array index picks the run when no flag is given.
  const std::string log = root + "/array.log";
  const int code = std::system(("env SLURM_ARRAY_TASK_ID=1 " + std::string(SACNAV_EXE) +
                                " experiment " + config + " --out " + root + " >" + log + " 2>&1")
                                   .c_str());
  ASSERT_TRUE(WIFEXITED(code) && WEXITSTATUS(code) == 0) << slurp(log);
  EXPECT_EQ(history_of(root + "/tiny", kRuns[1]).steps["train"], 1);
  EXPECT_FALSE(exists(root + "/tiny/" + kRuns[0]));
  EXPECT_FALSE(exists(root + "/tiny/" + kRuns[3]));
  const Result status = sacnav("experiment status " + root + "/tiny");
  EXPECT_EQ(status.code, 1);
  EXPECT_NE(status.out.find("total 4: 2 done, 0 running, 0 stale, 0 failed, 2 pending"),
            std::string::npos)
      << status.out;
}

TEST(ExperimentGrid, StaleClaimIsTakenOverAndTheRunResumesFromItsCheckpoint) {
  const std::string root = unique_root("stale");
  const std::string config = write_config(
      root,
      "name: stale\nalgorithms: [sac]\nscenes: [obstacle_free]\nseeds: [5]\nepisodes: 30\n"
      "jobs: 1\neval_sampled: 0\n"
      "train: {warmup_steps: 50, eval_every: 0, checkpoint_every: 1, sac: {hidden: [16, 16], "
      "batch_size: 16}, nav: {max_steps: 100}}\n");
  const std::string run = root + "/stale/sac/obstacle_free/seed-5";
  const pid_t parent = start_sacnav({"experiment", config, "--out", root}, root + "/first.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (count_lines(run + "/episodes.csv") < 4 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_GE(count_lines(run + "/episodes.csv"), 4) << slurp(root + "/first.log");
  // A machine dies: the runner and its worker are killed without a chance to clean up.
  std::istringstream children(
      slurp("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) + "/children"));
  pid_t worker = 0;
  children >> worker;
  ASSERT_GT(worker, 0);
  ::kill(parent, SIGKILL);
  ::kill(worker, SIGKILL);
  wait_code(parent);
  ASSERT_TRUE(exists(root + "/stale/claims/sac__obstacle_free__seed-5.claim"));
  ASSERT_TRUE(exists(run + "/checkpoint/state.bin"));
  ASSERT_FALSE(exists(run + "/eval.json"));
  const Result status = sacnav("experiment status " + root + "/stale --stale-after 600");
  EXPECT_EQ(status.code, 1);
  EXPECT_NE(status.out.find("running  sac/obstacle_free/seed-5"), std::string::npos) << status.out;
  // Another process takes the claim over once its heartbeat is 2 s old; the run resumes.
  const Result resumed = sacnav("experiment " + config + " --out " + root + " --stale-after 2");
  ASSERT_EQ(resumed.code, 0) << resumed.out << resumed.err;
  History h = history_of(root + "/stale", "sac/obstacle_free/seed-5");
  EXPECT_EQ(h.steps["train"], 1);
  EXPECT_EQ(h.steps["resume"], 1);
  EXPECT_EQ(count_lines(run + "/episodes.csv"), 31);
  EXPECT_EQ(slurp(run + "/meta.json").find("\"resumed_at\": []"), std::string::npos);
  EXPECT_TRUE(exists(run + "/evaluation/eval.json"));
}

TEST(ExperimentGrid, FailedRunIsReportedWithExitCodeAndLog) {
  const std::string root = unique_root("failed");
  const std::string config = write_config(root, kTiny);
  // A folder where the checkpoint file should be: the resume worker fails on it.
  const std::string broken = root + "/tiny/sac/u_shape/seed-2";
  std::system(("mkdir -p '" + broken + "/checkpoint/state.bin'").c_str());
  const Result grid = sacnav("experiment " + config + " --out " + root);
  EXPECT_EQ(grid.code, 1);
  EXPECT_NE(grid.err.find("sac/u_shape/seed-2"), std::string::npos) << grid.err;
  const Result status = sacnav("experiment status " + root + "/tiny");
  EXPECT_EQ(status.code, 1);
  EXPECT_NE(status.out.find("failed   sac/u_shape/seed-2"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("exited with 2"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("| "), std::string::npos) << status.out;  // the log's last lines
  EXPECT_NE(status.out.find("3 done"), std::string::npos) << status.out;
}

TEST(ExperimentGrid, BadInputExits2WithAMessage) {
  const std::string root = unique_root("bad");
  const std::string config = write_config(root, kTiny);
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"experiment " + config + " --out " + root + " --shard 3/2", "--shard"},
      {"experiment " + config + " --out " + root + " --shard 0/0", "--shard"},
      {"experiment " + config + " --out " + root + " --task 4", "outside the grid"},
      {"experiment " + config + " --out " + root + " --task -1", "--task"},
      {"experiment " + config + " --out " + config + "/below-a-file", "not writable"},
      {"experiment status " + root + "/nothing-here", "grid.json"},
      {"experiment " + config + " --out " + root + " --partition short", "only with --slurm"},
      {"experiment " + config + " --out " + root + " --shard 1/2 --task 0", "give one of them"},
  };
  for (const auto& c : cases) {
    const Result r = sacnav(c.args);
    EXPECT_EQ(r.code, 2) << c.args << r.out << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << r.err;
  }
  // --slurm without sbatch on PATH.
  const std::string no_sbatch = "env PATH=" + root + " " + std::string(SACNAV_EXE);
  const int status = std::system((no_sbatch + " experiment " + config + " --out " + root +
                                  " --slurm >" + root + "/slurm.out 2>" + root + "/slurm.err")
                                     .c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << slurp(root + "/slurm.err");
  EXPECT_NE(slurp(root + "/slurm.err").find("sbatch not found on PATH"), std::string::npos);
}

TEST(ExperimentGrid, SlurmDryRunWritesTheArrayAndReportScripts) {
  const std::string root = unique_root("dry");
  const std::string config = write_config(root, kTiny);
  const Result r = sacnav("experiment " + config + " --out " + root +
                          " --slurm --dry-run --partition short --max-parallel 3 --account lab "
                          "--qos normal --mem 2G --cpus-per-task 2 --sbatch=--constraint=avx512");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string grid = slurp(root + "/tiny/slurm/grid.sbatch");
  for (const char* line :
       {"#SBATCH --array=0-3%3", "#SBATCH --partition=short", "#SBATCH --account=lab",
        "#SBATCH --qos=normal", "#SBATCH --mem=2G", "#SBATCH --cpus-per-task=2",
        "#SBATCH --signal=TERM@120", "#SBATCH --requeue", "#SBATCH --constraint=avx512",
        "--task \"$SLURM_ARRAY_TASK_ID\"", "#SBATCH --time="}) {
    EXPECT_NE(grid.find(line), std::string::npos) << line << "\n" << grid;
  }
  const std::string report = slurp(root + "/tiny/slurm/report.sbatch");
  EXPECT_NE(report.find(" report "), std::string::npos) << report;
  EXPECT_NE(r.out.find("time limit per task"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nothing submitted"), std::string::npos) << r.out;
}

}  // namespace
