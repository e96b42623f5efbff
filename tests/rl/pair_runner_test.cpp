#include "rl/nn/pair_runner.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>
#include <vector>

namespace sacnav::nn {
namespace {

// Both halves run, on two different threads, and run() returns only after both: many rounds in a
// row (the worker spinning between them) and after pauses long enough for it to sleep.
TEST(PairRunner, RunsBothHalvesOnTwoThreadsAndJoins) {
  PairRunner pair;
  std::vector<long> a(1000, 0), b(1000, 0);
  for (int round = 0; round < 2000; ++round) {
    std::thread::id here, there;
    pair.run(
        [&] {
          here = std::this_thread::get_id();
          for (auto& x : a) x += round;
        },
        [&] {
          there = std::this_thread::get_id();
          for (auto& x : b) x += 2 * round;
        });
    EXPECT_EQ(here, std::this_thread::get_id());
    ASSERT_NE(here, there);
    ASSERT_EQ(b.back(), 2 * a.back()) << "round " << round;
    if (round % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  const long rounds_sum = 1999L * 2000L / 2;
  EXPECT_EQ(a.front(), rounds_sum);
  EXPECT_EQ(b.front(), 2 * rounds_sum);
  EXPECT_EQ(pair.tasks(), 2000);
}

// An exception on either thread comes back to the caller after both halves have finished, and
// the runner keeps working.
TEST(PairRunner, RethrowsEitherHalfsExceptionAfterBothFinish) {
  PairRunner pair;
  bool other_done = false;
  EXPECT_THROW(pair.run([] { throw std::runtime_error("here"); },
                        [&] {
                          std::this_thread::sleep_for(std::chrono::milliseconds(5));
                          other_done = true;
                        }),
               std::runtime_error);
  EXPECT_TRUE(other_done);
  other_done = false;
  try {
    pair.run([&] { other_done = true; }, [] { throw std::logic_error("there"); });
    ADD_FAILURE() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "there");
  }
  EXPECT_TRUE(other_done);
  int first = 0, second = 0;
  pair.run([&] { first = 1; }, [&] { second = 2; });
  EXPECT_EQ(first + second, 3);
}

// When both halves throw, the caller gets its own; the worker's is dropped with that run, not
// thrown by the next one.
TEST(PairRunner, BothHalvesThrowingLeavesNothingForTheNextRun) {
  PairRunner pair;
  EXPECT_THROW(
      pair.run([] { throw std::runtime_error("here"); }, [] { throw std::logic_error("there"); }),
      std::runtime_error);
  int first = 0, second = 0;
  EXPECT_NO_THROW(pair.run([&] { first = 1; }, [&] { second = 2; }));
  EXPECT_EQ(first + second, 3);
}

}  // namespace
}  // namespace sacnav::nn
