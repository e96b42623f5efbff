#pragma once
// The training loop (RLtools-style small steps: collect, update, evaluate, checkpoint, log) over
// any agent and replay of the algorithm registry: environment stepping, warm-up, gradient steps,
// per-episode logging, periodic deterministic evaluation through the one evaluator (src/eval) on
// the exported policy, atomic checkpoints with every RNG state, resume, SIGINT/SIGTERM handling.
// Torch-free header.
//
// Run folder (DESIGN.md results layout): config.yaml (resolved), meta.json, episodes.csv (one row
// per training episode), evals.csv (one row per periodic evaluation), eval.json (the final
// evaluation, the evaluator's schema), policy.sacnav (torch-free policy file, final),
// policy_best.sacnav (the policy of the best periodic evaluation), checkpoint/state.bin.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sacnav/rl/train/train_config.hpp"
#include "sacnav/rl/train/training_env.hpp"

namespace sacnav {

/// One row of episodes.csv (a training episode; the evaluator's episodes are EpisodeRecord).
struct TrainingEpisode {
  int episode{0};  ///< 1-based
  int steps{0};
  double episode_return{0.0};
  std::string outcome;  ///< goal, collision, timeout (nav); timeout (pendulum)
  bool success{false};
  double alpha{0.0}, entropy{0.0}, critic_loss{0.0}, actor_loss{0.0}, q_mean{0.0};  ///< means
  int updates_in_episode{0};
  std::int64_t buffer_size{0}, total_steps{0}, total_updates{0};
  double wall_time{0.0};  ///< seconds since the run started (summed over resumed parts)
  std::vector<std::pair<std::string, double>> extra;  ///< replay-specific columns
};

/// One periodic evaluation (a row of evals.csv).
struct PeriodicEvaluation {
  std::int64_t episode{0}, total_steps{0}, total_updates{0};
  int episodes{0};           ///< evaluation episodes in all
  double success_rate{0.0};  ///< fraction of episodes that reached the goal
  double collision_rate{0.0};
  double timeout_rate{0.0};
  double spl{0.0};          ///< mean SPL over all episodes (nav; 0 for pendulum)
  double mean_steps{0.0};   ///< mean episode length, steps
  double mean_return{0.0};  ///< mean return (pendulum; NaN for nav: the evaluator has no reward)
};

/// Called after each training episode (progress display).
struct TrainProgress {
  const TrainingEpisode* record{nullptr};
  int episodes_done{0};
  std::int64_t steps_done{0};
  double budget_fraction{0.0};  ///< of episodes or steps
  double recent_success{0.0};   ///< over the last 20 episodes
  double updates_per_second{0.0};
};

struct TrainOptions {
  std::string out_dir;
  std::string config_source{"command line"};
  std::string commit{"unknown"};
  std::string version{"unknown"};
  bool resume{false};
  std::function<void(const TrainProgress&)> on_episode;
  bool handle_signals{true};  ///< SIGINT/SIGTERM: checkpoint and stop
  /// Testing hook: the gradient step with this 1-based number (counted over the whole run,
  /// resumed parts included) gets a NaN reward in its first batch row, so the agent's own
  /// non-finite check fires as it would on corrupted data (0 = never). `sacnav train` sets it
  /// from the environment variable SACNAV_TESTING_NAN_AT_UPDATE.
  std::int64_t nan_at_update{0};
  /// Testing hook: after the environment step that brings total_steps to this value, stop as on
  /// SIGINT (checkpoint mid-episode, kInterrupted); 0 = never.
  std::int64_t stop_at_step{0};
};

enum class TrainStatus { kFinished, kInterrupted };

/// Runs (or resumes) a training run in options.out_dir. Throws InputError for bad config or a
/// truncated/foreign checkpoint, NumericalError on NaN (the last checkpoint is kept).
TrainStatus train(const TrainConfig& config, const TrainOptions& options);

}  // namespace sacnav
