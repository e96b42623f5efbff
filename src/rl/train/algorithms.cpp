// The algorithm registry's makers: the agent and the replay of a run config (the names and
// their validation: algorithm_names.cpp).
#include <cmath>

#include "sacnav/core/error.hpp"
#include "sacnav/rl/agents/agents.hpp"
#include "sacnav/rl/train/algorithms.hpp"

namespace sacnav {

std::unique_ptr<Agent> make_agent(const TrainConfig& config, int obs_dim, int action_dim,
                                  bool target_q_on_batch, Rng& rng) {
  SacConfig network = config.sac;
  network.target_q_on_batch = network.target_q_on_batch || target_q_on_batch;
  // n-step transitions (rl/train/n_step.hpp) cover n steps: the agent bootstraps with gamma^n.
  if (config.n_step > 1) network.gamma = std::pow(config.sac.gamma, config.n_step);
  const std::string agent = agent_name(config.algo);
  if (agent == "sac") return make_sac_agent(obs_dim, action_dim, network, rng, config.device);
  if (agent == "td3") {
    return make_td3_agent(obs_dim, action_dim, network, config.td3, rng, config.device);
  }
  throw InputError("algo = '" + config.algo + "': unknown algorithm");
}

std::unique_ptr<ExperienceReplay> make_replay(const TrainConfig& config, int obs_dim,
                                              int action_dim, const std::string& source) {
  ReplaySpec spec;
  spec.obs_dim = obs_dim;
  spec.action_dim = action_dim;
  spec.batch_size = config.sac.batch_size;
  spec.buffer_capacity = config.buffer_capacity;
  spec.prioritized = replay_preset(config.algo) != ReplayPreset::kUniform;
  spec.settings = config.replay;
  const bool entropy = algorithm_has_entropy(config.algo);
  resolve_replay_settings(spec.settings, config.algo, entropy);
  validate_replay_settings(spec.settings, config.algo, config.sac.batch_size, source, entropy);
  spec.target_entropy = config.sac.target_entropy_per_action * action_dim;
  return make_experience_replay(spec, source);
}

}  // namespace sacnav
