#include "sacnav/env/distance_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sacnav/eval/shortest_path.hpp"

namespace sacnav {
namespace {

Scenario scene(const std::string& obstacles, double width = 4.0, double height = 4.0) {
  return parse_scenario("name: t\narena: {width: " + std::to_string(width) +
                            ", height: " + std::to_string(height) + "}\n" +
                            "start: {x: -1.0, y: 0.0, yaw: 0.0}\ngoal: {x: 1.0, y: 0.0}\n" +
                            "obstacles: " + obstacles + "\n",
                        "distance_field_test");
}

Scenario paper(const std::string& name) {
  return load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml");
}

/// Points of `path` every `spacing` metres of arc length (the first and the last included).
std::vector<Vec2> resample(const std::vector<Vec2>& path, double spacing) {
  std::vector<Vec2> out{path.front()};
  double carried = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 a = path[k - 1];
    const Vec2 b = path[k];
    const double length = norm(b - a);
    double s = spacing - carried;
    while (s <= length) {
      out.push_back(a + (s / length) * (b - a));
      s += spacing;
    }
    carried = length - (s - spacing);
  }
  out.push_back(path.back());
  return out;
}

TEST(GeodesicField, EqualsEuclideanInAnEmptyArena) {
  const Scenario s = scene("[]");
  GeodesicField field(s, 0.105);
  for (const Vec2 goal : {Vec2{1.0, 0.0}, Vec2{0.33, -0.71}, Vec2{-1.5, 1.5}}) {
    field.set_goal(goal);
    double worst = 0.0;
    for (double x = -1.85; x <= 1.85; x += 0.037) {
      for (double y = -1.85; y <= 1.85; y += 0.041) {
        const double error = field.distance({x, y}) - norm(Vec2{x, y} - goal);
        worst = std::max(worst, std::abs(error));
      }
    }
    // The documented bound for open space (docs/METRICS.md): 2.5 cm at the 5 cm grid.
    EXPECT_LT(worst, 0.025) << "goal " << goal.x << ", " << goal.y;
  }
  EXPECT_NEAR(field.distance({-1.5, 1.5}), 0.0, 1e-9);
}

TEST(GeodesicField, MatchesTheExactShortestPathOnUShape) {
  const Scenario s = paper("u_shape");
  const GeodesicField field(s, s.robot.radius);
  const ShortestPathGraph graph(s, s.robot.radius);
  // Points with 5 cm of room beyond the robot radius, where every grid node nearby is free.
  int compared = 0;
  double worst = 0.0;
  double lowest = 0.0;
  double total = 0.0;
  for (double x = -1.8; x <= 1.8; x += 0.1) {
    for (double y = -1.8; y <= 1.8; y += 0.1) {
      const Vec2 p{x, y};
      if (disc_in_collision(s, p, s.robot.radius + 0.05, 0.0)) continue;
      const ShortestPath exact = graph.find(p, s.goal);
      ASSERT_TRUE(exact.found);
      ASSERT_TRUE(field.reachable(p));
      const double error = field.distance(p) - exact.length;
      worst = std::max(worst, std::abs(error));
      lowest = std::min(lowest, error);
      total += std::abs(error);
      ++compared;
    }
  }
  ASSERT_GT(compared, 800);
  // Bounds documented in docs/METRICS.md for the paper scenes at the 5 cm grid: the grid's paths
  // wrap around corners a little wide (the error grows near corners, like one cell per corner),
  // and the field hardly ever undershoots.
  EXPECT_LT(worst, 0.3);
  EXPECT_LT(total / compared, 0.06);
  EXPECT_GT(lowest, -0.02);
  // The trap itself: from inside the U the way out and around is far longer than the line.
  const Vec2 inside{0.1, 0.0};
  EXPECT_NEAR(field.distance(inside), graph.find(inside, s.goal).length, 0.25);
  EXPECT_GT(field.distance(inside), 2.0 * norm(s.goal - inside));
}

TEST(GeodesicField, DecreasesAlongTheShortestPath) {
  for (const char* name : {"u_shape", "mixed_1", "one_shape"}) {
    const Scenario s = paper(name);
    const GeodesicField field(s, s.robot.radius);
    const ShortestPathGraph graph(s, s.robot.radius);
    const ShortestPath path = graph.find({s.start.x, s.start.y}, s.goal);
    ASSERT_TRUE(path.found) << name;
    const std::vector<Vec2> points = resample(path.points, 0.1);
    for (std::size_t k = 1; k < points.size(); ++k) {
      const double drop = field.distance(points[k - 1]) - field.distance(points[k]);
      const double step = norm(points[k] - points[k - 1]);
      // The path hugs the inflated obstacles, where lookups use the extended values of the
      // blocked nodes next to it: each 10 cm step still loses most of its length.
      EXPECT_GT(drop, 0.5 * step) << name << " point " << k;
      EXPECT_LT(drop, 2.0 * step) << name << " point " << k;
    }
    EXPECT_NEAR(field.distance({s.start.x, s.start.y}), path.length, 0.15) << name;
  }
}

TEST(GeodesicField, FiniteEverywhereInTheArenaAndBeyond) {
  for (const char* name : {"mixed_1", "mixed_2", "u_shape", "lab"}) {
    const Scenario s = paper(name);
    GeodesicField field(s, s.robot.radius);
    for (const Vec2 goal : {s.goal, Vec2{0.0, 0.0}, Vec2{-0.4, 0.0}}) {
      field.set_goal(goal);
      for (double x = -s.half_width() - 0.3; x <= s.half_width() + 0.3; x += 0.013) {
        for (double y = -s.half_height() - 0.3; y <= s.half_height() + 0.3; y += 0.017) {
          const double d = field.distance({x, y});
          ASSERT_TRUE(std::isfinite(d)) << name << " at " << x << ", " << y;
          ASSERT_GE(d, 0.0);
        }
      }
    }
  }
}

TEST(GeodesicField, InsideAnObstacleIsNotReachableAndStillFinite) {
  const Scenario s = paper("u_shape");
  const GeodesicField field(s, s.robot.radius);
  // A robot pressed against the U's back wall from outside (its outer face at x = 0.45, the free
  // region starts at x = 0.555): the value continues from the free nodes beside it.
  const double outside = field.distance({0.6, 0.3});
  for (const double x : {0.54, 0.5}) {
    const double d = field.distance({x, 0.3});
    EXPECT_GT(d, outside) << x;
    EXPECT_LT(d, outside + 0.15) << x;
  }
  // Deep inside the wall: not reachable, still finite.
  EXPECT_FALSE(field.reachable({0.4, 0.3}));
  EXPECT_TRUE(std::isfinite(field.distance({0.4, 0.3})));
  EXPECT_TRUE(std::isnan(field.distance({std::nan(""), 0.0})));
}

TEST(GeodesicField, EnclosedPocketIsUnreachable) {
  // A closed square ring around (-1, 1): the inside is free but cut off from the goal.
  const Scenario s = scene(
      "[{box: {x: -1.0, y: 1.5, width: 1.0, height: 0.1}},"
      " {box: {x: -1.0, y: 0.5, width: 1.0, height: 0.1}},"
      " {box: {x: -1.5, y: 1.0, width: 0.1, height: 1.1}},"
      " {box: {x: -0.5, y: 1.0, width: 0.1, height: 1.1}}]");
  const GeodesicField field(s, 0.105);
  EXPECT_FALSE(field.reachable({-1.0, 1.0}));
  EXPECT_TRUE(field.reachable({-1.0, -1.0}));
  EXPECT_TRUE(std::isfinite(field.distance({-1.0, 1.0})));
  EXPECT_LT(field.reached_node_count(), field.free_node_count());
}

TEST(GeodesicField, FreeNodesAreTheCollisionFreeDiscCentres) {
  const Scenario s = paper("mixed_1");
  const GeodesicField field(s, s.robot.radius);
  int mismatches = 0;
  for (int row = 0; row < field.rows(); ++row) {
    for (int column = 0; column < field.columns(); ++column) {
      const bool free =
          !disc_in_collision(s, field.node_position(column, row), s.robot.radius, 0.0);
      mismatches += free != field.node_free(column, row);
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(field.free_node_count(), 0);
}

TEST(GeodesicField, TemporaryObstaclesFollowTheBuildTime) {
  const Scenario s = scene("[{circle: {x: 0.0, y: 0.0, radius: 0.5, appear_at: 5.0}}]");
  const GeodesicField before(s, 0.105, 0.05, 0.0);
  const GeodesicField after(s, 0.105, 0.05, 6.0);
  EXPECT_NEAR(before.distance({-1.0, 0.0}), 2.0, 0.01);
  EXPECT_GT(after.distance({-1.0, 0.0}), 2.1);
}

TEST(GeodesicField, GoalNextToAnObstacleIsAttachedToTheNearestFreeNode) {
  const Scenario s = paper("u_shape");
  GeodesicField field(s, s.robot.radius, 0.2);
  // 0.11 m from the back wall's outer face: free for the robot, but every node within two
  // cells of it is blocked at this coarse grid.
  field.set_goal({0.45 + 0.108, 0.0});
  EXPECT_GT(field.reached_node_count(), 0);
  EXPECT_TRUE(std::isfinite(field.distance({-1.0, 0.0})));
  EXPECT_GT(field.distance({-1.0, 0.0}), 2.0);
}

TEST(GeodesicField, DeterministicAndIndependentOfEarlierGoals) {
  const Scenario s = paper("mixed_2");
  GeodesicField reused(s, s.robot.radius);
  reused.set_goal({1.0, 1.0});
  reused.set_goal({-1.5, -0.5});
  reused.set_goal(s.goal);
  const GeodesicField fresh(s, s.robot.radius);
  for (double x = -2.9; x <= 2.9; x += 0.07) {
    for (double y = -2.9; y <= 2.9; y += 0.09) {
      ASSERT_EQ(reused.distance({x, y}), fresh.distance({x, y})) << x << ", " << y;
    }
  }
  GeodesicField other(paper("u_shape"), s.robot.radius);
  other.set_scenario(s, s.goal);
  EXPECT_EQ(other.distance({-2.0, 2.0}), fresh.distance({-2.0, 2.0}));
}

}  // namespace
}  // namespace sacnav
