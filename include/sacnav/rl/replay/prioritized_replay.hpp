#pragma once
// Proportional prioritized experience replay (Schaul et al. 2016) over a ReplayBuffer, and the
// per-sample TD priority signals of PER-SAC and EP-PER-SAC (paper Eq. 10). Torch-free.
// Formulas and choices: docs/ALGORITHMS.md.
//
//   priority      p_i = (|delta_i| + epsilon)^alpha
//   probability   P(i) = p_i / sum_k p_k                  (evicted slots have p = 0)
//   IS weight     w_i = (N P(i))^-beta / max_j w_j         (N = live transitions)
//   new rows      p = the largest priority given so far (starts at initial_max_priority)
//   batch         stratified: the total mass is cut into batch-size equal segments, one draw each
#include <cstdint>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/rl/replay/replay_buffer.hpp"
#include "sacnav/rl/replay/sum_tree.hpp"

namespace sacnav {

/// Settings of prioritized replay. Defaults: Schaul et al. 2016 (proportional variant).
struct PerConfig {
  double alpha{0.6};                 ///< priority exponent (0 = uniform)
  double beta_start{0.4};            ///< IS exponent at the start of the run
  double beta_end{1.0};              ///< IS exponent at the end of the run (linear anneal)
  double epsilon{1e-6};              ///< added to |delta| so no live transition has p = 0
  double initial_max_priority{1.0};  ///< priority of new transitions before any update
  /// "batch_max": divide by the largest weight in the batch (Schaul et al., Alg. 1);
  /// "global_min": divide by the largest possible weight, from the smallest live priority
  /// (OpenAI baselines; needs a min tree, slightly slower).
  std::string weight_normalization{"batch_max"};
  /// (Whether the actor and alpha losses use the IS weights is SacConfig::actor_uses_weights;
  /// default: critic loss only.)
  /// LA3P-style option (Saglam et al. 2023): the actor and alpha losses use a separate uniformly
  /// sampled batch, the critics the prioritized one.
  bool uniform_actor_batch{false};

  void visit(FieldVisitor& v) {
    v.field("alpha", alpha, "priority exponent");
    v.field("beta_start", beta_start, "IS exponent at the start");
    v.field("beta_end", beta_end, "IS exponent at the end");
    v.field("epsilon", epsilon, "added to |delta|");
    v.field("initial_max_priority", initial_max_priority, "priority of new transitions");
    v.choice("weight_normalization", weight_normalization, {"batch_max", "global_min"});
    v.field("uniform_actor_batch", uniform_actor_batch);
  }
};
/// Throws InputError naming `source` and the field for out-of-range values.
void validate_per_config(const PerConfig& config, const std::string& source);

/// How the scalar delta_i of each sample is formed from the SAC update's per-sample terms.
///   "critic":    delta = TD(Q)                                   (PER-SAC)
///   "composite": delta = |eta TD(Q)| + |sigma TD(Q')| + |phi TD(pi)|   (EP-PER-SAC, Eq. 10)
///   "auto":      the algorithm's preset (critic for per-sac, composite for ep-per-sac); resolved
///                by resolve_replay_settings() before use
struct TdPriorityConfig {
  std::string mode{"auto"};
  double eta{1.0};    ///< weight of the critic TD error TD(Q)
  double sigma{0.5};  ///< weight of the target-critic TD error TD(Q')
  double phi{0.25};   ///< weight of the policy term TD(pi)

  void visit(FieldVisitor& v) {
    v.choice("mode", mode, {"auto", "critic", "composite"});
    v.field("eta", eta, "weight of TD(Q)");
    v.field("sigma", sigma, "weight of TD(Q_target)");
    v.field("phi", phi, "weight of TD(pi)");
  }
};
void validate_td_priority_config(const TdPriorityConfig& config, const std::string& source);
/// True if the composite needs the target critics evaluated at (s, a) (sigma term).
bool needs_target_q_on_batch(const TdPriorityConfig& config);

/// Per-sample terms of one twin-critic SAC update, `count` floats each (batch order).
/// y = r + gamma (1 - d) (min_j Q'_j(s', a') - alpha log pi(a' | s')), a' ~ pi(. | s').
struct TdTerms {
  const float* td_q1{nullptr};       ///< Q_1(s, a) - y
  const float* td_q2{nullptr};       ///< Q_2(s, a) - y
  const float* target{nullptr};      ///< y
  const float* td_target{nullptr};   ///< min_j Q'_j(s, a) - y (may be null if sigma unused)
  const float* actor_term{nullptr};  ///< alpha log pi(a~ | s) - min_j Q_j(s, a~), a~ ~ pi(. | s)
};

/// Writes delta_i >= 0 for `count` samples into `delta` (see docs/ALGORITHMS.md):
///   TD(Q)_i  = (|Q_1 - y| + |Q_2 - y|) / 2
///   TD(Q')_i = min_j Q'_j(s, a) - y
///   TD(pi)_i = [min_j Q_j(s, a~) - alpha log pi(a~|s)] - min_j Q_j(s, a)   (soft advantage of the
///              policy's action over the stored one; = -actor_term - y - min(td_q1, td_q2))
/// No allocation.
void td_priority(const TdTerms& terms, int count, const TdPriorityConfig& config, float* delta);

class PrioritizedReplay {
 public:
  /// Attaches to `buffer` (which must outlive this object). Every add() and set_capacity() of the
  /// buffer must go through this object from now on, so the priorities follow the slots. Any
  /// transitions already in the buffer get initial_max_priority. Throws InputError on a bad config.
  PrioritizedReplay(ReplayBuffer& buffer, const PerConfig& config);

  /// Stores a transition with the current maximum priority (an evicted slot gets 0).
  std::int64_t add(const float* obs, const float* action, float reward, const float* next_obs,
                   bool terminal);
  /// Changes the buffer's logical capacity; evicted slots get priority 0. Returns the evictions.
  std::int64_t set_capacity(std::int64_t capacity);

  /// Stratified proportional sample of batch.size rows: data, slots, stamps and normalized IS
  /// weights (exponent `beta`) into `batch`. No allocation.
  void sample(Batch& batch, double beta, Rng& rng) const;
  /// sample() without copying the transitions: fills only batch.slot, batch.stamp and
  /// batch.weight (for a caller that gathers the rows itself, e.g. from device memory).
  void sample_indices(Batch& batch, double beta, Rng& rng) const;
  /// Sets p_i = (|delta_i| + epsilon)^alpha for each (slot, stamp). Rows whose slot was evicted or
  /// overwritten since it was sampled (stamp differs) are ignored; returns how many were ignored.
  int update_priorities(const std::int64_t* slots, const std::uint64_t* stamps, const float* delta,
                        int count);
  /// Same, for the rows of `batch` (its slots and stamps).
  int update_priorities(const Batch& batch, const float* delta);

  /// beta at `progress` in [0, 1] of the run (clamped): linear from beta_start to beta_end.
  double beta(double progress) const;
  /// Priority of a slot (0 if not live).
  double priority(std::int64_t slot) const { return tree_.get(slot); }
  /// The last known |delta| of a live slot, recovered from its priority (initial_max_priority
  /// rows give the value that maps to it).
  double abs_delta(std::int64_t slot) const;
  /// Mean last-known |delta| of the `count` oldest live transitions (Liu & Zou's "old" TD error).
  double oldest_mean_abs_delta(std::int64_t count) const;
  double max_priority() const { return max_priority_; }
  double total_priority() const { return tree_.total(); }
  const SumTree& tree() const { return tree_; }
  const ReplayBuffer& buffer() const { return buffer_; }
  ReplayBuffer& buffer() { return buffer_; }
  const PerConfig& config() const { return config_; }

  /// Binary state (priorities of the live slots, max priority). Load after the buffer itself has
  /// been restored; throws InputError naming `source` on truncation or mismatch.
  void save(std::vector<char>& out) const;
  void load(const char* data, std::size_t length, const std::string& source);

 private:
  // Stratified slots and IS weights into `batch` (no rows, no stamps); optionally prefetches the
  // rows' stamp lines.
  void sample_slots(Batch& batch, double beta, Rng& rng, bool prefetch_rows) const;

  ReplayBuffer& buffer_;
  PerConfig config_;
  SumTree tree_;
  double max_priority_;
  std::uint64_t synced_added_;  // buffer.total_added() when this object last changed it
};

}  // namespace sacnav
