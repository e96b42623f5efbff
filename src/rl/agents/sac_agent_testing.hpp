#pragma once
// White-box access to SacAgent for unit tests (gradient checks, target updates) and the learner
// benchmark's per-phase timing. Not installed.
#include <array>
#include <vector>

#include "sacnav/rl/agents/sac_agent.hpp"

namespace sacnav {

struct SacAgentTesting {
  enum class Net { kActor, kCritic, kTarget };
  struct Gradients {
    double critic_loss{0.0}, actor_loss{0.0};
    std::vector<float> critic, actor;  ///< flat, same layout as parameters()
  };
  /// Losses and gradients of one update on `batch` without changing any parameter.
  static Gradients gradients(SacAgent& agent, const Batch& batch, Rng& rng);
  /// The same with the actor and temperature losses on `actor_batch`.
  static Gradients gradients(SacAgent& agent, const Batch& batch, const Batch& actor_batch,
                             Rng& rng);
  /// Flat parameters: per network, per layer, weights [in][out] then bias (critics: both).
  static std::vector<float> parameters(const SacAgent& agent, Net net);
  static void set_parameters(SacAgent& agent, Net net, const std::vector<float>& values);

  /// Where an update's time goes (bench/rl/sac_bench.cpp): wall seconds per phase, summed over
  /// the updates since time_phases(agent, true) (which resets them); off by default.
  static constexpr int kPhases = 9;
  static const char* const kPhaseNames[kPhases];
  static void time_phases(SacAgent& agent, bool on);
  static std::array<double, kPhases> phase_seconds(const SacAgent& agent);
  /// False: every agent's CPU passes take the ATen operators instead of the direct BLAS path
  /// (src/rl/nn/network.hpp), for the equivalence tests. Process-wide; true by default.
  static void use_blas_path(bool on);
  /// Tasks the agent's two-thread worker has run (0 before its first two-thread call).
  static long worker_tasks(const SacAgent& agent);
};

}  // namespace sacnav
