#pragma once
// Experience replay for the trainer with prioritized sampling (PER-SAC), the composite TD priority
// and the adjustable experience pool (EP-PER-SAC), configured by TrainConfig::replay. Torch-free.
//
// Extra episodes.csv columns (all algorithms): capacity (transitions), fill (size / capacity),
// oldest_age_episodes (episodes since the oldest live transition was collected; 0 = this one),
// oldest_age_steps (transitions added since), per_beta (last IS exponent; 0 for uniform),
// mean_priority_delta (mean delta of the episode's updates), stale_updates (priority updates
// ignored because the slot was overwritten, per episode).
#include <memory>
#include <string>

#include "sacnav/rl/trainer.hpp"

namespace sacnav {

/// Replay for config.algo (sac, per-sac, ep-per-sac) with config.replay resolved for it.
std::unique_ptr<ExperienceReplay> make_experience_replay(const TrainConfig& config,
                                                         const std::string& config_source,
                                                         int obs_dim, int action_dim);

}  // namespace sacnav
