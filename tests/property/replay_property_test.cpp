// Property: uniform replay, prioritized replay and the experience-pool controller under long
// random sequences of add / sample / priority update / resize / save / load agree with a simple
// reference model (a deque of live transitions and a map of priorities).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <vector>

#include "sacnav/core/rng.hpp"
#if __has_include("sacnav/rl/replay/replay_buffer.hpp")  // the layout of src/rl since its split
#include "sacnav/rl/replay/experience_pool.hpp"
#include "sacnav/rl/replay/prioritized_replay.hpp"
#include "sacnav/rl/replay/replay_buffer.hpp"
#else
#include "sacnav/rl/experience_pool.hpp"
#include "sacnav/rl/prioritized_replay.hpp"
#include "sacnav/rl/replay_buffer.hpp"
#endif

namespace sacnav {
namespace {

constexpr int kObs = 3;
constexpr int kAct = 2;
constexpr std::int64_t kMaxCapacity = 97;  // prime: the ring wraps at odd places

// The transition with insertion stamp s: every float is derived from s, so a row names itself.
struct Transition {
  float obs[kObs], action[kAct], reward, next_obs[kObs];
  bool terminal;
  explicit Transition(std::uint64_t s) {
    for (int j = 0; j < kObs; ++j) obs[j] = static_cast<float>(s) + 0.25f * static_cast<float>(j);
    for (int j = 0; j < kAct; ++j)
      action[j] = -static_cast<float>(s) - 0.5f * static_cast<float>(j);
    reward = 0.5f * static_cast<float>(s);
    for (int j = 0; j < kObs; ++j)
      next_obs[j] = static_cast<float>(s) + 100.0f + static_cast<float>(j);
    terminal = s % 3 == 0;
  }
};

// Reference: live stamps oldest first, priorities by stamp, the capacity and the counters.
struct Model {
  std::deque<std::uint64_t> live;
  std::map<std::uint64_t, double> priority;
  std::int64_t capacity{kMaxCapacity};
  std::uint64_t added{0};
  double max_priority{1.0};
};

void expect_row(const Batch& batch, int i, std::uint64_t stamp) {
  const Transition t(stamp);
  for (int j = 0; j < kObs; ++j) {
    ASSERT_EQ(batch.obs[i * kObs + j], t.obs[j]);
    ASSERT_EQ(batch.next_obs[i * kObs + j], t.next_obs[j]);
  }
  for (int j = 0; j < kAct; ++j) ASSERT_EQ(batch.action[i * kAct + j], t.action[j]);
  ASSERT_EQ(batch.reward[i], t.reward);
  ASSERT_EQ(batch.terminal[i], t.terminal ? 1.0f : 0.0f);
}

void expect_matches(const ReplayBuffer& buffer, const PrioritizedReplay& per, const Model& m) {
  ASSERT_EQ(buffer.size(), static_cast<std::int64_t>(m.live.size()));
  ASSERT_EQ(buffer.capacity(), m.capacity);
  ASSERT_EQ(buffer.total_added(), m.added);
  double total = 0.0;
  int live_slots = 0;
  for (std::int64_t slot = 0; slot < kMaxCapacity; ++slot) {
    if (!buffer.is_live(slot)) {
      ASSERT_EQ(per.priority(slot), 0.0) << "evicted slot " << slot << " still has a priority";
      continue;
    }
    ++live_slots;
    const std::uint64_t stamp = buffer.stamp(slot);
    ASSERT_TRUE(std::find(m.live.begin(), m.live.end(), stamp) != m.live.end()) << stamp;
    const double expected = m.priority.at(stamp);
    ASSERT_NEAR(per.priority(slot), expected, 1e-6 * expected) << "slot " << slot;
    total += expected;
  }
  ASSERT_EQ(live_slots, static_cast<int>(m.live.size()));
  ASSERT_NEAR(per.total_priority(), total, 1e-6 * std::max(1.0, total));
  ASSERT_NEAR(per.max_priority(), m.max_priority, 1e-6 * m.max_priority);
  if (!m.live.empty()) {
    ASSERT_EQ(buffer.stamp(buffer.oldest_slot()), m.live.front());
  }
}

void evict_oldest(Model& m, std::int64_t count) {
  for (std::int64_t k = 0; k < count; ++k) {
    m.priority.erase(m.live.front());
    m.live.pop_front();
  }
}

void run_sequence(std::uint64_t seed, const std::string& normalization, const std::string& rule) {
  Rng rng(seed);
  PerConfig per_config;
  per_config.weight_normalization = normalization;
  per_config.alpha = 0.7;
  PoolConfig pool_config;
  pool_config.rule = rule;
  pool_config.min_capacity = 5;
  pool_config.max_capacity = kMaxCapacity;
  pool_config.interval = 1;
  pool_config.td_step = 11;
  pool_config.td_old_count = 7;
  auto buffer = std::make_unique<ReplayBuffer>(kObs, kAct, kMaxCapacity);
  auto per = std::make_unique<PrioritizedReplay>(*buffer, per_config);
  auto pool = make_pool_controller(pool_config, "property");
  Model m;
  m.max_priority = per_config.initial_max_priority;
  m.capacity = pool->initial_capacity();
  per->set_capacity(m.capacity);
  Batch batch(16, kObs, kAct);
  std::vector<float> delta(16);
  std::vector<std::uint64_t> sampled_stamps;
  std::vector<std::int64_t> sampled_slots;
  for (int op = 0; op < 20000; ++op) {
    const double u = rng.uniform();
    if (u < 0.45) {
      const Transition t(m.added);
      if (static_cast<std::int64_t>(m.live.size()) == m.capacity) evict_oldest(m, 1);
      per->add(t.obs, t.action, t.reward, t.next_obs, t.terminal);
      m.live.push_back(m.added);
      m.priority[m.added] = m.max_priority;
      ++m.added;
    } else if (u < 0.6 && !m.live.empty()) {
      batch.size = 1 + static_cast<int>(rng.uniform() * 15.99);
      const bool prioritized = rng.uniform() < 0.7;
      if (prioritized) {
        per->sample(batch, rng.uniform(0.0, 1.0), rng);
      } else {
        buffer->sample_uniform(batch, rng);
      }
      sampled_stamps.assign(batch.stamp.begin(), batch.stamp.begin() + batch.size);
      sampled_slots.assign(batch.slot.begin(), batch.slot.begin() + batch.size);
      float largest = 0.0f;
      for (int i = 0; i < batch.size; ++i) {
        ASSERT_TRUE(buffer->is_live(batch.slot[i]));
        ASSERT_EQ(buffer->stamp(batch.slot[i]), batch.stamp[i]);
        expect_row(batch, i, batch.stamp[i]);
        if (prioritized) {
          ASSERT_TRUE(std::isfinite(batch.weight[i]) && batch.weight[i] > 0.0f);
          ASSERT_LE(batch.weight[i], 1.0f + 1e-5f);
          largest = std::max(largest, batch.weight[i]);
        }
      }
      if (prioritized && normalization == "batch_max") {
        ASSERT_NEAR(largest, 1.0f, 1e-5f);
      }
    } else if (u < 0.75 && !sampled_slots.empty()) {
      // Priority update for the last sample; rows overwritten since then are ignored.
      const int count = static_cast<int>(sampled_slots.size());
      int stale = 0;
      for (int i = 0; i < count; ++i) {
        delta[i] = static_cast<float>(rng.uniform(-5.0, 5.0));
        const bool live =
            std::find(m.live.begin(), m.live.end(), sampled_stamps[i]) != m.live.end();
        if (!live) {
          ++stale;
          continue;
        }
        const double p = std::pow(static_cast<float>(std::fabs(delta[i]) + per_config.epsilon),
                                  static_cast<float>(per_config.alpha));
        m.priority[sampled_stamps[i]] = p;
        m.max_priority = std::max(m.max_priority, p);
      }
      ASSERT_EQ(
          per->update_priorities(sampled_slots.data(), sampled_stamps.data(), delta.data(), count),
          stale);
    } else if (u < 0.85) {
      // The pool controller picks the capacity from (random) training signals.
      PoolSignals signals;
      signals.env_steps = op;
      signals.size = buffer->size();
      signals.entropy = rng.uniform(-3.0, 1.0);
      signals.target_entropy = -2.0;
      signals.alpha = rng.uniform(0.0, 1.0);
      signals.mean_abs_td = rng.uniform(0.0, 2.0);
      signals.old_abs_td = rng.uniform(0.0, 2.0);
      auto twin = make_pool_controller(pool_config, "property");
      twin->set_state(pool->state(), "property state");
      const std::int64_t capacity = pool->adjust(signals);
      ASSERT_EQ(twin->adjust(signals), capacity) << "controller state does not round-trip";
      ASSERT_GE(capacity, pool_config.min_capacity);
      ASSERT_LE(capacity, pool_config.max_capacity);
      const std::int64_t excess = static_cast<std::int64_t>(m.live.size()) - capacity;
      ASSERT_EQ(per->set_capacity(capacity), std::max<std::int64_t>(0, excess));
      if (excess > 0) evict_oldest(m, excess);
      m.capacity = capacity;
    } else if (u < 0.88) {
      // Save and load into fresh objects, then carry on with those.
      std::vector<char> buffer_bytes, per_bytes;
      buffer->save(buffer_bytes);
      per->save(per_bytes);
      auto loaded = std::make_unique<ReplayBuffer>(kObs, kAct, kMaxCapacity);
      loaded->load(buffer_bytes.data(), buffer_bytes.size(), "buffer");
      auto loaded_per = std::make_unique<PrioritizedReplay>(*loaded, per_config);
      loaded_per->load(per_bytes.data(), per_bytes.size(), "per");
      per = std::move(loaded_per);
      buffer = std::move(loaded);
      if (rng.uniform() < 0.3 && buffer_bytes.size() > 8) {
        // A truncated copy is refused with InputError and leaves nothing half-loaded behind.
        ReplayBuffer broken(kObs, kAct, kMaxCapacity);
        const std::size_t cut =
            static_cast<std::size_t>(rng.uniform() * static_cast<double>(buffer_bytes.size() - 1));
        ASSERT_THROW(broken.load(buffer_bytes.data(), cut, "cut"), InputError);
      }
    }
    ASSERT_NO_FATAL_FAILURE(expect_matches(*buffer, *per, m)) << "after operation " << op;
  }
}

TEST(ReplayProperty, MatchesTheReferenceModelBatchMaxTdPool) {
  for (std::uint64_t seed : {1u, 2u, 3u})
    ASSERT_NO_FATAL_FAILURE(run_sequence(seed, "batch_max", "td"));
}

TEST(ReplayProperty, MatchesTheReferenceModelGlobalMinExplorationPool) {
  for (std::uint64_t seed : {4u, 5u, 6u}) {
    ASSERT_NO_FATAL_FAILURE(run_sequence(seed, "global_min", "exploration"));
  }
}

TEST(ReplayProperty, MatchesTheReferenceModelFixedPool) {
  ASSERT_NO_FATAL_FAILURE(run_sequence(7, "batch_max", "fixed"));
}

}  // namespace
}  // namespace sacnav
