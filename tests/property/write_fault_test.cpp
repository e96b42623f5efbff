// Fault injection for write_file_atomic: each step (open, partial write, fsync, rename) failing,
// and a full disk (a size-limited file in a forked child): the write throws an error naming the
// step, the previous file is intact and no temporary file is left behind.
#include <dirent.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/write_fault.hpp"
#include "sacnav/core/config.hpp"

namespace sacnav {
namespace {

using testing::WriteStep;

std::string folder(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "/write_fault_" + name + "_" + std::to_string(::getpid());
  ::mkdir(dir.c_str(), 0755);
  return dir;
}

int files_in(const std::string& dir) {
  int count = 0;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d)) count += e->d_name[0] != '.';
    ::closedir(d);
  }
  return count;
}

struct FaultCase {
  WriteStep step;
  const char* message;  // part of the error text
};

class WriteFault : public ::testing::TestWithParam<FaultCase> {
 protected:
  void TearDown() override { testing::set_write_fault_injection(WriteStep::kNone); }
};

TEST_P(WriteFault, ThrowsNamingTheStepAndKeepsThePreviousFile) {
  const std::string dir = folder(std::to_string(static_cast<int>(GetParam().step)));
  const std::string path = dir + "/state.bin";
  write_file_atomic(path, "previous contents");
  const int descriptors = files_in("/proc/self/fd");
  testing::set_write_fault_injection(GetParam().step);
  try {
    write_file_atomic(path, std::string(10000, 'x'));
    FAIL() << "the injected failure did not throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(GetParam().message), std::string::npos) << what;
    EXPECT_NE(what.find(path), std::string::npos) << what;
  }
  EXPECT_EQ(files_in("/proc/self/fd"), descriptors) << "a file descriptor leaked";
  EXPECT_EQ(read_text_file(path), "previous contents");
  EXPECT_EQ(files_in(dir), 1) << "a temporary file was left behind";
  // The hook fires once: the next write goes through.
  write_file_atomic(path, "new contents");
  EXPECT_EQ(read_text_file(path), "new contents");
}

INSTANTIATE_TEST_SUITE_P(
    EveryStep, WriteFault,
    ::testing::Values(FaultCase{WriteStep::kOpen, "cannot create"},
                      FaultCase{WriteStep::kPartialWrite, "No space left on device"},
                      FaultCase{WriteStep::kFsync, "fsync failed"},
                      FaultCase{WriteStep::kRename, "rename of the temporary file failed"}));

TEST(WriteFaultInjection, CountsDownToTheNthWrite) {
  const std::string dir = folder("nth");
  testing::set_write_fault_injection(WriteStep::kRename, 3);
  write_file_atomic(dir + "/a", "1");
  write_file_atomic(dir + "/b", "2");
  EXPECT_THROW(write_file_atomic(dir + "/c", "3"), std::runtime_error);
  write_file_atomic(dir + "/d", "4");
  EXPECT_EQ(files_in(dir), 3);
}

// A full disk, for real: RLIMIT_FSIZE in a forked child makes write() fail with EFBIG once the
// file would grow past the limit (SIGXFSZ ignored, as a full disk gives ENOSPC, not a signal).
TEST(WriteFaultInjection, FullDiskKeepsThePreviousFile) {
  const std::string dir = folder("full");
  const std::string path = dir + "/checkpoint.bin";
  write_file_atomic(path, "previous checkpoint");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{4096, 4096};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(3);
    try {
      write_file_atomic(path, std::string(1 << 20, 'c'));
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      _exit(what.find("write failed after 4096 of 1048576 bytes") != std::string::npos ? 0 : 4);
    }
    _exit(5);  // the write went through despite the limit
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: setrlimit, 4: unclear message, 5: no error";
  EXPECT_EQ(read_text_file(path), "previous checkpoint");
  EXPECT_EQ(files_in(dir), 1);
}

}  // namespace
}  // namespace sacnav
