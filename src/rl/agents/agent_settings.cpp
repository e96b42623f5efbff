// The agents' config sections: validation and the --hidden parser (torch-free, in
// sacnav::train_config with TrainConfig, so configs are checked and fuzzed without LibTorch).
#include <sstream>
#include <string>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/rl/agents/agents.hpp"

namespace sacnav {

void validate_sac_config(const SacConfig& c, const std::string& source) {
  auto bad = [&](const char* key, const std::string& value, const char* why) {
    throw InputError(source + ": sac." + key + " = " + value + ": " + why);
  };
  if (c.hidden.empty()) bad("hidden", "[]", "needs at least one hidden layer");
  for (int h : c.hidden) {
    if (h < 1 || h > 65536) bad("hidden", std::to_string(h), "layer sizes must be in [1, 65536]");
  }
  if (!(c.gamma >= 0.0 && c.gamma <= 1.0))
    bad("gamma", std::to_string(c.gamma), "must be in [0, 1]");
  if (!(c.tau > 0.0 && c.tau <= 1.0)) bad("tau", std::to_string(c.tau), "must be in (0, 1]");
  if (c.batch_size < 1) bad("batch_size", std::to_string(c.batch_size), "must be >= 1");
  if (!(c.actor_lr > 0.0)) bad("actor_lr", std::to_string(c.actor_lr), "must be > 0");
  if (!(c.critic_lr > 0.0)) bad("critic_lr", std::to_string(c.critic_lr), "must be > 0");
  if (!(c.alpha_lr > 0.0)) bad("alpha_lr", std::to_string(c.alpha_lr), "must be > 0");
  if (!(c.initial_alpha > 0.0))
    bad("initial_alpha", std::to_string(c.initial_alpha), "must be > 0");
  if (!(c.log_std_min < c.log_std_max)) {
    bad("log_std_min", std::to_string(c.log_std_min), "must be below log_std_max");
  }
  if (!(c.adam_eps > 0.0)) bad("adam_eps", std::to_string(c.adam_eps), "must be > 0");
}

std::vector<int> parse_hidden_sizes(const std::string& text, const std::string& what) {
  std::vector<int> sizes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || value < 1 || value > 65536) {
      throw InputError(what + ": '" + text +
                       "' is not a list of layer sizes like 512,512,512 (each in [1, 65536])");
    }
    sizes.push_back(value);
  }
  if (sizes.empty()) throw InputError(what + ": empty list of layer sizes");
  return sizes;
}

void validate_td3_config(const Td3Config& c, const std::string& source) {
  auto bad = [&](const char* key, double value, const char* why) {
    throw InputError(source + ": td3." + key + " = " + std::to_string(value) + ": " + why);
  };
  if (!(c.policy_noise >= 0.0 && c.policy_noise <= 2.0))
    bad("policy_noise", c.policy_noise, "must be in [0, 2]");
  if (!(c.noise_clip >= 0.0 && c.noise_clip <= 2.0))
    bad("noise_clip", c.noise_clip, "must be in [0, 2]");
  if (c.policy_delay < 1 || c.policy_delay > 100)
    bad("policy_delay", c.policy_delay, "must be in [1, 100]");
  if (!(c.exploration_noise >= 0.0 && c.exploration_noise <= 2.0)) {
    bad("exploration_noise", c.exploration_noise, "must be in [0, 2]");
  }
}

}  // namespace sacnav
