// The algorithm names (torch-free, sacnav::train_config): one row per agent, every agent with
// the three replay presets (uniform, per-, ep-per-). Adding an agent adds one row here and one
// case in make_agent (algorithms.cpp).
#include <string>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/rl/agents/agents.hpp"
#include "sacnav/rl/train/algorithms.hpp"

namespace sacnav {

namespace {

struct AgentEntry {
  const char* name;
  bool has_entropy;  ///< stochastic policy with an entropy (the exploration pool's signal)
  void (*validate)(const TrainConfig&, const std::string&);
};

const std::vector<AgentEntry>& agents() {
  static const std::vector<AgentEntry> entries{
      {"sac", true, [](const TrainConfig&, const std::string&) {}},
      {"td3", false,
       [](const TrainConfig& c, const std::string& source) { validate_td3_config(c.td3, source); }},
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

}  // namespace sacnav
