#include "sacnav/rl/replay_settings.hpp"

#include <string>

#include "sacnav/core/error.hpp"

namespace sacnav {

void resolve_replay_settings(ReplaySettings& s, const std::string& algo) {
  if (s.td_priority.mode == "auto")
    s.td_priority.mode = algo == "ep-per-sac" ? "composite" : "critic";
  if (s.pool.rule == "auto") s.pool.rule = algo == "ep-per-sac" ? "exploration" : "fixed";
}

void validate_replay_settings(const ReplaySettings& s, const std::string& algo, int batch_size,
                              const std::string& source) {
  validate_per_config(s.per, source);
  validate_td_priority_config(s.td_priority, source);
  validate_pool_config(s.pool, source);
  if (s.pool.rule != "fixed" && s.pool.min_capacity < batch_size) {
    throw InputError(source + ": key 'replay.pool.min_capacity': expected >= the batch size " +
                     std::to_string(batch_size) + ", got " + std::to_string(s.pool.min_capacity));
  }
  if (s.per.uniform_actor_batch && algo == "sac") {
    throw InputError(source +
                     ": key 'replay.per.uniform_actor_batch': true needs prioritized replay "
                     "(algo per-sac or ep-per-sac); algo sac samples uniformly already");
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
