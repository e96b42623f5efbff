// PER's cost inside a full SAC step: sampling + gradient step (+ priority update) from a full
// 1M-transition buffer, uniform vs prioritized vs EP-PER-SAC's composite priority (which also
// evaluates the target critics at (s, a)). Batch 256, 1 thread.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/rl/agents/sac_agent.hpp"
#include "sacnav/rl/replay/prioritized_replay.hpp"
#include "sacnav/rl/replay/replay_buffer.hpp"

namespace sacnav {
namespace {

constexpr int kObs = 12;
constexpr int kAct = 2;
constexpr std::int64_t kCapacity = 1000000;

struct Setup {
  ReplayBuffer buffer{kObs, kAct, kCapacity};
  std::unique_ptr<PrioritizedReplay> per;
};

Setup& setup() {
  static std::unique_ptr<Setup> s = [] {
    auto p = std::make_unique<Setup>();
    p->per = std::make_unique<PrioritizedReplay>(p->buffer, PerConfig{});
    Rng rng(1);
    float obs[kObs], next_obs[kObs], action[kAct];
    for (std::int64_t i = 0; i < kCapacity; ++i) {
      for (float& x : obs) x = float(rng.uniform());
      for (float& x : next_obs) x = float(rng.uniform());
      for (float& x : action) x = float(rng.uniform(-1.0, 1.0));
      p->per->add(obs, action, float(rng.normal()), next_obs, false);
    }
    return p;
  }();
  return *s;
}

// state.range(0): hidden units, range(1): layers, range(2): 0 uniform, 1 PER critic, 2 composite.
void BM_SacStep(benchmark::State& state) {
  set_learner_threads(1);
  Setup& s = setup();
  SacConfig config;
  config.hidden.assign(static_cast<std::size_t>(state.range(1)), static_cast<int>(state.range(0)));
  const int mode = static_cast<int>(state.range(2));
  TdPriorityConfig td;
  td.mode = mode == 2 ? "composite" : "critic";
  config.target_q_on_batch = needs_target_q_on_batch(td) && mode == 2;
  Rng rng(2);
  SacAgent agent(kObs, kAct, config, rng);
  Batch batch(config.batch_size, kObs, kAct);
  std::vector<float> delta(static_cast<std::size_t>(config.batch_size));
  const auto step = [&] {
    if (mode == 0) {
      s.buffer.sample_uniform(batch, rng);
      agent.update(batch, rng);
      return;
    }
    s.per->sample(batch, 0.7, rng);
    agent.update(batch, rng);
    const PerSampleTerms& t = agent.per_sample();
    const TdTerms terms{t.td_q1.data(), t.td_q2.data(), t.target.data(), t.td_target.data(),
                        t.actor_term.data()};
    td_priority(terms, batch.size, td, delta.data());
    s.per->update_priorities(batch, delta.data());
  };
  step();
  for (auto _ : state) step();
}
BENCHMARK(BM_SacStep)
    ->ArgNames({"hidden", "layers", "replay"})
    ->Args({256, 2, 0})
    ->Args({256, 2, 1})
    ->Args({256, 2, 2})
    ->Args({512, 3, 0})
    ->Args({512, 3, 1})
    ->Args({512, 3, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sacnav
