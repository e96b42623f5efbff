// The algorithm registry: one row per agent; every agent comes with the three replay presets
// (uniform, per-, ep-per-). Adding an agent adds one row here.
#include "sacnav/rl/train/algorithms.hpp"

#include <cmath>
#include <functional>

#include "sacnav/core/error.hpp"
#include "sacnav/rl/agents/agents.hpp"

namespace sacnav {

namespace {

struct AgentEntry {
  const char* name;
  bool has_entropy;  ///< stochastic policy with an entropy (the exploration pool's signal)
  std::function<void(const TrainConfig&, const std::string&)> validate;
  std::function<std::unique_ptr<Agent>(const TrainConfig&, int, int, const SacConfig&, Rng&)> make;
};

const std::vector<AgentEntry>& agents() {
  static const std::vector<AgentEntry> entries{
      {"sac", true, [](const TrainConfig&, const std::string&) {},
       [](const TrainConfig& c, int obs, int act, const SacConfig& sac, Rng& rng) {
         return make_sac_agent(obs, act, sac, rng, c.device);
       }},
      {"td3", false,
       [](const TrainConfig& c, const std::string& source) { validate_td3_config(c.td3, source); },
       [](const TrainConfig& c, int obs, int act, const SacConfig& sac, Rng& rng) {
         return make_td3_agent(obs, act, sac, c.td3, rng, c.device);
       }},
  };
  return entries;
}

const AgentEntry* find_agent(const std::string& algo) {
  const std::string name = agent_name(algo);
  for (const AgentEntry& e : agents()) {
    if (name == e.name) return &e;
  }
  return nullptr;
}

}  // namespace

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const char* prefix : {"", "per-", "ep-per-"}) {
      for (const AgentEntry& e : agents()) out.push_back(std::string(prefix) + e.name);
    }
    return out;
  }();
  return names;
}

std::string agent_name(const std::string& algo) {
  std::string name = algo;
  if (name.rfind("ep-per-", 0) == 0) {
    name = name.substr(7);
  } else if (name.rfind("per-", 0) == 0) {
    name = name.substr(4);
  }
  for (const AgentEntry& e : agents()) {
    if (name == e.name) return name;
  }
  return "";
}

bool algorithm_has_entropy(const std::string& algo) {
  const AgentEntry* e = find_agent(algo);
  return e == nullptr || e->has_entropy;
}

void validate_agent_settings(const TrainConfig& config, const std::string& source) {
  const AgentEntry* e = find_agent(config.algo);
  if (e == nullptr) throw InputError(source + ": algo = '" + config.algo + "': unknown algorithm");
  e->validate(config, source);
}

std::unique_ptr<Agent> make_agent(const TrainConfig& config, int obs_dim, int action_dim,
                                  bool target_q_on_batch, Rng& rng) {
  const AgentEntry* e = find_agent(config.algo);
  if (e == nullptr) throw InputError("algo = '" + config.algo + "': unknown algorithm");
  SacConfig network = config.sac;
  network.target_q_on_batch = network.target_q_on_batch || target_q_on_batch;
  // n-step transitions (rl/train/n_step.hpp) cover n steps: the agent bootstraps with gamma^n.
  if (config.n_step > 1) network.gamma = std::pow(config.sac.gamma, config.n_step);
  return e->make(config, obs_dim, action_dim, network, rng);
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
