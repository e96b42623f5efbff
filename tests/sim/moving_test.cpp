// Moving obstacles: the motion: format and its validation, poses as functions of time, random
// walks seeded per episode, the lidar at the scan time, and the sub-stepped collision check
// against a fine-sub-step oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sacnav/sim/sim.hpp"
#include "sim/movers.hpp"

namespace sacnav {
namespace {

// Movers: 0 linear circle bouncing in a region, 1 waypoint circle (loop, pause), 2 ping-pong
// box, 3 revolving door, 4 random walk, then a static circle.
const char* kMoving = R"(
name: moving
arena: {width: 6.0, height: 6.0}
start: {x: -2.5, y: -2.5, yaw: 0.0}
goal: {x: 2.5, y: 2.5}
obstacles:
  - circle: {x: 0.0, y: 0.0, radius: 0.2}
    motion: {type: linear, velocity: [0.5, 0.25], region: {x_min: -1.0, y_min: -1.0, x_max: 1.0, y_max: 1.0}}
  - circle: {x: -2.0, y: 1.0, radius: 0.15}
    motion: {type: waypoints, points: [[-1.0, 1.0], [-1.0, 2.0]], speed: 0.5, pause: 1.0}
  - box: {x: 1.5, y: -1.0, width: 0.4, height: 0.2, yaw: 0.0}
    motion: {type: waypoints, points: [[2.0, -1.0], [2.0, 0.0]], speed: 0.25, mode: ping_pong}
  - box: {x: 0.0, y: 2.0, width: 1.2, height: 0.1}
    motion: {type: rotate, yaw_rate: 0.5}
  - circle: {x: -1.5, y: -1.5, radius: 0.2}
    motion: {type: random_walk, speed_min: 0.2, speed_max: 0.5, turn_rate_min: -1.0, turn_rate_max: 1.0, change_interval: 0.5, region: {x_min: -2.0, y_min: -2.0, x_max: 0.0, y_max: 0.0}}
  - circle: {x: 2.0, y: 2.0, radius: 0.2}
)";

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "moving.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(MovingScenario, ParsesEveryMotionAndKeepsMoversOutOfTheStaticLists) {
  const Scenario s = parse_scenario(kMoving, "moving.yaml");
  ASSERT_EQ(s.obstacles.size(), 6u);
  EXPECT_EQ(s.obstacles[0].motion.type, Motion::Type::kLinear);
  EXPECT_EQ(s.obstacles[1].motion.type, Motion::Type::kWaypoints);
  EXPECT_FALSE(s.obstacles[1].motion.ping_pong);
  EXPECT_TRUE(s.obstacles[2].motion.ping_pong);
  EXPECT_EQ(s.obstacles[3].motion.type, Motion::Type::kRotate);
  EXPECT_EQ(s.obstacles[4].motion.type, Motion::Type::kRandomWalk);
  EXPECT_FALSE(s.obstacles[5].moving());
  ASSERT_EQ(s.geometry.movers.size(), 5u);
  EXPECT_EQ(s.geometry.circle_x.size(), 1u);  // only the static circle
  EXPECT_TRUE(s.geometry.edge_ax.empty());
  EXPECT_TRUE(s.geometry.has_random_walk);
}

TEST(MovingScenario, YamlRoundTripKeepsTheMotions) {
  const Scenario s = parse_scenario(kMoving, "moving.yaml");
  const Scenario back = parse_scenario(scenario_to_yaml(s), "roundtrip");
  ASSERT_EQ(back.geometry.movers.size(), s.geometry.movers.size());
  for (std::size_t k = 0; k < s.geometry.movers.size(); ++k) {
    for (double t : {0.0, 0.7, 3.3, 17.9}) {
      const Pose2 a = mover_pose_at(s, k, t), b = mover_pose_at(back, k, t);
      EXPECT_EQ(a.x, b.x) << k << " at " << t;
      EXPECT_EQ(a.y, b.y) << k << " at " << t;
      EXPECT_EQ(a.yaw, b.yaw) << k << " at " << t;
    }
  }
  const Motion& m = back.obstacles[4].motion;
  EXPECT_EQ(m.speed_max, 0.5);
  EXPECT_EQ(m.change_interval, 0.5);
  EXPECT_TRUE(m.has_region);
  EXPECT_EQ(back.obstacles[1].motion.pause, 1.0);
}

TEST(MovingScenario, LinearBouncesInsideItsRegion) {
  const Scenario s = parse_scenario(kMoving, "moving.yaml");
  // Centre bounds: the region shrunk by the radius, [-0.8, 0.8] on both axes.
  EXPECT_NEAR(mover_pose_at(s, 0, 1.0).x, 0.5, 1e-12);
  EXPECT_NEAR(mover_pose_at(s, 0, 2.0).x, 0.6, 1e-12);  // 1.0 reflected at 0.8
  EXPECT_NEAR(mover_pose_at(s, 0, 2.0).y, 0.5, 1e-12);
  EXPECT_NEAR(mover_pose_at(s, 0, 4.0).x, -0.4, 1e-12);  // 2.0 -> 0.8 - 1.2
  for (double t = 0.0; t < 60.0; t += 0.37) {
    const Pose2 p = mover_pose_at(s, 0, t);
    EXPECT_GE(p.x, -0.8 - 1e-12);
    EXPECT_LE(p.x, 0.8 + 1e-12);
    EXPECT_GE(p.y, -0.8 - 1e-12);
    EXPECT_LE(p.y, 0.8 + 1e-12);
  }
}

TEST(MovingScenario, WaypointsLoopWithPausesAndPingPong) {
  const Scenario s = parse_scenario(kMoving, "moving.yaml");
  // Loop: (-2,1) -> (-1,1) 2 s, pause 1 s, -> (-1,2) 2 s, pause, -> back (sqrt 2 m), pause.
  EXPECT_NEAR(mover_pose_at(s, 1, 1.0).x, -1.5, 1e-12);
  EXPECT_NEAR(mover_pose_at(s, 1, 2.5).x, -1.0, 1e-12);  // resting
  EXPECT_NEAR(mover_pose_at(s, 1, 2.5).y, 1.0, 1e-12);
  EXPECT_NEAR(mover_pose_at(s, 1, 4.0).y, 1.5, 1e-12);
  const double period = 2.0 + 1.0 + 2.0 + 1.0 + std::sqrt(2.0) / 0.5 + 1.0;
  EXPECT_NEAR(s.geometry.movers[1].period, period, 1e-12);
  EXPECT_NEAR(mover_pose_at(s, 1, period + 1.0).x, -1.5, 1e-9);
  // Ping-pong: (1.5,-1) -> (2,-1) -> (2,0) -> (2,-1) -> (1.5,-1), 0.25 m/s.
  EXPECT_NEAR(mover_pose_at(s, 2, 1.0).x, 1.75, 1e-12);
  EXPECT_NEAR(mover_pose_at(s, 2, 4.0).y, -0.5, 1e-12);
  EXPECT_NEAR(mover_pose_at(s, 2, 8.0).y, -0.5, 1e-12);  // on the way back down
  EXPECT_NEAR(mover_pose_at(s, 2, 11.0).x, 1.75, 1e-12);
  EXPECT_NEAR(mover_pose_at(s, 2, 12.0).x, 1.5, 1e-12);
  EXPECT_NEAR(mover_pose_at(s, 2, 12.0).yaw, 0.0, 1e-12);
}

TEST(MovingScenario, RotatingBoxTurnsAboutItsCentre) {
  const Scenario s = parse_scenario(kMoving, "moving.yaml");
  const Pose2 p = mover_pose_at(s, 3, 2.0);
  EXPECT_EQ(p.x, 0.0);
  EXPECT_EQ(p.y, 2.0);
  EXPECT_NEAR(p.yaw, 1.0, 1e-12);
  // At yaw pi/2 the door is vertical: a point 0.5 m above the centre is inside it.
  const double quarter = 0.5 * kPi / 0.5;
  EXPECT_TRUE(disc_in_collision(s, {0.0, 2.5}, 0.01, quarter));
  EXPECT_FALSE(disc_in_collision(s, {0.0, 2.5}, 0.01, 0.0));
  EXPECT_TRUE(disc_in_collision(s, {0.5, 2.0}, 0.01, 0.0));
}

struct BadMotion {
  std::string from, to, key;
};
class MovingValidation : public ::testing::TestWithParam<BadMotion> {};

TEST_P(MovingValidation, NamesFileAndKey) {
  const BadMotion& c = GetParam();
  const std::string message = error_of(replace(kMoving, c.from, c.to));
  EXPECT_NE(message.find("moving.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find(c.key), std::string::npos) << "expected '" << c.key << "' in: " << message;
}

INSTANTIATE_TEST_SUITE_P(
    Errors, MovingValidation,
    ::testing::Values(
        BadMotion{"velocity: [0.5, 0.25]", "velocity: [0.5, 0.25], speed: 1",
                  "obstacles[0].motion.speed"},
        BadMotion{"velocity: [0.5, 0.25]", "velocity: [.inf, 0.25]",
                  "obstacles[0].motion.velocity[0]"},
        BadMotion{"velocity: [0.5, 0.25]", "velocity: [.nan, 0.25]",
                  "obstacles[0].motion.velocity[0]"},
        BadMotion{"velocity: [0.5, 0.25]", "velocity: [50.0, 0.0]", "obstacles[0].motion.velocity"},
        BadMotion{"type: linear", "type: teleport", "obstacles[0].motion.type"},
        BadMotion{"x_max: 1.0, y_max: 1.0}", "x_max: 3.5, y_max: 1.0}",
                  "obstacles[0].motion.region.x_max"},
        BadMotion{"x_min: -1.0, y_min: -1.0", "x_min: 0.5, y_min: -1.0",
                  "obstacles[0].motion.region"},
        BadMotion{"[-1.0, 2.0]]", "[-1.0, 2.95]]", "obstacles[1].motion.points[1]"},
        BadMotion{"speed: 0.5, pause", "speed: 0.0, pause", "obstacles[1].motion.speed"},
        BadMotion{"speed: 0.5, pause: 1.0", "pause: 1.0", "obstacles[1].motion.speed"},
        BadMotion{"pause: 1.0}", "pause: -1.0}", "obstacles[1].motion.pause"},
        BadMotion{"mode: ping_pong", "mode: bounce", "obstacles[2].motion.mode"},
        BadMotion{"width: 1.2, height: 0.1}", "width: 6.2, height: 0.1}", "obstacles[3].motion"},
        BadMotion{"- box: {x: 0.0, y: 2.0, width: 1.2, height: 0.1}",
                  "- circle: {x: 0.0, y: 2.0, radius: 0.2}", "obstacles[3].motion.type"},
        BadMotion{"speed_min: 0.2, speed_max: 0.5", "speed_min: 0.6, speed_max: 0.5",
                  "obstacles[4].motion.speed_max"},
        BadMotion{"turn_rate_min: -1.0", "turn_rate_min: 2.0", "obstacles[4].motion.turn_rate_max"},
        BadMotion{"change_interval: 0.5", "change_interval: 0",
                  "obstacles[4].motion.change_interval"},
        BadMotion{"- circle: {x: 2.0, y: 2.0, radius: 0.2}",
                  "- polygon: {points: [[1.5, 1.5], [1.8, 1.5], [1.8, 1.8]]}\n    motion: {type: "
                  "rotate, yaw_rate: 1.0}",
                  "obstacles[5].motion"},
        // The start within the region a mover sweeps in the first step (0.5 m/s over 0.1 s).
        BadMotion{"start: {x: -2.5, y: -2.5", "start: {x: -1.5, y: -1.19", "start"},
        BadMotion{"goal: {x: 2.5, y: 2.5}", "goal: {x: 0.0, y: 0.33}", "goal"}));

TEST(MovingScenario, StartJustOutsideTheSweptRegionIsAccepted) {
  // Circle r 0.2 at (-1.5, -1.5), speed <= 0.5 m/s: swept reach 0.2 + 0.05 + robot 0.105.
  EXPECT_EQ(error_of(replace(kMoving, "start: {x: -2.5, y: -2.5", "start: {x: -1.5, y: -1.14")),
            "");
}

// ---------------------------------------------------------------------------------------------
// The simulator.

TEST(MovingSim, RandomWalksAreSeededPerEpisodeAndStayInTheirRegion) {
  const Scenario s = parse_scenario(kMoving, "moving.yaml");
  auto run = [&](std::uint64_t seed) {
    SimState st;
    Rng rng(seed);
    reset_state(s, st, s.start, rng);
    std::vector<Pose2> path;
    for (int i = 0; i < 600; ++i) {
      advance_obstacles(s, st);
      path.push_back(st.obstacle_poses[4]);
    }
    return path;
  };
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    differs = differs || a[i].x != c[i].x;
    EXPECT_GE(a[i].x, -1.8 - 1e-12);
    EXPECT_LE(a[i].x, -0.2 + 1e-12);
    EXPECT_GE(a[i].y, -1.8 - 1e-12);
    EXPECT_LE(a[i].y, -0.2 + 1e-12);
  }
  EXPECT_TRUE(differs);
  // It moves, at no more than speed_max per second.
  for (std::size_t i = 1; i < a.size(); ++i) {
    EXPECT_LE(std::hypot(a[i].x - a[i - 1].x, a[i].y - a[i - 1].y), 0.5 * 0.1 + 1e-12);
  }
  double farthest = 0.0;
  for (const Pose2& p : a) farthest = std::max(farthest, std::hypot(p.x + 1.5, p.y + 1.5));
  EXPECT_GT(farthest, 0.2);
}

TEST(MovingSim, ResetPutsObstaclesBackAndStaticScenesDrawNothing) {
  const Scenario s = parse_scenario(kMoving, "moving.yaml");
  SimState st;
  Rng rng(3);
  reset_state(s, st, s.start, rng);
  const Pose2 first = st.obstacle_poses[4];
  for (int i = 0; i < 50; ++i) step(s, st, {0.0, 0.0}, rng);
  EXPECT_NE(st.obstacle_poses[4].x, first.x);
  EXPECT_NEAR(st.obstacle_poses[0].x, mover_pose_at(s, 0, st.time).x, 1e-12);
  reset_state(s, st, s.start, rng);
  EXPECT_EQ(st.obstacle_poses[4].x, first.x);
  EXPECT_EQ(st.time, 0.0);

  // Without random walks the episode's generator is not touched by reset.
  const Scenario scripted =
      parse_scenario(replace(kMoving,
                             "type: random_walk, speed_min: 0.2, speed_max: 0.5, turn_rate_min: "
                             "-1.0, turn_rate_max: 1.0, change_interval: 0.5,",
                             "type: linear, velocity: [0.1, 0.0],"),
                     "scripted.yaml");
  EXPECT_FALSE(scripted.geometry.has_random_walk);
  Rng a(11), b(11);
  SimState sa;
  reset_state(scripted, sa, scripted.start, a);
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

/// Robot at the origin facing +x, one circle coming at it along x.
const char* kHeadOn = R"(
name: head_on
arena: {width: 6.0, height: 4.0}
start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: -2.0, y: 1.5}
obstacles:
  - circle: {x: 2.0, y: 0.0, radius: 0.2}
    motion: {type: linear, velocity: [-1.0, 0.0]}
)";

TEST(MovingSim, LidarSeesTheObstacleWhereItIsAtScanTime) {
  const Scenario s = parse_scenario(kHeadOn, "head_on.yaml");
  SimState st;
  Rng rng(1);
  reset_state(s, st, s.start, rng);
  const int front = static_cast<int>(st.ranges.size()) / 2;  // 10 beams: beam 5 is at +10 deg
  // At t = 0 the beam at -10 deg passes beside the circle (2 sin 10 deg > 0.2) to the wall.
  EXPECT_NEAR(st.ranges[4], 3.0 / std::cos(s.geometry.beam_angle[4]), 1e-9);
  EXPECT_FALSE(st.nearest_moving);
  for (int i = 0; i < 10; ++i) step(s, st, {0.0, 0.0}, rng);
  // At t = 1 s the circle's centre is at x = 1: the beam at -10 deg sees it near 0.8 m.
  const Pose2 at = mover_pose_at(s, 0, st.time);
  EXPECT_NEAR(at.x, 1.0, 1e-9);
  const double a = s.geometry.beam_angle[4];
  const double b = std::cos(a) * at.x, c = at.x * at.x - 0.2 * 0.2;
  EXPECT_NEAR(st.ranges[4], b - std::sqrt(b * b - c), 1e-9);
  EXPECT_NEAR(st.ranges[front], st.ranges[4], 1e-9);  // symmetric pair +-10 deg
  EXPECT_TRUE(st.nearest_moving);
  EXPECT_FALSE(st.collided);
}

TEST(MovingSim, ObstacleHittingAStandingRobotIsAMovingCollision) {
  const Scenario s = parse_scenario(kHeadOn, "head_on.yaml");
  SimState st;
  Rng rng(1);
  reset_state(s, st, s.start, rng);
  int steps = 0;
  while (!st.collided && steps < 40) {
    step(s, st, {0.0, 0.0}, rng);
    ++steps;
  }
  ASSERT_TRUE(st.collided);
  EXPECT_TRUE(st.collided_moving);
  EXPECT_TRUE(collision_with_moving(st));
  // Contact when the gap of 2 - 0.2 - 0.105 m closes at 1 m/s: during step 17 (t = 1.6..1.7 s).
  EXPECT_EQ(steps, 17);
  EXPECT_EQ(st.pose.x, 0.0);
}

TEST(MovingSim, FastThinObstacleCannotTunnelThroughTheRobot) {
  // A 2 cm wide box at 8 m/s (0.8 m per step) passes the standing robot during the fourth step:
  // at t = 0.3 s it is 0.14 m ahead of the centre, at t = 0.4 s 0.65 m behind.
  const Scenario s = parse_scenario(R"(
name: tunnel
arena: {width: 6.0, height: 4.0}
start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: -2.0, y: 1.5}
obstacles:
  - box: {x: 2.55, y: 0.0, width: 0.02, height: 0.5}
    motion: {type: linear, velocity: [-8.0, 0.0], region: {x_min: -2.9, y_min: -1.0, x_max: 2.9, y_max: 1.0}}
)",
                                    "tunnel.yaml");
  SimState st;
  Rng rng(1);
  reset_state(s, st, s.start, rng);
  for (int i = 0; i < 3; ++i) {
    step(s, st, {0.0, 0.0}, rng);
    EXPECT_FALSE(st.collided) << "step " << i + 1;
  }
  step(s, st, {0.0, 0.0}, rng);
  EXPECT_TRUE(st.collided);
  EXPECT_TRUE(st.collided_moving);
  // Checks at the step ends alone would miss it.
  EXPECT_FALSE(disc_in_collision(s, {0.0, 0.0}, s.robot.radius, 0.3));
  EXPECT_FALSE(disc_in_collision(s, {0.0, 0.0}, s.robot.radius, 0.4));
}

TEST(MovingSim, StaticContactIsNotMoving) {
  const Scenario s = parse_scenario(
      replace(kHeadOn, "obstacles:\n", "obstacles:\n  - circle: {x: 0.5, y: 0.0, radius: 0.1}\n"),
      "static.yaml");
  SimState st;
  Rng rng(1);
  reset_state(s, st, s.start, rng);
  int steps = 0;
  while (!st.collided && steps < 40) {
    step(s, st, {0.0, 0.34}, rng);
    ++steps;
  }
  ASSERT_TRUE(st.collided);
  EXPECT_FALSE(st.collided_moving);
  EXPECT_FALSE(collision_with_moving(st));
}

/// Fine-sub-step oracle: the deepest overlap (robot radius minus the distance from the robot's
/// centre to the shape) over 4000 sub-steps of the step and the time it first becomes >= 0.
struct Oracle {
  double deepest{-1e9};
  double first_contact{-1.0};
};
Oracle fine_oracle(const Scenario& s, const SimState& before, Action a) {
  Oracle o;
  constexpr int kFine = 4000;
  const double dt = s.sim.dt;
  const Action clamped = clamp_action(s.robot, a, before.v, before.omega, dt);
  std::vector<Pose2> poses(s.geometry.movers.size());
  for (int j = 1; j <= kFine; ++j) {
    const double tau = dt * j / kFine;
    const Pose2 robot = integrate_arc(before.pose, clamped.v, clamped.omega, tau);
    obstacle_poses_at(s, before, before.time + tau, poses.data());
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const double depth =
          s.robot.radius - movers::distance(s.geometry.movers[k], poses[k], {robot.x, robot.y});
      o.deepest = std::max(o.deepest, depth);
      if (depth >= 0.0 && o.first_contact < 0.0) o.first_contact = tau;
    }
  }
  return o;
}

TEST(MovingSim, SubSteppedCheckAgreesWithAFineSubStepOracle) {
  // Fast movers of every kind in an open arena; the robot drives random arcs among them.
  const Scenario s = parse_scenario(R"(
name: oracle
arena: {width: 8.0, height: 8.0}
start: {x: -3.5, y: -3.5, yaw: 0.0}
goal: {x: 3.5, y: 3.5}
obstacles:
  - circle: {x: 0.0, y: 0.0, radius: 0.15}
    motion: {type: linear, velocity: [2.5, 1.7], region: {x_min: -2.0, y_min: -2.0, x_max: 2.0, y_max: 2.0}}
  - box: {x: 0.0, y: 1.0, width: 0.05, height: 0.6, yaw: 0.4}
    motion: {type: linear, velocity: [-3.0, 0.5], region: {x_min: -2.0, y_min: -2.0, x_max: 2.0, y_max: 2.0}}
  - box: {x: 1.0, y: -1.0, width: 1.4, height: 0.04}
    motion: {type: rotate, yaw_rate: 4.0}
  - circle: {x: -1.0, y: 1.0, radius: 0.1}
    motion: {type: random_walk, speed_min: 1.0, speed_max: 2.0, turn_rate_min: -3.0, turn_rate_max: 3.0, region: {x_min: -2.0, y_min: -2.0, x_max: 2.0, y_max: 2.0}}
  - circle: {x: 1.0, y: 1.0, radius: 0.2}
    motion: {type: waypoints, points: [[-1.0, -1.0], [1.0, -1.5]], speed: 2.0}
)",
                                    "oracle.yaml");
  Rng draws(99);
  int contacts = 0, deep = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    SimState st;
    Rng rng(static_cast<std::uint64_t>(trial));
    reset_state(s, st, {-3.5, -3.5, 0.0}, rng);
    const int warmup = static_cast<int>(draws.below(60));
    for (int i = 0; i < warmup; ++i) advance_obstacles(s, st);
    st.pose = {draws.uniform(-1.8, 1.8), draws.uniform(-1.8, 1.8), draws.uniform(-kPi, kPi)};
    if (disc_in_collision(s, {st.pose.x, st.pose.y}, s.robot.radius, st.time,
                          st.obstacle_poses.data())) {
      continue;  // starts in contact: not a step's question
    }
    const Action a{draws.uniform(-2.0, 2.0), draws.uniform(0.0, 0.34)};
    const Oracle oracle = fine_oracle(s, st, a);
    step(s, st, a, rng);
    if (oracle.deepest > 0.5 * kMovingSubstepTravel) {
      ++deep;
      EXPECT_TRUE(st.collided) << "trial " << trial << ": missed an overlap of " << oracle.deepest;
    }
    if (st.collided) {
      ++contacts;
      EXPECT_TRUE(st.collided_moving);
      EXPECT_GE(oracle.first_contact, 0.0) << "trial " << trial << ": contact the oracle never saw";
    }
  }
  EXPECT_GT(deep, 50);  // the test exercises real contacts
  EXPECT_GE(contacts, deep);
}

TEST(MovingSim, QueriesUseTheGivenPoses) {
  const Scenario s = parse_scenario(kHeadOn, "head_on.yaml");
  const Pose2 here{0.3, 0.0, 0.0};
  EXPECT_TRUE(disc_in_collision(s, {0.0, 0.0}, 0.105, 0.0, &here));
  EXPECT_FALSE(disc_in_collision(s, {0.0, 0.0}, 0.105, 0.0));
  EXPECT_NEAR(clearance(s, {0.0, 0.0}, 0.0, &here), 0.1, 1e-12);
  EXPECT_NEAR(cast_ray(s, {0.0, 0.0}, {1.0, 0.0}, 0.0, 3.5, &here), 0.1, 1e-12);
  EXPECT_NEAR(cast_ray(s, {0.0, 0.0}, {1.0, 0.0}, 1.0, 3.5), 0.8, 1e-12);
}

}  // namespace
}  // namespace sacnav
