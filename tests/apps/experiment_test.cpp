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

TEST(Experiment, InterruptedGridResumesToTheSameBudget) {
  const std::string root = unique_root("resume");
  const std::string config = write_file(
      "resume.yaml",
      "name: resume\nalgorithms: [sac]\nscenes: [obstacle_free]\nseeds: [7]\nepisodes: 40\n"
      "jobs: 1\neval_sampled: 0\n"
      "train: {warmup_steps: 100, eval_every: 0, checkpoint_every: 1, sac: {hidden: [32, 32], "
      "batch_size: 32}, nav: {max_steps: 100}}\n");
  const std::string episodes = root + "/resume/sac/obstacle_free/seed-7/episodes.csv";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string out = ::testing::TempDir() + "/resume_first.log";
    if (std::freopen(out.c_str(), "w", stdout) == nullptr) std::_Exit(126);
    ::dup2(1, 2);
    ::execl(SACNAV_EXE, SACNAV_EXE, "experiment", config.c_str(), "--out", root.c_str(), nullptr);
    std::_Exit(127);
  }
  // Interrupt once a few episodes are written.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (count_lines(episodes) < 4 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const int rows_at_stop = count_lines(episodes) - 1;
  if (rows_at_stop < 40) {
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << status;
    EXPECT_TRUE(exists(root + "/resume/sac/obstacle_free/seed-7/checkpoint/state.bin"));
    EXPECT_FALSE(exists(root + "/resume/sac/obstacle_free/seed-7/eval.json"));
  }
  const Result resumed = sacnav("experiment " + config + " --out " + root);
  ASSERT_EQ(resumed.code, 0) << resumed.out << resumed.err;
  EXPECT_EQ(count_lines(episodes), 41);
  EXPECT_TRUE(exists(root + "/resume/sac/obstacle_free/seed-7/eval.json"));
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
