#include "sacnav/eval/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "eval/eval_json.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/eval/shortest_path.hpp"

namespace sacnav {

void validate_eval_config(const EvalConfig& config, const std::string& source) {
  auto fail = [&](const std::string& key, const std::string& value, const std::string& why) {
    throw InputError(source + ": eval." + key + " = " + value + ": " + why);
  };
  if (config.fixed_episodes < 0) {
    fail("fixed_episodes", std::to_string(config.fixed_episodes), "must be >= 0");
  }
  if (config.sampled_episodes < 0) {
    fail("sampled_episodes", std::to_string(config.sampled_episodes), "must be >= 0");
  }
  if (config.fixed_episodes + config.sampled_episodes == 0) {
    fail("fixed_episodes", "0", "no episodes to run (fixed_episodes + sampled_episodes = 0)");
  }
  const auto& modes = global_plan_modes();
  if (std::find(modes.begin(), modes.end(), config.global_plan) == modes.end()) {
    std::string rule = "must be one of";
    for (const std::string& m : modes) rule += " " + m;
    fail("global_plan", config.global_plan, rule);
  }
  if (!(config.plan_clearance >= 0.0 && config.plan_clearance <= 1.0)) {
    fail("plan_clearance", std::to_string(config.plan_clearance), "must be in [0, 1] m");
  }
  double previous_step = config.plan_clearance;
  for (double step : config.plan_narrow_clearance) {
    if (!(step >= 0.0 && step < previous_step)) {
      fail("plan_narrow_clearance", std::to_string(step),
           "each step must be >= 0 and below plan_clearance and the step before it (" +
               std::to_string(previous_step) + " m)");
    }
    previous_step = step;
  }
  if (config.plan_stuck_steps < 0 || config.plan_stuck_steps > 100000) {
    fail("plan_stuck_steps", std::to_string(config.plan_stuck_steps),
         "must be in [0, 100000] steps (0: off)");
  }
  if (!(config.plan_lookahead > 0.0 && config.plan_lookahead <= 10.0)) {
    fail("plan_lookahead", std::to_string(config.plan_lookahead), "must be in (0, 10] m");
  }
  if (!(config.confidence > 0.0 && config.confidence < 1.0)) {
    fail("confidence", std::to_string(config.confidence), "must be in (0, 1)");
  }
  if (config.bootstrap_resamples < 1) {
    fail("bootstrap_resamples", std::to_string(config.bootstrap_resamples), "must be >= 1");
  }
  if (config.clearance_substeps < 1) {
    fail("clearance_substeps", std::to_string(config.clearance_substeps), "must be >= 1");
  }
  validate_safety_shield_config(config.shield, source);
  if (!(config.plan_min_lookahead >= 0.0 && config.plan_min_lookahead <= config.plan_lookahead)) {
    fail("plan_min_lookahead", std::to_string(config.plan_min_lookahead),
         "must be in [0, plan_lookahead]");
  }
  if (!(config.plan_sight_margin <= 1.0)) {
    fail("plan_sight_margin", std::to_string(config.plan_sight_margin),
         "must be at most 1 m (negative: off)");
  }
  if (!(config.plan_sight_narrow_margin <= 1.0)) {
    fail("plan_sight_narrow_margin", std::to_string(config.plan_sight_narrow_margin),
         "must be at most 1 m (negative: off)");
  }
}

const std::vector<std::string>& global_plan_modes() {
  static const std::vector<std::string> modes{"none", "shortest", "explored", "mapped"};
  return modes;
}

Trajectory run_episode(NavEnv& env, Policy& policy, std::uint64_t seed,
                       const std::function<void(NavEnv&)>& after_reset) {
  Trajectory trajectory;
  const Observation* observation = &env.reset(seed);
  if (after_reset) {
    after_reset(env);
    observation = &env.observation();
  }
  policy.reset();
  trajectory.goal = env.goal();
  const std::size_t capacity = static_cast<std::size_t>(env.max_steps()) + 1;
  trajectory.poses.reserve(capacity);
  trajectory.times.reserve(capacity);
  trajectory.actions.reserve(capacity);
  trajectory.poses.push_back(env.state().pose);
  trajectory.times.push_back(env.state().time);
  // Moving obstacles: their poses with every robot pose.
  const std::vector<Pose2>& obstacles = env.state().obstacle_poses;
  trajectory.obstacle_count = static_cast<int>(obstacles.size());
  trajectory.obstacle_poses.reserve(capacity * obstacles.size());
  trajectory.obstacle_poses.insert(trajectory.obstacle_poses.end(), obstacles.begin(),
                                   obstacles.end());

  // Act and step until goal, collision or timeout; record what the robot actually did.
  for (;;) {
    const Action action = policy.act(*observation);
    if (!std::isfinite(action.omega) || !std::isfinite(action.v)) {
      throw NumericalError("policy '" + policy.name() + "' returned a non-finite action (omega " +
                           std::to_string(action.omega) + ", v " + std::to_string(action.v) +
                           ") at step " + std::to_string(trajectory.steps()));
    }
    const StepResult result = env.step(action);
    const SimState& state = env.state();
    trajectory.actions.push_back({state.omega, state.v});
    trajectory.poses.push_back(state.pose);
    trajectory.times.push_back(state.time);
    trajectory.obstacle_poses.insert(trajectory.obstacle_poses.end(), state.obstacle_poses.begin(),
                                     state.obstacle_poses.end());
    if (result.outcome != Outcome::kRunning) {
      trajectory.outcome = result.outcome;
      trajectory.collision_moving =
          result.outcome == Outcome::kCollision && collision_with_moving(state);
      break;
    }
    SACNAV_DEMAND(trajectory.steps() <= env.max_steps());
    observation = &env.observation();
  }
  if (const ExploredPlanner* explored = env.explored_planner()) {
    trajectory.plans = explored->plans();
  } else if (env.plan().active()) {
    trajectory.plans = 1 + env.replans();
  }
  return trajectory;
}

EvalSummary summarize_episodes(const std::vector<const EpisodeMetrics*>& episodes,
                               double confidence, int resamples, Rng& rng) {
  EvalSummary summary;
  summary.episodes = static_cast<int>(episodes.size());
  int goals = 0;
  int collisions = 0;
  int collisions_moving = 0;
  int timeouts = 0;
  std::vector<double> steps, length, time, ratio, d_omega, d_v, jerk_v, jerk_omega, clearance, barn,
      spl, shield;
  for (const EpisodeMetrics* m : episodes) {
    shield.push_back(m->steps > 0 ? static_cast<double>(m->shield_steps) / m->steps : 0.0);
    goals += m->outcome == Outcome::kGoal;
    collisions += m->outcome == Outcome::kCollision;
    collisions_moving += m->outcome == Outcome::kCollision && m->collision_moving;
    timeouts += m->outcome == Outcome::kTimeout;
    summary.not_drivable += !std::isfinite(m->drivable_path_length);
    clearance.push_back(m->min_clearance);
    barn.push_back(m->barn_score);
    spl.push_back(m->spl);
    if (m->outcome != Outcome::kGoal) continue;
    steps.push_back(m->steps);
    length.push_back(m->path_length);
    time.push_back(m->duration);
    ratio.push_back(m->path_length_ratio);
    d_omega.push_back(m->mean_abs_delta_omega);
    d_v.push_back(m->mean_abs_delta_v);
    jerk_v.push_back(m->mean_abs_linear_jerk);
    jerk_omega.push_back(m->mean_abs_angular_jerk);
  }
  const int n = summary.episodes;
  summary.success = summarize_proportion(goals, n, confidence);
  summary.collision = summarize_proportion(collisions, n, confidence);
  summary.collision_moving = summarize_proportion(collisions_moving, n, confidence);
  summary.timeout = summarize_proportion(timeouts, n, confidence);
  auto stats = [&](const std::vector<double>& values) {
    return summarize_bootstrap(values, confidence, resamples, rng);
  };
  summary.path_steps = stats(steps);
  summary.path_length = stats(length);
  summary.time_to_goal = stats(time);
  summary.path_length_ratio = stats(ratio);
  summary.mean_abs_delta_omega = stats(d_omega);
  summary.mean_abs_delta_v = stats(d_v);
  summary.mean_abs_linear_jerk = stats(jerk_v);
  summary.mean_abs_angular_jerk = stats(jerk_omega);
  summary.min_clearance = stats(clearance);
  summary.barn_score = stats(barn);
  summary.spl = stats(spl);
  // From a copy of the generator: the other intervals stay those of evaluations before the shield.
  Rng copy = rng;
  summary.shield_fraction = summarize_bootstrap(shield, confidence, resamples, copy);
  return summary;
}

EvalResult evaluate(std::shared_ptr<const Scenario> scenario, Policy& policy,
                    const EnvConfig& env_config, const EvalConfig& config) {
  SACNAV_DEMAND(scenario != nullptr);
  validate_eval_config(config, "evaluation config");
  EvalResult result;
  result.policy = policy.name();
  result.scenario = scenario->name;
  result.scenario_source = scenario->source;
  result.config = config;

  // Independent streams: changing one set's size leaves the other set's episodes unchanged.
  Rng master(static_cast<std::uint64_t>(config.seed));
  Rng fixed_seeds = master.split();
  Rng sampled_seeds = master.split();
  Rng bootstrap = master.split();

  const ShortestPathGraph graph(*scenario, scenario->robot.radius, 0.0);
  // Paths along which no reading falls below the collision threshold (the centre keeps c_o).
  const double collision_distance =
      std::max(scenario->robot.radius, env_config.reward.obstacle_threshold);
  const ShortestPathGraph drivable(*scenario, collision_distance, 0.0);
  check_shield_margin(config.shield, scenario->robot.radius, env_config.reward.obstacle_threshold,
                      "evaluation config");
  std::unique_ptr<GlobalPlanner> planner;
  if (config.global_plan == "shortest") {
    planner = std::make_unique<GlobalPlanner>(*scenario, config.plan_clearance, 0.0,
                                              config.plan_narrow_clearance);
  }
  MetricsReference reference;
  reference.goal_tolerance = env_config.reward.goal_tolerance;
  reference.v_max = scenario->robot.v_max;
  reference.robot_radius = scenario->robot.radius;
  reference.clearance_substeps = config.clearance_substeps;

  auto run_set = [&](const char* set, StartGoalMode mode, int count, Rng& seeds) {
    EnvConfig set_config = env_config;
    set_config.start_goal = mode;
    NavEnv env(scenario, set_config);
    // The shield reads the sensor the environment simulates.
    std::optional<ShieldedPolicy> shielded;
    if (config.shield.enabled) {
      shielded.emplace(policy, env.scenario().robot, env.scenario().lidar, env.scenario().sim.dt,
                       config.shield);
    }
    Policy& acting = shielded ? static_cast<Policy&>(*shielded) : policy;
    for (int k = 0; k < count; ++k) {
      EpisodeRecord record;
      record.set = set;
      record.index = k;
      record.seed = seeds.next_u64();
      // With --global-plan shortest the policy follows the exact shortest path of the world.
      ShortestPath plan;
      std::vector<Circle> closed;  // passages the progress watch closed this episode
      auto follow_plan = [&](NavEnv& e) {
        if (config.global_plan == "explored" || config.global_plan == "mapped") {
          ExploredPlanConfig explored;
          explored.clearance = config.plan_clearance;
          explored.narrow = !config.plan_narrow_clearance.empty()
                                ? config.plan_narrow_clearance.back()
                                : std::min(explored.narrow, config.plan_clearance);
          explored.stuck_steps = config.plan_stuck_steps;
          e.set_explored_plan(explored, config.plan_lookahead, config.plan_min_lookahead,
                              {config.plan_sight_margin, config.plan_sight_narrow_margin},
                              config.global_plan == "mapped");
          return;
        }
        // The plan keeps plan_clearance beyond the robot radius where the world allows.
        plan = planner->plan({e.start().x, e.start().y}, e.goal());
        if (!plan.found) return;
        e.set_global_plan(plan.points, config.plan_lookahead, config.plan_min_lookahead,
                          {config.plan_sight_margin, config.plan_sight_narrow_margin});
        if (config.plan_stuck_steps == 0) return;
        // Progress watch: plan again from where the robot stands with the passages it failed
        // to pass closed (0.1 m discs, as the explored map marks them); where that finds no
        // path, with only the latest closed, else with none.
        closed.clear();
        e.watch_global_plan(config.plan_stuck_steps,
                            [&](Vec2 robot, Vec2 ahead, std::vector<Vec2>& path) {
                              constexpr double kClosed = 0.1;  // metres
                              closed.push_back({ahead, kClosed});
                              ShortestPath again = planner->plan(robot, e.goal(), closed, true);
                              if (!again.found) {
                                closed.assign(1, Circle{ahead, kClosed});
                                again = planner->plan(robot, e.goal(), closed, true);
                              }
                              if (!again.found) {
                                closed.clear();
                                again = planner->plan(robot, e.goal(), {}, true);
                              }
                              if (!again.found) return false;
                              path = std::move(again.points);
                              return true;
                            });
      };
      const bool planned = config.global_plan != "none";
      record.trajectory = run_episode(
          env, acting, record.seed,
          planned ? std::function<void(NavEnv&)>(follow_plan) : std::function<void(NavEnv&)>());
      if (shielded) {
        record.trajectory.shield_steps = shielded->episode_interventions();
        record.trajectory.shield_recoveries = shielded->episode_recoveries();
      }
      record.start = record.trajectory.poses.front();
      record.goal = record.trajectory.goal;
      reference.shortest_path_length =
          graph.find({record.start.x, record.start.y}, record.goal).length;
      reference.drivable_path_length =
          drivable.find({record.start.x, record.start.y}, record.goal).length;
      record.metrics =
          compute_episode_metrics(*scenario, record.trajectory, reference, scenario->sim.dt);
      if (!config.record_trajectories) record.trajectory = Trajectory{};
      result.episodes.push_back(std::move(record));
    }
  };
  run_set("fixed", StartGoalMode::kFixed, config.fixed_episodes, fixed_seeds);
  run_set("sampled", StartGoalMode::kSampled, config.sampled_episodes, sampled_seeds);

  // Aggregates per set and over everything.
  std::vector<const EpisodeMetrics*> fixed, sampled, all;
  for (const EpisodeRecord& record : result.episodes) {
    (record.set == "fixed" ? fixed : sampled).push_back(&record.metrics);
    all.push_back(&record.metrics);
  }
  result.fixed =
      summarize_episodes(fixed, config.confidence, config.bootstrap_resamples, bootstrap);
  result.sampled =
      summarize_episodes(sampled, config.confidence, config.bootstrap_resamples, bootstrap);
  result.all = summarize_episodes(all, config.confidence, config.bootstrap_resamples, bootstrap);
  return result;
}

namespace {

using nlohmann::json;

json to_json(const SampleSummary& s) {
  return {{"n", s.n},     {"mean", s.mean},     {"std", s.stddev},     {"min", s.min},
          {"max", s.max}, {"ci_low", s.ci_low}, {"ci_high", s.ci_high}};
}

json to_json(const ProportionSummary& s) {
  return {{"k", s.successes},
          {"n", s.n},
          {"rate", s.rate},
          {"ci_low", s.ci_low},
          {"ci_high", s.ci_high}};
}

json to_json(const EvalSummary& s) {
  return {{"episodes", s.episodes},
          {"success", to_json(s.success)},
          {"collision", to_json(s.collision)},
          {"collision_moving", to_json(s.collision_moving)},
          {"timeout", to_json(s.timeout)},
          {"not_drivable", s.not_drivable},
          {"path_steps", to_json(s.path_steps)},
          {"path_length", to_json(s.path_length)},
          {"time_to_goal", to_json(s.time_to_goal)},
          {"path_length_ratio", to_json(s.path_length_ratio)},
          {"mean_abs_delta_omega", to_json(s.mean_abs_delta_omega)},
          {"mean_abs_delta_v", to_json(s.mean_abs_delta_v)},
          {"mean_abs_linear_jerk", to_json(s.mean_abs_linear_jerk)},
          {"mean_abs_angular_jerk", to_json(s.mean_abs_angular_jerk)},
          {"min_clearance", to_json(s.min_clearance)},
          {"barn_score", to_json(s.barn_score)},
          {"spl", to_json(s.spl)},
          {"shield_fraction", to_json(s.shield_fraction)}};
}

json to_json(const EpisodeMetrics& m) {
  return {{"outcome", outcome_name(m.outcome)},
          {"collision_moving", m.collision_moving},
          {"steps", m.steps},
          {"path_length", m.path_length},
          {"duration", m.duration},
          {"mean_abs_delta_omega", m.mean_abs_delta_omega},
          {"mean_abs_delta_v", m.mean_abs_delta_v},
          {"mean_abs_linear_jerk", m.mean_abs_linear_jerk},
          {"mean_abs_angular_jerk", m.mean_abs_angular_jerk},
          {"min_clearance", m.min_clearance},
          {"shortest_path_length", m.shortest_path_length},
          {"drivable_path_length", m.drivable_path_length},
          {"reference_length", m.reference_length},
          {"path_length_ratio", m.path_length_ratio},
          {"optimal_time", m.optimal_time},
          {"barn_score", m.barn_score},
          {"spl", m.spl},
          {"shield_steps", m.shield_steps},
          {"shield_recoveries", m.shield_recoveries},
          {"plans", m.plans}};
}

json to_json(const Trajectory& t) {
  json x = json::array(), y = json::array(), yaw = json::array(), time = json::array();
  json omega = json::array(), v = json::array();
  for (std::size_t k = 0; k < t.poses.size(); ++k) {
    x.push_back(t.poses[k].x);
    y.push_back(t.poses[k].y);
    yaw.push_back(t.poses[k].yaw);
    time.push_back(t.times[k]);
  }
  for (const Action& a : t.actions) {
    omega.push_back(a.omega);
    v.push_back(a.v);
  }
  json out = {{"t", time}, {"x", x}, {"y", y}, {"yaw", yaw}, {"omega", omega}, {"v", v}};
  // Moving obstacles: per recorded pose, [x, y, yaw] of each (scenario geometry.movers order).
  const auto movers = static_cast<std::size_t>(t.obstacle_count);
  if (movers > 0 && t.obstacle_poses.size() == movers * t.poses.size()) {
    json rows = json::array();
    for (std::size_t k = 0; k < t.poses.size(); ++k) {
      json row = json::array();
      for (std::size_t m = 0; m < movers; ++m) {
        const Pose2& p = t.obstacle_poses[k * movers + m];
        row.push_back({p.x, p.y, p.yaw});
      }
      rows.push_back(std::move(row));
    }
    out["obstacle_poses"] = std::move(rows);
  }
  return out;
}

}  // namespace

namespace eval_json {

json summary(const EvalSummary& s) {
  return to_json(s);
}

json config(const EvalConfig& c) {
  // Every field through the config's one visitor, so a new field cannot be left out.
  json j = json::parse(config_to_json(c));
  j["interval_mean"] = "percentile bootstrap of the mean";
  j["interval_rate"] = "Wilson score";
  return j;
}

json episodes(const std::vector<EpisodeRecord>& records) {
  json list = json::array();
  for (const EpisodeRecord& record : records) {
    json e = {{"set", record.set},
              {"index", record.index},
              {"seed", record.seed},
              {"start", {{"x", record.start.x}, {"y", record.start.y}, {"yaw", record.start.yaw}}},
              {"goal", {{"x", record.goal.x}, {"y", record.goal.y}}},
              {"metrics", to_json(record.metrics)}};
    if (!record.trajectory.poses.empty()) e["trajectory"] = to_json(record.trajectory);
    list.push_back(std::move(e));
  }
  return list;
}

}  // namespace eval_json

std::string eval_result_to_json(const EvalResult& result) {
  json root = {{"format", "sacnav-eval-1"},
               {"policy", result.policy},
               {"scenario", result.scenario},
               {"scenario_source", result.scenario_source},
               {"config", eval_json::config(result.config)},
               {"summary",
                {{"fixed", to_json(result.fixed)},
                 {"sampled", to_json(result.sampled)},
                 {"all", to_json(result.all)}}},
               {"episodes", eval_json::episodes(result.episodes)}};
  return root.dump(1) + "\n";
}

}  // namespace sacnav
