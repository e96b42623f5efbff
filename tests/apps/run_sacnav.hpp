#pragma once
// Test helpers shared by the tests that run the sacnav program (SACNAV_EXE) as a user would.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace sacnav::test_util {

struct CommandResult {
  int code{0};
  std::string out, err;
};

/// The whole file at `path` ("" if it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

/// Runs `sacnav ARGS` (a shell command line) and returns its exit code and output. The output
/// files are unique per process and call (CTest runs tests in parallel processes); `tag` names
/// them after the calling test file.
inline CommandResult run_sacnav(const std::string& args, const std::string& tag) {
  static int counter = 0;
  const std::string base = ::testing::TempDir() + "/" + tag + "_" + std::to_string(::getpid()) +
                           "_" + std::to_string(counter++);
  const int status = std::system(
      (std::string(SACNAV_EXE) + " " + args + " >" + base + ".out 2>" + base + ".err").c_str());
  CommandResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  return r;
}

}  // namespace sacnav::test_util
