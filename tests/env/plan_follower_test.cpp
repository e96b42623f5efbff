#include "sacnav/env/plan_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sacnav/env/nav_env.hpp"

namespace sacnav {
namespace {

TEST(PlanFollower, SubgoalIsLookaheadAlongThePath) {
  PlanFollower f;
  f.set_plan({{0, 0}, {2, 0}, {2, 2}});
  EXPECT_DOUBLE_EQ(f.length(), 4.0);
  Vec2 g = f.subgoal({0.5, 0.1}, 1.0);
  EXPECT_NEAR(g.x, 1.5, 1e-12);
  EXPECT_NEAR(g.y, 0.0, 1e-12);
  g = f.subgoal({1.9, 0.0}, 1.0);  // around the corner
  EXPECT_NEAR(g.x, 2.0, 1e-12);
  EXPECT_NEAR(g.y, 0.9, 1e-12);
  g = f.subgoal({2.0, 1.8}, 1.0);  // the end is closer than the lookahead
  EXPECT_NEAR(g.y, 2.0, 1e-12);
}

TEST(PlanFollower, ProgressNeverGoesBackAndDoesNotShortCutAU) {
  // A U: out along y = 0, back along y = 0.4. Near the start, the return leg is 0.4 m away.
  PlanFollower f;
  f.set_plan({{0, 0}, {3, 0}, {3, 0.4}, {0, 0.4}});
  f.subgoal({0.2, 0.0}, 0.5);
  EXPECT_NEAR(f.progress(), 0.2, 1e-12);
  // Standing nearer the return leg does not jump to it (beyond the 2 m window).
  f.subgoal({0.2, 0.35}, 0.5);
  EXPECT_LT(f.progress(), 1.0);
  // Moving backwards keeps the progress made.
  f.subgoal({1.5, 0.0}, 0.5);
  const double made = f.progress();
  f.subgoal({0.5, 0.0}, 0.5);
  EXPECT_DOUBLE_EQ(f.progress(), made);
}

TEST(PlanFollower, SinglePointAndRepeatedPoints) {
  PlanFollower f;
  f.set_plan({{1, 1}});
  EXPECT_EQ(f.subgoal({0, 0}, 1.0).x, 1.0);
  f.set_plan({{0, 0}, {0, 0}, {1, 0}, {1, 0}});
  EXPECT_EQ(f.points().size(), 2u);
  EXPECT_NEAR(f.subgoal({0, 0}, 0.5).x, 0.5, 1e-12);
  f.clear();
  EXPECT_FALSE(f.active());
}

TEST(NavEnvPlan, ObservationSeesTheSubgoalEpisodeEndsAtTheGoal) {
  auto scenario = std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\nstart: {x: -1.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 1.0, y: 0.0}\nobstacles: []\n",
      "t.yaml"));
  NavEnv env(scenario, EnvConfig{});
  env.reset(0);
  // A detour plan: up, across, down.
  env.set_global_plan({{-1, 0}, {-1, 1}, {1, 1}, {1, 0}}, 0.5);
  EXPECT_NEAR(env.observation().goal_distance, 0.5, 1e-12);
  EXPECT_NEAR(env.observation().goal_angle, kPi / 2, 1e-12);
  EXPECT_NEAR(env.goal_distance(), 2.0, 1e-12);
  // The real goal still ends the episode; reset clears the plan.
  env.reset(0);
  EXPECT_FALSE(env.plan().active());
  EXPECT_NEAR(env.observation().goal_distance, 2.0, 1e-12);
}

TEST(NavEnvPlan, SpeedScaledLookaheadAimsNearWhenSlow) {
  auto scenario = std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\nstart: {x: -1.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 1.0, y: 0.0}\nobstacles: []\n",
      "t.yaml"));
  NavEnv env(scenario, EnvConfig{});
  env.reset(0);
  // At rest: the minimum lookahead, 0.3 m up the first leg.
  env.set_global_plan({{-1, 0}, {-1, 1.5}, {1, 1.5}, {1, 0}}, 1.0, 0.3);
  EXPECT_NEAR(env.observation().goal_distance, 0.3, 1e-9);
  env.step({0.0, 0.0});  // standing: still the minimum
  EXPECT_NEAR(env.observation().goal_distance, 0.3, 1e-9);
  const double v_max = scenario->robot.v_max;
  env.step({2.0, 0.0});  // turning in place: v = 0
  EXPECT_NEAR(env.observation().goal_distance, 0.3, 1e-9);
  // At full speed the whole lookahead.
  env.step({0.0, v_max});
  EXPECT_GT(env.observation().goal_distance, 0.9);
  // Half speed: half the lookahead, never below the minimum.
  env.step({0.0, 0.5 * v_max});
  EXPECT_NEAR(env.observation().goal_distance, 0.5, 0.05);
}

}  // namespace
}  // namespace sacnav
