// The explored-map planner: optimistic A* on a grid of what the scans have shown, replanning when
// a newly seen obstacle blocks the plan; and NavEnv following it.
#include "sacnav/env/explored_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {
namespace {

double path_length(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += norm(path[k] - path[k - 1]);
  return length;
}

double nearest(const std::vector<Vec2>& path, const std::vector<double>& x,
               const std::vector<double>& y) {
  double best = 1e9;
  for (const Vec2& p : path) {
    for (std::size_t i = 0; i < x.size(); ++i)
      best = std::min(best, std::hypot(p.x - x[i], p.y - y[i]));
  }
  return best;
}

// A wall of points across the straight line from (-2, 0) to (2, 0), x = 0, y in [-1, 1].
void wall(std::vector<double>& x, std::vector<double>& y, double half = 1.0) {
  for (double t = -half; t <= half + 1e-9; t += 0.02) {
    x.push_back(0.0);
    y.push_back(t);
  }
}

TEST(ExploredPlanner, UnseenSpaceIsFreeSoTheFirstPlanIsStraight) {
  ExploredPlanner planner(6.0, 4.0, 0.105);
  planner.reset({2.0, 0.0});
  EXPECT_TRUE(planner.observe(nullptr, nullptr, 0));  // no plan yet
  std::vector<Vec2> path;
  ASSERT_TRUE(planner.plan({-2.0, 0.0}, path));
  EXPECT_EQ(path.front().x, -2.0);
  EXPECT_EQ(path.back().x, 2.0);
  EXPECT_NEAR(path_length(path), 4.0, 0.05);
  EXPECT_FALSE(planner.observe(nullptr, nullptr, 0));  // nothing new: keep the plan
}

TEST(ExploredPlanner, ASeenWallBlocksThePlanAndTheNewPlanKeepsTheClearance) {
  ExploredPlanner planner(6.0, 4.0, 0.105);
  planner.reset({2.0, 0.0});
  std::vector<Vec2> path;
  ASSERT_TRUE(planner.plan({-2.0, 0.0}, path));
  // Points far from the path do not ask for a new plan.
  std::vector<double> fx{-2.5, 2.5}, fy{1.8, -1.8};
  EXPECT_FALSE(planner.observe(fx.data(), fy.data(), 2));
  std::vector<double> x, y;
  wall(x, y);
  EXPECT_TRUE(planner.observe(x.data(), y.data(), static_cast<int>(x.size())));
  ASSERT_TRUE(planner.plan({-2.0, 0.0}, path));
  // Around an end of the wall: longer than straight, at least radius + clearance from every
  // point (up to the grid's half-diagonal).
  EXPECT_GT(path_length(path), 4.5);
  EXPECT_GE(nearest(path, x, y), 0.105 + 0.1 - 0.5 * 0.05 * std::sqrt(2.0));
  EXPECT_EQ(planner.plans(), 2);
  EXPECT_EQ(planner.marked_cells(), 1 + 1 + 41);
}

// mark_static: the static obstacles present at time 0 are on the map before any scan (the first
// plan goes around the box); a moving obstacle and one that appears later are not.
TEST(ExploredPlanner, MarkStaticPutsTheStaticWorldOnTheMap) {
  const Scenario s = parse_scenario(
      "name: t\narena: {width: 6.0, height: 4.0}\nstart: {x: -2.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 2.0, y: 0.0}\nobstacles:\n"
      "  - box: {x: 0.0, y: 0.0, width: 0.2, height: 2.0}\n"
      "  - circle: {x: 1.0, y: 1.5, radius: 0.2}\n"
      "    motion: {type: linear, velocity: [0.3, 0.0]}\n"
      "  - circle: {x: -1.0, y: -1.5, radius: 0.2, appear_at: 3.0}\n",
      "explored_plan_test");
  ExploredPlanner planner(6.0, 4.0, 0.105);
  planner.reset({2.0, 0.0});
  planner.mark_static(s);
  // The box's outline: 2 x (2.0 + 0.2) m at 5 cm cells, about 88 cells.
  EXPECT_GT(planner.marked_cells(), 80);
  EXPECT_LT(planner.marked_cells(), 100);
  std::vector<Vec2> path;
  ASSERT_TRUE(planner.plan({-2.0, 0.0}, path));
  EXPECT_GT(path_length(path), 4.5);  // around an end of the box
  ExploredPlanner box_only(6.0, 4.0, 0.105);
  box_only.reset({2.0, 0.0});
  box_only.mark_static(parse_scenario(
      "name: t\narena: {width: 6.0, height: 4.0}\nstart: {x: -2.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 2.0, y: 0.0}\nobstacles:\n  - box: {x: 0.0, y: 0.0, width: 0.2, height: 2.0}\n",
      "explored_plan_test"));
  EXPECT_EQ(box_only.marked_cells(), planner.marked_cells());  // the two circles add nothing
}

TEST(ExploredPlanner, NarrowPassageFallsBackToTheSmallerClearance) {
  // A wall across the whole arena with a 0.30 m gap: radius + 0.1 (0.41 m) does not fit, radius +
  // 0.02 (0.25 m) does.
  ExploredPlanner planner(6.0, 4.0, 0.105);
  planner.reset({2.0, 0.0});
  std::vector<double> x, y;
  for (double t = -2.0; t <= 2.0 + 1e-9; t += 0.02) {
    if (std::abs(t - 0.5) < 0.15) continue;
    x.push_back(0.0);
    y.push_back(t);
  }
  planner.observe(x.data(), y.data(), static_cast<int>(x.size()));
  std::vector<Vec2> path;
  ASSERT_TRUE(planner.plan({-2.0, 0.0}, path));
  bool through_gap = false;
  for (const Vec2& p : path)
    through_gap = through_gap || (std::abs(p.x) < 0.03 && std::abs(p.y - 0.5) < 0.1);
  EXPECT_TRUE(through_gap);
  EXPECT_GE(nearest(path, x, y), 0.105 + 0.02 - 0.5 * 0.05 * std::sqrt(2.0));
}

TEST(ExploredPlanner, EnclosedGoalHasNoPlanAndRetriesOnlyAfterAPause) {
  ExploredPlanner planner(6.0, 4.0, 0.105);
  planner.reset({2.0, 0.0});
  std::vector<double> x, y;
  for (int k = 0; k < 400; ++k) {
    const double a = 2.0 * 3.14159265358979 * k / 400;
    x.push_back(2.0 + 0.6 * std::cos(a));
    y.push_back(0.6 * std::sin(a));
  }
  planner.observe(x.data(), y.data(), static_cast<int>(x.size()));
  std::vector<Vec2> path;
  EXPECT_FALSE(planner.plan({-2.0, 0.0}, path));
  EXPECT_TRUE(path.empty());
  int asked = 0;
  for (int k = 0; k < 20; ++k) asked += planner.observe(nullptr, nullptr, 0) ? 1 : 0;
  EXPECT_EQ(asked, 11);  // the 10th and every later observation ask for a new try
  // reset() forgets the map.
  planner.reset({2.0, 0.0});
  EXPECT_TRUE(planner.plan({-2.0, 0.0}, path));
  EXPECT_EQ(planner.marked_cells(), 0);
}

TEST(ExploredPlanner, RefusesBadSizes) {
  EXPECT_THROW(ExploredPlanner(0.0, 4.0, 0.1), InputError);
  EXPECT_THROW(ExploredPlanner(4.0, 4.0, 0.1, ExploredPlanConfig{0.0}), InputError);
  ExploredPlanConfig narrow_over_clearance;
  narrow_over_clearance.narrow = 0.2;
  EXPECT_THROW(ExploredPlanner(4.0, 4.0, 0.1, narrow_over_clearance), InputError);
  EXPECT_THROW(ExploredPlanner(1e6, 1e6, 0.1), InputError);  // over the node limit
  EXPECT_THROW(ExploredPlanner(4.0, 4.0, 0.0), InputError);
}

TEST(ExploredPlanner, ValidationNamesTheKeyAndTheValue) {
  const auto message = [](ExploredPlanConfig c) {
    try {
      validate_explored_plan_config(c, "node.yaml", "explored/");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({}), "accepted");
  ExploredPlanConfig c;
  c.cell = 2.0;
  EXPECT_NE(message(c).find("node.yaml: explored/cell must be in (0, 1] m, got 2"),
            std::string::npos);
  c = {};
  c.clearance = -0.1;
  EXPECT_NE(message(c).find("explored/clearance"), std::string::npos);
  c = {};
  c.free_near = std::nan("");
  EXPECT_NE(message(c).find("explored/free_near"), std::string::npos);
  c = {};
  c.stuck_steps = -1;
  EXPECT_NE(message(c).find("explored/stuck_steps"), std::string::npos);
}

// The progress watch: a robot that makes no progress along its plan for stuck_steps steps gets the
// passage 0.3 m ahead closed and a new plan around it; progress resets the count; off by default.
TEST(ExploredPlanner, WatchClosesThePassageAheadOfARobotThatMakesNoProgress) {
  ExploredPlanner off(6.0, 4.0, 0.105);
  off.reset({2.0, 0.0});
  std::vector<Vec2> path;
  ASSERT_TRUE(off.plan({-2.0, 0.0}, path));
  for (int k = 0; k < 200; ++k) EXPECT_FALSE(off.watch({-2.0, 0.0}));

  ExploredPlanConfig c;
  c.stuck_steps = 20;
  ExploredPlanner planner(6.0, 4.0, 0.105, c);
  planner.reset({2.0, 0.0});
  EXPECT_FALSE(planner.watch({-2.0, 0.0}));  // no plan yet
  ASSERT_TRUE(planner.plan({-2.0, 0.0}, path));
  // Progress: the robot drives along the plan, 6 cm per step, for 20 steps.
  for (int k = 0; k < 20; ++k) EXPECT_FALSE(planner.watch({-2.0 + 0.06 * k, 0.0})) << k;
  // Then it stands: the 20th call without progress closes the plan ahead.
  const Vec2 stand{-2.0 + 0.06 * 19, 0.0};
  for (int k = 0; k < 19; ++k) EXPECT_FALSE(planner.watch(stand)) << k;
  const int marked = planner.marked_cells();
  EXPECT_TRUE(planner.watch(stand));
  EXPECT_GT(planner.marked_cells(), marked);
  ASSERT_TRUE(planner.plan(stand, path));
  // The new plan keeps the robot disc plus the clearance from the closed disc 0.3 m ahead.
  const Vec2 closed{stand.x + 0.3, 0.0};
  double nearest_to_closed = 1e9;
  for (const Vec2& p : path) nearest_to_closed = std::min(nearest_to_closed, norm(p - closed));
  EXPECT_GT(nearest_to_closed, 0.1 + 0.105);
  EXPECT_GT(path_length(path), 1e-3 + norm(Vec2{2.0, 0.0} - stand));
}

// NavEnv with an explored plan: from u_shape's fixed start the first plan is straight into the U;
// once the U's inside is seen the sub-goal moves around it, and the plan never crosses a seen
// obstacle point closer than radius + narrow.
TEST(ExploredPlanner, NavEnvReplansAroundTheUWhenItSeesIt) {
  auto scenario = std::make_shared<const Scenario>(
      load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/u_shape.yaml"));
  EnvConfig config;
  NavEnv env(scenario, config);
  env.reset(7);
  env.set_explored_plan(ExploredPlanConfig{}, 1.0);
  ASSERT_NE(env.explored_planner(), nullptr);
  const int first = env.explored_planner()->plans();
  EXPECT_GE(first, 1);
  // Drive straight at the goal (what a greedy local planner does) until something is seen.
  for (int k = 0; k < 80 && !env.state().collided; ++k) {
    const Observation& o = env.observation();
    env.step({std::clamp(2.0 * o.goal_angle, -1.0, 1.0), 0.2});
    if (env.explored_planner() == nullptr) break;
  }
  ASSERT_NE(env.explored_planner(), nullptr);
  EXPECT_GT(env.explored_planner()->marked_cells(), 0);
  EXPECT_GT(env.explored_planner()->plans(), first);
  EXPECT_TRUE(env.plan().active());
  // reset() turns it off.
  env.reset(8);
  EXPECT_EQ(env.explored_planner(), nullptr);
  EXPECT_FALSE(env.plan().active());
}

}  // namespace
}  // namespace sacnav
