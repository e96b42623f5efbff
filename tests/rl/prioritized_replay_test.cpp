#include "sacnav/rl/replay/prioritized_replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <vector>

#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

constexpr int kObs = 2;
constexpr int kAct = 1;
// The sum tree adds each group of 16 leaves (and level 1) in single precision: its total is the
// exact sum of the live priorities up to float rounding of those partial sums.
constexpr double kSumTolerance = 1e-6;

std::int64_t add_tagged(PrioritizedReplay& per, int id) {
  const float obs[kObs] = {float(id), 0.0f};
  const float next_obs[kObs] = {float(id), 1.0f};
  const float action[kAct] = {0.5f};
  return per.add(obs, action, float(id), next_obs, false);
}

// Sets the priority of `slot` so that p = target exactly enough for the tests (alpha = 1).
void set_delta(PrioritizedReplay& per, std::int64_t slot, float delta) {
  const std::uint64_t stamp = per.buffer().stamp(slot);
  ASSERT_EQ(per.update_priorities(&slot, &stamp, &delta, 1), 0);
}

// Sum of live priorities recomputed from scratch.
double live_sum(const PrioritizedReplay& per) {
  double sum = 0.0;
  for (std::int64_t s = 0; s < per.buffer().max_capacity(); ++s) {
    if (per.buffer().is_live(s)) {
      sum += per.priority(s);
    } else {
      EXPECT_EQ(per.priority(s), 0.0) << "dead slot " << s << " has a priority";
    }
  }
  return sum;
}

TEST(PrioritizedReplay, NewTransitionsGetTheRunningMaxPriority) {
  ReplayBuffer buffer(kObs, kAct, 10);
  PerConfig config;
  PrioritizedReplay per(buffer, config);
  const std::int64_t a = add_tagged(per, 0);
  EXPECT_EQ(per.priority(a), 1.0);
  set_delta(per, a, 9.0f);  // p = (9 + 1e-6)^0.6, computed in single precision
  const double p = std::pow(9.0 + 1e-6, 0.6);
  EXPECT_NEAR(per.priority(a), p, 1e-6 * p);
  EXPECT_EQ(per.max_priority(), per.priority(a));
  const std::int64_t b = add_tagged(per, 1);
  EXPECT_EQ(per.priority(b), per.priority(a));
  // Lower priorities do not lower the running maximum.
  const double high = per.priority(a);
  set_delta(per, a, 0.0f);
  EXPECT_EQ(per.max_priority(), high);
  EXPECT_NEAR(per.priority(a), std::pow(1e-6, 0.6), 1e-6 * std::pow(1e-6, 0.6));
  EXPECT_NEAR(per.abs_delta(b), 9.0, 1e-5);
}

TEST(PrioritizedReplay, SamplingFrequenciesMatchPriorities) {
  // Chi-square goodness of fit: 20 slots with priorities 1..20 (alpha = 1), 128k draws.
  ReplayBuffer buffer(kObs, kAct, 20);
  PerConfig config;
  config.alpha = 1.0;
  config.epsilon = 1e-12;
  PrioritizedReplay per(buffer, config);
  for (int id = 0; id < 20; ++id) set_delta(per, add_tagged(per, id), float(id + 1));
  std::vector<double> counts(20, 0.0);
  Batch batch(64, kObs, kAct);
  Rng rng(2024);
  const int batches = 2000;
  for (int b = 0; b < batches; ++b) {
    per.sample(batch, 0.4, rng);
    for (int row = 0; row < batch.size; ++row) {
      const int tag = int(batch.obs[std::size_t(row) * kObs]);
      ASSERT_EQ(batch.reward[std::size_t(row)], float(tag));
      counts[std::size_t(tag)] += 1.0;
    }
  }
  const double draws = 64.0 * batches;
  const double total = 210.0;  // 1 + ... + 20
  double chi2 = 0.0;
  for (int i = 0; i < 20; ++i) {
    const double expected = draws * (i + 1) / total;
    chi2 += (counts[std::size_t(i)] - expected) * (counts[std::size_t(i)] - expected) / expected;
  }
  // 19 degrees of freedom: P(chi2 > 43.8) = 0.001 for independent draws (stratified draws vary
  // less). Uniform sampling would give chi2 ~ 1e4 here.
  EXPECT_LT(chi2, 43.8);
}

TEST(PrioritizedReplay, StratifiedSamplingCoversEverySegment) {
  // Equal priorities, batch = size: stratification puts exactly one draw in each slot.
  ReplayBuffer buffer(kObs, kAct, 32);
  PrioritizedReplay per(buffer, PerConfig{});
  for (int id = 0; id < 32; ++id) add_tagged(per, id);
  Batch batch(32, kObs, kAct);
  Rng rng(1);
  per.sample(batch, 1.0, rng);
  std::set<std::int64_t> slots(batch.slot.begin(), batch.slot.end());
  EXPECT_EQ(slots.size(), 32u);
  for (float w : batch.weight) EXPECT_EQ(w, 1.0f);
}

TEST(PrioritizedReplay, ImportanceWeightsFollowTheFormula) {
  ReplayBuffer buffer(kObs, kAct, 8);
  PerConfig config;
  config.alpha = 0.6;
  PrioritizedReplay per(buffer, config);
  const float deltas[8] = {0.1f, 0.5f, 1.0f, 2.0f, 4.0f, 8.0f, 0.01f, 3.0f};
  for (int id = 0; id < 8; ++id) set_delta(per, add_tagged(per, id), deltas[id]);
  Batch batch(16, kObs, kAct);
  Rng rng(77);
  for (double beta : {0.4, 0.7, 1.0}) {
    per.sample(batch, beta, rng);
    // Reference: w_i = (N P(i))^-beta / max_j w_j over the batch.
    const double n = 8.0;
    double max_w = 0.0;
    std::vector<double> w(16);
    for (int row = 0; row < 16; ++row) {
      const double prob = per.priority(batch.slot[std::size_t(row)]) / per.total_priority();
      w[std::size_t(row)] = std::pow(n * prob, -beta);
      max_w = std::max(max_w, w[std::size_t(row)]);
    }
    float largest = 0.0f;
    for (int row = 0; row < 16; ++row) {
      EXPECT_NEAR(batch.weight[std::size_t(row)], w[std::size_t(row)] / max_w, 1e-6);
      largest = std::max(largest, batch.weight[std::size_t(row)]);
    }
    EXPECT_FLOAT_EQ(largest, 1.0f);
  }
}

TEST(PrioritizedReplay, GlobalMinNormalizationUsesTheSmallestLivePriority) {
  ReplayBuffer buffer(kObs, kAct, 4);
  PerConfig config;
  config.alpha = 1.0;
  config.epsilon = 1e-12;
  config.weight_normalization = "global_min";
  PrioritizedReplay per(buffer, config);
  const float deltas[4] = {1.0f, 1000.0f, 1000.0f, 1000.0f};
  for (int id = 0; id < 4; ++id) set_delta(per, add_tagged(per, id), deltas[id]);
  Batch batch(1, kObs, kAct);
  Rng rng(3);
  // Almost surely a high-priority row; its weight is relative to the rare p = 1 row.
  per.sample(batch, 1.0, rng);
  ASSERT_NE(int(batch.obs[0]), 0);
  EXPECT_NEAR(batch.weight[0], 1.0 / 1000.0, 1e-9);
}

TEST(PrioritizedReplay, BetaAnnealsLinearlyAndClamps) {
  ReplayBuffer buffer(kObs, kAct, 4);
  PrioritizedReplay per(buffer, PerConfig{});
  EXPECT_DOUBLE_EQ(per.beta(0.0), 0.4);
  EXPECT_DOUBLE_EQ(per.beta(0.5), 0.7);
  EXPECT_DOUBLE_EQ(per.beta(1.0), 1.0);
  EXPECT_DOUBLE_EQ(per.beta(-3.0), 0.4);
  EXPECT_DOUBLE_EQ(per.beta(7.0), 1.0);
}

TEST(PrioritizedReplay, ShrinkEvictsSlotsThatAreNeverSampledAgain) {
  ReplayBuffer buffer(kObs, kAct, 100);
  PrioritizedReplay per(buffer, PerConfig{});
  Rng rng(8);
  for (int id = 0; id < 100; ++id) {
    const std::int64_t slot = add_tagged(per, id);
    set_delta(per, slot, float(rng.uniform() * 10.0));
  }
  EXPECT_EQ(per.set_capacity(30), 70);
  EXPECT_NEAR(per.total_priority(), live_sum(per), kSumTolerance * per.total_priority());
  Batch batch(64, kObs, kAct);
  for (int b = 0; b < 300; ++b) {
    per.sample(batch, 0.5, rng);
    for (int row = 0; row < batch.size; ++row) {
      ASSERT_GE(int(batch.obs[std::size_t(row) * kObs]), 70) << "evicted row sampled";
      ASSERT_TRUE(buffer.is_live(batch.slot[std::size_t(row)]));
    }
  }
  // At the small capacity the ring keeps evicting: the evicted slot's priority drops to 0.
  for (int id = 100; id < 150; ++id) add_tagged(per, id);
  EXPECT_EQ(buffer.size(), 30);
  EXPECT_NEAR(per.total_priority(), live_sum(per), kSumTolerance * per.total_priority());
  // Growing loses nothing: the same 30 rows stay live with their priorities.
  std::vector<double> before(100);
  for (std::int64_t s = 0; s < 100; ++s) before[std::size_t(s)] = per.priority(s);
  EXPECT_EQ(per.set_capacity(100), 0);
  for (std::int64_t s = 0; s < 100; ++s) EXPECT_EQ(per.priority(s), before[std::size_t(s)]);
  for (int id = 150; id < 220; ++id) add_tagged(per, id);
  EXPECT_EQ(buffer.size(), 100);
  EXPECT_NEAR(per.total_priority(), live_sum(per), kSumTolerance * per.total_priority());
  // Every row 120..219 is live, including the ones kept across the growth.
  std::set<int> tags;
  for (std::int64_t s = 0; s < 100; ++s) tags.insert(int(buffer.row(s)[0]));
  EXPECT_EQ(*tags.begin(), 120);
  EXPECT_EQ(*tags.rbegin(), 219);
}

TEST(PrioritizedReplay, StaleUpdatesForOverwrittenSlotsAreIgnored) {
  ReplayBuffer buffer(kObs, kAct, 16);
  PrioritizedReplay per(buffer, PerConfig{});
  for (int id = 0; id < 16; ++id) add_tagged(per, id);
  Batch batch(16, kObs, kAct);
  Rng rng(5);
  per.sample(batch, 0.4, rng);
  // Overwrite the 4 oldest slots before the update arrives.
  for (int id = 16; id < 20; ++id) add_tagged(per, id);
  int expected_ignored = 0;
  for (int row = 0; row < batch.size; ++row) {
    if (int(batch.obs[std::size_t(row) * kObs]) < 4) ++expected_ignored;
  }
  ASSERT_GT(expected_ignored, 0);
  std::vector<float> delta(16, 50.0f);
  EXPECT_EQ(per.update_priorities(batch, delta.data()), expected_ignored);
  // The new transitions in the overwritten slots keep the priority they were added with.
  const double p_new = 1.0;
  for (int row = 0; row < batch.size; ++row) {
    const std::int64_t slot = batch.slot[std::size_t(row)];
    if (int(batch.obs[std::size_t(row) * kObs]) < 4) {
      EXPECT_EQ(per.priority(slot), p_new);
    } else {
      EXPECT_NEAR(per.priority(slot), std::pow(50.0 + 1e-6, 0.6), 1e-5);
    }
  }
  // Evicted (not live) slots are ignored too.
  per.set_capacity(2);
  int current = 0;
  for (int row = 0; row < batch.size; ++row) {
    const std::int64_t slot = batch.slot[std::size_t(row)];
    current += buffer.is_live(slot) && buffer.stamp(slot) == batch.stamp[std::size_t(row)];
  }
  ASSERT_LT(current, 16);
  EXPECT_EQ(per.update_priorities(batch, delta.data()), 16 - current);
  EXPECT_NEAR(per.total_priority(), live_sum(per), 1e-12);
}

TEST(PrioritizedReplay, NonFiniteTdErrorIsANumericalError) {
  ReplayBuffer buffer(kObs, kAct, 4);
  PrioritizedReplay per(buffer, PerConfig{});
  const std::int64_t slot = add_tagged(per, 0);
  const std::uint64_t stamp = buffer.stamp(slot);
  const float nan = std::nanf("");
  EXPECT_THROW(per.update_priorities(&slot, &stamp, &nan, 1), NumericalError);
}

TEST(PrioritizedReplay, SamplingIsDeterministicForASeed) {
  const auto run = [](std::uint64_t seed) {
    ReplayBuffer buffer(kObs, kAct, 500);
    PrioritizedReplay per(buffer, PerConfig{});
    Rng rng(seed);
    Batch batch(32, kObs, kAct);
    std::vector<std::int64_t> trace;
    for (int id = 0; id < 800; ++id) {
      add_tagged(per, id);
      if (id < 40) continue;
      per.sample(batch, 0.5, rng);
      std::vector<float> delta(32);
      for (auto& d : delta) d = float(rng.uniform() * 3.0);
      per.update_priorities(batch, delta.data());
      trace.insert(trace.end(), batch.slot.begin(), batch.slot.end());
    }
    return std::make_pair(trace, per.total_priority());
  };
  const auto a = run(17), b = run(17), c = run(18);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(PrioritizedReplay, SaveLoadRoundTrip) {
  ReplayBuffer buffer(kObs, kAct, 50);
  PrioritizedReplay per(buffer, PerConfig{});
  Rng rng(2);
  for (int id = 0; id < 70; ++id) set_delta(per, add_tagged(per, id), float(rng.uniform() * 5));
  per.set_capacity(40);
  std::vector<char> data_bytes, priority_bytes;
  buffer.save(data_bytes);
  per.save(priority_bytes);

  ReplayBuffer buffer2(kObs, kAct, 50);
  PrioritizedReplay per2(buffer2, PerConfig{});
  // Loading priorities before the buffer is a clear error.
  EXPECT_THROW(per2.load(priority_bytes.data(), priority_bytes.size(), "ckpt/per.bin"), InputError);
  buffer2.load(data_bytes.data(), data_bytes.size(), "ckpt/replay.bin");
  per2.load(priority_bytes.data(), priority_bytes.size(), "ckpt/per.bin");
  EXPECT_EQ(per2.total_priority(), per.total_priority());
  EXPECT_EQ(per2.max_priority(), per.max_priority());
  Batch a(16, kObs, kAct), b(16, kObs, kAct);
  Rng ra(9), rb(9);
  per.sample(a, 0.6, ra);
  per2.sample(b, 0.6, rb);
  EXPECT_EQ(a.slot, b.slot);
  EXPECT_EQ(a.weight, b.weight);
  // Truncation names the source.
  try {
    per2.load(priority_bytes.data(), priority_bytes.size() - 3, "ckpt/per.bin");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ckpt/per.bin"), std::string::npos);
  }
}

// Format 1 stores priorities as doubles, and checkpoints written before the float sum tree may
// hold doubles that are not floats (an initial_max_priority such as 0.3): they load, rounded to
// the nearest float, the maximum with them, so no priority exceeds it.
TEST(PrioritizedReplay, LoadsDoublePrioritiesOfEarlierCheckpoints) {
  ReplayBuffer buffer(kObs, kAct, 8);
  PrioritizedReplay per(buffer, PerConfig{});
  for (int id = 0; id < 3; ++id) add_tagged(per, id);
  std::vector<char> bytes;
  per.save(bytes);
  // Header: magic (8), version (4), max capacity, size, total added, max priority (8 each).
  const double max_priority = 0.3, priorities[3] = {0.3, 0.1, 1e-300};
  ASSERT_EQ(bytes.size(), 8 + 4 + 4 * 8 + 3 * 8u);
  std::memcpy(bytes.data() + 8 + 4 + 3 * 8, &max_priority, 8);
  std::memcpy(bytes.data() + 8 + 4 + 4 * 8, priorities, sizeof(priorities));
  per.load(bytes.data(), bytes.size(), "old/per.bin");
  EXPECT_EQ(per.max_priority(), double(0.3f));
  EXPECT_EQ(per.priority(buffer.oldest_slot()), double(0.3f));
  EXPECT_EQ(per.priority((buffer.oldest_slot() + 1) % 8), double(0.1f));
  // Below the smallest float: still positive, still sampleable.
  EXPECT_GT(per.priority((buffer.oldest_slot() + 2) % 8), 0.0);
  EXPECT_NEAR(per.total_priority(), double(0.3f) + double(0.1f), 1e-7);
  // A maximum no float can hold is refused.
  const double huge = 1e300;
  std::memcpy(bytes.data() + 8 + 4 + 3 * 8, &huge, 8);
  EXPECT_THROW(per.load(bytes.data(), bytes.size(), "old/per.bin"), InputError);
}

TEST(PrioritizedReplay, RejectsBadConfig) {
  ReplayBuffer buffer(kObs, kAct, 4);
  PerConfig bad;
  bad.alpha = 1.5;
  EXPECT_THROW(PrioritizedReplay(buffer, bad), InputError);
  bad = PerConfig{};
  bad.epsilon = 0.0;
  EXPECT_THROW(validate_per_config(bad, "f.yaml"), InputError);
  bad = PerConfig{};
  bad.initial_max_priority = 1e39;  // priorities are stored as floats
  EXPECT_THROW(validate_per_config(bad, "f.yaml"), InputError);
  bad = PerConfig{};
  bad.beta_start = -0.1;
  try {
    validate_per_config(bad, "f.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("beta_start"), std::string::npos);
  }
}

TEST(TdPriority, CriticModeAveragesBothCriticErrors) {
  const float q1[3] = {1.0f, -2.0f, 0.0f};
  const float q2[3] = {-3.0f, -2.0f, 0.5f};
  TdTerms terms;
  terms.td_q1 = q1;
  terms.td_q2 = q2;
  float delta[3];
  TdPriorityConfig config;
  config.mode = "critic";
  td_priority(terms, 3, config, delta);
  EXPECT_FLOAT_EQ(delta[0], 2.0f);
  EXPECT_FLOAT_EQ(delta[1], 2.0f);
  EXPECT_FLOAT_EQ(delta[2], 0.25f);
}

TEST(TdPriority, CompositeCombinesTheThreeTerms) {
  // One sample: Q1 = 4, Q2 = 5, y = 3, min Q'(s, a) = 3.5, policy value min Q(s, a~) - a log pi
  // = 6.
  const float td_q1[1] = {1.0f}, td_q2[1] = {2.0f}, target[1] = {3.0f}, td_target[1] = {0.5f};
  const float actor_term[1] = {-6.0f};
  TdTerms terms{td_q1, td_q2, target, td_target, actor_term};
  TdPriorityConfig config;
  config.mode = "composite";
  config.eta = 1.0;
  config.sigma = 0.5;
  config.phi = 0.25;
  float delta[1];
  td_priority(terms, 1, config, delta);
  // TD(Q) = 1.5, TD(Q') = 0.5, TD(pi) = 6 - min(4, 5) = 2.
  EXPECT_FLOAT_EQ(delta[0], 1.0f * 1.5f + 0.5f * 0.5f + 0.25f * 2.0f);
  EXPECT_TRUE(needs_target_q_on_batch(config));
  config.sigma = 0.0;
  EXPECT_FALSE(needs_target_q_on_batch(config));
  terms.td_target = nullptr;  // not needed without sigma
  td_priority(terms, 1, config, delta);
  EXPECT_FLOAT_EQ(delta[0], 1.5f + 0.5f);
}

TEST(TdPriority, RejectsBadConfig) {
  TdPriorityConfig config;
  config.mode = "composite";
  config.eta = config.sigma = config.phi = 0.0;
  EXPECT_THROW(validate_td_priority_config(config, "x"), InputError);
  config.eta = -1.0;
  EXPECT_THROW(validate_td_priority_config(config, "x"), InputError);
  config = TdPriorityConfig{};
  config.mode = "foo";
  EXPECT_THROW(validate_td_priority_config(config, "x"), InputError);
  EXPECT_THROW(validate_td_priority_config(TdPriorityConfig{}, "x"), InputError);  // auto
  PerConfig per;
  per.uniform_actor_batch = true;
  EXPECT_NO_THROW(validate_per_config(per, "x"));
}

}  // namespace
}  // namespace sacnav
