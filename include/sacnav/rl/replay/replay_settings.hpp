#pragma once
// Replay settings of a training run (the `replay:` section of a run's config): prioritized replay,
// the TD priority signal and the experience pool, with per-algorithm presets.
//
//   algo        sampling      priority signal        pool rule      buffer
//   sac         uniform       (none)                 fixed          buffer_capacity
//   per-sac     prioritized   critic TD              fixed          buffer_capacity
//   ep-per-sac  prioritized   composite (Eq. 10)     exploration    pool.max_capacity
//
// "auto" values take the algorithm's preset; any explicit value overrides it (for ablations:
// e.g. ep-per-sac with td_priority.mode critic, or with pool.rule fixed).
#include <string>

#include "sacnav/core/config.hpp"
#include "sacnav/rl/experience_pool.hpp"
#include "sacnav/rl/prioritized_replay.hpp"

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

/// Replaces "auto" values by the preset of `algo` (sac, per-sac, ep-per-sac).
void resolve_replay_settings(ReplaySettings& settings, const std::string& algo);
/// Validates resolved settings for `algo` (InputError naming `source` and the key). `batch_size`
/// bounds the pool's smallest capacity from below.
void validate_replay_settings(const ReplaySettings& settings, const std::string& algo,
                              int batch_size, const std::string& source);

}  // namespace sacnav
