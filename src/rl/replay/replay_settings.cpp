#include "sacnav/rl/replay/replay_settings.hpp"

#include <string>

#include "sacnav/core/error.hpp"

namespace sacnav {

ReplayPreset replay_preset(const std::string& algo) {
  if (algo.rfind("ep-per-", 0) == 0) return ReplayPreset::kExperiencePool;
  if (algo.rfind("per-", 0) == 0) return ReplayPreset::kPrioritized;
  return ReplayPreset::kUniform;
}

void resolve_replay_settings(ReplaySettings& s, const std::string& algo, bool policy_has_entropy) {
  const bool pool = replay_preset(algo) == ReplayPreset::kExperiencePool;
  if (s.td_priority.mode == "auto") s.td_priority.mode = pool ? "composite" : "critic";
  if (s.pool.rule == "auto") {
    s.pool.rule = !pool ? "fixed" : policy_has_entropy ? "exploration" : "td";
  }
}

void validate_replay_settings(const ReplaySettings& s, const std::string& algo, int batch_size,
                              const std::string& source, bool policy_has_entropy) {
  validate_per_config(s.per, source);
  validate_td_priority_config(s.td_priority, source);
  validate_pool_config(s.pool, source);
  if (s.pool.rule != "fixed" && s.pool.min_capacity < batch_size) {
    throw InputError(source + ": key 'replay.pool.min_capacity': expected >= the batch size " +
                     std::to_string(batch_size) + ", got " + std::to_string(s.pool.min_capacity));
  }
  if (s.per.uniform_actor_batch && replay_preset(algo) == ReplayPreset::kUniform) {
    throw InputError(source +
                     ": key 'replay.per.uniform_actor_batch': true needs prioritized replay "
                     "(algo per-" +
                     algo + " or ep-per-" + algo + "); algo " + algo +
                     " samples uniformly already");
  }
  if (!policy_has_entropy && s.pool.rule == "exploration") {
    throw InputError(
        source +
        ": key 'replay.pool.rule': exploration reads the policy entropy or temperature, "
        "which algo " +
        algo + " does not have (deterministic policy): use td or fixed");
  }
  if (s.per.uniform_actor_batch && s.td_priority.mode == "composite" && s.td_priority.phi > 0.0) {
    throw InputError(source +
                     ": key 'replay.per.uniform_actor_batch': true computes the actor term on "
                     "the uniform batch, so the composite priority's actor term has no value "
                     "for the prioritized rows: set replay.td_priority.phi to 0 (it is " +
                     std::to_string(s.td_priority.phi) + ")");
  }
}

}  // namespace sacnav
