#include "sacnav/rl/replay/experience_pool.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sacnav/core/error.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/rl/replay/prioritized_replay.hpp"

namespace sacnav {
namespace {

PoolConfig exploration_config() {
  PoolConfig config;
  config.rule = "exploration";
  config.min_capacity = 1000;
  config.max_capacity = 20000;
  return config;
}

PoolSignals signals(double entropy, double mean_abs_td) {
  PoolSignals s;
  s.entropy = entropy;
  s.target_entropy = -2.0;
  s.alpha = 0.5;
  s.mean_abs_td = mean_abs_td;
  return s;
}

TEST(PoolController, FixedKeepsItsCapacity) {
  PoolConfig config;
  config.rule = "fixed";
  config.min_capacity = 1000;
  config.max_capacity = 5000;
  auto pool = make_pool_controller(config);
  EXPECT_STREQ(pool->rule(), "fixed");
  EXPECT_EQ(pool->initial_capacity(), 5000);
  EXPECT_EQ(pool->adjust(signals(1.0, 3.0)), 5000);
  EXPECT_EQ(pool->adjust(signals(-5.0, 0.0)), 5000);
}

TEST(PoolController, ExplorationRuleGrowsWhileExplorationIsHigh) {
  auto pool = make_pool_controller(exploration_config());
  EXPECT_EQ(pool->initial_capacity(), 1000);
  // Entropy stays at its starting value, TD error at its peak: the pool grows, rate-limited.
  std::int64_t previous = pool->initial_capacity();
  for (int k = 0; k < 30; ++k) {
    const std::int64_t capacity = pool->adjust(signals(1.0, 2.0));
    EXPECT_GE(capacity, previous);
    EXPECT_LE(capacity, std::int64_t(std::llround(double(previous) * 1.25)));
    previous = capacity;
  }
  EXPECT_EQ(previous, 20000);
}

TEST(PoolController, ExplorationRuleShrinksAsExplorationFalls) {
  auto pool = make_pool_controller(exploration_config());
  for (int k = 0; k < 30; ++k) pool->adjust(signals(1.0, 2.0));
  // Entropy falls linearly to the target and the TD error decays: the capacity falls steadily.
  std::int64_t previous = 20000;
  for (int k = 0; k <= 40; ++k) {
    const double entropy = 1.0 - 3.0 * std::min(1.0, k / 20.0);
    const std::int64_t capacity = pool->adjust(signals(entropy, 2.0 * std::exp(-0.2 * k)));
    EXPECT_LE(capacity, previous) << "step " << k;
    EXPECT_GE(capacity, std::int64_t(std::floor(double(previous) * 0.9)));
    previous = capacity;
  }
  EXPECT_LT(previous, 3000);
  // And it grows again if exploration returns (e.g. alpha pushed entropy back up).
  const std::int64_t low = previous;
  EXPECT_GT(pool->adjust(signals(1.0, 2.0)), low);
}

TEST(PoolController, RulesNeverLeaveTheirBounds) {
  for (const char* rule : {"fixed", "td", "exploration"}) {
    PoolConfig config = exploration_config();
    config.rule = rule;
    config.td_step = 3000;
    config.max_growth = 3.0;
    config.max_shrink = 0.9;
    auto pool = make_pool_controller(config);
    Rng rng(12);
    for (int k = 0; k < 2000; ++k) {
      PoolSignals s;
      // Wild and partly missing signals.
      s.entropy = rng.uniform() < 0.1 ? PoolSignals::kUnknown : rng.uniform(-50.0, 50.0);
      s.target_entropy = -2.0;
      s.alpha = rng.uniform(0.0, 10.0);
      s.mean_abs_td = rng.uniform() < 0.1 ? PoolSignals::kUnknown : rng.uniform(0.0, 1e6);
      s.old_abs_td = rng.uniform() < 0.5 ? PoolSignals::kUnknown : rng.uniform(0.0, 10.0);
      const std::int64_t capacity = pool->adjust(s);
      ASSERT_GE(capacity, config.min_capacity) << rule;
      ASSERT_LE(capacity, config.max_capacity) << rule;
    }
  }
}

TEST(PoolController, AlphaSignalFollowsTheTemperature) {
  PoolConfig config = exploration_config();
  config.exploration_signal = "alpha";
  config.exploration_weight = 1.0;
  config.max_growth = 100.0;
  config.max_shrink = 0.99;
  auto pool = make_pool_controller(config);
  PoolSignals s;
  s.alpha = 1.0;
  EXPECT_EQ(pool->adjust(s), 20000);  // alpha at its start value: x = 1
  s.alpha = 0.5;
  EXPECT_EQ(pool->adjust(s), 1000 + 19000 / 2);
  s.alpha = 0.0;
  EXPECT_EQ(pool->adjust(s), 1000);
}

TEST(PoolController, TdRuleGrowsWhenOldTdErrorFallsAndShrinksOtherwise) {
  PoolConfig config = exploration_config();
  config.rule = "td";
  config.td_step = 500;
  auto pool = make_pool_controller(config);
  PoolSignals s;
  EXPECT_EQ(pool->adjust(s), 1000);  // nothing measured
  s.old_abs_td = 2.0;
  EXPECT_EQ(pool->adjust(s), 1000);  // first measurement: reference only
  s.old_abs_td = 1.5;
  EXPECT_EQ(pool->adjust(s), 1500);
  s.old_abs_td = 1.0;
  EXPECT_EQ(pool->adjust(s), 2000);
  s.old_abs_td = 1.2;
  EXPECT_EQ(pool->adjust(s), 1500);
  // Without the old-transition TD error it falls back to the sampled mean.
  s.old_abs_td = PoolSignals::kUnknown;
  s.mean_abs_td = 0.1;
  EXPECT_EQ(pool->adjust(s), 2000);
}

TEST(PoolController, StateRoundTripContinuesIdentically) {
  auto a = make_pool_controller(exploration_config());
  for (int k = 0; k < 7; ++k) a->adjust(signals(1.0 - 0.3 * k, 2.0 / (1 + k)));
  auto b = make_pool_controller(exploration_config());
  b->set_state(a->state(), "ckpt");
  for (int k = 0; k < 10; ++k) {
    const PoolSignals s = signals(-1.0 + 0.1 * k, 0.5);
    ASSERT_EQ(a->adjust(s), b->adjust(s));
  }
  EXPECT_THROW(b->set_state({1.0}, "ckpt"), InputError);
}

TEST(PoolController, RejectsBadConfigNamingTheField) {
  PoolConfig config = exploration_config();
  config.min_capacity = 30000;  // above max
  try {
    make_pool_controller(config, "configs/ep.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("configs/ep.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("max_capacity"), std::string::npos);
  }
  config = exploration_config();
  config.initial_capacity = 50;
  EXPECT_THROW(make_pool_controller(config), InputError);
  config = exploration_config();
  config.max_shrink = 1.0;
  EXPECT_THROW(make_pool_controller(config), InputError);
  config = exploration_config();
  config.interval = 0;
  EXPECT_THROW(make_pool_controller(config), InputError);
  EXPECT_THROW(make_pool_controller(PoolConfig{}), InputError);  // rule auto is not resolved
}

TEST(PoolController, DrivesPrioritizedReplayWithoutLosingConsistency) {
  // A miniature run: the controller resizes a prioritized buffer every 100 steps.
  PoolConfig config = exploration_config();
  config.min_capacity = 200;
  config.max_capacity = 2000;
  config.interval = 100;
  auto pool = make_pool_controller(config);
  ReplayBuffer buffer(2, 1, config.max_capacity);
  PrioritizedReplay per(buffer, PerConfig{});
  per.set_capacity(pool->initial_capacity());
  Rng rng(6);
  Batch batch(32, 2, 1);
  const float obs[2] = {0.0f, 0.0f}, action[1] = {0.0f};
  std::int64_t max_seen = 0;
  for (int step = 1; step <= 6000; ++step) {
    per.add(obs, action, 0.0f, obs, false);
    if (step >= 64) {
      per.sample(batch, 0.5, rng);
      std::vector<float> delta(32, float(rng.uniform()));
      per.update_priorities(batch, delta.data());
    }
    if (step % config.interval == 0) {
      const double progress = step / 6000.0;
      const std::int64_t capacity = pool->adjust(signals(1.0 - 3.0 * progress, 1.0 - progress));
      per.set_capacity(capacity);
      max_seen = std::max(max_seen, capacity);
      ASSERT_EQ(buffer.capacity(), capacity);
      ASSERT_LE(buffer.size(), capacity);
    }
  }
  EXPECT_GT(max_seen, 1500);
  EXPECT_LT(buffer.capacity(), 600);
  double live = 0.0;
  for (std::int64_t s = 0; s < buffer.max_capacity(); ++s) {
    if (buffer.is_live(s)) {
      live += per.priority(s);
    } else {
      ASSERT_EQ(per.priority(s), 0.0);
    }
  }
  // Up to the float rounding of the sum tree's 16-leaf group sums.
  EXPECT_NEAR(per.total_priority(), live, 1e-6 * live);
}

}  // namespace
}  // namespace sacnav
