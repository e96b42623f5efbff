#pragma once
// Evaluation over many worlds: the one-world evaluation (evaluator.hpp) on every world, then
// aggregates over all worlds and per family, with intervals. Used by `sacnav eval` with several
// scenarios or a folder, and by anything that evaluates on held-out worlds (the trainer).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/eval/evaluator.hpp"

namespace sacnav {

/// A world's family: its name up to the first '-' ("cellular-000123" -> "cellular"); a name
/// without '-' (the paper scenes) is its own family.
std::string world_family(const std::string& world_name);

/// Aggregate over a group of worlds: every episode of them pooled (bootstrap over episodes).
struct WorldGroupSummary {
  std::string name;  ///< family name, or "all" for the aggregate
  int worlds{0};
  EvalSummary fixed;
  EvalSummary sampled;
  EvalSummary all;
};

struct WorldsResult {
  std::string policy;  ///< Policy::name() of the first world's policy
  EvalConfig config;
  bool policy_sensor{false};                ///< true: every world ran with the policy's own lidar
  LidarConfig sensor;                       ///< that lidar (meaningful when policy_sensor)
  std::vector<EvalResult> worlds;           ///< in the order given
  std::vector<std::string> world_families;  ///< world_family() of each world
  std::vector<WorldGroupSummary> families;  ///< sorted by family name
  WorldGroupSummary aggregate;              ///< over every world ("all")
};

/// Makes the policy to run on a world (classical planners take the scenario).
using PolicyFactory = std::function<std::unique_ptr<Policy>(const Scenario& world)>;
/// Called after each world: (worlds done, worlds in all, that world's result).
using WorldProgress = std::function<void(int done, int total, const EvalResult& world)>;

/// Evaluates one policy on every world with `config` (each world with the same seed, so a
/// world's row equals its one-world evaluation). If policy.required_lidar() names a sensor, each
/// world is run on a copy of the scenario with that lidar. Throws InputError for an empty list.
WorldsResult evaluate_worlds(const std::vector<std::shared_ptr<const Scenario>>& worlds,
                             Policy& policy, const EnvConfig& env_config, const EvalConfig& config,
                             const WorldProgress& progress = {});
/// The same with a policy made per world by `make_policy` (and made again for the copy with the
/// policy's sensor, if it requires one).
WorldsResult evaluate_worlds(const std::vector<std::shared_ptr<const Scenario>>& worlds,
                             const PolicyFactory& make_policy, const EnvConfig& env_config,
                             const EvalConfig& config, const WorldProgress& progress = {});

/// Pools the worlds' episodes into per-family and overall summaries (fills families and
/// aggregate; the bootstrap stream is derived from config.seed).
void summarize_worlds(WorldsResult& result);

/// eval.json for many worlds ("sacnav-eval-worlds-1", docs/METRICS.md).
std::string worlds_result_to_json(const WorldsResult& result);

}  // namespace sacnav
