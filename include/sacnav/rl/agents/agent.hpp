#pragma once
// What the training loop needs from a learning algorithm (SB3's off-policy algorithm, as one
// interface): act, act_batch, update(batch[, actor batch]) -> scalars and per-sample terms (for
// prioritized replay), save/load of the whole learner state, and the actor's weights for the
// deployable policy file. Torch-free header; SacAgent and the TD3 agent implement it.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/rl/replay/replay_buffer.hpp"

namespace sacnav {

/// Scalars of one gradient step (losses are the values before the step).
struct UpdateStats {
  double critic_loss{0.0};  ///< mean_b w_b * 0.5 * sum_i (Q_i - y)^2
  double actor_loss{0.0};   ///< SAC: mean_b (alpha log pi - min_i Q_i(s, a_pi)); TD3: -mean Q_1
  double alpha_loss{0.0};   ///< SAC: -mean_b log(alpha) (log pi + target entropy); TD3: 0
  double alpha{0.0};        ///< entropy temperature used in this step (0: deterministic policy)
  double entropy{0.0};      ///< -mean_b log pi(a_pi | s), nats (0 for a deterministic policy)
  double q_mean{0.0};       ///< mean_b min_i Q_i(s, a)
};

/// Per-sample terms of the last update (batch order), for prioritized replay. All float arrays of
/// batch_size entries, valid until the next update.
struct PerSampleTerms {
  std::vector<float> td_q1;       ///< Q_1(s, a) - y
  std::vector<float> td_q2;       ///< Q_2(s, a) - y
  std::vector<float> target;      ///< y (the bootstrapped target)
  std::vector<float> td_target;   ///< min_i Q'_i(s, a) - y (only with target_q_on_batch, else 0)
  std::vector<float> actor_term;  ///< SAC: alpha log pi(a_pi | s) - min_i Q_i(s, a_pi);
                                  ///< TD3: -min_i Q_i(s, pi(s))
  std::vector<float> log_prob;    ///< log pi(a_pi | s) (0 for a deterministic policy)
};

class Agent {
 public:
  virtual ~Agent() = default;

  /// Action in [-1, 1]^A for one normalized observation: the policy's deterministic action, or an
  /// exploratory one with noise from `rng`. Throws NumericalError on a non-finite action.
  virtual void act(const float* obs, float* action, bool deterministic, Rng& rng) = 0;
  /// The same for `rows` observations (row-major) into `actions` (rows x action_dim).
  virtual void act_batch(const float* obs, int rows, float* actions, bool deterministic, Rng& rng);

  /// One gradient step on `batch` (batch.size == batch_size, IS weights in batch.weight), noise
  /// from `rng`. Throws NumericalError (parameters untouched) on a non-finite loss or gradient.
  virtual UpdateStats update(const Batch& batch, Rng& rng) = 0;
  /// The same with the actor (and temperature) losses on `actor_batch`: prioritized critics with
  /// a uniformly sampled actor batch (LA3P). per_sample().actor_term then refers to its rows.
  virtual UpdateStats update(const Batch& critic_batch, const Batch& actor_batch, Rng& rng) = 0;
  virtual const PerSampleTerms& per_sample() const = 0;

  /// The complete learner state (networks, optimizer moments, counters). load() throws
  /// InputError naming `source` if the data is truncated or from another network or algorithm.
  virtual void save(std::vector<char>& out) const = 0;
  virtual void load(const char* data, std::size_t length, const std::string& source) = 0;

  /// Float copy of the actor in the policy file's layout: the last layer has 2 * action_dim
  /// outputs (mean, raw log std); the deployed action is tanh(mean).
  virtual MlpWeights actor_weights() const = 0;
  /// Entropy temperature (0 for a deterministic policy).
  virtual double alpha() const = 0;
  /// True if the policy is stochastic with an entropy (the exploration pool's signal).
  virtual bool has_entropy() const = 0;
  virtual std::int64_t updates() const = 0;
  virtual int obs_dim() const = 0;
  virtual int action_dim() const = 0;
  virtual int batch_size() const = 0;
  /// The matrix products of one update as {m, k, n, transpose_a, transpose_b}.
  virtual std::vector<std::array<int, 5>> update_gemm_shapes() const = 0;
  /// Floating-point operations of the matrix products in one update.
  double update_flops() const;
};

}  // namespace sacnav
