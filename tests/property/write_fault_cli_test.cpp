// `sacnav train` on a full disk at checkpoint time (a file-size limit, inherited by the program):
// it exits 1 with a message naming the checkpoint, the previous checkpoint is byte-identical and
// a later resume finishes the run.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>

#include "apps/run_sacnav.hpp"

namespace sacnav {
namespace {

using test_util::slurp;

const std::string kTiny = "--env pendulum --hidden 16,16 --warmup 100 --eval-every 1 --quiet";

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/write_fault_cli_" + std::to_string(::getpid()) + "_" + name;
}

// Runs `sacnav train --resume DIR --episodes N` with files limited to `max_bytes`; returns the
// exit code and writes stderr to `err`.
int resume_with_file_limit(const std::string& dir, int episodes, rlim_t max_bytes,
                           const std::string& err) {
  const pid_t child = ::fork();
  if (child < 0) return -1;
  if (child == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) _exit(126);
    ::dup2(fd, 2);
    ::signal(SIGXFSZ, SIG_IGN);  // EFBIG from write(), as ENOSPC from a full disk
    rlimit limit{max_bytes, max_bytes};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(125);
    const std::string count = std::to_string(episodes);
    ::execl(SACNAV_EXE, SACNAV_EXE, "train", "--resume", dir.c_str(), "--episodes", count.c_str(),
            "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(WriteFaultCli, FullDiskAtCheckpointExits1AndThePreviousCheckpointResumes) {
  const std::string dir = temp("run");
  const auto first = test_util::run_sacnav(
      "train " + kTiny + " --episodes 2 --checkpoint-every 1 --out " + dir, "write_fault_cli");
  ASSERT_EQ(first.code, 0) << first.err;
  const std::string checkpoint = dir + "/checkpoint/state.bin";
  const std::string before = slurp(checkpoint);
  ASSERT_GT(before.size(), 1000u);
  // The next checkpoint holds 200 more transitions: it cannot fit under the old size + 100 bytes,
  // while every smaller file of the run (CSV rows, meta.json, eval.json, the policy) does.
  const std::string err = temp("err.txt");
  const int code = resume_with_file_limit(dir, 4, before.size() + 100, err);
  const std::string message = slurp(err);
  EXPECT_EQ(code, 1) << message;
  EXPECT_NE(message.find("state.bin"), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_NE(message.find("was not changed"), std::string::npos) << message;
  EXPECT_EQ(slurp(checkpoint), before) << "the previous checkpoint was damaged";
  const auto resumed =
      test_util::run_sacnav("train --resume " + dir + " --episodes 4 --quiet", "write_fault_cli");
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(slurp(checkpoint), before);
}

}  // namespace
}  // namespace sacnav
