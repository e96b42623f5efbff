// One SAC gradient step (batch 256) at the paper's and SB3's network sizes, 1 thread.
#include <benchmark/benchmark.h>

#include "sacnav/core/rng.hpp"
#include "sacnav/rl/agents/sac_agent.hpp"

namespace {

void BM_SacUpdate(benchmark::State& state) {
  sacnav::set_learner_threads(1);
  sacnav::SacConfig config;
  config.hidden.assign(static_cast<std::size_t>(state.range(1)), static_cast<int>(state.range(0)));
  sacnav::Rng rng(1);
  sacnav::SacAgent agent(12, 2, config, rng);
  sacnav::Batch batch(config.batch_size, 12, 2);
  for (auto& x : batch.obs) x = static_cast<float>(rng.uniform(0, 1));
  for (auto& x : batch.next_obs) x = static_cast<float>(rng.uniform(0, 1));
  for (auto& x : batch.action) x = static_cast<float>(rng.uniform(-1, 1));
  for (auto& x : batch.reward) x = static_cast<float>(rng.normal());
  for (auto& x : batch.weight) x = 1.0f;
  agent.update(batch, rng);
  for (auto _ : state) benchmark::DoNotOptimize(agent.update(batch, rng));
  state.counters["GFLOP/s"] = benchmark::Counter(agent.update_flops() * 1e-9,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SacUpdate)
    ->Args({512, 3})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
