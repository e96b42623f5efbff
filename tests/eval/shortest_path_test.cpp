#include "sacnav/eval/shortest_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "sacnav/core/rng.hpp"

namespace sacnav {
namespace {

Scenario scene(const std::string& obstacles, double size = 4.0) {
  const std::string s = std::to_string(size);
  return parse_scenario("name: t\narena: {width: " + s + ", height: " + s + "}\n" +
                            "start: {x: -1.0, y: 0.0, yaw: 0.0}\ngoal: {x: 1.0, y: 0.0}\n" +
                            "obstacles: " + obstacles + "\n",
                        "shortest_path_test");
}

double polyline_length(const std::vector<Vec2>& points) {
  double total = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) total += norm(points[k] - points[k - 1]);
  return total;
}

TEST(ShortestPath, EmptyArenaIsTheStraightLine) {
  const ShortestPathGraph graph(scene("[]"), 0.105);
  const ShortestPath path = graph.find({-1.0, 0.0}, {1.0, 0.5});
  ASSERT_TRUE(path.found);
  EXPECT_NEAR(path.length, std::hypot(2.0, 0.5), 1e-12);
  EXPECT_EQ(path.points.size(), 2u);
}

TEST(ShortestPath, SingleCircleIsTangentArcTangent) {
  // Circle of radius 0.3 at the origin, robot radius 0.1: the centre must stay 0.4 away.
  const ShortestPathGraph graph(scene("[{circle: {x: 0.0, y: 0.0, radius: 0.3}}]"), 0.1);
  const ShortestPath path = graph.find({-1.0, 0.0}, {1.0, 0.0});
  ASSERT_TRUE(path.found);
  const double d = 1.0, R = 0.4;
  const double tangent = std::sqrt(d * d - R * R);
  const double arc = R * (kPi - 2.0 * std::acos(R / d));
  EXPECT_NEAR(path.length, 2.0 * tangent + arc, 1e-9);
  EXPECT_NEAR(polyline_length(path.points), path.length, 1e-3);
  EXPECT_DOUBLE_EQ(path.points.front().x, -1.0);
  EXPECT_DOUBLE_EQ(path.points.back().x, 1.0);
}

TEST(ShortestPath, OffCentreCircleLeavesTheStraightLineIfClear) {
  // The inflated circle (0.25 + 0.1) at y = 0.4 does not reach the line y = 0.
  const ShortestPathGraph graph(scene("[{circle: {x: 0.0, y: 0.4, radius: 0.25}}]"), 0.1);
  EXPECT_NEAR(graph.find({-1.0, 0.0}, {1.0, 0.0}).length, 2.0, 1e-12);
}

TEST(ShortestPath, WallIsPassedAroundItsRoundedCorners) {
  // A 0.2 x 1.0 wall at the origin; with robot radius r the path hugs the discs of radius r at
  // the corners (-0.1, 0.5) and (0.1, 0.5) and runs along the offset top edge between them.
  const double r = 0.1;
  const ShortestPathGraph graph(
      scene("[{box: {x: 0.0, y: 0.0, width: 0.2, height: 1.0, yaw: 0.0}}]"), r);
  const ShortestPath path = graph.find({-1.0, 0.0}, {1.0, 0.0});
  ASSERT_TRUE(path.found);
  const Vec2 corner{-0.1, 0.5};
  const Vec2 to_start = Vec2{-1.0, 0.0} - corner;
  const double d = norm(to_start);
  const double tangent = std::sqrt(d * d - r * r);
  // Tangent point angle on the corner disc, then the arc up to the top (angle pi/2).
  const double tangent_angle = std::atan2(to_start.y, to_start.x) - std::acos(r / d) + 2.0 * kPi;
  const double arc = r * (tangent_angle - 0.5 * kPi);
  EXPECT_NEAR(path.length, 2.0 * (tangent + arc) + 0.2, 1e-9);
}

TEST(ShortestPath, PolygonObstacleIsAvoided) {
  const Scenario s = scene("[{polygon: {points: [[-0.2, -0.6], [0.3, 0.0], [-0.2, 0.6]]}}]");
  const ShortestPathGraph graph(s, 0.105);
  const ShortestPath path = graph.find({-1.0, 0.0}, {1.0, 0.0});
  ASSERT_TRUE(path.found);
  EXPECT_GT(path.length, 2.0);
  // Every sampled piece of the path keeps the robot off the obstacle (up to arc sampling).
  for (std::size_t k = 1; k < path.points.size(); ++k) {
    EXPECT_GE(clearance(s, path.points[k], 0.0), 0.105 - 1e-3);
  }
}

TEST(ShortestPath, EnclosedGoalIsUnreachable) {
  const std::string walls =
      "[{box: {x: 1.0, y: 0.45, width: 1.0, height: 0.1}},"
      " {box: {x: 1.0, y: -0.45, width: 1.0, height: 0.1}},"
      " {box: {x: 0.55, y: 0.0, width: 0.1, height: 1.0}},"
      " {box: {x: 1.45, y: 0.0, width: 0.1, height: 1.0}}]";
  const ShortestPathGraph graph(scene(walls), 0.105);
  const ShortestPath path = graph.find({-1.0, 0.0}, {1.0, 0.0});
  EXPECT_FALSE(path.found);
  EXPECT_TRUE(std::isinf(path.length));
}

TEST(ShortestPath, PointsInCollisionAreNotFound) {
  const ShortestPathGraph graph(scene("[{circle: {x: 0.0, y: 0.0, radius: 0.3}}]"), 0.1);
  EXPECT_FALSE(graph.find({0.35, 0.0}, {1.0, 0.0}).found);   // inside the inflated circle
  EXPECT_FALSE(graph.find({-1.0, 0.0}, {1.95, 0.0}).found);  // too close to the wall
  EXPECT_FALSE(graph.point_free({0.0, 0.39}));
  EXPECT_TRUE(graph.point_free({0.0, 0.41}));
}

TEST(ShortestPath, OnlyObstaclesPresentAtTimeZeroCount) {
  const Scenario s = scene(
      "[{circle: {x: 0.0, y: 0.0, radius: 0.3, appear_at: 5.0}},"
      " {circle: {x: 0.0, y: 1.0, radius: 0.3, vanish_at: 5.0}}]");
  const ShortestPathGraph at_start(s, 0.1);
  EXPECT_NEAR(at_start.find({-1.0, 0.0}, {1.0, 0.0}).length, 2.0, 1e-12);
  const ShortestPathGraph later(s, 0.1, 6.0);
  EXPECT_GT(later.find({-1.0, 0.0}, {1.0, 0.0}).length, 2.0 + 1e-3);
}

TEST(ShortestPath, GapBetweenTwoCirclesIsUsedOnlyIfTheRobotFits) {
  // Two circles leave a gap on the line: straight through only if it is wider than the robot.
  const ShortestPathGraph narrow(
      scene("[{circle: {x: 0.0, y: 0.3, radius: 0.2}}, {circle: {x: 0.0, y: -0.3, radius: 0.2}}]"),
      0.105);
  EXPECT_GT(narrow.find({-1.0, 0.0}, {1.0, 0.0}).length, 2.0 + 1e-3);  // gap 0.2 < 0.21
  const ShortestPathGraph wide(
      scene(
          "[{circle: {x: 0.0, y: 0.35, radius: 0.2}}, {circle: {x: 0.0, y: -0.35, radius: 0.2}}]"),
      0.105);
  EXPECT_NEAR(wide.find({-1.0, 0.0}, {1.0, 0.0}).length, 2.0, 1e-12);  // gap 0.3 > 0.21
}

// Where a path crosses x = 0 (the first crossing; NaN if it never does).
double crossing_y(const std::vector<Vec2>& points) {
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Vec2 a = points[k - 1], b = points[k];
    if ((a.x <= 0.0) != (b.x <= 0.0)) return a.y + (b.y - a.y) * (0.0 - a.x) / (b.x - a.x);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(GlobalPlanner, NarrowStepPrefersAPassageTheRobotCanDriveThrough) {
  // A wall across x = 0 with a 0.275 m gap on the straight line and a 0.32 m gap at y 0.8-1.12.
  // Clearance 0.07 (needs 0.35 m) fits neither, so the plan falls back; to the exact radius
  // (0.21 m) it takes the straight gap, through a narrow step of 0.035 (0.28 m) the wider one.
  const Scenario s = scene(
      "[{box: {x: 0.0, y: -1.06875, width: 0.1, height: 1.8625}},"
      " {box: {x: 0.0, y: 0.46875, width: 0.1, height: 0.6625}},"
      " {box: {x: 0.0, y: 1.56, width: 0.1, height: 0.88}}]");
  const Vec2 start{-1.0, 0.0}, goal{1.0, 0.0};
  const ShortestPath exact = GlobalPlanner(s, 0.07).plan(start, goal);
  ASSERT_TRUE(exact.found);
  EXPECT_NEAR(crossing_y(exact.points), 0.0, 1e-6);
  const ShortestPath wide = GlobalPlanner(s, 0.07, 0.0, {0.035}).plan(start, goal);
  ASSERT_TRUE(wide.found);
  EXPECT_GT(crossing_y(wide.points), 0.8 + 0.14 - 1e-6);
  EXPECT_LT(crossing_y(wide.points), 1.12 - 0.14 + 1e-6);
  EXPECT_GT(wide.length, exact.length + 0.5);
  // A narrow step that fits the straight gap (0.02: 0.25 m) takes it; one at or above the
  // clearance is no step at all.
  EXPECT_NEAR(crossing_y(GlobalPlanner(s, 0.07, 0.0, {0.02}).plan(start, goal).points), 0.0, 1e-6);
  EXPECT_NEAR(crossing_y(GlobalPlanner(s, 0.07, 0.0, {0.07}).plan(start, goal).points), 0.0, 1e-6);
  // Where even the narrow step finds nothing, the exact radius still does; steps are tried in
  // turn (0.06 finds nothing, 0.035 the wider gap).
  EXPECT_TRUE(GlobalPlanner(s, 0.07, 0.0, {0.06}).plan(start, goal).found);
  EXPECT_NEAR(crossing_y(GlobalPlanner(s, 0.07, 0.0, {0.06}).plan(start, goal).points), 0.0, 1e-6);
  EXPECT_GT(crossing_y(GlobalPlanner(s, 0.07, 0.0, {0.06, 0.035, 0.02}).plan(start, goal).points),
            0.8);
}

}  // namespace
}  // namespace sacnav

namespace sacnav {
namespace {

/// 8-connected grid Dijkstra over cell centres whose disc is free (an independent upper bound on
/// the true length, at most 8.3 % above it plus the snapping of start and goal to cells).
double grid_path_length(const Scenario& s, Vec2 start, Vec2 goal, double h) {
  const int nx = static_cast<int>(s.arena_width / h);
  const int ny = static_cast<int>(s.arena_height / h);
  auto centre = [&](int i, int j) {
    return Vec2{-s.half_width() + (i + 0.5) * h, -s.half_height() + (j + 0.5) * h};
  };
  std::vector<char> free(static_cast<std::size_t>(nx * ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      free[j * nx + i] = !disc_in_collision(s, centre(i, j), s.robot.radius, 0.0);
    }
  }
  auto cell = [&](Vec2 p) {
    const int i = static_cast<int>((p.x + s.half_width()) / h);
    const int j = static_cast<int>((p.y + s.half_height()) / h);
    return j * nx + i;
  };
  std::vector<double> dist(free.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  const int from = cell(start);
  const int to = cell(goal);
  dist[from] = 0.0;
  queue.push({0.0, from});
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > dist[c]) continue;
    if (c == to) break;
    const int i = c % nx;
    const int j = c / nx;
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const int a = i + di;
        const int b = j + dj;
        if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny) continue;
        const int n = b * nx + a;
        if (!free[n]) continue;
        // Diagonal moves must not cut a blocked corner.
        if (di != 0 && dj != 0 && (!free[j * nx + a] || !free[b * nx + i])) continue;
        const double candidate = d + h * std::hypot(di, dj);
        if (candidate < dist[n]) {
          dist[n] = candidate;
          queue.push({candidate, n});
        }
      }
    }
  }
  return dist[to] + norm(centre(from % nx, from / nx) - start) +
         norm(centre(to % nx, to / nx) - goal);
}

TEST(ShortestPath, PaperScenesAgreeWithAFineGridAndStayFree) {
  for (const char* name : {"discrete", "one_shape", "u_shape", "mixed_1", "mixed_2"}) {
    SCOPED_TRACE(name);
    const Scenario s =
        load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml");
    const ShortestPathGraph graph(s, s.robot.radius);
    const Vec2 start{s.start.x, s.start.y};
    const ShortestPath path = graph.find(start, s.goal);
    ASSERT_TRUE(path.found);
    const double grid = grid_path_length(s, start, s.goal, 0.02);
    EXPECT_LE(path.length, grid + 1e-9);  // the exact path is never longer than a grid path
    EXPECT_GE(path.length, grid / 1.0824 - 0.05);  // nor shorter than the grid's error bound allows
    // Every piece of the returned path keeps the robot's disc free (sampled every 5 mm).
    for (std::size_t k = 1; k < path.points.size(); ++k) {
      const Vec2 a = path.points[k - 1];
      const Vec2 b = path.points[k];
      const int samples = std::max(1, static_cast<int>(norm(b - a) / 0.005));
      for (int q = 0; q <= samples; ++q) {
        const Vec2 p = a + (static_cast<double>(q) / samples) * (b - a);
        ASSERT_GE(clearance(s, p, 0.0), s.robot.radius - 2e-3) << p.x << ", " << p.y;
      }
    }
  }
}

// A wall with two gaps: the middle one on the straight line, a wide one near the top (y 1.2-2).
// Closing the middle gap with a disc sends the path through the top one; a disc that holds the
// start is ignored; every segment and arc of the path keeps the inflated disc off the closed one.
TEST(ShortestPath, ClosedDiscsAreAvoidedForOneQuery) {
  const Scenario s = scene(
      "[{box: {x: 0.0, y: -1.125, width: 0.2, height: 1.75}},"
      " {box: {x: 0.0, y: 0.725, width: 0.2, height: 0.95}}]");
  const ShortestPathGraph graph(s, 0.105);
  const Vec2 start{-1.0, 0.0}, goal{1.0, 0.0};
  const ShortestPath open = graph.find(start, goal);
  ASSERT_TRUE(open.found);
  EXPECT_NEAR(crossing_y(open.points), 0.0, 0.2);
  const std::vector<Circle> closed{{{0.0, 0.0}, 0.1}};
  const ShortestPath around = graph.find(start, goal, closed);
  ASSERT_TRUE(around.found);
  EXPECT_GT(crossing_y(around.points), 1.2);
  EXPECT_GT(around.length, open.length + 1.0);
  for (std::size_t k = 1; k < around.points.size(); ++k) {
    EXPECT_GE(point_segment_distance(closed[0].center, around.points[k - 1], around.points[k]),
              0.1 + 0.105 - 1e-6);
  }
  // Arcs too: a disc beside a circle the path must wrap around.
  const Scenario pillar = scene("[{circle: {x: 0.0, y: 0.0, radius: 0.3}}]");
  const ShortestPathGraph wrap(pillar, 0.105);
  const ShortestPath over = wrap.find(start, goal);
  ASSERT_TRUE(over.found);
  const double side = over.points[over.points.size() / 2].y;  // the side the path takes
  const std::vector<Circle> on_arc{{{0.0, side > 0.0 ? 0.5 : -0.5}, 0.05}};
  const ShortestPath under = wrap.find(start, goal, on_arc);
  ASSERT_TRUE(under.found);
  EXPECT_LT(under.points[under.points.size() / 2].y * side, 0.0);  // the other side
  // A closed disc holding the start (or the goal) is ignored.
  EXPECT_NEAR(graph.find(start, goal, {{{-1.0, 0.05}, 0.1}}).length, open.length, 1e-9);
  // Closing every way leaves no path.
  EXPECT_FALSE(graph.find(start, goal, {{{0.0, 0.0}, 0.1}, {{0.0, 1.6}, 0.3}}).found);
}

// A robot standing within the clearance of an obstacle (beside a gap it could not pass) still
// gets the plan that keeps the clearance elsewhere when it plans with `depart`; without it the
// clear graph refuses the start and the plan falls back to the exact radius.
TEST(GlobalPlanner, DepartPlansFromAStartInsideTheClearance) {
  const Scenario s = scene(
      "[{box: {x: 0.0, y: -1.125, width: 0.2, height: 1.75}},"
      " {box: {x: 0.0, y: 0.725, width: 0.2, height: 0.95}},"
      " {circle: {x: -0.9, y: 0.35, radius: 0.1}}]");
  const GlobalPlanner planner(s, 0.2);  // the middle gap (0.5 m) is too narrow for 0.2
  const Vec2 beside{-0.9, 0.1};         // 0.15 m from the circle: inside radius + clearance
  const ShortestPath exact = planner.plan(beside, {1.0, 0.0});
  ASSERT_TRUE(exact.found);
  EXPECT_LT(std::abs(crossing_y(exact.points)), 0.25);  // the exact radius takes the middle gap
  const ShortestPath departed = planner.plan(beside, {1.0, 0.0}, {}, true);
  ASSERT_TRUE(departed.found);
  EXPECT_GT(crossing_y(departed.points), 1.2);  // the clear plan: the wide gap
  // The first leg moves away from the circle it starts beside.
  const Vec2 first = departed.points[1];
  EXPECT_GE(point_segment_distance({-0.9, 0.35}, beside, first), 0.25 - 1e-6);
}

// The grid broad phase answers every collision query as the test against every obstacle does:
// random points and segments, short and across the arena, in a dense field of circles and
// rotated boxes (an obstacle the grid left out would show as a free answer that is not).
TEST(ShortestPath, BroadPhaseAnswersAsEveryObstacleDoes) {
  constexpr double kRadius = 0.105, kTolerance = 1e-7;
  Rng rng(41);
  std::string obstacles = "[";
  std::vector<Circle> circles;
  std::vector<Polygon> boxes;
  for (int k = 0; k < 300; ++k) {
    const double x = rng.uniform(-4.8, 4.8), y = rng.uniform(-2.8, 2.8);
    if (k % 4 != 3) {
      const double r = rng.uniform(0.05, 0.3);
      circles.push_back({{x, y}, r});
      obstacles += "{circle: {x: " + std::to_string(x) + ", y: " + std::to_string(y) +
                   ", radius: " + std::to_string(r) + "}},";
    } else {
      const double w = rng.uniform(0.1, 1.5), h = rng.uniform(0.1, 0.6), yaw = rng.uniform(-3, 3);
      obstacles += "{box: {x: " + std::to_string(x) + ", y: " + std::to_string(y) +
                   ", width: " + std::to_string(w) + ", height: " + std::to_string(h) +
                   ", yaw: " + std::to_string(yaw) + "}},";
    }
  }
  obstacles.back() = ']';
  const Scenario s = parse_scenario(
      "name: t\narena: {width: 12.0, height: 6.0}\n"
      "start: {x: -5.85, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 5.85, y: 0.0}\nobstacles: " +
          obstacles + "\n",
      "shortest_path_test");
  circles.clear();
  for (const Obstacle& o : s.obstacles) {
    if (o.kind == Obstacle::Kind::kCircle) {
      circles.push_back(o.circle);
    } else {
      boxes.push_back(o.polygon);
    }
  }
  ASSERT_EQ(boxes.size(), 75u);
  const ShortestPathGraph graph(s, kRadius);
  // The reference: the smallest clearance over every obstacle, less the radius.
  auto margin = [&](Vec2 a, Vec2 b) {
    double best = std::numeric_limits<double>::infinity();
    for (const Circle& c : circles)
      best = std::min(best, point_segment_distance(c.center, a, b) - c.radius);
    for (const Polygon& box : boxes) {
      if (point_in_polygon(a, box) || point_in_polygon(b, box)) return -kRadius;
      for (std::size_t e = 0; e < box.points.size(); ++e) {
        const Vec2 c = box.points[e], d = box.points[(e + 1) % box.points.size()];
        const double o1 = cross(b - a, c - a), o2 = cross(b - a, d - a);
        const double o3 = cross(d - c, a - c), o4 = cross(d - c, b - c);
        if (o1 * o2 < 0.0 && o3 * o4 < 0.0) return -kRadius;  // the segment crosses an edge
        best = std::min({best, point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                         point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
      }
    }
    return best - (kRadius - kTolerance);
  };
  int free_answers = 0, blocked_answers = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 a{rng.uniform(-5.8, 5.8), rng.uniform(-2.8, 2.8)};
    const double length = k % 2 == 0 ? rng.uniform(0.0, 0.6) : rng.uniform(0.0, 12.0);
    const double angle = rng.uniform(-kPi, kPi);
    Vec2 b = a + length * Vec2{std::cos(angle), std::sin(angle)};
    b = {std::clamp(b.x, -5.8, 5.8), std::clamp(b.y, -2.8, 2.8)};
    const double m = margin(a, b);
    if (std::abs(m) < 1e-9) continue;  // too near the threshold to call
    ASSERT_EQ(graph.segment_free(a, b), m > 0.0) << a.x << "," << a.y << " " << b.x << "," << b.y;
    const double mp = margin(a, a);
    if (std::abs(mp) >= 1e-9) ASSERT_EQ(graph.point_free(a), mp > 0.0) << a.x << "," << a.y;
    (m > 0.0 ? free_answers : blocked_answers) += 1;
  }
  EXPECT_GT(free_answers, 2000);  // both answers are exercised
  EXPECT_GT(blocked_answers, 2000);
}

}  // namespace
}  // namespace sacnav
