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

/// A 4 x 4 m arena without obstacles, start (-1, 0) facing +x, goal (1, 0).
std::shared_ptr<const Scenario> open_scene() {
  return std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\nstart: {x: -1.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 1.0, y: 0.0}\nobstacles: []\n",
      "t.yaml"));
}

TEST(NavEnvPlan, ObservationSeesTheSubgoalEpisodeEndsAtTheGoal) {
  const auto scenario = open_scene();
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
  const auto scenario = open_scene();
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

TEST(ProgressWatch, StallsAfterStuckStepsWithoutFiveCentimetresAndPointsAhead) {
  ProgressWatch watch;
  Vec2 ahead;
  EXPECT_FALSE(watch.stalled({0, 0}, 3, ahead));  // no plan
  watch.set_plan({{0, 0}, {1, 0}, {2, 0}});
  EXPECT_FALSE(watch.stalled({0.0, 0.0}, 3, ahead));   // the first call sets the best
  EXPECT_FALSE(watch.stalled({0.04, 0.0}, 3, ahead));  // 4 cm: not progress
  EXPECT_FALSE(watch.stalled({0.04, 0.0}, 3, ahead));
  EXPECT_TRUE(watch.stalled({0.04, 0.0}, 3, ahead));  // the third call without progress
  EXPECT_NEAR(ahead.x, 1.0, 1e-12);  // nearest point (0, 0), 0.3 m along: the next plan point
  EXPECT_FALSE(watch.stalled({0.04, 0.0}, 3, ahead));  // the count restarts
  EXPECT_FALSE(watch.stalled({1.0, 0.0}, 3, ahead));   // progress resets it
  EXPECT_FALSE(watch.stalled({1.0, 0.0}, 3, ahead));
  EXPECT_FALSE(watch.stalled({1.0, 0.0}, 0, ahead));  // 0 steps: off
  watch.clear();
  EXPECT_FALSE(watch.stalled({1.0, 0.0}, 1, ahead));
  // A long straight plan: from its two ends alone a robot halfway along seems to gain nothing;
  // with points every 5 cm it does, and the point ahead is 0.3 m along the line.
  watch.set_plan({{0, 0}, {4, 0}});
  EXPECT_FALSE(watch.stalled({0.0, 0.0}, 2, ahead));
  EXPECT_FALSE(watch.stalled({1.0, 0.0}, 2, ahead));
  EXPECT_TRUE(watch.stalled({1.5, 0.0}, 2, ahead));  // nearest point still the start
  watch.set_plan({{0, 0}, {4, 0}}, 0.05);
  EXPECT_FALSE(watch.stalled({0.0, 0.0}, 2, ahead));
  EXPECT_FALSE(watch.stalled({1.0, 0.0}, 2, ahead));
  EXPECT_FALSE(watch.stalled({1.5, 0.0}, 2, ahead));
  EXPECT_FALSE(watch.stalled({1.5, 0.0}, 2, ahead));
  EXPECT_TRUE(watch.stalled({1.5, 0.0}, 2, ahead));
  EXPECT_NEAR(ahead.x, 1.8, 0.05 + 1e-9);  // the first point at least 0.3 m along
}

// The known-map progress watch: a robot that stands still asks for a new plan every stuck_steps
// steps, from where it stands with the plan point 0.3 m ahead; the sub-goal follows the plan it
// gets, and reset() turns the watch off.
TEST(NavEnvPlan, WatchedPlanIsReplacedWhenTheRobotMakesNoProgress) {
  const auto scenario = open_scene();
  NavEnv env(scenario, EnvConfig{});
  env.reset(0);
  env.set_global_plan({{-1, 0}, {-0.5, 0}, {1, 0}}, 0.5);
  int calls = 0;
  Vec2 asked_robot, asked_ahead;
  env.watch_global_plan(5, [&](Vec2 robot, Vec2 ahead, std::vector<Vec2>& path) {
    ++calls;
    asked_robot = robot;
    asked_ahead = ahead;
    path = {robot, {robot.x, 1.0}, {1.0, 1.0}, {1.0, 0.0}};  // a detour up
    return true;
  });
  for (int k = 0; k < 5; ++k) env.step({0.0, 0.0});  // the first step sets the best, 4 more
  EXPECT_EQ(calls, 0);
  EXPECT_NEAR(env.observation().goal_angle, 0.0, 1e-9);  // still along the first plan
  env.step({0.0, 0.0});
  ASSERT_EQ(calls, 1);
  EXPECT_EQ(env.replans(), 1);
  EXPECT_NEAR(asked_robot.x, -1.0, 1e-12);
  EXPECT_NEAR(asked_ahead.x, -0.7, 1e-9);                    // 0.3 m along the plan
  EXPECT_NEAR(env.observation().goal_angle, kPi / 2, 1e-9);  // now up the detour
  for (int k = 0; k < 6; ++k) env.step({0.0, 0.0});
  EXPECT_EQ(calls, 2);  // the new plan is watched in turn
  env.reset(0);
  EXPECT_EQ(env.replans(), 0);
  env.set_global_plan({{-1, 0}, {1, 0}}, 0.5);
  for (int k = 0; k < 10; ++k) env.step({0.0, 0.0});
  EXPECT_EQ(calls, 2);  // not watched without watch_global_plan
}

TEST(LineClearOfPoints, BlocksWithinTheClearanceAndAllowsAwayFromANearPoint) {
  const double x[] = {1.0};
  const double y[] = {0.1};
  // A point 0.1 m off a line from (0, 0) to (2, 0): blocked at clearance 0.2, clear at 0.05.
  EXPECT_FALSE(line_clear_of_points({0, 0}, {2, 0}, x, y, 1, 0.2));
  EXPECT_TRUE(line_clear_of_points({0, 0}, {2, 0}, x, y, 1, 0.05));
  // Beyond the end of the segment it does not count.
  EXPECT_TRUE(line_clear_of_points({0, 0}, {0.5, 0}, x, y, 1, 0.2));
  // The robot is already 0.1 m from the point: moving away is clear, moving past it is not.
  EXPECT_TRUE(line_clear_of_points({1.0, 0.0}, {1.0, -1.0}, x, y, 1, 0.2));
  EXPECT_FALSE(line_clear_of_points({1.0, 0.0}, {2.0, 0.05}, x, y, 1, 0.2));
  EXPECT_TRUE(line_clear_of_points({0, 0}, {2, 0}, x, y, 0, 0.2));  // no points: clear
}

TEST(PlanFollower, VisibleSubgoalPullsBackToWhatCanBeReachedStraight) {
  PlanFollower f;
  f.set_plan({{0, 0}, {2, 0}, {2, 2}});
  // Everything past the corner is hidden: the sub-goal stops at the corner.
  const auto before_corner = [](Vec2 q) { return q.y < 1e-9; };
  Vec2 g = f.visible_subgoal({1.5, 0.0}, 1.0, before_corner);
  EXPECT_NEAR(g.x, 2.0, 1e-9);
  EXPECT_NEAR(g.y, 0.0, 1e-9);
  EXPECT_NEAR(f.progress(), 1.5, 1e-12);  // the projection is subgoal()'s
  // All visible: the plain lookahead point.
  g = f.visible_subgoal({1.5, 0.0}, 1.0, [](Vec2) { return true; });
  EXPECT_NEAR(g.y, 0.5, 1e-9);
  // Nothing visible: the plain lookahead point too (the policy still has a goal).
  g = f.visible_subgoal({1.5, 0.0}, 1.0, [](Vec2) { return false; });
  EXPECT_NEAR(g.y, 0.5, 1e-9);
}

TEST(PlanFollower, SubgoalInSightInsideAPassageNarrowerThanTheMarginKeepsTheNarrowOne) {
  // A plan through a passage 0.30 m wide (walls of points at y = +-0.15 for x in [0.5, 0.8]) that
  // turns left 0.2 m past it. Inside it no straight line keeps 0.155 m from the walls (radius
  // 0.105 + margin 0.05), so the sub-goal was the plain lookahead point past the turn, into the
  // wall; with a narrow margin of 0.025 m (0.13 m) it is the farthest point along the passage.
  std::vector<double> x, y;
  for (double px = 0.5; px <= 0.8 + 1e-9; px += 0.01) {
    for (const double py : {-0.15, 0.15}) x.push_back(px), y.push_back(py);
  }
  const int n = static_cast<int>(x.size());
  // Clearances centre to point: the radius 0.105 + the margins.
  const auto aim = [&](double clearance, double narrow) {
    PlanFollower f;
    f.set_plan({{0, 0}, {1, 0}, {1, 2}});
    return f.subgoal_in_sight({0.55, 0.0}, 1.0, x.data(), y.data(), n, 0.105,
                              {clearance - 0.105, narrow < 0.0 ? -1.0 : narrow - 0.105});
  };
  const Vec2 wide = aim(0.155, -1.0);
  EXPECT_NEAR(wide.x, 1.0, 1e-9);
  EXPECT_NEAR(wide.y, 0.55, 1e-9);  // the lookahead point: the line to it cuts the wall
  EXPECT_FALSE(line_clear_of_points({0.55, 0.0}, wide, x.data(), y.data(), n, 0.13));
  EXPECT_NEAR(aim(0.155, 0.155).y, 0.55, 1e-9);  // a narrow margin not below: no second try
  const Vec2 narrow = aim(0.155, 0.13);
  EXPECT_GT(narrow.x, 0.95);
  EXPECT_LT(narrow.y, 0.1);
  EXPECT_TRUE(line_clear_of_points({0.55, 0.0}, narrow, x.data(), y.data(), n, 0.13));
  // Where a line keeps the wide margin (before the passage) the narrow one is not used.
  PlanFollower f;
  f.set_plan({{0, 0}, {1, 0}, {1, 2}});
  const Vec2 before =
      f.subgoal_in_sight({0.0, 0.0}, 1.0, x.data(), y.data(), n, 0.105, {0.05, 0.025});
  EXPECT_LT(before.x, 0.5);  // stops at the mouth
}

TEST(NavEnvPlan, LineOfSightSubgoalDoesNotAimThroughTheCorner) {
  // A wall corner the plan turns around: from (-1, 0) right to (0.5, 0), then up to (0.5, 1.5).
  // The box fills x < 0.3, y > 0.25: the line to the point 1.5 m ahead cuts through it.
  auto scenario = std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\nstart: {x: -0.2, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 0.5, y: 1.5}\nobstacles: [{box: {x: -0.6, y: 1.0, width: 1.8, height: 1.5}}]\n",
      "t.yaml"));
  const std::vector<Vec2> plan{{-1, 0}, {0.5, 0}, {0.5, 1.5}};
  const auto crosses_box = [](Vec2 a, Vec2 b) {
    for (double t = 0.0; t <= 1.0; t += 0.01) {
      const Vec2 q = a + (b - a) * t;
      if (q.x < 0.3 && q.y > 0.25) return true;
    }
    return false;
  };
  const auto target = [](const NavEnv& env) {
    const Pose2 p = env.state().pose;
    const double a = p.yaw + env.observation().goal_angle;
    return Vec2{p.x + env.observation().goal_distance * std::cos(a),
                p.y + env.observation().goal_distance * std::sin(a)};
  };
  NavEnv env(scenario, EnvConfig{});
  env.reset(0);
  env.set_global_plan(plan, 1.5);
  const Vec2 start{-0.2, 0.0};
  EXPECT_TRUE(crosses_box(start, target(env)));  // off: through the wall
  env.reset(0);
  env.set_global_plan(plan, 1.5, 0.0, {0.02});
  const Vec2 seen = target(env);
  EXPECT_FALSE(crosses_box(start, seen));
  EXPECT_LT(norm(seen - start), 1.0);
  EXPECT_GT(norm(seen - start), 0.6);  // still well ahead: up to the corner and a little past
}

}  // namespace
}  // namespace sacnav
