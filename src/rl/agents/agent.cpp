// The defaults of the Agent interface.
#include "sacnav/rl/agents/agent.hpp"

namespace sacnav {

void Agent::act_batch(const float* obs, int rows, float* actions, bool deterministic, Rng& rng) {
  const int o = obs_dim(), a = action_dim();
  for (int i = 0; i < rows; ++i) {
    act(obs + static_cast<std::size_t>(i) * o, actions + static_cast<std::size_t>(i) * a,
        deterministic, rng);
  }
}

double Agent::update_flops() const {
  double flops = 0.0;
  for (const auto& s : update_gemm_shapes()) flops += 2.0 * s[0] * s[1] * s[2];
  return flops;
}

}  // namespace sacnav
