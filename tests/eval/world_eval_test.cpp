#include "sacnav/eval/world_eval.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

std::shared_ptr<const Scenario> world(const std::string& name, const std::string& obstacles) {
  return std::make_shared<const Scenario>(
      parse_scenario("name: " + name +
                         "\narena: {width: 4.0, height: 4.0}\n"
                         "start: {x: -1.0, y: 0.0, yaw: 0.0}\ngoal: {x: 1.0, y: 0.0}\n"
                         "obstacles: " +
                         obstacles + "\n",
                     "world_eval_test/" + name + ".yaml"));
}

/// Steers at the goal with a proportional law (reaches any goal in an empty arena); counts beams.
class GoalSeeker : public Policy {
 public:
  Action act(const Observation& obs) override {
    beams_seen = static_cast<int>(obs.ranges.size());
    return {2.0 * obs.goal_angle, std::abs(obs.goal_angle) < 0.5 ? 0.3 : 0.0};
  }
  std::string name() const override { return "seeker"; }
  int beams_seen{0};
};

/// A policy trained with a 5-beam, 120-degree sensor.
class FiveBeamSeeker : public GoalSeeker {
 public:
  Action act(const Observation& obs) override {
    if (obs.ranges.size() != 5) throw InputError("sensor mismatch");
    return GoalSeeker::act(obs);
  }
  bool required_lidar(LidarConfig& lidar) const override {
    lidar.beams = 5;
    lidar.angle_min_deg = -60.0;
    lidar.angle_max_deg = 60.0;
    return true;
  }
};

EvalConfig small_config() {
  EvalConfig config;
  config.fixed_episodes = 1;
  config.sampled_episodes = 3;
  config.bootstrap_resamples = 200;
  config.record_trajectories = false;
  return config;
}

TEST(WorldFamily, IsTheNameUpToTheFirstDash) {
  EXPECT_EQ(world_family("cellular-000123"), "cellular");
  EXPECT_EQ(world_family("rooms-2-b"), "rooms");
  EXPECT_EQ(world_family("u_shape"), "u_shape");
  EXPECT_EQ(world_family(""), "");
}

TEST(EvaluateWorlds, RowsEqualOneWorldEvaluationsAndAggregatesPoolEpisodes) {
  const std::vector<std::shared_ptr<const Scenario>> worlds = {
      world("clutter-001", "[{circle: {x: 0.0, y: 1.0, radius: 0.2}}]"), world("clutter-002", "[]"),
      world("open", "[{circle: {x: 0.0, y: -1.2, radius: 0.3}}]")};
  GoalSeeker policy;
  const EvalConfig config = small_config();
  const WorldsResult r = evaluate_worlds(worlds, policy, EnvConfig{}, config);
  ASSERT_EQ(r.worlds.size(), 3u);
  EXPECT_EQ(r.policy, "seeker");
  EXPECT_FALSE(r.policy_sensor);
  EXPECT_EQ(r.world_families, (std::vector<std::string>{"clutter", "clutter", "open"}));
  // Each row is exactly the one-world evaluation (same seed).
  const EvalResult alone = evaluate(worlds[1], policy, EnvConfig{}, config);
  EXPECT_EQ(eval_result_to_json(r.worlds[1]), eval_result_to_json(alone));
  // Families sorted by name, pooled over their worlds; the aggregate over all 12 episodes.
  ASSERT_EQ(r.families.size(), 2u);
  EXPECT_EQ(r.families[0].name, "clutter");
  EXPECT_EQ(r.families[0].worlds, 2);
  EXPECT_EQ(r.families[0].all.episodes, 8);
  EXPECT_EQ(r.families[0].fixed.episodes, 2);
  EXPECT_EQ(r.families[1].name, "open");
  EXPECT_EQ(r.aggregate.name, "all");
  EXPECT_EQ(r.aggregate.worlds, 3);
  EXPECT_EQ(r.aggregate.all.episodes, 12);
  int goals = 0;
  double spl = 0.0;
  for (const EvalResult& w : r.worlds) {
    goals += w.all.success.successes;
    for (const EpisodeRecord& e : w.episodes) spl += e.metrics.spl;
  }
  EXPECT_EQ(r.aggregate.all.success.successes, goals);
  EXPECT_NEAR(r.aggregate.all.spl.mean, spl / 12.0, 1e-12);
  EXPECT_LE(r.aggregate.all.spl.ci_low, r.aggregate.all.spl.mean);
  EXPECT_GE(r.aggregate.all.spl.ci_high, r.aggregate.all.spl.mean);
}

TEST(EvaluateWorlds, PolicySensorReplacesEveryWorldsLidar) {
  const std::vector<std::shared_ptr<const Scenario>> worlds = {world("a", "[]"), world("b", "[]")};
  FiveBeamSeeker policy;
  const WorldsResult r = evaluate_worlds(worlds, policy, EnvConfig{}, small_config());
  EXPECT_TRUE(r.policy_sensor);
  EXPECT_EQ(r.sensor.beams, 5);
  EXPECT_EQ(policy.beams_seen, 5);
  EXPECT_EQ(worlds[0]->lidar.beams, 10);  // the caller's scenarios are left alone
  const auto j = nlohmann::json::parse(worlds_result_to_json(r));
  EXPECT_EQ(j["sensor"]["source"], "policy");
  EXPECT_EQ(j["sensor"]["lidar"]["beams"], 5);
}

TEST(EvaluateWorlds, FactoryMakesAPolicyPerWorld) {
  const std::vector<std::shared_ptr<const Scenario>> worlds = {world("a", "[]"), world("b", "[]")};
  std::vector<std::string> made_for;
  const PolicyFactory make = [&](const Scenario& w) {
    made_for.push_back(w.name);
    return std::make_unique<GoalSeeker>();
  };
  const WorldsResult r = evaluate_worlds(worlds, make, EnvConfig{}, small_config());
  EXPECT_EQ(made_for, (std::vector<std::string>{"a", "b"}));
  EXPECT_DOUBLE_EQ(r.aggregate.all.success.rate, 1.0);
}

TEST(EvaluateWorlds, JsonHoldsWorldsFamiliesAndAggregate) {
  const std::vector<std::shared_ptr<const Scenario>> worlds = {world("rooms-1", "[]"),
                                                               world("rooms-2", "[]")};
  GoalSeeker policy;
  const WorldsResult r = evaluate_worlds(worlds, policy, EnvConfig{}, small_config());
  const std::string text = worlds_result_to_json(r);
  EXPECT_EQ(text, worlds_result_to_json(evaluate_worlds(worlds, policy, EnvConfig{},
                                                        small_config())));  // deterministic
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["format"], "sacnav-eval-worlds-1");
  ASSERT_EQ(j["worlds"].size(), 2u);
  EXPECT_EQ(j["worlds"][1]["name"], "rooms-2");
  EXPECT_EQ(j["worlds"][1]["source"], "world_eval_test/rooms-2.yaml");
  EXPECT_EQ(j["worlds"][1]["family"], "rooms");
  EXPECT_EQ(j["worlds"][1]["episodes"].size(), 4u);
  EXPECT_FALSE(j["worlds"][1]["episodes"][0].contains("trajectory"));
  EXPECT_EQ(j["families"].size(), 1u);
  EXPECT_EQ(j["families"][0]["worlds"], 2);
  EXPECT_EQ(j["aggregate"]["summary"]["all"]["episodes"], 8);
  EXPECT_TRUE(j["aggregate"]["summary"]["all"]["spl"].contains("ci_low"));
  EXPECT_EQ(j["sensor"]["source"], "scenario");
}

TEST(EvaluateWorlds, NoWorldIsAnInputError) {
  GoalSeeker policy;
  EXPECT_THROW(evaluate_worlds({}, policy, EnvConfig{}, small_config()), InputError);
}

}  // namespace
}  // namespace sacnav
