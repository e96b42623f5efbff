#pragma once
// What the training loop needs from experience replay (add, sample, after-update), and the one
// implementation behind it: uniform or prioritized sampling (PER), the TD priority signal
// (critic or composite) and the adjustable experience pool. Knows no training config and no
// agent type: it is configured by a ReplaySpec and fed per-sample TD terms. Torch-free.
//
// Extra episodes.csv columns (all algorithms): capacity (transitions), fill (size / capacity),
// oldest_age_episodes (episodes since the oldest live transition was collected; 0 = this one),
// oldest_age_steps (transitions added since), per_beta (last IS exponent; 0 for uniform),
// mean_priority_delta (mean delta of the episode's updates), stale_updates (priority updates
// ignored because the slot was overwritten, per episode).
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/rl/replay/prioritized_replay.hpp"
#include "sacnav/rl/replay/replay_buffer.hpp"
#include "sacnav/rl/replay/replay_settings.hpp"

namespace sacnav {

/// What one gradient step reports back to the replay: the per-sample TD terms of its critic batch
/// (`count` rows, batch order) and the step's policy scalars (NaN where the agent has none).
struct ReplayFeedback {
  TdTerms terms;
  int count{0};
  double entropy{0.0};  ///< nats (NaN for a deterministic policy)
  double alpha{0.0};    ///< entropy temperature (NaN for a deterministic policy)
};

class ExperienceReplay {
 public:
  virtual ~ExperienceReplay() = default;
  virtual void add(const float* obs, const float* action, float reward, const float* next_obs,
                   bool terminal) = 0;
  virtual std::int64_t size() const = 0;
  /// Fills `batch` (including batch.weight). `progress` in [0, 1]: fraction of the budget done.
  virtual void sample(Batch& batch, Rng& rng, double progress) = 0;
  /// Called after each gradient step with that step's terms for the rows of `batch`.
  virtual void after_update(const Batch& batch, const ReplayFeedback& feedback) {
    (void)batch, (void)feedback;
  }
  /// Called at the end of every training episode (1-based `episode`), before its row is written.
  virtual void end_episode(int episode) { (void)episode; }
  /// Extra episodes.csv columns (fixed names, in order).
  virtual std::vector<std::pair<std::string, double>> columns() const { return {}; }
  /// True if the update must also evaluate the target critics at (s, a) (the TD(Q') term).
  virtual bool needs_target_q_on_batch() const { return false; }
  /// True if the actor losses take a batch of their own (sample_actor).
  virtual bool samples_actor_batch() const { return false; }
  /// Fills `batch` for the actor losses (uniform, weights 1); called after sample() when
  /// samples_actor_batch().
  virtual void sample_actor(Batch& batch, Rng& rng) { (void)batch, (void)rng; }
  virtual void save(std::vector<char>& out) const = 0;
  virtual void load(const char* data, std::size_t length, const std::string& source) = 0;
};

/// Everything the replay needs to know about a run.
struct ReplaySpec {
  int obs_dim{0};
  int action_dim{0};
  int batch_size{256};                    ///< rows per sampled batch
  std::int64_t buffer_capacity{1000000};  ///< transitions, used when the pool rule is fixed
  bool prioritized{false};                ///< PER sampling (else uniform)
  ReplaySettings settings;                ///< resolved (no "auto" left) and validated
  double target_entropy{0.0};             ///< nats, the exploration pool's reference
};

/// The replay of `spec` (throws InputError naming `source` for a bad pool configuration).
std::unique_ptr<ExperienceReplay> make_experience_replay(const ReplaySpec& spec,
                                                         const std::string& source);
/// Plain uniform replay over a ReplayBuffer, without the pool's bookkeeping and columns.
std::unique_ptr<ExperienceReplay> make_uniform_replay(int obs_dim, int action_dim,
                                                      std::int64_t capacity);

}  // namespace sacnav
