#pragma once
// Replay settings of a training run (the `replay:` section of a run's config): prioritized replay,
// the TD priority signal and the experience pool, with per-algorithm presets.
//
// The preset comes from the prefix of the algorithm's name (AGENT is sac or td3):
//   algo          sampling      priority signal        pool rule           buffer
//   AGENT         uniform       (none)                 fixed               buffer_capacity
//   per-AGENT     prioritized   critic TD              fixed               buffer_capacity
//   ep-per-AGENT  prioritized   composite (Eq. 10)     exploration (td*)   pool.max_capacity
// (*) td for an agent without an entropy (TD3): the exploration rule reads the policy entropy.
//
// "auto" values take the algorithm's preset; any explicit value overrides it (for ablations:
// e.g. ep-per-sac with td_priority.mode critic, or with pool.rule fixed).
#include <string>

#include "sacnav/core/config.hpp"
#include "sacnav/rl/replay/experience_pool.hpp"
#include "sacnav/rl/replay/prioritized_replay.hpp"

namespace sacnav {

struct ReplaySettings {
  PerConfig per;
  TdPriorityConfig td_priority;
  PoolConfig pool;

  void visit(FieldVisitor& v) {
    v.section("per", per);
    v.section("td_priority", td_priority);
    v.section("pool", pool);
  }
};

enum class ReplayPreset { kUniform, kPrioritized, kExperiencePool };
/// The preset named by the prefix of `algo`: "ep-per-..." pool, "per-..." prioritized, else
/// uniform.
ReplayPreset replay_preset(const std::string& algo);

/// Replaces "auto" values by the preset of `algo` (sac, per-sac, ep-per-sac, td3, ...);
/// `policy_has_entropy` false (TD3) picks the td pool rule for the experience pool.
void resolve_replay_settings(ReplaySettings& settings, const std::string& algo,
                             bool policy_has_entropy = true);
/// Validates resolved settings for `algo` (InputError naming `source` and the key). `batch_size`
/// bounds the pool's smallest capacity from below.
void validate_replay_settings(const ReplaySettings& settings, const std::string& algo,
                              int batch_size, const std::string& source,
                              bool policy_has_entropy = true);

}  // namespace sacnav
