#include "sacnav/rl/replay/replay_buffer.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

constexpr int kObs = 3;
constexpr int kAct = 2;

// Adds a transition whose every field encodes `id`, so rows can be recognised after sampling.
std::int64_t add_tagged(ReplayBuffer& buffer, int id) {
  const float obs[kObs] = {float(id), float(id) + 0.25f, float(id) + 0.5f};
  const float next_obs[kObs] = {-float(id), -float(id) - 0.25f, -float(id) - 0.5f};
  const float action[kAct] = {float(id) * 0.001f, -float(id) * 0.001f};
  return buffer.add(obs, action, float(id) * 10.0f, next_obs, id % 2 == 1);
}

int tag_of_row(const Batch& batch, int row) {
  return int(batch.obs[std::size_t(row) * kObs]);
}

std::set<int> live_tags(const ReplayBuffer& buffer) {
  std::set<int> tags;
  Batch batch(1, kObs, kAct);
  for (std::int64_t slot = 0; slot < buffer.max_capacity(); ++slot) {
    if (!buffer.is_live(slot)) continue;
    buffer.gather(&slot, 1, batch);
    tags.insert(tag_of_row(batch, 0));
  }
  return tags;
}

TEST(ReplayBuffer, StartsEmptyAtFullCapacity) {
  ReplayBuffer buffer(kObs, kAct, 5);
  EXPECT_EQ(buffer.size(), 0);
  EXPECT_EQ(buffer.capacity(), 5);
  EXPECT_EQ(buffer.max_capacity(), 5);
  EXPECT_EQ(buffer.total_added(), 0u);
  for (std::int64_t slot = 0; slot < 5; ++slot) EXPECT_FALSE(buffer.is_live(slot));
}

TEST(ReplayBuffer, GatherReturnsWhatWasAdded) {
  ReplayBuffer buffer(kObs, kAct, 4);
  const std::int64_t slot = add_tagged(buffer, 7);
  Batch batch(1, kObs, kAct);
  buffer.gather(&slot, 1, batch);
  EXPECT_EQ(batch.obs[0], 7.0f);
  EXPECT_EQ(batch.obs[2], 7.5f);
  EXPECT_EQ(batch.next_obs[1], -7.25f);
  EXPECT_FLOAT_EQ(batch.action[0], 0.007f);
  EXPECT_FLOAT_EQ(batch.action[1], -0.007f);
  EXPECT_EQ(batch.reward[0], 70.0f);
  EXPECT_EQ(batch.terminal[0], 1.0f);
  EXPECT_EQ(batch.slot[0], slot);
  EXPECT_EQ(batch.stamp[0], 0u);
}

TEST(ReplayBuffer, AddWhenFullEvictsTheOldest) {
  ReplayBuffer buffer(kObs, kAct, 3);
  for (int id = 0; id < 5; ++id) add_tagged(buffer, id);
  EXPECT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.total_added(), 5u);
  EXPECT_EQ(live_tags(buffer), (std::set<int>{2, 3, 4}));
  // Stamps count insertions: the oldest live row was the third one added.
  EXPECT_EQ(buffer.stamp(buffer.oldest_slot()), 2u);
}

TEST(ReplayBuffer, ShrinkEvictsOldestAndGrowKeepsEverything) {
  ReplayBuffer buffer(kObs, kAct, 8);
  for (int id = 0; id < 6; ++id) add_tagged(buffer, id);
  EXPECT_EQ(buffer.set_capacity(4), 2);
  EXPECT_EQ(buffer.size(), 4);
  EXPECT_EQ(live_tags(buffer), (std::set<int>{2, 3, 4, 5}));
  // At the smaller capacity, adding keeps evicting the oldest.
  add_tagged(buffer, 6);
  EXPECT_EQ(live_tags(buffer), (std::set<int>{3, 4, 5, 6}));
  // Growing drops nothing and lets the pool fill up again.
  EXPECT_EQ(buffer.set_capacity(8), 0);
  EXPECT_EQ(live_tags(buffer), (std::set<int>{3, 4, 5, 6}));
  for (int id = 7; id < 11; ++id) add_tagged(buffer, id);
  EXPECT_EQ(buffer.size(), 8);
  EXPECT_EQ(live_tags(buffer), (std::set<int>{3, 4, 5, 6, 7, 8, 9, 10}));
  add_tagged(buffer, 11);
  EXPECT_EQ(live_tags(buffer), (std::set<int>{4, 5, 6, 7, 8, 9, 10, 11}));
}

TEST(ReplayBuffer, ShrinkBelowFillThenWrapAroundKeepsRingConsistent) {
  ReplayBuffer buffer(kObs, kAct, 5);
  int id = 0;
  Rng rng(3);
  // Random capacity changes interleaved with adds; compare against a simple model (a deque).
  std::vector<int> model;
  for (int step = 0; step < 400; ++step) {
    if (step % 7 == 0) {
      const auto capacity = std::int64_t(1 + rng.below(5));
      const std::int64_t evicted = buffer.set_capacity(capacity);
      std::int64_t expected = 0;
      while (std::int64_t(model.size()) > capacity) {
        model.erase(model.begin());
        ++expected;
      }
      ASSERT_EQ(evicted, expected);
    }
    add_tagged(buffer, id);
    model.push_back(id++);
    if (std::int64_t(model.size()) > buffer.capacity()) model.erase(model.begin());
    ASSERT_EQ(buffer.size(), std::int64_t(model.size()));
    ASSERT_EQ(live_tags(buffer), std::set<int>(model.begin(), model.end()));
    Batch batch(1, kObs, kAct);
    const std::int64_t oldest = buffer.oldest_slot();
    buffer.gather(&oldest, 1, batch);
    ASSERT_EQ(tag_of_row(batch, 0), model.front());
  }
}

TEST(ReplayBuffer, StampChangesWhenSlotIsOverwritten) {
  ReplayBuffer buffer(kObs, kAct, 2);
  const std::int64_t slot = add_tagged(buffer, 0);
  const std::uint64_t before = buffer.stamp(slot);
  add_tagged(buffer, 1);
  add_tagged(buffer, 2);  // overwrites slot 0
  EXPECT_EQ(buffer.next_slot(), 1);
  EXPECT_TRUE(buffer.is_live(slot));
  EXPECT_NE(buffer.stamp(slot), before);
  EXPECT_EQ(buffer.stamp(slot), 2u);
}

TEST(ReplayBuffer, UniformSamplingOnlyReturnsLiveRowsAndCoversThem) {
  ReplayBuffer buffer(kObs, kAct, 10);
  for (int id = 0; id < 14; ++id) add_tagged(buffer, id);
  buffer.set_capacity(6);  // live: 8..13
  Batch batch(64, kObs, kAct);
  Rng rng(11);
  std::vector<int> counts(14, 0);
  for (int draw = 0; draw < 200; ++draw) {
    buffer.sample_uniform(batch, rng);
    ASSERT_EQ(batch.size, 64);
    for (int row = 0; row < batch.size; ++row) {
      const int tag = tag_of_row(batch, row);
      ASSERT_GE(tag, 8);
      ASSERT_TRUE(buffer.is_live(batch.slot[std::size_t(row)]));
      EXPECT_EQ(batch.weight[std::size_t(row)], 1.0f);
      EXPECT_EQ(batch.reward[std::size_t(row)], float(tag) * 10.0f);
      ++counts[std::size_t(tag)];
    }
  }
  // 12800 draws over 6 rows: each near 2133 (binomial sd ~ 42).
  for (int tag = 8; tag < 14; ++tag) {
    EXPECT_NEAR(counts[std::size_t(tag)], 12800.0 / 6.0, 250.0) << "tag " << tag;
  }
}

TEST(ReplayBuffer, SamplingIsDeterministicForASeed) {
  ReplayBuffer buffer(kObs, kAct, 100);
  for (int id = 0; id < 100; ++id) add_tagged(buffer, id);
  Batch first(32, kObs, kAct), second(32, kObs, kAct);
  Rng rng_a(42), rng_b(42);
  buffer.sample_uniform(first, rng_a);
  buffer.sample_uniform(second, rng_b);
  EXPECT_EQ(first.slot, second.slot);
  EXPECT_EQ(first.obs, second.obs);
}

TEST(ReplayBuffer, SaveLoadRoundTripRestoresEverything) {
  ReplayBuffer buffer(kObs, kAct, 6);
  for (int id = 0; id < 9; ++id) add_tagged(buffer, id);
  buffer.set_capacity(4);
  std::vector<char> bytes;
  buffer.save(bytes);

  ReplayBuffer restored(kObs, kAct, 6);
  add_tagged(restored, 99);  // content to be replaced
  restored.load(bytes.data(), bytes.size(), "ckpt/replay.bin");
  EXPECT_EQ(restored.size(), buffer.size());
  EXPECT_EQ(restored.capacity(), 4);
  EXPECT_EQ(restored.oldest_slot(), buffer.oldest_slot());
  EXPECT_EQ(restored.total_added(), buffer.total_added());
  EXPECT_EQ(live_tags(restored), live_tags(buffer));
  for (std::int64_t slot = 0; slot < 6; ++slot) {
    EXPECT_EQ(restored.is_live(slot), buffer.is_live(slot));
    if (buffer.is_live(slot)) {
      EXPECT_EQ(restored.stamp(slot), buffer.stamp(slot));
    }
  }
  // Both continue identically.
  Rng rng_a(5), rng_b(5);
  Batch a(16, kObs, kAct), b(16, kObs, kAct);
  add_tagged(buffer, 9);
  add_tagged(restored, 9);
  buffer.sample_uniform(a, rng_a);
  restored.sample_uniform(b, rng_b);
  EXPECT_EQ(a.slot, b.slot);
  EXPECT_EQ(a.obs, b.obs);
  EXPECT_EQ(a.stamp, b.stamp);
}

TEST(ReplayBuffer, LoadRejectsTruncatedDataNamingTheSource) {
  ReplayBuffer buffer(kObs, kAct, 6);
  for (int id = 0; id < 5; ++id) add_tagged(buffer, id);
  std::vector<char> bytes;
  buffer.save(bytes);
  ReplayBuffer restored(kObs, kAct, 6);
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, std::size_t{30}, bytes.size() - 1}) {
    try {
      restored.load(bytes.data(), cut, "run/checkpoint/replay.bin");
      FAIL() << "accepted " << cut << " of " << bytes.size() << " bytes";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("run/checkpoint/replay.bin"), std::string::npos);
    }
  }
  // A failed load leaves the buffer untouched.
  EXPECT_EQ(restored.size(), 0);
}

TEST(ReplayBuffer, LoadRejectsShapeMismatchForeignDataAndTrailingBytes) {
  ReplayBuffer buffer(kObs, kAct, 6);
  add_tagged(buffer, 1);
  std::vector<char> bytes;
  buffer.save(bytes);
  ReplayBuffer other_obs(kObs + 1, kAct, 6);
  EXPECT_THROW(other_obs.load(bytes.data(), bytes.size(), "x"), InputError);
  ReplayBuffer other_capacity(kObs, kAct, 7);
  EXPECT_THROW(other_capacity.load(bytes.data(), bytes.size(), "x"), InputError);

  std::vector<char> foreign = bytes;
  foreign[0] = 'X';
  ReplayBuffer same(kObs, kAct, 6);
  EXPECT_THROW(same.load(foreign.data(), foreign.size(), "x"), InputError);
  std::vector<char> trailing = bytes;
  trailing.push_back('\0');
  EXPECT_THROW(same.load(trailing.data(), trailing.size(), "x"), InputError);
  std::vector<char> bad_state = bytes;
  bad_state[8 + 4 + 4 + 4 + 8 + 8 + 8] = 9;  // size > capacity
  EXPECT_THROW(same.load(bad_state.data(), bad_state.size(), "x"), InputError);
  same.load(bytes.data(), bytes.size(), "x");
  EXPECT_EQ(same.size(), 1);
}

TEST(ReplayBuffer, RejectsBadConstructionAndCapacity) {
  EXPECT_THROW(ReplayBuffer(0, kAct, 4), InputError);
  EXPECT_THROW(ReplayBuffer(kObs, 0, 4), InputError);
  EXPECT_THROW(ReplayBuffer(kObs, kAct, 0), InputError);
  ReplayBuffer buffer(kObs, kAct, 4);
  EXPECT_THROW(buffer.set_capacity(0), InputError);
  EXPECT_THROW(buffer.set_capacity(5), InputError);
  EXPECT_FALSE(buffer.is_live(-1));
  EXPECT_FALSE(buffer.is_live(4));
}

}  // namespace
}  // namespace sacnav
