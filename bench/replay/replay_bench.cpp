// Replay-layer benchmarks: uniform and prioritized replay at 1M transitions, batch 256, with the
// paper's observation (10 ranges + angle + distance) and action (omega, v) sizes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/rl/replay/prioritized_replay.hpp"
#include "sacnav/rl/replay/replay_buffer.hpp"
#include "sacnav/rl/replay/sum_tree.hpp"

namespace sacnav {
namespace {

constexpr int kObs = 12;
constexpr int kAct = 2;
constexpr std::int64_t kCapacity = 1000000;
constexpr int kBatch = 256;

struct Transition {
  float obs[kObs];
  float next_obs[kObs];
  float action[kAct];
};

Transition random_transition(Rng& rng) {
  Transition t{};
  for (float& x : t.obs) x = float(rng.uniform());
  for (float& x : t.next_obs) x = float(rng.uniform());
  for (float& x : t.action) x = float(rng.uniform(-1.0, 1.0));
  return t;
}

// A full 1M buffer, built once and shared by the benchmarks (filling takes a moment).
ReplayBuffer& full_buffer() {
  static std::unique_ptr<ReplayBuffer> buffer = [] {
    auto b = std::make_unique<ReplayBuffer>(kObs, kAct, kCapacity);
    Rng rng(1);
    const Transition t = random_transition(rng);
    for (std::int64_t i = 0; i < kCapacity; ++i) b->add(t.obs, t.action, 0.5f, t.next_obs, false);
    return b;
  }();
  return *buffer;
}

// A full prioritized buffer whose priorities are spread like |TD| errors (exponential).
PrioritizedReplay& full_per(const std::string& normalization) {
  static std::unique_ptr<ReplayBuffer> buffers[2];
  static std::unique_ptr<PrioritizedReplay> pers[2];
  const int k = normalization == "global_min" ? 1 : 0;
  if (!pers[k]) {
    buffers[k] = std::make_unique<ReplayBuffer>(kObs, kAct, kCapacity);
    PerConfig config;
    config.weight_normalization = normalization;
    pers[k] = std::make_unique<PrioritizedReplay>(*buffers[k], config);
    Rng rng(2);
    const Transition t = random_transition(rng);
    std::vector<std::int64_t> slots(1);
    std::vector<std::uint64_t> stamps(1);
    for (std::int64_t i = 0; i < kCapacity; ++i) {
      slots[0] = pers[k]->add(t.obs, t.action, 0.5f, t.next_obs, false);
      stamps[0] = buffers[k]->stamp(slots[0]);
      const float delta = float(-std::log(1.0 - rng.uniform()));
      pers[k]->update_priorities(slots.data(), stamps.data(), &delta, 1);
    }
  }
  return *pers[k];
}

void BM_ReplayAdd(benchmark::State& state) {
  ReplayBuffer& buffer = full_buffer();
  Rng rng(3);
  const Transition t = random_transition(rng);
  for (auto _ : state) {
    benchmark::DoNotOptimize(buffer.add(t.obs, t.action, 1.0f, t.next_obs, false));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ReplayAdd);

void BM_ReplaySampleUniform(benchmark::State& state) {
  ReplayBuffer& buffer = full_buffer();
  Batch batch(kBatch, kObs, kAct);
  Rng rng(4);
  for (auto _ : state) {
    buffer.sample_uniform(batch, rng);
    benchmark::DoNotOptimize(batch.obs.data());
  }
  state.SetItemsProcessed(state.iterations());  // batches
}
BENCHMARK(BM_ReplaySampleUniform);

void BM_PerAdd(benchmark::State& state) {
  PrioritizedReplay& per = full_per("batch_max");
  Rng rng(5);
  const Transition t = random_transition(rng);
  for (auto _ : state) {
    benchmark::DoNotOptimize(per.add(t.obs, t.action, 1.0f, t.next_obs, false));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PerAdd);

void BM_PerSample(benchmark::State& state) {
  PrioritizedReplay& per = full_per("batch_max");
  Batch batch(kBatch, kObs, kAct);
  Rng rng(6);
  for (auto _ : state) {
    per.sample(batch, 0.6, rng);
    benchmark::DoNotOptimize(batch.weight.data());
  }
  state.SetItemsProcessed(state.iterations());  // batches
}
BENCHMARK(BM_PerSample);

void BM_PerUpdate(benchmark::State& state) {
  PrioritizedReplay& per = full_per("batch_max");
  Batch batch(kBatch, kObs, kAct);
  Rng rng(7);
  per.sample(batch, 0.6, rng);
  std::vector<float> delta(kBatch);
  for (float& d : delta) d = float(rng.uniform() * 2.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(per.update_priorities(batch, delta.data()));
  }
  state.SetItemsProcessed(state.iterations());  // batches
}
BENCHMARK(BM_PerUpdate);

// The goal figure: one prioritized batch sampled (data, IS weights) and its priorities updated.
void sample_and_update(benchmark::State& state, const std::string& normalization) {
  PrioritizedReplay& per = full_per(normalization);
  Batch batch(kBatch, kObs, kAct);
  Rng rng(8);
  std::vector<float> delta(kBatch);
  for (float& d : delta) d = float(rng.uniform() * 2.0);
  for (auto _ : state) {
    per.sample(batch, 0.6, rng);
    benchmark::DoNotOptimize(per.update_priorities(batch, delta.data()));
  }
  state.SetItemsProcessed(state.iterations());  // batches
}
void BM_PerSampleAndUpdate(benchmark::State& state) {
  sample_and_update(state, "batch_max");
}
BENCHMARK(BM_PerSampleAndUpdate);
void BM_PerSampleAndUpdateGlobalMin(benchmark::State& state) {
  sample_and_update(state, "global_min");
}
BENCHMARK(BM_PerSampleAndUpdateGlobalMin);

// The same without copying the transitions (slots, stamps and IS weights only), for a learner that
// gathers rows itself.
void BM_PerSampleIndicesAndUpdate(benchmark::State& state) {
  PrioritizedReplay& per = full_per("batch_max");
  Batch batch(kBatch, kObs, kAct);
  Rng rng(10);
  std::vector<float> delta(kBatch);
  for (float& d : delta) d = float(rng.uniform() * 2.0);
  for (auto _ : state) {
    per.sample_indices(batch, 0.6, rng);
    benchmark::DoNotOptimize(per.update_priorities(batch, delta.data()));
  }
  state.SetItemsProcessed(state.iterations());  // batches
}
BENCHMARK(BM_PerSampleIndicesAndUpdate);

// Single-batch timings, 2000 repetitions of one iteration each, reported as their minimum: on a
// shared machine the least-disturbed cost (the averages above include other jobs' interference).
double smallest(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}
BENCHMARK(BM_PerSampleAndUpdate)
    ->Name("BM_PerSampleAndUpdate_single")
    ->Iterations(1)
    ->Repetitions(2000)
    ->ComputeStatistics("min", smallest)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_PerSampleIndicesAndUpdate)
    ->Name("BM_PerSampleIndicesAndUpdate_single")
    ->Iterations(1)
    ->Repetitions(2000)
    ->ComputeStatistics("min", smallest)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ReplaySampleUniform)
    ->Name("BM_ReplaySampleUniform_single")
    ->Iterations(1)
    ->Repetitions(2000)
    ->ComputeStatistics("min", smallest)
    ->ReportAggregatesOnly(true);

void BM_SumTreeFind(benchmark::State& state) {
  const SumTree& tree = full_per("batch_max").tree();
  Rng rng(9);
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree.find(rng.uniform() * tree.total()));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SumTreeFind);

// The tree alone, as one PER batch uses it: 256 stratified (sorted) masses searched together,
// then the 256 found leaves set to new priorities (the same tree, so the next search sees them).
void BM_SumTreeFindManyAndSetMany(benchmark::State& state) {
  SumTree tree(kCapacity);
  Rng rng(11);
  for (std::int64_t i = 0; i < kCapacity; ++i) {
    tree.set_leaf_only(i, std::pow(-std::log(1.0 - rng.uniform()) + 1e-6, 0.6));
  }
  tree.rebuild();
  std::vector<double> masses(kBatch), priorities(kBatch);
  std::vector<std::int64_t> leaves(kBatch);
  for (double& p : priorities) p = std::pow(rng.uniform() * 2.0 + 1e-6, 0.6);
  for (auto _ : state) {
    const double segment = tree.total() / kBatch;
    for (int r = 0; r < kBatch; ++r) masses[std::size_t(r)] = (r + rng.uniform()) * segment;
    tree.find_many(masses.data(), leaves.data(), kBatch);
    tree.set_many(leaves.data(), priorities.data(), kBatch);
    benchmark::DoNotOptimize(leaves.data());
  }
  state.SetItemsProcessed(state.iterations());  // batches
}
BENCHMARK(BM_SumTreeFindManyAndSetMany);

// A whole-tree rebuild at 1 M leaves (PER load and pool resize), since 2026-12-17 the same
// per-level update as set_many over every node.
void BM_SumTreeRebuild(benchmark::State& state) {
  SumTree tree(kCapacity);
  Rng rng(12);
  for (std::int64_t i = 0; i < kCapacity; ++i) tree.set_leaf_only(i, rng.uniform() + 1e-6);
  for (auto _ : state) {
    tree.rebuild();
    benchmark::DoNotOptimize(tree.total());
  }
  state.SetItemsProcessed(state.iterations() * kCapacity);  // leaves
}
BENCHMARK(BM_SumTreeRebuild);

}  // namespace
}  // namespace sacnav
