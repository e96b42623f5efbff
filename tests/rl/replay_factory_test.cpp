#include "sacnav/rl/replay/experience_replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/core/rng.hpp"

namespace sacnav {
namespace {

constexpr int kObs = 4;
constexpr int kAct = 2;
constexpr int kBatch = 32;

// The fields of a run config the replay is built from (the registry's make_replay does the same
// with a TrainConfig; the replay library knows no TrainConfig).
struct ReplayTestConfig {
  std::string algo;
  std::int64_t buffer_capacity{0};
  struct {
    int batch_size{0};
    double target_entropy_per_action{-1.0};
  } sac;
  ReplaySettings replay;
};

std::unique_ptr<ExperienceReplay> make_experience_replay(const ReplayTestConfig& config,
                                                         const std::string& source, int obs_dim,
                                                         int action_dim) {
  ReplaySpec spec;
  spec.obs_dim = obs_dim;
  spec.action_dim = action_dim;
  spec.batch_size = config.sac.batch_size;
  spec.buffer_capacity = config.buffer_capacity;
  spec.prioritized = replay_preset(config.algo) != ReplayPreset::kUniform;
  spec.settings = config.replay;
  resolve_replay_settings(spec.settings, config.algo);
  validate_replay_settings(spec.settings, config.algo, config.sac.batch_size, source);
  spec.target_entropy = config.sac.target_entropy_per_action * action_dim;
  return sacnav::make_experience_replay(spec, source);
}

ReplayTestConfig small_config(const std::string& algo) {
  ReplayTestConfig config;
  config.algo = algo;
  config.buffer_capacity = 3000;
  config.sac.batch_size = kBatch;
  config.replay.pool.min_capacity = 200;
  config.replay.pool.max_capacity = 2000;
  config.replay.pool.interval = 100;
  return config;
}

struct FakeTerms {
  std::vector<float> td_q1, td_q2, target, td_target, actor_term, log_prob;
};

// Per-sample terms with TD errors that depend on the row's reward (so priorities differ).
void fake_terms(const Batch& batch, FakeTerms& terms) {
  for (auto* v : {&terms.td_q1, &terms.td_q2, &terms.target, &terms.td_target, &terms.actor_term,
                  &terms.log_prob}) {
    v->assign(std::size_t(batch.size), 0.0f);
  }
  for (int i = 0; i < batch.size; ++i) {
    const float r = batch.reward[std::size_t(i)];
    terms.td_q1[std::size_t(i)] = r;
    terms.td_q2[std::size_t(i)] = -r;
    terms.target[std::size_t(i)] = 1.0f;
    terms.td_target[std::size_t(i)] = 0.5f * r;
    terms.actor_term[std::size_t(i)] = -2.0f;
  }
}

struct Trace {
  std::vector<std::int64_t> slots;
  std::vector<std::map<std::string, double>> rows;
};

// A miniature training loop: `episodes` episodes of 50 steps, one update per step after 64.
void drive(ExperienceReplay& replay, Rng& rng, int first_episode, int episodes, Trace& trace,
           double entropy_start = 1.0) {
  Batch batch(kBatch, kObs, kAct);
  FakeTerms terms;
  float obs[kObs] = {}, action[kAct] = {};
  for (int e = first_episode; e < first_episode + episodes; ++e) {
    for (int t = 0; t < 50; ++t) {
      for (float& x : obs) x = float(rng.uniform());
      const float reward = float(rng.uniform() * 4.0);
      replay.add(obs, action, reward, obs, t == 49);
      if (replay.size() >= 64) {
        replay.sample(batch, rng, double(e) / 40.0);
        trace.slots.insert(trace.slots.end(), batch.slot.begin(), batch.slot.end());
        fake_terms(batch, terms);
        ReplayFeedback feedback;
        feedback.terms = {terms.td_q1.data(), terms.td_q2.data(), terms.target.data(),
                          terms.td_target.data(), terms.actor_term.data()};
        feedback.count = batch.size;
        feedback.entropy = entropy_start - 0.1 * e;  // exploration falls over the run
        feedback.alpha = 0.5;
        replay.after_update(batch, feedback);
      }
    }
    replay.end_episode(e);
    std::map<std::string, double> row;
    for (const auto& [name, value] : replay.columns()) row[name] = value;
    trace.rows.push_back(row);
  }
}

TEST(ReplayFactory, ColumnsHaveFixedNamesFromTheStart) {
  for (const char* algo : {"sac", "per-sac", "ep-per-sac"}) {
    auto replay = make_experience_replay(small_config(algo), "test", kObs, kAct);
    std::vector<std::string> names;
    for (const auto& [name, value] : replay->columns()) names.push_back(name);
    EXPECT_EQ(names, (std::vector<std::string>{"capacity", "fill", "oldest_age_episodes",
                                               "oldest_age_steps", "per_beta",
                                               "mean_priority_delta", "stale_updates"}))
        << algo;
  }
}

TEST(ReplayFactory, PresetsChooseSamplingSignalAndPool) {
  auto sac = make_experience_replay(small_config("sac"), "test", kObs, kAct);
  auto per = make_experience_replay(small_config("per-sac"), "test", kObs, kAct);
  auto ep = make_experience_replay(small_config("ep-per-sac"), "test", kObs, kAct);
  EXPECT_FALSE(sac->needs_target_q_on_batch());
  EXPECT_FALSE(per->needs_target_q_on_batch());  // critic TD only
  EXPECT_TRUE(ep->needs_target_q_on_batch());    // composite with sigma > 0
  Rng rng(1);
  Trace ts, tp, te;
  drive(*sac, rng, 1, 3, ts);
  drive(*per, rng, 1, 3, tp);
  drive(*ep, rng, 1, 3, te);
  EXPECT_EQ(ts.rows.back()["capacity"], 3000.0);  // fixed at buffer_capacity
  EXPECT_EQ(tp.rows.back()["capacity"], 3000.0);
  EXPECT_EQ(ts.rows.back()["per_beta"], 0.0);    // uniform
  EXPECT_GT(tp.rows.back()["per_beta"], 0.4);    // annealing
  EXPECT_GT(te.rows.back()["capacity"], 200.0);  // the pool grew from C_min
  EXPECT_LE(te.rows.back()["capacity"], 2000.0);
}

TEST(ReplayFactory, ExperiencePoolGrowsThenShrinksAndLogsTheOldestAge) {
  auto ep = make_experience_replay(small_config("ep-per-sac"), "test", kObs, kAct);
  Rng rng(2);
  Trace trace;
  drive(*ep, rng, 1, 40, trace, 1.0);
  double peak = 0.0;
  for (const auto& row : trace.rows) {
    peak = std::max(peak, row.at("capacity"));
    ASSERT_GE(row.at("capacity"), 200.0);
    ASSERT_LE(row.at("capacity"), 2000.0);
    ASSERT_LE(row.at("fill"), 1.0);
  }
  EXPECT_GT(peak, 1000.0);
  EXPECT_LT(trace.rows.back().at("capacity"), peak);
  // 50 transitions per episode: a full pool of C transitions spans about C / 50 episodes.
  const auto& last = trace.rows.back();
  EXPECT_NEAR(last.at("oldest_age_steps"), last.at("capacity") - 1.0, 1.0);
  EXPECT_NEAR(last.at("oldest_age_episodes"), std::floor(last.at("capacity") / 50.0), 1.0);
}

TEST(ReplayFactory, SaveLoadContinuesIdentically) {
  for (const char* algo : {"sac", "per-sac", "ep-per-sac"}) {
    const ReplayTestConfig config = small_config(algo);
    auto a = make_experience_replay(config, "test", kObs, kAct);
    Rng rng(3);
    Trace first;
    drive(*a, rng, 1, 12, first);
    std::vector<char> bytes;
    a->save(bytes);
    const Rng::State rng_state = rng.state();

    auto b = make_experience_replay(config, "test", kObs, kAct);
    b->load(bytes.data(), bytes.size(), "ckpt");
    Rng rng_b(0);
    rng_b.set_state(rng_state);
    Trace ta, tb;
    drive(*a, rng, 13, 6, ta);
    drive(*b, rng_b, 13, 6, tb);
    EXPECT_EQ(ta.slots, tb.slots) << algo;
    EXPECT_EQ(ta.rows, tb.rows) << algo;

    // Truncated or foreign data is a clear error.
    auto c = make_experience_replay(config, "test", kObs, kAct);
    EXPECT_THROW(c->load(bytes.data(), bytes.size() / 2, "ckpt"), InputError) << algo;
    auto other = make_experience_replay(
        small_config(std::string(algo) == "sac" ? "per-sac" : "sac"), "test", kObs, kAct);
    EXPECT_THROW(other->load(bytes.data(), bytes.size(), "ckpt"), InputError) << algo;
  }
}

TEST(ReplayFactory, RejectsBadSettingsNamingTheSource) {
  ReplayTestConfig config = small_config("ep-per-sac");
  config.replay.pool.min_capacity = 10;  // below the batch
  try {
    make_experience_replay(config, "runs/x/config.yaml", kObs, kAct);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("runs/x/config.yaml"), std::string::npos);
  }
  config = small_config("per-sac");
  config.replay.per.alpha = 2.0;
  EXPECT_THROW(make_experience_replay(config, "x", kObs, kAct), InputError);
}

TEST(ReplayFactory, UniformActorBatchSamplesTheLiveBufferUniformly) {
  ReplayTestConfig config = small_config("per-sac");
  config.replay.per.uniform_actor_batch = true;
  auto replay = make_experience_replay(config, "test", kObs, kAct);
  EXPECT_TRUE(replay->samples_actor_batch());
  EXPECT_FALSE(
      make_experience_replay(small_config("per-sac"), "test", kObs, kAct)->samples_actor_batch());
  Rng rng(3);
  Trace trace;
  drive(*replay, rng, 1, 2, trace);  // 100 transitions, priorities far from uniform
  Batch batch(kBatch, kObs, kAct);
  std::map<std::int64_t, int> hits;
  for (int k = 0; k < 400; ++k) {
    replay->sample_actor(batch, rng);
    for (int i = 0; i < kBatch; ++i) {
      EXPECT_EQ(batch.weight[std::size_t(i)], 1.0f);
      ++hits[batch.slot[std::size_t(i)]];
    }
  }
  // 12800 draws over 100 slots: every slot near 128 (a binomial sd of ~11).
  ASSERT_EQ(hits.size(), 100u);
  for (const auto& [slot, n] : hits) EXPECT_NEAR(n, 128, 60) << "slot " << slot;
}

TEST(ReplayFactory, UniformActorBatchRejectsSacAndTheCompositeActorTerm) {
  ReplayTestConfig config = small_config("sac");
  config.replay.per.uniform_actor_batch = true;
  EXPECT_THROW(make_experience_replay(config, "x", kObs, kAct), InputError);
  config = small_config("ep-per-sac");  // composite with phi = 0.25
  config.replay.per.uniform_actor_batch = true;
  try {
    make_experience_replay(config, "runs/y/config.yaml", kObs, kAct);
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("runs/y/config.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("replay.td_priority.phi"), std::string::npos) << what;
  }
  config.replay.td_priority.phi = 0.0;
  EXPECT_TRUE(make_experience_replay(config, "x", kObs, kAct)->samples_actor_batch());
}

}  // namespace
}  // namespace sacnav
