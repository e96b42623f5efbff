#pragma once
// The agents room's public face: each agent's settings (a section of the run config), the
// sections together (AgentSections, which TrainConfig embeds), and a maker per agent. Adding an
// agent: its config struct and maker here, its update in src/rl/agents/<name>_agent.cpp, one row
// in the algorithm registry (src/rl/train/algorithms.cpp), one source line in src/rl/CMakeLists.txt.
// Torch-free header.
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/rl/agents/agent.hpp"

namespace sacnav {

/// Network and optimizer settings of every agent, and SAC's temperature. Defaults: the paper's Table I (3x512 ReLU, gamma 0.99, batch 256, both
/// learning rates 3e-4); the rest from the SAC paper / Stable-Baselines3.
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
  }
};
/// Throws InputError naming `source` for out-of-range values.
void validate_sac_config(const SacConfig& config, const std::string& source);
/// Parses "512,512,512" into layer sizes; throws InputError naming `what` on bad input.
std::vector<int> parse_hidden_sizes(const std::string& text, const std::string& what);

/// The agent sections of a run's config.yaml, in order.
struct AgentSections {
  SacConfig sac;  ///< every agent's network and optimizer; SAC's temperature

  void visit_agents(FieldVisitor& v) { v.section("sac", sac); }
};

/// SAC (sacnav/rl/agents/sac_agent.hpp) behind the Agent interface.
std::unique_ptr<Agent> make_sac_agent(int obs_dim, int action_dim, const SacConfig& config,
                                      Rng& rng, const std::string& device);

}  // namespace sacnav
