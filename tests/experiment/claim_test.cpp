// Claim files: one winner among racing processes, stale claims taken over, live ones kept.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "sacnav/experiment/claim.hpp"

namespace sacnav {
namespace {

std::string fresh_folder(const std::string& tag) {
  const std::string dir = ::testing::TempDir() + "/claim_" + tag + "_" + std::to_string(::getpid());
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  return dir;
}

void write_claim(const std::string& path, double heartbeat, const std::string& token) {
  std::ofstream(path) << "host elsewhere\npid 4242\nstart_time " << heartbeat - 10 << "\nheartbeat "
                      << std::to_string(heartbeat) << "\ntoken " << token << "\n";
}

TEST(Claim, OneOfManyRacingProcessesWins) {
  const std::string dir = fresh_folder("race");
  for (int round = 0; round < 20; ++round) {
    const std::string path = dir + "/run" + std::to_string(round) + ".claim";
    // Children wait on a pipe so they all try at the same moment; each reports 1 if it won.
    int go[2];
    ASSERT_EQ(::pipe(go), 0);
    std::vector<pid_t> children;
    for (int c = 0; c < 6; ++c) {
      const pid_t pid = ::fork();
      ASSERT_GE(pid, 0);
      if (pid == 0) {
        ::close(go[1]);
        char byte = 0;
        if (::read(go[0], &byte, 1) < 0) std::_Exit(3);
        std::optional<Claim> claim = Claim::try_acquire(path, 60.0);
        std::_Exit(claim ? 1 : 0);
      }
      children.push_back(pid);
    }
    ::close(go[0]);
    ::close(go[1]);  // EOF releases every child at once
    int winners = 0;
    for (const pid_t pid : children) {
      int status = 0;
      ::waitpid(pid, &status, 0);
      ASSERT_TRUE(WIFEXITED(status));
      ASSERT_NE(WEXITSTATUS(status), 3);
      winners += WEXITSTATUS(status);
    }
    EXPECT_EQ(winners, 1) << "round " << round;
    const auto info = read_claim(path);
    ASSERT_TRUE(info.has_value());
    EXPECT_NE(info->pid, ::getpid());
  }
}

TEST(Claim, RacingTakeoversOfOneStaleClaimHaveOneWinner) {
  const std::string dir = fresh_folder("stale_race");
  for (int round = 0; round < 20; ++round) {
    const std::string path = dir + "/run" + std::to_string(round) + ".claim";
    write_claim(path, unix_time_now() - 100.0, "old" + std::to_string(round));
    int go[2];
    ASSERT_EQ(::pipe(go), 0);
    std::vector<pid_t> children;
    for (int c = 0; c < 8; ++c) {
      const pid_t pid = ::fork();
      ASSERT_GE(pid, 0);
      if (pid == 0) {
        ::close(go[1]);
        char byte = 0;
        if (::read(go[0], &byte, 1) < 0) std::_Exit(3);
        std::optional<Claim> claim = Claim::try_acquire(path, 5.0);
        std::_Exit(claim ? 1 : 0);
      }
      children.push_back(pid);
    }
    ::close(go[0]);
    ::close(go[1]);
    int winners = 0;
    for (const pid_t pid : children) {
      int status = 0;
      ::waitpid(pid, &status, 0);
      ASSERT_TRUE(WIFEXITED(status));
      winners += WEXITSTATUS(status);
    }
    EXPECT_EQ(winners, 1) << "round " << round;
    const auto info = read_claim(path);
    ASSERT_TRUE(info.has_value());
    EXPECT_NE(info->token, "old" + std::to_string(round));
  }
}

TEST(Claim, StaleClaimIsTakenOverAndItsHolderNoticesOnRefresh) {
  const std::string dir = fresh_folder("stale");
  const std::string path = dir + "/run.claim";
  std::optional<Claim> first = Claim::try_acquire(path, 1.0);
  ASSERT_TRUE(first.has_value());
  EXPECT_FALSE(Claim::try_acquire(path, 1.0).has_value());  // live: kept
  std::this_thread::sleep_for(std::chrono::milliseconds(1300));
  std::optional<Claim> second = Claim::try_acquire(path, 1.0);  // no heartbeat for 1.3 s: stale
  ASSERT_TRUE(second.has_value());
  EXPECT_FALSE(first->refresh());  // no longer ours
  first->release();                // must not remove the new holder's claim
  const auto info = read_claim(path);
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->token, second->info().token);
  EXPECT_TRUE(second->refresh());
  second->release();
  EXPECT_FALSE(read_claim(path).has_value());
  EXPECT_TRUE(Claim::try_acquire(path, 1.0).has_value());  // free again
}

TEST(Claim, HeartbeatKeepsAClaimLive) {
  const std::string dir = fresh_folder("heartbeat");
  const std::string path = dir + "/run.claim";
  std::optional<Claim> held = Claim::try_acquire(path, 1.0);
  ASSERT_TRUE(held.has_value());
  for (int i = 0; i < 4; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    ASSERT_TRUE(held->refresh());
    EXPECT_FALSE(Claim::try_acquire(path, 1.0).has_value()) << i;
  }
  const auto info = read_claim(path);
  ASSERT_TRUE(info.has_value());
  EXPECT_GT(info->heartbeat, info->start_time + 1.0);
  EXPECT_EQ(info->pid, ::getpid());
}

TEST(Claim, TakeoverTicketOfALiveTakerBlocksAndADeadTakersIsPassed) {
  const std::string dir = fresh_folder("ticket");
  const std::string path = dir + "/run.claim";
  write_claim(path, unix_time_now() - 100.0, "old/token");  // any byte but a space, '/' too
  // Another process is taking it over right now: its ticket is fresh.
  write_claim(path + ".takeover.old_token.0", unix_time_now(), "taker");
  EXPECT_FALSE(Claim::try_acquire(path, 5.0).has_value());
  EXPECT_EQ(read_claim(path)->token, "old/token");
  // That taker died before replacing the claim: its ticket goes stale and the next level is used.
  write_claim(path + ".takeover.old_token.0", unix_time_now() - 50.0, "taker");
  std::optional<Claim> taken = Claim::try_acquire(path, 5.0);
  ASSERT_TRUE(taken.has_value());
  EXPECT_EQ(read_claim(path)->token, taken->info().token);
  std::ifstream level0(path + ".takeover.old_token.0");
  std::ifstream level1(path + ".takeover.old_token.1");
  EXPECT_FALSE(level0.good());  // both tickets are removed
  EXPECT_FALSE(level1.good());
}

TEST(Claim, ForeignStaleClaimFileIsReclaimed) {
  const std::string dir = fresh_folder("foreign");
  const std::string path = dir + "/run.claim";
  write_claim(path, unix_time_now() - 30.0, "dead-host-token");
  EXPECT_FALSE(Claim::try_acquire(path, 60.0).has_value());  // 30 s old, timeout 60 s: live
  std::optional<Claim> taken = Claim::try_acquire(path, 10.0);
  ASSERT_TRUE(taken.has_value());
  EXPECT_EQ(read_claim(path)->token, taken->info().token);
}

}  // namespace
}  // namespace sacnav
