#pragma once
// Soft Actor-Critic (Haarnoja et al. 2018, automatic temperature) on LibTorch, behind a torch-free
// interface (sacnav::Agent): the networks, optimizers and update live in
// src/rl/agents/sac_agent.cpp (pimpl) on the shared building blocks of src/rl/nn.
//
// The update computes every loss from the same parameters and then applies all steps at once (as
// the reference softlearning implementation does): one actor forward over [next_obs; obs], one
// forward of the fused twin critics over [(obs, a); (obs, a_pi)], one target-critic forward, and
// a hand-written backward that computes only the gradients that are used (no critic weight
// gradients from the actor loss, no gradients into targets). On the CPU the element-wise work
// (head, losses, upstream gradients, per-sample terms) runs as loops over the rows and the
// matrix products go straight to LibTorch's sgemm: no operator dispatch and no heap allocation
// per update; elsewhere (CUDA) the same equations run as ATen operators. See docs/BENCHMARKS.md.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/rl/agents/agent.hpp"
#include "sacnav/rl/agents/agents.hpp"
#include "sacnav/rl/nn/learner_threads.hpp"

namespace sacnav {

class SacAgent final : public Agent {
 public:
  /// Builds networks for obs_dim -> action_dim (actions in [-1, 1]) on `device` ("cpu" or
  /// "cuda"); weights are initialized from `rng` (PyTorch's default Linear init).
  SacAgent(int obs_dim, int action_dim, const SacConfig& config, Rng& rng,
           const std::string& device = "cpu");
  ~SacAgent() override;
  SacAgent(const SacAgent&) = delete;
  SacAgent& operator=(const SacAgent&) = delete;

  /// One gradient step on `batch` (batch.size == config.batch_size, IS weights in batch.weight).
  /// Policy noise comes from `rng`. Throws NumericalError (parameters untouched) on a NaN loss.
  UpdateStats update(const Batch& batch, Rng& rng) override;
  /// The same with the actor and temperature losses on `actor_batch` (its obs and, with
  /// actor_uses_weights, its weights) and the critic loss on `critic_batch`: prioritized critics
  /// with a uniformly sampled actor batch (LA3P, Saglam et al. 2023). Same cost as update().
  /// per_sample().actor_term and log_prob then refer to `actor_batch`'s rows.
  UpdateStats update(const Batch& critic_batch, const Batch& actor_batch, Rng& rng) override;
  const PerSampleTerms& per_sample() const override;

  /// Action in [-1, 1]^A for one normalized observation: tanh(mean) if deterministic, else a
  /// sample with noise from `rng`.
  void act(const float* obs, float* action, bool deterministic, Rng& rng) override;
  /// The same for `rows` observations in one actor forward (on the CPU; elsewhere row by row).
  /// The noise is drawn in the order of `rows` act() calls; the squashing is a plain loop, so an
  /// action can differ from act()'s in the last bit. With the two-thread update on (2 learner
  /// threads) 4 or more rows of a small enough net (half the rows times the largest layer within
  /// 2^20 multiply-adds) are split over the two threads: the same actions to rounding, the same
  /// noise stream, the same bits in every run with the same threads.
  void act_batch(const float* obs, int rows, float* actions, bool deterministic, Rng& rng) override;

  /// Serialized state: all networks, Adam moments, step counters, log alpha. load() throws
  /// InputError naming `source` if the data is truncated or from another network shape.
  void save(std::vector<char>& out) const override;
  void load(const char* data, std::size_t length, const std::string& source) override;

  /// Float copy of the actor network (for exported policies).
  MlpWeights actor_weights() const override;
  double alpha() const override;
  bool has_entropy() const override { return true; }
  std::int64_t updates() const override;
  int obs_dim() const override;
  int action_dim() const override;
  int batch_size() const override;
  const SacConfig& config() const;
  /// The matrix products of one update as {m, k, n, transpose_a, transpose_b} (C[m,n] = A B with
  /// A m x k, B k x n), for the sgemm reference of the benchmark.
  std::vector<std::array<int, 5>> update_gemm_shapes() const override;

 private:
  friend struct SacAgentTesting;  // src/rl/sac_agent_testing.hpp (unit tests only)
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sacnav
