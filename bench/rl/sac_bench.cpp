// One SAC gradient step at the paper's, SB3's and the generalist's network sizes, 1 thread, and
// where its time goes (per phase); batched acting against one observation at a time.
#include <benchmark/benchmark.h>

#include <vector>

#include "rl/agents/sac_agent_testing.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/rl/agents/sac_agent.hpp"

namespace {

// Args: units per hidden layer, hidden layers, batch, observation size.
sacnav::SacConfig config_of(const benchmark::State& state) {
  sacnav::SacConfig config;
  config.hidden.assign(static_cast<std::size_t>(state.range(1)), static_cast<int>(state.range(0)));
  if (state.range(2) > 0) config.batch_size = static_cast<int>(state.range(2));
  return config;
}

sacnav::Batch fixed_batch(int size, int obs_dim, int action_dim, sacnav::Rng& rng) {
  sacnav::Batch batch(size, obs_dim, action_dim);
  for (auto& x : batch.obs) x = static_cast<float>(rng.uniform(0, 1));
  for (auto& x : batch.next_obs) x = static_cast<float>(rng.uniform(0, 1));
  for (auto& x : batch.action) x = static_cast<float>(rng.uniform(-1, 1));
  for (auto& x : batch.reward) x = static_cast<float>(rng.normal());
  for (auto& x : batch.weight) x = 1.0f;
  return batch;
}

void BM_SacUpdate(benchmark::State& state) {
  sacnav::set_learner_threads(1);
  const sacnav::SacConfig config = config_of(state);
  const int obs_dim = state.range(3) > 0 ? static_cast<int>(state.range(3)) : 12;
  sacnav::Rng rng(1);
  sacnav::SacAgent agent(obs_dim, 2, config, rng);
  const sacnav::Batch batch = fixed_batch(config.batch_size, obs_dim, 2, rng);
  agent.update(batch, rng);
  for (auto _ : state) benchmark::DoNotOptimize(agent.update(batch, rng));
  state.counters["GFLOP/s"] = benchmark::Counter(agent.update_flops() * 1e-9,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SacUpdate)
    ->Args({512, 3, 256, 12})
    ->Args({256, 2, 256, 12})
    ->Args({256, 2, 128, 113})
    ->Args({64, 2, 256, 12})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The generalist's update with sac.critic_layer_norm (Linear -> LayerNorm -> ReLU critics).
void BM_SacUpdateCriticLayerNorm(benchmark::State& state) {
  sacnav::set_learner_threads(1);
  sacnav::SacConfig config = config_of(state);
  config.critic_layer_norm = true;
  const int obs_dim = static_cast<int>(state.range(3));
  sacnav::Rng rng(1);
  sacnav::SacAgent agent(obs_dim, 2, config, rng);
  const sacnav::Batch batch = fixed_batch(config.batch_size, obs_dim, 2, rng);
  agent.update(batch, rng);
  for (auto _ : state) benchmark::DoNotOptimize(agent.update(batch, rng));
}
BENCHMARK(BM_SacUpdateCriticLayerNorm)
    ->Args({256, 2, 128, 113})
    ->Args({64, 2, 256, 12})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same update with its phases timed (microseconds per update in the counters).
void BM_SacUpdatePhases(benchmark::State& state) {
  sacnav::set_learner_threads(1);
  const sacnav::SacConfig config = config_of(state);
  const int obs_dim = static_cast<int>(state.range(3));
  sacnav::Rng rng(1);
  sacnav::SacAgent agent(obs_dim, 2, config, rng);
  const sacnav::Batch batch = fixed_batch(config.batch_size, obs_dim, 2, rng);
  agent.update(batch, rng);
  sacnav::SacAgentTesting::time_phases(agent, true);
  std::int64_t updates = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(agent.update(batch, rng));
    ++updates;
  }
  const auto seconds = sacnav::SacAgentTesting::phase_seconds(agent);
  for (int p = 0; p < sacnav::SacAgentTesting::kPhases; ++p) {
    state.counters[sacnav::SacAgentTesting::kPhaseNames[p]] =
        seconds[static_cast<std::size_t>(p)] * 1e6 / static_cast<double>(updates);
  }
}
BENCHMARK(BM_SacUpdatePhases)
    ->Args({512, 3, 256, 12})
    ->Args({256, 2, 128, 113})
    ->Args({64, 2, 256, 12})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Acting for N observations at once (Agent::act_batch): args {rows, learner threads, width,
// depth}; obs 113 (the generalist's). With 2 threads the rows are split over the two-thread
// update's threads (SacAgent::act_batch).
void BM_SacActBatch(benchmark::State& state) {
  const int rows = static_cast<int>(state.range(0));
  sacnav::set_learner_threads(static_cast<int>(state.range(1)));
  sacnav::SacConfig config;
  config.hidden.assign(static_cast<std::size_t>(state.range(3)), static_cast<int>(state.range(2)));
  sacnav::Rng rng(1);
  sacnav::SacAgent agent(113, 2, config, rng);
  std::vector<float> obs(static_cast<std::size_t>(rows) * 113), actions(2 * rows);
  for (auto& x : obs) x = static_cast<float>(rng.uniform(0, 1));
  agent.act_batch(obs.data(), rows, actions.data(), false, rng);
  for (auto _ : state) {
    agent.act_batch(obs.data(), rows, actions.data(), false, rng);
    benchmark::DoNotOptimize(actions.data());
  }
  state.counters["obs/s"] =
      benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsIterationInvariantRate);
  sacnav::set_learner_threads(1);
}
BENCHMARK(BM_SacActBatch)
    ->ArgsProduct({{1, 8, 16}, {1, 2}, {256}, {2}})
    ->ArgsProduct({{1, 8, 16}, {1, 2}, {512}, {3}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
