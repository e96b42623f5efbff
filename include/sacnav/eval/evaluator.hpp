#pragma once
// Runs any Policy on a scenario, on the scene's fixed start/goal and on sampled start/goal pairs
// (fixed seed), records every trajectory and aggregates the metrics of docs/METRICS.md.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/env/policy.hpp"
#include "sacnav/eval/metrics.hpp"
#include "sacnav/eval/statistics.hpp"
#include "sacnav/planners/safety_shield.hpp"

namespace sacnav {

/// The --global-plan modes: none, shortest, explored, mapped (EvalConfig::global_plan).
const std::vector<std::string>& global_plan_modes();

struct EvalConfig {
  int fixed_episodes{1};     ///< episodes from the scenario's start and goal
  int sampled_episodes{20};  ///< episodes from sampled start/goal pairs (EnvConfig sampling)
  std::int64_t seed{1};      ///< seeds the episodes (sensor noise, sampled pairs) and bootstrap
  double confidence{0.95};   ///< two-sided confidence level of the intervals
  int bootstrap_resamples{2000};   ///< count of bootstrap resamples per interval
  int clearance_substeps{4};       ///< clearance samples per step
  bool record_trajectories{true};  ///< keep poses/actions/times in the result (and eval.json)
  /// none; shortest: follow the world's exact shortest path (a global planner on a known map);
  /// explored: follow a plan on what the robot's scans have shown so far, unseen space taken as
  /// free, planned again whenever a new obstacle blocks it (a robot without a prior map);
  /// mapped: the explored plan on a map that starts with the world's static obstacles (a robot
  /// with a map of the static world that marks what its scans show, movers included).
  std::string global_plan{"none"};
  double plan_lookahead{1.0};  ///< metres along the plan to the sub-goal (global_plan)
  double plan_clearance{0.1};  ///< metres the plan keeps beyond the robot radius (if it can)
  /// Metres beyond the radius a plan keeps where plan_clearance finds no path, descending steps
  /// (shortest: each in turn before falling back to the exact radius; explored: the last, as its
  /// `narrow`). Empty: the planners' own (shortest: straight to the exact radius; explored:
  /// min(0.02, plan_clearance)).
  std::vector<double> plan_narrow_clearance;
  /// Steps without progress along the plan after which the passage ahead is taken as closed and
  /// the plan redone from the robot's position (explored: ExploredPlanner::watch; shortest:
  /// NavEnv::watch_global_plan, the passages closed as 0.1 m discs; 0: off).
  int plan_stuck_steps{0};
  /// Metres; > 0: the lookahead scales with speed between this and plan_lookahead (NavEnv).
  double plan_min_lookahead{0.0};
  /// Metres beyond the robot radius; >= 0: the sub-goal stays in the scan's line of sight
  /// (NavEnv::set_global_plan), < 0: off.
  double plan_sight_margin{-1.0};
  /// Metres beyond the robot radius; >= 0: where no sub-goal keeps plan_sight_margin (a passage
  /// narrower than the robot and twice that), the farthest that keeps this; < 0: off.
  double plan_sight_narrow_margin{-1.0};
  SafetyShieldConfig shield;  ///< collision monitor after the policy (off by default)

  void visit(FieldVisitor& v) {
    v.field("fixed_episodes", fixed_episodes, "count");
    v.field("sampled_episodes", sampled_episodes, "count");
    v.field("seed", seed, "");
    v.field("confidence", confidence, "fraction");
    v.field("bootstrap_resamples", bootstrap_resamples, "count");
    v.field("clearance_substeps", clearance_substeps, "count per step");
    v.field("record_trajectories", record_trajectories);
    v.choice("global_plan", global_plan, global_plan_modes());
    v.field("plan_lookahead", plan_lookahead, "m");
    v.field("plan_clearance", plan_clearance, "m");
    v.field("plan_narrow_clearance", plan_narrow_clearance,
            "m, descending (empty = the planners' own)");
    v.field("plan_stuck_steps", plan_stuck_steps, "steps (0 = off)");
    v.field("plan_min_lookahead", plan_min_lookahead, "m (0 = fixed lookahead)");
    v.field("plan_sight_margin", plan_sight_margin, "m (< 0 = off)");
    v.field("plan_sight_narrow_margin", plan_sight_narrow_margin, "m (< 0 = off)");
    v.section("shield", shield);
  }
};
/// Throws InputError naming `source` and the field for out-of-range values.
void validate_eval_config(const EvalConfig& config, const std::string& source);

/// One evaluated episode.
struct EpisodeRecord {
  std::string set;        ///< "fixed" or "sampled"
  int index{0};           ///< position within its set
  std::uint64_t seed{0};  ///< the NavEnv::reset seed of this episode
  Pose2 start;            ///< metres, radians
  Vec2 goal;              ///< metres
  Trajectory trajectory;  ///< empty poses/actions/times unless record_trajectories
  EpisodeMetrics metrics;
};

/// Aggregate of one set of episodes (definitions in docs/METRICS.md).
struct EvalSummary {
  int episodes{0};
  ProportionSummary success;           ///< outcome = goal
  ProportionSummary collision;         ///< outcome = collision
  ProportionSummary collision_moving;  ///< collision involving a moving obstacle (a subset)
  ProportionSummary timeout;           ///< outcome = timeout
  /// Episodes whose goal no path reaches keeping the collision reading c_o from every obstacle
  /// (EpisodeMetrics::drivable_path_length infinite): reachable for the robot's radius only.
  int not_drivable{0};
  // Over successful episodes only:
  SampleSummary path_steps;             ///< steps
  SampleSummary path_length;            ///< metres
  SampleSummary time_to_goal;           ///< seconds
  SampleSummary path_length_ratio;      ///< path length / shortest path to the goal region
  SampleSummary mean_abs_delta_omega;   ///< rad/s per step
  SampleSummary mean_abs_delta_v;       ///< m/s per step
  SampleSummary mean_abs_linear_jerk;   ///< m/s^3
  SampleSummary mean_abs_angular_jerk;  ///< rad/s^3
  // Over all episodes:
  SampleSummary min_clearance;    ///< metres
  SampleSummary barn_score;       ///< 0 for failures
  SampleSummary spl;              ///< success weighted by path length, 0 for failures
  SampleSummary shield_fraction;  ///< steps at which the shield lowered v / steps (0 without)
};

struct EvalResult {
  std::string policy;           ///< Policy::name()
  std::string scenario;         ///< scenario name
  std::string scenario_source;  ///< file the scenario came from
  EvalConfig config;
  std::vector<EpisodeRecord> episodes;  ///< fixed episodes first, then sampled
  EvalSummary fixed;                    ///< over the fixed-start/goal episodes
  EvalSummary sampled;                  ///< over the sampled episodes
  EvalSummary all;                      ///< over every episode
};

/// Runs one episode: env.reset(seed), policy.reset(), then act/step until the episode ends.
/// Throws NumericalError if the policy returns a non-finite action.
/// `after_reset`, if given, runs right after the reset (e.g. to give the env a global plan).
Trajectory run_episode(NavEnv& env, Policy& policy, std::uint64_t seed,
                       const std::function<void(NavEnv&)>& after_reset = {});

/// Aggregates a set of episode metrics; the bootstrap draws from `rng`.
EvalSummary summarize_episodes(const std::vector<const EpisodeMetrics*>& episodes,
                               double confidence, int resamples, Rng& rng);

/// Evaluates `policy` on `scenario`. `env_config` sets the reward/termination and the sampling of
/// start/goal pairs (its start_goal mode is overridden per set). Deterministic for a given seed
/// and a deterministic policy.
EvalResult evaluate(std::shared_ptr<const Scenario> scenario, Policy& policy,
                    const EnvConfig& env_config, const EvalConfig& config);

/// eval.json text (schema in docs/METRICS.md); trajectories are included if recorded.
std::string eval_result_to_json(const EvalResult& result);

}  // namespace sacnav
