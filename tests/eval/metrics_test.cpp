#include "sacnav/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sacnav {
namespace {

Scenario arena_scenario(const std::string& obstacles) {
  return parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\n"
      "start: {x: -1.0, y: 0.0, yaw: 0.0}\ngoal: {x: 1.0, y: 0.0}\n"
      "obstacles: " +
          obstacles + "\n",
      "metrics_test");
}

TEST(PathLength, StraightSegmentsSumTheirChords) {
  EXPECT_DOUBLE_EQ(trajectory_path_length({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}}), 2.0);
  EXPECT_DOUBLE_EQ(trajectory_path_length({{0, 0, 0}}), 0.0);
}

TEST(PathLength, QuarterCircleIsArcExact) {
  // Poses on a unit circle with the tangent heading: the chords alone would be too short.
  std::vector<Pose2> poses;
  const int n = 5;
  for (int k = 0; k <= n; ++k) {
    const double a = 0.5 * kPi * k / n;
    poses.push_back({std::sin(a), 1.0 - std::cos(a), a});
  }
  EXPECT_NEAR(trajectory_path_length(poses), 0.5 * kPi, 1e-12);
}

TEST(PathLength, TurningInPlaceAddsNothing) {
  EXPECT_DOUBLE_EQ(trajectory_path_length({{0, 0, 0}, {0, 0, 0.2}, {0, 0, 0.4}}), 0.0);
}

TEST(Smoothness, DifferencesAndJerkOfKnownCommands) {
  const std::vector<Action> actions{{0.0, 0.1}, {1.0, 0.2}, {-1.0, 0.4}};
  const Smoothness s = action_smoothness(actions, 0.1);
  EXPECT_NEAR(s.mean_abs_delta_v, 0.15, 1e-12);
  EXPECT_NEAR(s.mean_abs_delta_omega, 1.5, 1e-12);
  EXPECT_NEAR(s.mean_abs_linear_jerk, 10.0, 1e-9);    // |0.4 - 0.4 + 0.1| / 0.01
  EXPECT_NEAR(s.mean_abs_angular_jerk, 300.0, 1e-9);  // |-1 - 2 + 0| / 0.01
}

TEST(Smoothness, UndefinedForTooFewSteps) {
  const Smoothness one = action_smoothness({{0.5, 0.1}}, 0.1);
  EXPECT_TRUE(std::isnan(one.mean_abs_delta_v));
  EXPECT_TRUE(std::isnan(one.mean_abs_linear_jerk));
  const Smoothness two = action_smoothness({{0.5, 0.1}, {0.5, 0.3}}, 0.1);
  EXPECT_NEAR(two.mean_abs_delta_v, 0.2, 1e-12);
  EXPECT_TRUE(std::isnan(two.mean_abs_angular_jerk));
}

TEST(MinClearance, SubstepsCatchTheClosestPointBetweenPoses) {
  const Scenario scenario = arena_scenario("[{circle: {x: 0.0, y: 1.0, radius: 0.2}}]");
  Trajectory t;
  t.poses = {{-1.0, 0.5, 0.0}, {1.0, 0.5, 0.0}};
  t.times = {0.0, 0.1};
  t.actions = {{0.0, 0.3}};
  const double r = 0.105;
  // Ends only: nearest is the circle, sqrt(1 + 0.25) - 0.2 from each end.
  EXPECT_NEAR(trajectory_min_clearance(scenario, t, r, 1), std::sqrt(1.25) - 0.2 - r, 1e-9);
  // The midpoint (0, 0.5) passes 0.3 from the circle's surface.
  EXPECT_NEAR(trajectory_min_clearance(scenario, t, r, 2), 0.3 - r, 1e-9);
}

TEST(MinClearance, WallsCountAndOverlapIsNegative) {
  const Scenario scenario = arena_scenario("[]");
  Trajectory t;
  t.poses = {{0.0, 0.0, 0.0}, {1.5, 0.0, 0.0}, {1.95, 0.0, 0.0}};
  t.times = {0.0, 0.1, 0.2};
  t.actions = {{0.0, 0.3}, {0.0, 0.3}};
  EXPECT_NEAR(trajectory_min_clearance(scenario, t, 0.105, 4), 0.05 - 0.105, 1e-9);
}

TEST(BarnScore, FollowsTheChallengeDefinition) {
  EXPECT_DOUBLE_EQ(barn_score(true, 10.0, 15.0), 0.5);  // faster than 2 OT is clipped
  EXPECT_DOUBLE_EQ(barn_score(true, 10.0, 50.0), 0.2);
  EXPECT_DOUBLE_EQ(barn_score(true, 10.0, 100.0), 0.125);  // slower than 8 OT is clipped
  EXPECT_DOUBLE_EQ(barn_score(false, 10.0, 20.0), 0.0);
  EXPECT_DOUBLE_EQ(barn_score(true, 0.0, 20.0), 0.0);
  EXPECT_DOUBLE_EQ(barn_score(true, std::nan(""), 20.0), 0.0);
}

TEST(Spl, FollowsAndersonEtAl) {
  EXPECT_DOUBLE_EQ(success_weighted_path_length(true, 2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(success_weighted_path_length(true, 2.0, 4.0), 0.5);
  EXPECT_DOUBLE_EQ(success_weighted_path_length(true, 3.0, 2.0), 1.0);  // shorter than L*: 1
  EXPECT_DOUBLE_EQ(success_weighted_path_length(false, 2.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(success_weighted_path_length(true, std::nan(""), 2.0), 0.0);
  EXPECT_DOUBLE_EQ(success_weighted_path_length(true, 0.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(success_weighted_path_length(true, 0.0, 0.5), 0.0);
}

Trajectory straight_run(int steps, double v, double dt, Outcome outcome) {
  Trajectory t;
  t.goal = {1.0, 0.0};
  t.outcome = outcome;
  t.poses.push_back({-1.0, 0.0, 0.0});
  t.times.push_back(0.0);
  for (int k = 1; k <= steps; ++k) {
    t.actions.push_back({0.0, v});
    t.poses.push_back({-1.0 + k * v * dt, 0.0, 0.0});
    t.times.push_back(k * dt);
  }
  return t;
}

TEST(EpisodeMetrics, StraightRunToTheGoalRegion) {
  const Scenario scenario = arena_scenario("[]");
  MetricsReference ref;
  ref.shortest_path_length = 2.0;
  ref.goal_tolerance = 0.2;
  ref.v_max = 0.34;
  // 6 steps of 0.3 m end at x = 0.8, exactly the edge of the goal region.
  const EpisodeMetrics m =
      compute_episode_metrics(scenario, straight_run(6, 3.0, 0.1, Outcome::kGoal), ref, 0.1);
  EXPECT_EQ(m.steps, 6);
  EXPECT_NEAR(m.path_length, 1.8, 1e-12);
  EXPECT_NEAR(m.duration, 0.6, 1e-12);
  EXPECT_NEAR(m.reference_length, 1.8, 1e-12);
  EXPECT_NEAR(m.path_length_ratio, 1.0, 1e-12);
  EXPECT_NEAR(m.optimal_time, 1.8 / 0.34, 1e-12);
  EXPECT_DOUBLE_EQ(m.barn_score, 0.5);
  EXPECT_NEAR(m.spl, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.mean_abs_delta_v, 0.0);
  EXPECT_NEAR(m.min_clearance, 1.0 - 0.105, 1e-9);  // the left wall, at the start
}

TEST(EpisodeMetrics, FailuresHaveNoRatioAndZeroScore) {
  const Scenario scenario = arena_scenario("[]");
  MetricsReference ref;
  ref.shortest_path_length = 2.0;
  const EpisodeMetrics m =
      compute_episode_metrics(scenario, straight_run(3, 0.1, 0.1, Outcome::kTimeout), ref, 0.1);
  EXPECT_EQ(m.outcome, Outcome::kTimeout);
  EXPECT_TRUE(std::isnan(m.path_length_ratio));
  EXPECT_DOUBLE_EQ(m.barn_score, 0.0);
  EXPECT_DOUBLE_EQ(m.spl, 0.0);
  EXPECT_NEAR(m.path_length, 0.03, 1e-12);
}

TEST(EpisodeMetrics, UnreachableGoalHasNoReference) {
  const Scenario scenario = arena_scenario("[]");
  MetricsReference ref;
  ref.shortest_path_length = std::numeric_limits<double>::infinity();
  const EpisodeMetrics m =
      compute_episode_metrics(scenario, straight_run(6, 3.0, 0.1, Outcome::kGoal), ref, 0.1);
  EXPECT_TRUE(std::isnan(m.reference_length));
  EXPECT_TRUE(std::isnan(m.path_length_ratio));
  EXPECT_DOUBLE_EQ(m.barn_score, 0.0);
}

}  // namespace
}  // namespace sacnav
