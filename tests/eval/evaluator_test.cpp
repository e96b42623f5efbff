#include "sacnav/eval/evaluator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

namespace sacnav {
namespace {

std::shared_ptr<const Scenario> scene(const std::string& obstacles) {
  return std::make_shared<const Scenario>(
      parse_scenario("name: t\narena: {width: 4.0, height: 4.0}\n"
                     "start: {x: -1.0, y: 0.0, yaw: 0.0}\ngoal: {x: 1.0, y: 0.0}\n"
                     "obstacles: " +
                         obstacles + "\n",
                     "evaluator_test"));
}

/// Drives straight ahead at a fixed speed.
class StraightPolicy : public Policy {
 public:
  explicit StraightPolicy(double v) : v_(v) {}
  Action act(const Observation&) override { return {0.0, v_}; }
  std::string name() const override { return "straight"; }

 private:
  double v_;
};

/// Steers at the goal with a proportional law (reaches any goal in an empty arena).
class GoalSeeker : public Policy {
 public:
  Action act(const Observation& obs) override {
    return {2.0 * obs.goal_angle, std::abs(obs.goal_angle) < 0.5 ? 0.3 : 0.0};
  }
  std::string name() const override { return "seeker"; }
};

class NanPolicy : public Policy {
 public:
  Action act(const Observation&) override {
    return {std::numeric_limits<double>::quiet_NaN(), 0.1};
  }
  std::string name() const override { return "nan"; }
};

TEST(RunEpisode, StraightRunRecordsEveryStep) {
  const auto scenario = scene("[]");
  NavEnv env(scenario, EnvConfig{});
  StraightPolicy policy(0.34);
  const Trajectory t = run_episode(env, policy, 1);
  // 1.8 m to the goal region at 0.034 m per step: the 53rd step ends inside it.
  EXPECT_EQ(t.outcome, Outcome::kGoal);
  EXPECT_EQ(t.steps(), 53);
  ASSERT_EQ(t.poses.size(), 54u);
  ASSERT_EQ(t.times.size(), 54u);
  EXPECT_DOUBLE_EQ(t.poses.front().x, -1.0);
  EXPECT_NEAR(t.poses.back().x, -1.0 + 53 * 0.034, 1e-9);
  EXPECT_NEAR(t.times.back(), 5.3, 1e-9);
  EXPECT_DOUBLE_EQ(t.actions[10].v, 0.34);
}

TEST(RunEpisode, ClampedCommandsAreRecordedAsApplied) {
  const auto scenario = scene("[]");
  NavEnv env(scenario, EnvConfig{});
  StraightPolicy policy(5.0);
  const Trajectory t = run_episode(env, policy, 1);
  EXPECT_DOUBLE_EQ(t.actions.front().v, 0.34);
}

TEST(RunEpisode, WallCollisionAndTimeoutEndEpisodes) {
  const auto scenario = scene("[{circle: {x: 0.0, y: 0.0, radius: 0.3}}]");
  NavEnv env(scenario, EnvConfig{});
  StraightPolicy forward(0.3);
  EXPECT_EQ(run_episode(env, forward, 1).outcome, Outcome::kCollision);
  EnvConfig short_episodes;
  short_episodes.max_steps = 5;
  NavEnv short_env(scenario, short_episodes);
  StraightPolicy still(0.0);
  const Trajectory t = run_episode(short_env, still, 1);
  EXPECT_EQ(t.outcome, Outcome::kTimeout);
  EXPECT_EQ(t.steps(), 5);
}

TEST(RunEpisode, NonFiniteActionIsANumericalError) {
  const auto scenario = scene("[]");
  NavEnv env(scenario, EnvConfig{});
  NanPolicy policy;
  EXPECT_THROW(run_episode(env, policy, 1), NumericalError);
}

TEST(Evaluate, StraightPolicyOnTheFixedPairScoresTheOptimum) {
  StraightPolicy policy(0.34);
  EvalConfig config;
  config.fixed_episodes = 2;
  config.sampled_episodes = 0;
  const EvalResult r = evaluate(scene("[]"), policy, EnvConfig{}, config);
  ASSERT_EQ(r.episodes.size(), 2u);
  EXPECT_EQ(r.policy, "straight");
  EXPECT_DOUBLE_EQ(r.fixed.success.rate, 1.0);
  EXPECT_DOUBLE_EQ(r.fixed.path_steps.mean, 53.0);
  EXPECT_NEAR(r.fixed.path_length.mean, 53 * 0.034, 1e-9);
  const EpisodeMetrics& m = r.episodes[0].metrics;
  EXPECT_NEAR(m.shortest_path_length, 2.0, 1e-12);
  EXPECT_NEAR(m.path_length_ratio, 53 * 0.034 / 1.8, 1e-9);
  EXPECT_DOUBLE_EQ(m.barn_score, 0.5);  // at top speed on the shortest path
  // 53 steps of 0.034 m overshoot the 1.8 m to the goal region's edge by 0.002 m.
  EXPECT_NEAR(m.spl, 1.8 / (53 * 0.034), 1e-9);
  EXPECT_NEAR(r.fixed.spl.mean, 1.8 / (53 * 0.034), 1e-9);
  EXPECT_EQ(r.sampled.episodes, 0);
  EXPECT_TRUE(std::isnan(r.sampled.success.rate));
}

TEST(Evaluate, GoalsOnlyBeyondAGapNarrowerThanTheCollisionReadingAreNotDrivable) {
  // A wall across the arena at x = 0 with one gap: 0.24 m is wider than the robot (0.21 m) but
  // narrower than twice the collision reading c_o = 0.13 m, so the shortest path exists and no
  // path along which every reading stays >= c_o does; 0.30 m leaves one.
  const auto wall_with_gap = [](double gap) {
    const double h = 2.0 - gap / 2.0;
    const std::string half = std::to_string(h);
    const std::string y = std::to_string(gap / 2.0 + h / 2.0);
    return scene("[{box: {x: 0.0, y: " + y + ", width: 0.1, height: " + half +
                 "}}, {box: {x: 0.0, y: -" + y + ", width: 0.1, height: " + half + "}}]");
  };
  StraightPolicy policy(0.34);
  EvalConfig config;
  config.fixed_episodes = 1;
  config.sampled_episodes = 0;
  const EvalResult narrow = evaluate(wall_with_gap(0.24), policy, EnvConfig{}, config);
  EXPECT_NEAR(narrow.episodes[0].metrics.shortest_path_length, 2.0, 1e-9);
  EXPECT_TRUE(std::isinf(narrow.episodes[0].metrics.drivable_path_length));
  EXPECT_EQ(narrow.all.not_drivable, 1);
  const EvalResult wide = evaluate(wall_with_gap(0.30), policy, EnvConfig{}, config);
  EXPECT_NEAR(wide.episodes[0].metrics.drivable_path_length, 2.0, 1e-9);
  EXPECT_EQ(wide.all.not_drivable, 0);
  // A collision reading below the radius leaves the radius as the distance kept.
  EnvConfig touching;
  touching.reward.obstacle_threshold = 0.05;
  const EvalResult radius = evaluate(wall_with_gap(0.24), policy, touching, config);
  EXPECT_NEAR(radius.episodes[0].metrics.drivable_path_length, 2.0, 1e-9);
}

TEST(Summary, SplAveragesOverEveryEpisodeWithFailuresAsZero) {
  EpisodeMetrics good, slow, crash;
  good.outcome = slow.outcome = Outcome::kGoal;
  crash.outcome = Outcome::kCollision;
  good.spl = 1.0;
  slow.spl = 0.5;
  crash.spl = 0.0;
  Rng rng(1);
  const EvalSummary s = summarize_episodes({&good, &slow, &crash}, 0.95, 100, rng);
  EXPECT_EQ(s.spl.n, 3);
  EXPECT_DOUBLE_EQ(s.spl.mean, 0.5);
  EXPECT_EQ(s.path_length.n, 2);  // success-only metrics leave the crash out
}

TEST(Evaluate, SampledPairsAreDeterministicForASeed) {
  GoalSeeker policy;
  EvalConfig config;
  config.fixed_episodes = 1;
  config.sampled_episodes = 4;
  config.seed = 7;
  config.bootstrap_resamples = 200;
  const auto scenario = scene("[]");
  const std::string a = eval_result_to_json(evaluate(scenario, policy, EnvConfig{}, config));
  const std::string b = eval_result_to_json(evaluate(scenario, policy, EnvConfig{}, config));
  EXPECT_EQ(a, b);
  config.seed = 8;
  const std::string c = eval_result_to_json(evaluate(scenario, policy, EnvConfig{}, config));
  EXPECT_NE(a, c);
}

TEST(Evaluate, SampledSetDoesNotDependOnTheFixedSetSize) {
  GoalSeeker policy;
  EvalConfig one, three;
  one.sampled_episodes = three.sampled_episodes = 3;
  one.fixed_episodes = 1;
  three.fixed_episodes = 3;
  const auto scenario = scene("[]");
  const EvalResult a = evaluate(scenario, policy, EnvConfig{}, one);
  const EvalResult b = evaluate(scenario, policy, EnvConfig{}, three);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a.episodes[1 + k].seed, b.episodes[3 + k].seed);
    EXPECT_DOUBLE_EQ(a.episodes[1 + k].start.x, b.episodes[3 + k].start.x);
  }
  // Sampled pairs differ from the fixed one and from each other.
  EXPECT_NE(a.episodes[1].start.x, a.episodes[2].start.x);
  EXPECT_DOUBLE_EQ(a.sampled.success.rate, 1.0);
}

TEST(Evaluate, JsonHoldsSummariesEpisodesAndTrajectories) {
  GoalSeeker policy;
  EvalConfig config;
  config.sampled_episodes = 2;
  const EvalResult r = evaluate(scene("[]"), policy, EnvConfig{}, config);
  const auto j = nlohmann::json::parse(eval_result_to_json(r));
  EXPECT_EQ(j["format"], "sacnav-eval-1");
  EXPECT_EQ(j["episodes"].size(), 3u);
  EXPECT_EQ(j["summary"]["all"]["episodes"], 3);
  EXPECT_EQ(j["episodes"][0]["metrics"]["outcome"], "goal");
  const auto& t = j["episodes"][0]["trajectory"];
  EXPECT_EQ(t["x"].size(), t["omega"].size() + 1);
  // Undefined values (no failures: no ratio for them) are written as null, not NaN.
  config.record_trajectories = false;
  config.sampled_episodes = 0;
  StraightPolicy still(0.0);
  EnvConfig short_episodes;
  short_episodes.max_steps = 3;
  const auto k = nlohmann::json::parse(
      eval_result_to_json(evaluate(scene("[]"), still, short_episodes, config)));
  EXPECT_TRUE(k["episodes"][0]["metrics"]["path_length_ratio"].is_null());
  EXPECT_FALSE(k["episodes"][0].contains("trajectory"));
  EXPECT_DOUBLE_EQ(k["summary"]["fixed"]["timeout"]["rate"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(k["summary"]["fixed"]["spl"]["mean"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(k["episodes"][0]["metrics"]["spl"].get<double>(), 0.0);
}

/// Turns toward the observed goal and drives when roughly facing it (pure pursuit).
class PursuitPolicy : public Policy {
 public:
  Action act(const Observation& obs) override {
    const double omega = std::clamp(3.0 * obs.goal_angle, -2.0, 2.0);
    return {omega, std::abs(obs.goal_angle) < 0.4 ? 0.3 : 0.0};
  }
  std::string name() const override { return "pursuit"; }
};

TEST(Evaluate, GlobalPlanShortestLeadsAPursuitOutOfAWall) {
  // A wall across the straight line: pursuit of the goal drives into it; pursuit of the
  // sub-goal on the exact shortest path goes around.
  const auto wall = scene("[{box: {x: 0.0, y: 0.0, width: 0.2, height: 2.4}}]");
  PursuitPolicy policy;
  EvalConfig config;
  config.sampled_episodes = 0;
  EnvConfig env;
  env.max_steps = 600;
  const EvalResult direct = evaluate(wall, policy, env, config);
  EXPECT_EQ(direct.fixed.success.successes, 0);
  config.global_plan = "shortest";
  config.plan_lookahead = 0.25;  // pure pursuit cuts corners by more with a longer lookahead
  const EvalResult planned = evaluate(wall, policy, env, config);
  EXPECT_EQ(planned.fixed.success.successes, 1)
      << outcome_name(planned.episodes[0].trajectory.outcome) << " after "
      << planned.episodes[0].trajectory.steps() << " steps at "
      << planned.episodes[0].trajectory.poses.back().x << ", "
      << planned.episodes[0].trajectory.poses.back().y;
  EXPECT_GT(planned.episodes[0].metrics.spl, 0.8);
  config.global_plan = "astar";
  EXPECT_THROW(validate_eval_config(config, "eval.yaml"), InputError);
  config.global_plan = "shortest";
  config.plan_lookahead = 0.0;
  EXPECT_THROW(validate_eval_config(config, "eval.yaml"), InputError);
}

// A box appears in the gap the known-map plan uses (the map is of time 0): the shield holds the
// pursuit in front of it until the timeout. With the progress watch (plan_stuck_steps) the plan
// is made again from where the robot stands with that passage closed, through the other gap.
TEST(Evaluate, GlobalPlanShortestProgressWatchFindsAnotherWayPastAnUnmappedBlock) {
  const auto walls = scene(
      "[{box: {x: 0.0, y: -1.125, width: 0.2, height: 1.75}},"
      " {box: {x: 0.0, y: 0.725, width: 0.2, height: 0.95}},"
      " {box: {x: 0.0, y: 0.0, width: 0.2, height: 0.5, yaw: 0.0, appear_at: 0.3}}]");
  PursuitPolicy policy;
  EvalConfig config;
  config.sampled_episodes = 0;
  config.global_plan = "shortest";
  config.plan_lookahead = 0.25;
  config.shield.enabled = true;
  EnvConfig env;
  env.max_steps = 600;
  const EvalResult held = evaluate(walls, policy, env, config);
  EXPECT_EQ(held.episodes[0].metrics.outcome, Outcome::kTimeout);
  EXPECT_EQ(held.episodes[0].metrics.plans, 1);
  config.plan_stuck_steps = 30;
  validate_eval_config(config, "eval.yaml");
  const EvalResult watched = evaluate(walls, policy, env, config);
  const Trajectory& t = watched.episodes[0].trajectory;
  EXPECT_EQ(watched.episodes[0].metrics.outcome, Outcome::kGoal)
      << outcome_name(t.outcome) << " after " << t.steps() << " steps at " << t.poses.back().x
      << ", " << t.poses.back().y;
  EXPECT_GE(watched.episodes[0].metrics.plans, 2);
  double highest = 0.0;
  for (const Pose2& p : t.poses) highest = std::max(highest, p.y);
  EXPECT_GT(highest, 1.2);  // through the top gap
  const auto j = nlohmann::json::parse(eval_result_to_json(watched));
  EXPECT_EQ(j["episodes"][0]["metrics"]["plans"].get<int>(), watched.episodes[0].metrics.plans);
}

// The explored plan knows nothing of the wall at first (its first plan is the straight line);
// once the scan has shown the wall the plan goes around it, and the pursuit reaches the goal.
TEST(Evaluate, GlobalPlanExploredLeadsAPursuitAroundAWallItDiscovers) {
  const auto wall = scene("[{box: {x: 0.0, y: 0.0, width: 0.2, height: 2.4}}]");
  PursuitPolicy policy;
  EvalConfig config;
  config.sampled_episodes = 0;
  config.global_plan = "explored";
  config.plan_lookahead = 0.25;
  EnvConfig env;
  env.max_steps = 600;
  validate_eval_config(config, "eval.yaml");
  const EvalResult planned = evaluate(wall, policy, env, config);
  EXPECT_EQ(planned.fixed.success.successes, 1)
      << outcome_name(planned.episodes[0].trajectory.outcome) << " after "
      << planned.episodes[0].trajectory.steps() << " steps";
  EXPECT_GT(planned.episodes[0].metrics.spl, 0.6);
  const auto j = nlohmann::json::parse(eval_result_to_json(planned));
  EXPECT_EQ(j["config"]["global_plan"].get<std::string>(), "explored");
}

// With the static map known (mapped) the first plan already goes around the wall: one plan and
// the goal, where the explored plan found the wall on the way and planned again.
TEST(Evaluate, GlobalPlanMappedKnowsTheWallFromTheStart) {
  const auto wall = scene("[{box: {x: 0.0, y: 0.0, width: 0.2, height: 2.4}}]");
  PursuitPolicy policy;
  EvalConfig config;
  config.sampled_episodes = 0;
  config.plan_lookahead = 0.25;
  EnvConfig env;
  env.max_steps = 600;
  config.global_plan = "explored";
  const EvalResult explored = evaluate(wall, policy, env, config);
  config.global_plan = "mapped";
  validate_eval_config(config, "eval.yaml");
  const EvalResult mapped = evaluate(wall, policy, env, config);
  ASSERT_EQ(explored.episodes[0].metrics.outcome, Outcome::kGoal);
  ASSERT_EQ(mapped.episodes[0].metrics.outcome, Outcome::kGoal);
  EXPECT_GE(explored.episodes[0].metrics.plans, 2);
  EXPECT_EQ(mapped.episodes[0].metrics.plans, 1);
  config.global_plan = "map";
  EXPECT_THROW(validate_eval_config(config, "eval.yaml"), InputError);
}

// eval.json describes its run with every field of the evaluation config (the plan's narrow steps
// and progress watch included), and how its intervals were computed.
TEST(Evaluate, EvalJsonRecordsEveryConfigField) {
  EvalResult result;
  result.config.plan_stuck_steps = 37;
  result.config.plan_narrow_clearance = {0.05, 0.035};
  result.config.shield.margin = 0.04;
  const auto j = nlohmann::json::parse(eval_result_to_json(result));
  EXPECT_EQ(j["config"]["plan_stuck_steps"].get<int>(), 37);
  EXPECT_EQ(j["config"]["plan_narrow_clearance"].get<std::vector<double>>(),
            (std::vector<double>{0.05, 0.035}));
  EXPECT_DOUBLE_EQ(j["config"]["shield"]["margin"].get<double>(), 0.04);
  EXPECT_EQ(j["config"]["interval_rate"].get<std::string>(), "Wilson score");
  EXPECT_EQ(j["config"]["interval_mean"].get<std::string>(), "percentile bootstrap of the mean");
}

TEST(Evaluate, ShieldTurnsAWallCollisionIntoATimeoutAndCountsItsSteps) {
  const auto wall = scene("[{box: {x: 0.0, y: 0.0, width: 0.2, height: 2.4}}]");
  StraightPolicy policy(0.34);
  EvalConfig config;
  config.sampled_episodes = 2;
  EnvConfig env;
  env.max_steps = 200;
  const EvalResult plain = evaluate(wall, policy, env, config);
  EXPECT_EQ(plain.episodes[0].metrics.outcome, Outcome::kCollision);
  EXPECT_EQ(plain.episodes[0].metrics.shield_steps, 0);
  config.shield.enabled = true;
  const EvalResult shielded = evaluate(wall, policy, env, config);
  EXPECT_EQ(shielded.episodes[0].metrics.outcome, Outcome::kTimeout);
  EXPECT_GT(shielded.episodes[0].metrics.shield_steps, 100);
  EXPECT_GT(shielded.fixed.shield_fraction.mean, 0.5);
  // The episodes' seeds and starts are those of the unshielded run.
  for (std::size_t k = 0; k < plain.episodes.size(); ++k) {
    EXPECT_EQ(plain.episodes[k].seed, shielded.episodes[k].seed);
    EXPECT_DOUBLE_EQ(plain.episodes[k].start.x, shielded.episodes[k].start.x);
  }
  const auto j = nlohmann::json::parse(eval_result_to_json(shielded));
  EXPECT_TRUE(j["config"]["shield"]["enabled"].get<bool>());
  EXPECT_EQ(j["config"]["shield"]["steer_samples"].get<int>(), config.shield.steer_samples);
  EXPECT_GT(j["episodes"][0]["metrics"]["shield_steps"].get<int>(), 100);
  EXPECT_GT(j["summary"]["fixed"]["shield_fraction"]["mean"].get<double>(), 0.5);
  EXPECT_EQ(j["episodes"][0]["metrics"]["shield_recoveries"].get<int>(), 0);
  // With recovery the held robot is turned away from the wall: recoveries are counted, recorded,
  // and the robot still never collides.
  EvalConfig recovering = config;
  recovering.shield.recovery_after = 10;
  const EvalResult freed = evaluate(wall, policy, env, recovering);
  EXPECT_GT(freed.episodes[0].metrics.shield_recoveries, 0);
  EXPECT_NE(freed.episodes[0].metrics.outcome, Outcome::kCollision);
  const auto jf = nlohmann::json::parse(eval_result_to_json(freed));
  EXPECT_EQ(jf["config"]["shield"]["recovery_after"].get<int>(), 10);
  EXPECT_EQ(jf["episodes"][0]["metrics"]["shield_recoveries"].get<int>(),
            freed.episodes[0].metrics.shield_recoveries);
  // A margin that lets the centre come closer than the collision reading is refused.
  config.shield.margin = 0.01;
  try {
    evaluate(wall, policy, env, config);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shield.margin"), std::string::npos) << e.what();
  }
}

TEST(EvalConfig, BadValuesAreInputErrors) {
  EvalConfig c;
  c.confidence = 1.0;
  EXPECT_THROW(validate_eval_config(c, "f.yaml"), InputError);
  c = EvalConfig{};
  c.fixed_episodes = 0;
  c.sampled_episodes = 0;
  EXPECT_THROW(validate_eval_config(c, "f.yaml"), InputError);
  c = EvalConfig{};
  c.bootstrap_resamples = 0;
  try {
    validate_eval_config(c, "f.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bootstrap_resamples"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("f.yaml"), std::string::npos);
  }
  // The narrow steps of a plan descend below its clearance, none negative.
  for (const std::vector<double>& narrow :
       {std::vector<double>{0.11}, {0.1}, {std::nan("")}, {0.035, 0.05}, {0.05, -0.01}}) {
    c = EvalConfig{};
    c.plan_narrow_clearance = narrow;
    try {
      validate_eval_config(c, "f.yaml");
      FAIL() << narrow.front();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("plan_narrow_clearance"), std::string::npos);
    }
  }
  c = EvalConfig{};
  c.plan_narrow_clearance = {0.05, 0.035};
  validate_eval_config(c, "f.yaml");
  for (const double margin : {2.0, std::nan("")}) {
    c = EvalConfig{};
    c.plan_sight_narrow_margin = margin;
    try {
      validate_eval_config(c, "f.yaml");
      FAIL() << margin;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("plan_sight_narrow_margin"), std::string::npos);
    }
  }
}

TEST(EvalConfig, YamlRoundTrip) {
  EvalConfig c;
  c.sampled_episodes = 7;
  c.seed = 42;
  const EvalConfig back = config_from_yaml_text<EvalConfig>(config_to_yaml(c), "rt");
  EXPECT_EQ(back.sampled_episodes, 7);
  EXPECT_EQ(back.seed, 42);
  EXPECT_THROW(config_from_yaml_text<EvalConfig>("episodes: 3\n", "typo.yaml"), InputError);
}

}  // namespace
}  // namespace sacnav
