#pragma once
// Soft Actor-Critic (Haarnoja et al. 2018, automatic temperature) on LibTorch, behind a torch-free
// interface: the networks, optimizers and update live in src/rl/sac_agent.cpp (pimpl).
//
// The update computes every loss from the same parameters and then applies all steps at once (as
// the reference softlearning implementation does): one actor forward over [next_obs; obs], one
// forward of the fused twin critics over [(obs, a); (obs, a_pi)], one target-critic forward, and
// a hand-written backward that computes only the gradients that are used (no critic weight
// gradients from the actor loss, no gradients into targets). See docs/BENCHMARKS.md.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/rl/replay_buffer.hpp"

namespace sacnav {

/// SAC hyper-parameters. Defaults: the paper's Table I (3x512 ReLU, gamma 0.99, batch 256, both
/// learning rates 3e-4); the rest from the SAC paper / Stable-Baselines3.
struct SacConfig {
  std::vector<int> hidden{512, 512, 512};  ///< units per hidden layer (actor and critics)
  double gamma{0.99};                      ///< discount factor
  double tau{0.005};                       ///< Polyak factor for the target critics, per update
  int batch_size{256};                     ///< transitions per gradient step
  double actor_lr{3e-4};                   ///< Adam learning rate of the policy
  double critic_lr{3e-4};                  ///< Adam learning rate of the twin critics
  double alpha_lr{3e-4};                   ///< Adam learning rate of log(alpha)
  bool auto_alpha{true};                   ///< tune the entropy temperature automatically
  double initial_alpha{1.0};               ///< entropy temperature at the start (or fixed)
  double target_entropy_per_action{-1.0};  ///< nats per action dimension (-1: target = -|A|)
  double log_std_min{-20.0};               ///< clamp of the policy's log standard deviation
  double log_std_max{2.0};                 ///< clamp of the policy's log standard deviation
  double adam_eps{1e-8};                   ///< Adam epsilon (PyTorch default)
  bool actor_uses_weights{false};          ///< apply batch.weight (PER IS weights) to actor/alpha
  bool target_q_on_batch{false};           ///< also evaluate target critics at (s, a) (PER term)

  void visit(FieldVisitor& v) {
    v.field("hidden", hidden, "units per hidden layer");
    v.field("gamma", gamma, "discount");
    v.field("tau", tau, "Polyak factor per update");
    v.field("batch_size", batch_size, "transitions");
    v.field("actor_lr", actor_lr, "Adam learning rate");
    v.field("critic_lr", critic_lr, "Adam learning rate");
    v.field("alpha_lr", alpha_lr, "Adam learning rate of log alpha");
    v.field("auto_alpha", auto_alpha);
    v.field("initial_alpha", initial_alpha, "entropy temperature");
    v.field("target_entropy_per_action", target_entropy_per_action, "nats per action dimension");
    v.field("log_std_min", log_std_min, "log std");
    v.field("log_std_max", log_std_max, "log std");
    v.field("adam_eps", adam_eps, "");
    v.field("actor_uses_weights", actor_uses_weights);
    v.field("target_q_on_batch", target_q_on_batch);
  }
};
/// Throws InputError naming `source` for out-of-range values.
void validate_sac_config(const SacConfig& config, const std::string& source);
/// Parses "512,512,512" into layer sizes; throws InputError naming `what` on bad input.
std::vector<int> parse_hidden_sizes(const std::string& text, const std::string& what);

/// Scalars of one gradient step (losses are the values before the step).
struct UpdateStats {
  double critic_loss{0.0};  ///< mean_b w_b * 0.5 * sum_i (Q_i - y)^2
  double actor_loss{0.0};   ///< mean_b (alpha log pi - min_i Q_i(s, a_pi))
  double alpha_loss{0.0};   ///< -mean_b log(alpha) (log pi + target entropy)
  double alpha{0.0};        ///< temperature used in this step
  double entropy{0.0};      ///< -mean_b log pi(a_pi | s), nats
  double q_mean{0.0};       ///< mean_b min_i Q_i(s, a)
};

/// Per-sample terms of the last update (batch order), for prioritized replay. All float arrays of
/// batch_size entries, valid until the next update.
struct PerSampleTerms {
  std::vector<float> td_q1;       ///< Q_1(s, a) - y
  std::vector<float> td_q2;       ///< Q_2(s, a) - y
  std::vector<float> target;      ///< y = r + gamma (1 - d) (min_i Q'_i(s', a') - alpha log pi')
  std::vector<float> td_target;   ///< min_i Q'_i(s, a) - y (only with target_q_on_batch, else 0)
  std::vector<float> actor_term;  ///< alpha log pi(a_pi | s) - min_i Q_i(s, a_pi)
  std::vector<float> log_prob;    ///< log pi(a_pi | s)
};

class SacAgent {
 public:
  /// Builds networks for obs_dim -> action_dim (actions in [-1, 1]) on `device` ("cpu" or
  /// "cuda"); weights are initialized from `rng` (PyTorch's default Linear init).
  SacAgent(int obs_dim, int action_dim, const SacConfig& config, Rng& rng,
           const std::string& device = "cpu");
  ~SacAgent();
  SacAgent(const SacAgent&) = delete;
  SacAgent& operator=(const SacAgent&) = delete;

  /// One gradient step on `batch` (batch.size == config.batch_size, IS weights in batch.weight).
  /// Policy noise comes from `rng`. Throws NumericalError (parameters untouched) on a NaN loss.
  UpdateStats update(const Batch& batch, Rng& rng);
  /// The same with the actor and temperature losses on `actor_batch` (its obs and, with
  /// actor_uses_weights, its weights) and the critic loss on `critic_batch`: prioritized critics
  /// with a uniformly sampled actor batch (LA3P, Saglam et al. 2023). Same cost as update().
  /// per_sample().actor_term and log_prob then refer to `actor_batch`'s rows.
  UpdateStats update(const Batch& critic_batch, const Batch& actor_batch, Rng& rng);
  const PerSampleTerms& per_sample() const;

  /// Action in [-1, 1]^A for one normalized observation: tanh(mean) if deterministic, else a
  /// sample with noise from `rng`.
  void act(const float* obs, float* action, bool deterministic, Rng& rng);

  /// Serialized state: all networks, Adam moments, step counters, log alpha. load() throws
  /// InputError naming `source` if the data is truncated or from another network shape.
  void save(std::vector<char>& out) const;
  void load(const char* data, std::size_t length, const std::string& source);

  /// Float copy of the actor network (for exported policies).
  MlpWeights actor_weights() const;
  double alpha() const;
  std::int64_t updates() const;
  int obs_dim() const;
  int action_dim() const;
  const SacConfig& config() const;
  /// Floating-point operations of the matrix products in one update (counted from the shapes).
  double update_flops() const;
  /// The matrix products of one update as {m, k, n, transpose_a, transpose_b} (C[m,n] = A B with
  /// A m x k, B k x n), for the sgemm reference of the benchmark.
  std::vector<std::array<int, 5>> update_gemm_shapes() const;

 private:
  friend struct SacAgentTesting;  // src/rl/sac_agent_testing.hpp (unit tests only)
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Sets the learner's threads: OpenBLAS's pool to `threads`; LibTorch's intra-op pool to `threads`
/// if OpenBLAS shares it (OpenMP build) or to 1 if OpenBLAS has its own (pthreads build), so the
/// two pools never oversubscribe the cores; inter-op threads to 1.
void set_learner_threads(int threads);
/// The BLAS threading in use, e.g. "openblas-pthreads, aten threads 1" (for logs and benchmarks).
std::string learner_threading();
/// True if LibTorch was built with CUDA and a device is present.
bool cuda_available();
/// Seconds for one pass over the given matrix products (update_gemm_shapes() format) through the
/// same BLAS the update uses, on `device`, each product timed over `repeats` back-to-back runs on
/// its own matrices (hot cache, the best case): the sgemm reference of `sacnav bench learner`.
/// `cpu_seconds`, if given, receives the process CPU time of one pass.
double time_gemm_shapes(const std::vector<std::array<int, 5>>& shapes, int repeats,
                        const std::string& device, double* cpu_seconds = nullptr);

}  // namespace sacnav
