#pragma once
// The algorithm registry: every name `sacnav train --algo` accepts is an agent (sac, td3) with an
// optional replay prefix (per-: prioritized replay; ep-per-: prioritized replay with the
// experience pool and the composite priority). The registry builds the agent and the replay of a
// run config; the training loop knows neither type. Torch-free header.
#include <memory>
#include <string>
#include <vector>

#include "sacnav/rl/agents/agent.hpp"
#include "sacnav/rl/replay/experience_replay.hpp"
#include "sacnav/rl/train/train_config.hpp"

namespace sacnav {

/// The agent of an algorithm name ("ep-per-td3" -> "td3"); empty if the name is unknown.
std::string agent_name(const std::string& algo);
/// True if the agent of `algo` has a policy entropy (SAC) rather than a deterministic policy.
bool algorithm_has_entropy(const std::string& algo);
/// Validates the agent's own section of `config` (InputError naming `source`).
void validate_agent_settings(const TrainConfig& config, const std::string& source);

/// The agent of config.algo for obs_dim -> action_dim, initialized from `rng`. Its discount is
/// sac.gamma^n_step (n-step transitions).
std::unique_ptr<Agent> make_agent(const TrainConfig& config, int obs_dim, int action_dim,
                                  bool target_q_on_batch, Rng& rng);
/// The replay of config.algo (config.replay resolved for it here).
std::unique_ptr<ExperienceReplay> make_replay(const TrainConfig& config, int obs_dim,
                                              int action_dim, const std::string& source);

}  // namespace sacnav
