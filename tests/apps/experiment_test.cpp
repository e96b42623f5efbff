// The experiment runner and the report, run as a user would: a small grid, skip-when-finished,
// interruption and resume, bad experiment files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "run_sacnav.hpp"

namespace {

using sacnav::test_util::exists;
using sacnav::test_util::slurp;

int count_lines(const std::string& path) {
  const std::string text = slurp(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

using Result = sacnav::test_util::CommandResult;

Result sacnav(const std::string& args) {
  return sacnav::test_util::run_sacnav(args, "exp");
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string unique_root(const std::string& tag) {
  const std::string root = ::testing::TempDir() + "/exp_" + tag + "_" + std::to_string(::getpid());
  std::system(("rm -rf '" + root + "'").c_str());
  return root;
}

const char* kGrid =
    "name: grid\n"
    "algorithms: [sac]\n"
    "scenes: [obstacle_free, u_shape]\n"
    "seeds: [1, 2]\n"
    "episodes: 3\n"
    "jobs: 2\n"
    "eval_sampled: 2\n"
    "baselines: [dwa]\n"
    "train: {warmup_steps: 200, eval_every: 0, checkpoint_every: 1, sac: {hidden: [32, 32], "
    "batch_size: 64},"
    " nav: {max_steps: 150}}\n";

TEST(Experiment, GridRunsEvaluatesSkipsWhenFinishedAndReports) {
  const std::string root = unique_root("grid");
  const std::string config = write_file("grid.yaml", kGrid);
  const Result first = sacnav("experiment " + config + " --out " + root);
  ASSERT_EQ(first.code, 0) << first.out << first.err;
  for (const char* scene : {"obstacle_free", "u_shape"}) {
    for (const char* seed : {"seed-1", "seed-2"}) {
      const std::string run = root + "/grid/sac/" + scene + "/" + seed;
      EXPECT_TRUE(exists(run + "/eval.json")) << run;
      EXPECT_TRUE(exists(run + "/config.yaml")) << run;
      EXPECT_TRUE(exists(run + "/meta.json")) << run;
      EXPECT_TRUE(exists(run + "/evaluation/eval.json")) << run;
      EXPECT_EQ(count_lines(run + "/episodes.csv"), 4) << run;  // header + 3 episodes
    }
    EXPECT_TRUE(exists(root + "/grid/baselines/dwa/" + std::string(scene) + "/eval.json"));
  }
  // A second call finds everything done and runs nothing.
  const Result second = sacnav("experiment " + config + " --out " + root);
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_NE(second.out.find("0 of 10 tasks to do"), std::string::npos) << second.out;

  const Result report = sacnav("report " + root + "/grid -o " + root + "/report");
  ASSERT_EQ(report.code, 0) << report.out << report.err;
  for (const char* file : {"summary.md", "tables.md", "curves_obstacle_free.png",
                           "curves_u_shape.svg", "paths_u_shape.png", "path_steps.png"}) {
    EXPECT_TRUE(exists(root + "/report/" + file)) << file;
  }
  const std::string tables = slurp(root + "/report/tables.md");
  EXPECT_NE(tables.find("## u_shape"), std::string::npos);
  EXPECT_NE(tables.find("DWA (classical)"), std::string::npos);
  EXPECT_NE(tables.find("| SAC | 2 |"), std::string::npos) << tables;
}

// episodes.csv without its last column (wall time, the only clock-dependent value).
std::string rows_without_wall_time(const std::string& path) {
  std::stringstream in(slurp(path));
  std::string line, rows;
  while (std::getline(in, line)) rows += line.substr(0, line.rfind(',')) + "\n";
  return rows;
}

// A grid interrupted (SIGINT) for sure part-way through its run, then resumed, ends with the
// rows, the policy and the evaluation of the same grid run without interruption.
TEST(Experiment, InterruptedGridResumesToTheRowsOfAnUninterruptedOne) {
  const std::string config = write_file(
      "resume.yaml",
      "name: resume\nalgorithms: [sac]\nscenes: [obstacle_free]\nseeds: [7]\nepisodes: 40\n"
      "jobs: 1\neval_sampled: 0\n"
      "train: {warmup_steps: 100, eval_every: 0, checkpoint_every: 1, sac: {hidden: [32, 32], "
      "batch_size: 32}, nav: {max_steps: 100}}\n");
  const std::string run = "/resume/sac/obstacle_free/seed-7";
  const std::string reference = unique_root("resume_reference");
  const Result uninterrupted = sacnav("experiment " + config + " --out " + reference);
  ASSERT_EQ(uninterrupted.code, 0) << uninterrupted.out << uninterrupted.err;
  ASSERT_EQ(count_lines(reference + run + "/episodes.csv"), 41);

  // Interrupt once a few episodes are written (40 episodes take several times longer). On a
  // loaded machine the watcher can be starved until the run is over (seen once in CI,
  // 2026-12-24): then the attempt proves nothing and is repeated, at most 3 times.
  std::string root, episodes;
  int status = 0, rows_at_stop = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    root = unique_root("resume" + std::to_string(attempt));
    episodes = root + run + "/episodes.csv";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string out = ::testing::TempDir() + "/resume_first.log";
      if (std::freopen(out.c_str(), "w", stdout) == nullptr) std::_Exit(126);
      ::dup2(1, 2);
      ::execl(SACNAV_EXE, SACNAV_EXE, "experiment", config.c_str(), "--out", root.c_str(), nullptr);
      std::_Exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (count_lines(episodes) < 4 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(pid, SIGINT);
    ::waitpid(pid, &status, 0);
    rows_at_stop = count_lines(episodes) - 1;
    if (rows_at_stop < 40) break;
  }
  ASSERT_GE(rows_at_stop, 3);
  ASSERT_LT(rows_at_stop, 40) << "the run finished before it could be interrupted, 3 times";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << status;
  EXPECT_TRUE(exists(root + run + "/checkpoint/state.bin"));
  EXPECT_FALSE(exists(root + run + "/eval.json"));

  const Result resumed = sacnav("experiment " + config + " --out " + root);
  ASSERT_EQ(resumed.code, 0) << resumed.out << resumed.err;
  EXPECT_EQ(count_lines(episodes), 41);
  EXPECT_EQ(rows_without_wall_time(episodes),
            rows_without_wall_time(reference + run + "/episodes.csv"));
  const std::string policy = slurp(reference + run + "/policy.sacnav");
  ASSERT_FALSE(policy.empty());
  EXPECT_TRUE(slurp(root + run + "/policy.sacnav") == policy) << "policy bytes differ";
  // The final evaluation of the trained policy: the same file but for the run folder's path.
  const std::string eval_a = slurp(reference + run + "/evaluation/eval.json");
  std::string eval_b = slurp(root + run + "/evaluation/eval.json");
  ASSERT_FALSE(eval_a.empty());
  for (std::size_t at = eval_b.find(root); at != std::string::npos; at = eval_b.find(root, at)) {
    eval_b.replace(at, root.size(), reference);
    at += reference.size();
  }
  EXPECT_EQ(eval_a, eval_b);
}

TEST(Experiment, BadFilesExit2WithFileAndKey) {
  struct Case {
    const char* text;
    const char* expect;
  } cases[] = {
      {"name: x\nalgorithms: [sac]\nscenes: [obstacle_free]\nseeds: [1]\nepisodes: 2\ncolour: "
       "red\n",
       "colour"},
      {"name: x\nalgorithms: [dqn]\nscenes: [obstacle_free]\nseeds: [1]\nepisodes: 2\n", "dqn"},
      {"name: x\nalgorithms: [sac]\nscenes: [obstacle_free]\nepisodes: 2\n", "seeds"},
      {"name: x\nalgorithms: [sac]\nscenes: [no_such_scene]\nseeds: [1]\nepisodes: 2\n",
       "no_such_scene"},
      {"name: x\nalgorithms: [sac]\nscenes: [obstacle_free]\nseeds: [1]\n", "episodes"},
      {"name: x\nalgorithms: [sac]\nscenes: [obstacle_free]\nseeds: [1]\nepisodes: 2\n"
       "train: {sac: {gama: 0.9}}\n",
       "train.sac.gama"},
      {"name: x\nalgorithms: [sac]\nscenes: [obstacle_free]\nseeds: [1]\nepisodes: 2\nbaselines: "
       "[rrt]\n",
       "rrt"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string path = write_file("bad_" + std::to_string(i++) + ".yaml", c.text);
    const Result r = sacnav("experiment " + path + " --out " + unique_root("bad") + " --dry-run");
    EXPECT_EQ(r.code, 2) << c.text << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
}

TEST(Report, MissingOrEmptyFolderExits2) {
  EXPECT_EQ(sacnav("report /nonexistent/experiment -o " + ::testing::TempDir() + "/r").code, 2);
  const std::string empty = unique_root("empty");
  std::system(("mkdir -p '" + empty + "'").c_str());
  const Result r = sacnav("report " + empty + " -o " + empty + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no training runs"), std::string::npos) << r.err;
}

}  // namespace
