#pragma once
// The agents room's public face: each agent's settings (a section of the run config), the
// sections together (AgentSections, which TrainConfig embeds), and a maker per agent. Adding an
// agent: its config struct and maker here, its update in src/rl/agents/<name>_agent.cpp, one row
// in the algorithm registry (src/rl/train/algorithms.cpp), one source line in
// src/rl/CMakeLists.txt. Torch-free header.
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/rl/agents/agent.hpp"

namespace sacnav {

/// Network and optimizer settings of every agent, and SAC's temperature. Defaults: the paper's
/// Table I (3x512 ReLU, gamma 0.99, batch 256, both learning rates 3e-4); the rest from the SAC
/// paper / Stable-Baselines3.
struct SacConfig {
  std::vector<int> hidden{512, 512, 512};  ///< units per hidden layer (actor and critics)
  double gamma{0.99};                      ///< discount factor
  double tau{0.005};                       ///< Polyak factor for the target critics, per update
  int batch_size{256};                     ///< transitions per gradient step
  double actor_lr{3e-4};                   ///< Adam learning rate of the policy
  double critic_lr{3e-4};                  ///< Adam learning rate of the twin critics
  double alpha_lr{3e-4};                   ///< Adam learning rate of log(alpha)
  bool auto_alpha{true};                   ///< tune the entropy temperature automatically
  double initial_alpha{1.0};               ///< entropy temperature at the start (or fixed)
  double target_entropy_per_action{-1.0};  ///< nats per action dimension (-1: target = -|A|)
  double log_std_min{-20.0};               ///< clamp of the policy's log standard deviation
  double log_std_max{2.0};                 ///< clamp of the policy's log standard deviation
  double adam_eps{1e-8};                   ///< Adam epsilon (PyTorch default)
  bool actor_uses_weights{false};          ///< apply batch.weight (PER IS weights) to actor/alpha
  bool target_q_on_batch{false};           ///< also evaluate target critics at (s, a) (PER term)
  bool critic_layer_norm{false};  ///< LayerNorm (learnable gain, bias) after every hidden Linear
                                  ///< of the critics and their targets (DroQ / SimBa style)

  void visit(FieldVisitor& v) {
    v.field("hidden", hidden, "units per hidden layer");
    v.field("gamma", gamma, "discount");
    v.field("tau", tau, "Polyak factor per update");
    v.field("batch_size", batch_size, "transitions");
    v.field("actor_lr", actor_lr, "Adam learning rate");
    v.field("critic_lr", critic_lr, "Adam learning rate");
    v.field("alpha_lr", alpha_lr, "Adam learning rate of log alpha");
    v.field("auto_alpha", auto_alpha);
    v.field("initial_alpha", initial_alpha, "entropy temperature");
    v.field("target_entropy_per_action", target_entropy_per_action, "nats per action dimension");
    v.field("log_std_min", log_std_min, "log std");
    v.field("log_std_max", log_std_max, "log std");
    v.field("adam_eps", adam_eps, "");
    v.field("actor_uses_weights", actor_uses_weights);
    v.field("target_q_on_batch", target_q_on_batch);
    v.field("critic_layer_norm", critic_layer_norm);
  }
};
/// Throws InputError naming `source` for out-of-range values.
void validate_sac_config(const SacConfig& config, const std::string& source);
/// Parses "512,512,512" into layer sizes; throws InputError naming `what` on bad input.
std::vector<int> parse_hidden_sizes(const std::string& text, const std::string& what);

/// TD3 (Fujimoto et al. 2018): target policy smoothing, delayed actor updates, exploration noise.
/// Network, learning rates, gamma, tau and batch size come from SacConfig. Defaults: the paper's.
struct Td3Config {
  double policy_noise{0.2};       ///< std of the target policy smoothing noise (action units)
  double noise_clip{0.5};         ///< the smoothing noise is clipped to [-noise_clip, noise_clip]
  int policy_delay{2};            ///< critic updates per actor and target update
  double exploration_noise{0.1};  ///< std of the Gaussian noise on collected actions

  void visit(FieldVisitor& v) {
    v.field("policy_noise", policy_noise, "action units (actions in [-1, 1])");
    v.field("noise_clip", noise_clip, "action units");
    v.field("policy_delay", policy_delay, "critic updates per actor update");
    v.field("exploration_noise", exploration_noise, "action units");
  }
};
/// Throws InputError naming `source` for out-of-range values.
void validate_td3_config(const Td3Config& config, const std::string& source);

/// The agent sections of a run's config.yaml, in order.
struct AgentSections {
  SacConfig sac;  ///< every agent's network and optimizer; SAC's temperature
  Td3Config td3;  ///< TD3's noise and delay (algo td3, per-td3, ep-per-td3)

  void visit_agents(FieldVisitor& v) {
    v.section("sac", sac);
    v.section("td3", td3);
  }
};

/// SAC (sacnav/rl/agents/sac_agent.hpp) behind the Agent interface.
std::unique_ptr<Agent> make_sac_agent(int obs_dim, int action_dim, const SacConfig& config,
                                      Rng& rng, const std::string& device);
/// TD3 (src/rl/agents/td3_agent.cpp) behind the Agent interface; the exported actor's last layer
/// has 2 * action_dim outputs (the actor's output as mean, zero log std).
std::unique_ptr<Agent> make_td3_agent(int obs_dim, int action_dim, const SacConfig& config,
                                      const Td3Config& td3, Rng& rng, const std::string& device);

}  // namespace sacnav
