#pragma once
// Gym-like navigation environment over the simulator: reset(seed) / step(action).
// Observation (paper Eq. 6): the beam ranges, the angle from heading to goal, the goal distance.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/env/explored_plan.hpp"
#include "sacnav/env/observation.hpp"
#include "sacnav/env/plan_follower.hpp"
#include "sacnav/sim/sim.hpp"

namespace sacnav {

/// How an episode ended. kRunning while it goes on.
enum class Outcome { kRunning, kGoal, kCollision, kTimeout };
const char* outcome_name(Outcome outcome);

enum class RewardPreset {
  kPaper,     ///< Eq. 11: R1 terminal (r_g, r_c) + R2 heading term (+C / -C)
  kProgress,  ///< terminal rewards + gain * (distance progress) - step cost (dense, shaped)
  kGeodesic,  ///< as progress, on the exact-radius geodesic distance to the goal (no trap optima)
};

/// Reward and termination parameters (the paper leaves r_g, r_c, c_d, c_o, C open; see
/// docs/ENVIRONMENT.md for the choices).
struct RewardConfig {
  RewardPreset preset{RewardPreset::kPaper};
  double goal_reward{200.0};        ///< r_g, on reaching the goal
  double collision_reward{-200.0};  ///< r_c, on contact or a range reading below c_o
  double goal_tolerance{0.2};       ///< c_d, metres from robot centre to goal
  double obstacle_threshold{0.13};  ///< c_o, metres: a range reading below it ends the episode
  double heading_reward{1.0};       ///< C (paper preset), per step
  double heading_window_deg{45.0};  ///< |theta| <= this gives +C, else -C (paper: pi/4)
  double progress_gain{30.0};       ///< progress/geodesic presets, reward per metre of approach
  double step_cost{0.05};           ///< progress/geodesic presets, per step
  double geodesic_cell{0.05};       ///< geodesic preset, metres per distance-field cell

  void visit(FieldVisitor& v) {
    v.enumeration("preset", preset,
                  {{"paper", RewardPreset::kPaper},
                   {"progress", RewardPreset::kProgress},
                   {"geodesic", RewardPreset::kGeodesic}});
    v.field("goal_reward", goal_reward, "reward");
    v.field("collision_reward", collision_reward, "reward");
    v.field("goal_tolerance", goal_tolerance, "m");
    v.field("obstacle_threshold", obstacle_threshold, "m");
    v.field("heading_reward", heading_reward, "reward per step");
    v.field("heading_window_deg", heading_window_deg, "deg");
    v.field("progress_gain", progress_gain, "reward per m");
    v.field("step_cost", step_cost, "reward per step");
    v.field("geodesic_cell", geodesic_cell, "m");
  }
};

enum class StartGoalMode {
  kFixed,    ///< the scenario's start and goal (paper)
  kSampled,  ///< uniform over free space with a minimum separation, from the env's Rng
};

struct EnvConfig {
  RewardConfig reward;
  StartGoalMode start_goal{StartGoalMode::kFixed};
  double min_separation{1.0};     ///< metres between sampled start and goal
  double sample_clearance{0.05};  ///< metres of free space beyond the robot radius when sampling
  int max_steps{0};               ///< steps; 0 = use the scenario's max_steps (paper: 1000)
  double fixed_pair_probability{0.0};  ///< sampled mode: chance of the scene's own pair instead
  bool require_reachable{false};  ///< sampled mode: the goal reachable from the start (geodesic)
  ObservationConfig observation;  ///< network input preset (sacnav/env/observation.hpp)
  // Training with sub-goals (used by the training env, NavTrainingEnv): with this probability an
  // episode follows the world's shortest path as a global plan (GlobalPlanner, the plan of
  // `sacnav eval --global-plan shortest`), the observation's goal then the sub-goal
  // plan_lookahead metres ahead on it. 0: never (every episode sees the real goal).
  double plan_probability{0.0};
  double plan_lookahead{1.0};  ///< metres along the plan to the sub-goal
  double plan_clearance{0.1};  ///< metres the plan keeps beyond the robot radius where it can

  void visit(FieldVisitor& v) {
    v.section("reward", reward);
    v.enumeration("start_goal", start_goal,
                  {{"fixed", StartGoalMode::kFixed}, {"sampled", StartGoalMode::kSampled}});
    v.field("min_separation", min_separation, "m");
    v.field("sample_clearance", sample_clearance, "m");
    v.field("max_steps", max_steps, "steps (0 = scenario)");
    v.field("fixed_pair_probability", fixed_pair_probability, "probability");
    v.field("require_reachable", require_reachable);
    v.section("observation", observation);
    v.field("plan_probability", plan_probability, "probability");
    v.field("plan_lookahead", plan_lookahead, "m");
    v.field("plan_clearance", plan_clearance, "m");
  }
};
void validate_env_config(const EnvConfig& config, const std::string& source);

/// Raw observation (paper Eq. 6), SI units.
struct Observation {
  std::vector<double> ranges;  ///< metres, beam order (-90 deg first)
  double goal_angle{0.0};      ///< radians, from heading to goal, (-pi, pi], CCW positive
  double goal_distance{0.0};   ///< metres
};

/// Network input: ranges / range_max in [0, 1], goal_angle / pi in [-1, 1],
/// goal_distance / arena diagonal clipped to [0, 1]. Writes beams + 2 floats.
void normalize_observation(const Observation& obs, double range_max, double distance_scale,
                           float* out);

struct StepResult {
  double reward{0.0};
  bool terminated{false};  ///< goal or collision (no bootstrap)
  bool truncated{false};   ///< timeout (bootstrap)
  Outcome outcome{Outcome::kRunning};
};

class GeodesicField;

class NavEnv {
 public:
  /// The env simulates the observation preset's sensor: where it differs from the scene's lidar,
  /// the env keeps its own copy of the scene with that sensor.
  NavEnv(std::shared_ptr<const Scenario> scenario, EnvConfig config);
  ~NavEnv();
  NavEnv(NavEnv&&) noexcept;
  NavEnv& operator=(NavEnv&&) noexcept;
  /// Switches to another world (same sensor after the preset is applied); takes effect at the
  /// next reset().
  void set_scenario(std::shared_ptr<const Scenario> scenario);

  /// Reseeds the env's generator with `seed`, then reset().
  const Observation& reset(std::uint64_t seed);
  /// Starts a new episode with the generator's current stream (fixed or sampled start/goal).
  const Observation& reset();
  /// Applies one action (clamped to the robot limits) for one control period.
  StepResult step(Action action);
  /// Follow a global plan this episode (call right after reset()): the observation's goal is then
  /// the sub-goal `lookahead` metres along `points` (PlanFollower); the episode still ends at the
  /// real goal and the reward still measures the approach to it. reset() clears the plan.
  /// `min_lookahead` > 0 scales the lookahead with speed (Nav2's regulated pure pursuit):
  /// max(min_lookahead, lookahead * v / v_max), so a robot slowed at a corner aims at the plan
  /// near it instead of past the corner; 0 keeps it fixed. `sight.margin` >= 0 keeps the
  /// sub-goal in line of sight (PlanFollower::subgoal_in_sight): the farthest point within the
  /// lookahead that the robot disc can drive straight to keeping `sight.margin` metres beyond its
  /// radius from every hit point of the current scan (where none can, `sight.narrow` metres if
  /// >= 0); < 0: off.
  void set_global_plan(const std::vector<Vec2>& points, double lookahead,
                       double min_lookahead = 0.0, PlanSight sight = {});
  /// Asked for a new plan (metres, `robot` first, goal last) from `robot` with the passage at
  /// `ahead` taken as closed; false: keep the current plan.
  using Replanner = std::function<bool(Vec2 robot, Vec2 ahead, std::vector<Vec2>& path)>;
  /// Progress watch on the plan of set_global_plan (call right after it; stuck_steps > 0): when
  /// the robot has not gained 5 cm on the plan for `stuck_steps` steps (ProgressWatch), `replan`
  /// gets the robot's position and the plan point 0.3 m ahead of it, and the sub-goal follows the
  /// plan it returns (watched in turn). What a robot on a known map does when its local planner
  /// cannot pass a gap the map shows open (Nav2's progress checker, then a new plan).
  /// reset(), set_global_plan and set_explored_plan turn it off.
  void watch_global_plan(int stuck_steps, Replanner replan);
  /// New plans the progress watch got this episode.
  int replans() const { return replans_; }
  /// Follow a plan on what the robot has seen this episode (call right after reset()): an
  /// ExploredPlanner over the arena marks every scan's hit points and plans to the real goal with
  /// unseen space taken as free; whenever a newly seen obstacle blocks the plan it plans again from
  /// the robot's pose (no path: the observation shows the real goal until one is found). The
  /// sub-goal then follows the plan as with set_global_plan (same `lookahead`, `min_lookahead`,
  /// `sight`). reset() turns it off.
  /// `known_static_map`: the map starts with the scenario's static obstacles marked
  /// (ExploredPlanner::mark_static; `--global-plan mapped`).
  void set_explored_plan(const ExploredPlanConfig& planner, double lookahead,
                         double min_lookahead = 0.0, PlanSight sight = {},
                         bool known_static_map = false);
  const PlanFollower& plan() const { return plan_; }
  /// The explored-map planner of this episode, or null (set_explored_plan).
  const ExploredPlanner* explored_planner() const {
    return explored_active_ ? explored_.get() : nullptr;
  }
  /// Metres from the robot centre to the real goal (the observation's may be a sub-goal's).
  double goal_distance() const { return goal_distance_; }

  const Observation& observation() const { return obs_; }
  /// Writes the network input of the observation preset (observation_size() floats).
  void normalized_observation(float* out) const { encoder_.write(out); }
  int observation_size() const { return encoder_.size(); }
  const ObservationEncoder& encoder() const { return encoder_; }
  static constexpr int kActionSize = 2;  ///< (omega, v)

  const Scenario& scenario() const { return *scenario_; }
  const EnvConfig& config() const { return config_; }
  const SimState& state() const { return state_; }
  Pose2 start() const { return start_; }
  Vec2 goal() const { return goal_; }
  int max_steps() const { return max_steps_; }
  double distance_scale() const { return encoder_.distance_scale(); }
  Rng& rng() { return rng_; }
  /// Geodesic distance from `p` to the current goal (geodesic preset or require_reachable), else
  /// the Euclidean distance; metres.
  double goal_potential(Vec2 p) const;

 private:
  /// The observation of the current state; `hits` >= 0: the scan's hit points are already in
  /// hit_x_/hit_y_ (scan_hits() this step), else they are computed where the sub-goal needs them.
  void update_observation(int hits = -1);
  /// The sub-goal settings of set_global_plan / set_explored_plan, then the first observation.
  void follow_plan(double lookahead, double min_lookahead, PlanSight sight);
  /// The current scan's hit points into hit_x_/hit_y_ (world frame); returns their count.
  int scan_hits();
  /// With an explored plan: marks the scan and plans again where it is blocked; returns the
  /// scan's hit count (scan_hits()).
  int update_explored_plan();
  void sample_start_goal();
  void adopt_scenario(std::shared_ptr<const Scenario> scenario);
  bool uses_field() const;
  std::shared_ptr<const Scenario> scenario_;
  std::unique_ptr<GeodesicField> field_;  ///< built per world, goal set per episode
  const Scenario* field_scenario_{nullptr};
  ObservationEncoder encoder_;
  PlanFollower plan_;
  double plan_lookahead_{1.0};
  double plan_min_lookahead_{0.0};     ///< metres; 0: fixed lookahead
  PlanSight plan_sight_;               ///< margin < 0: the sub-goal need not be in line of sight
  std::vector<double> hit_x_, hit_y_;  ///< the scan's hit points, world frame (line of sight)
  std::unique_ptr<ExploredPlanner> explored_;  ///< made by set_explored_plan, reused if it fits
  bool explored_active_{false};
  std::vector<Vec2> explored_path_;
  ProgressWatch plan_progress_;  ///< watch_global_plan
  Replanner replan_;
  int plan_stuck_steps_{0};
  int replans_{0};
  std::vector<Vec2> replan_path_;
  double goal_distance_{0.0};
  EnvConfig config_;
  Rng rng_;
  SimState state_;
  Observation obs_;
  Pose2 start_;
  Vec2 goal_;
  int max_steps_{1000};
  double previous_distance_{0.0};
};

}  // namespace sacnav
