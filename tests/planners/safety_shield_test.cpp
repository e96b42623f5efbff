#include "sacnav/planners/safety_shield.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "planners/planner_test_util.hpp"
#include "sacnav/core/config.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/sim/sim.hpp"

namespace sacnav {
namespace {

using test::open_observation;
using test::planner_scene;
using test::roll_out;

SafetyShieldConfig on(double horizon = 0.3, double margin = 0.04) {
  SafetyShieldConfig c;
  c.enabled = true;
  c.horizon = horizon;
  c.margin = margin;
  return c;
}

/// Drives a constant command, whatever it sees; remembers what it was told was executed.
class Constant final : public Policy {
 public:
  explicit Constant(Action a) : a_(a) {}
  Action act(const Observation&) override { return a_; }
  void executed(const Action& command) override { executed_ = command; }
  std::string name() const override { return "constant"; }
  Action executed_{-9.0, -9.0};

 private:
  Action a_;
};

/// Random commands from a seeded generator (a policy that knows nothing).
class Wild final : public Policy {
 public:
  Wild(const RobotConfig& robot, std::uint64_t seed) : robot_(robot), rng_(seed) {}
  Action act(const Observation&) override {
    // Mostly full speed: the hardest case for the shield.
    const double v = rng_.uniform() < 0.7 ? robot_.v_max : rng_.uniform(0.0, robot_.v_max);
    return {rng_.uniform(robot_.omega_min, robot_.omega_max), v};
  }
  std::string name() const override { return "wild"; }

 private:
  RobotConfig robot_;
  Rng rng_;
};

std::shared_ptr<const Scenario> wide_scene(const std::string& obstacles,
                                           const std::string& extra = "") {
  return std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\nstart: {x: -1.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 1.5, y: 1.5}\nlidar: {beams: 360, angle_min_deg: -180.0, angle_max_deg: 179.0}\n" +
          extra + "obstacles: " + obstacles + "\n",
      "shield_test"));
}

TEST(SafetyShield, OpenSpaceLeavesTheCommandUnchanged) {
  const auto s = planner_scene("[]");
  SafetyShield shield(s->robot, s->lidar, s->sim.dt, on());
  const Action a = shield.filter(open_observation(*s, 2.0, 0.3), {0.7, 0.3});
  EXPECT_DOUBLE_EQ(a.omega, 0.7);
  EXPECT_DOUBLE_EQ(a.v, 0.3);
  EXPECT_EQ(shield.interventions(), 0);
}

TEST(SafetyShield, StopsBeforeAWallAhead) {
  const auto s = planner_scene("[]");
  SafetyShield shield(s->robot, s->lidar, s->sim.dt, on(0.3, 0.02));
  Observation obs = open_observation(*s, 2.0, 0.0);
  // Hit points 10 deg left and right of ahead, 0.16 m from the centre.
  obs.ranges[4] = obs.ranges[5] = 0.16;
  const Action a = shield.filter(obs, {0.0, 0.34});
  // The robot may travel at most 0.16 - 0.105 - 0.02 = 0.035 m in the 0.3 s horizon.
  EXPECT_LE(a.v * 0.3, 0.035 + 1e-3);
  EXPECT_LT(a.v, 0.34);
  EXPECT_DOUBLE_EQ(a.omega, 0.0);
  EXPECT_EQ(shield.interventions(), 1);
}

TEST(SafetyShield, LetsTheRobotMoveAwayFromAPointInsideTheMargin) {
  const auto s = planner_scene("[]");
  SafetyShield shield(s->robot, s->lidar, s->sim.dt, on());
  Observation obs = open_observation(*s, 2.0, 0.0);
  obs.ranges[0] = 0.11;  // a point 5 mm off the robot's right side, inside the margin
  // Driving on never brings the robot closer to it: allowed, straight or curving.
  EXPECT_DOUBLE_EQ(shield.filter(obs, {0.0, 0.3}).v, 0.3);
  EXPECT_DOUBLE_EQ(shield.filter(obs, {1.5, 0.3}).v, 0.3);
  // Turning in place is always allowed.
  EXPECT_DOUBLE_EQ(shield.filter(obs, {-2.0, 0.0}).omega, -2.0);
  // A second point ahead still stops it.
  obs.ranges[4] = obs.ranges[5] = 0.15;
  EXPECT_LT(shield.filter(obs, {0.0, 0.3}).v, 0.3);
}

TEST(SafetyShield, SteeringSlidesPastAnObstacleInsteadOfStopping) {
  const auto s = planner_scene("[]");
  SafetyShieldConfig steer = on();
  steer.steer_samples = 21;
  steer.steer_weight = 0.2;  // turning is cheap against slowing down
  SafetyShield slowing(s->robot, s->lidar, s->sim.dt, on());
  SafetyShield sliding(s->robot, s->lidar, s->sim.dt, steer);
  Observation obs = open_observation(*s, 2.0, 0.0);
  obs.ranges[5] = obs.ranges[6] = 0.2;  // points 10 and 30 deg to the left, 0.2 m away
  const Action slow = slowing.filter(obs, {0.0, 0.34});
  const Action slide = sliding.filter(obs, {0.0, 0.34});
  EXPECT_LT(slow.v, 0.2);
  EXPECT_DOUBLE_EQ(slow.omega, 0.0);
  EXPECT_GT(slide.v, slow.v);
  EXPECT_LT(slide.omega, 0.0);  // away from the points, to the right
  EXPECT_TRUE(sliding.safe(slide.omega, slide.v));
  EXPECT_FALSE(sliding.safe(0.0, 0.34));
  // A safe command passes unchanged.
  const Action open = sliding.filter(open_observation(*s, 2.0, 0.0), {0.4, 0.3});
  EXPECT_DOUBLE_EQ(open.omega, 0.4);
  EXPECT_DOUBLE_EQ(open.v, 0.3);
  EXPECT_EQ(sliding.interventions(), 1);
}

TEST(SafetyShield, NeverRaisesSpeedNorChangesTheTurnRate) {
  const auto s = planner_scene("[]");
  SafetyShield shield(s->robot, s->lidar, s->sim.dt, on(0.5, 0.05));
  Rng rng(7);
  for (int k = 0; k < 20000; ++k) {
    Observation obs = open_observation(*s, 1.0, 0.0);
    for (double& r : obs.ranges) r = rng.uniform() < 0.5 ? rng.uniform(0.0, 1.0) : r;
    if (k % 7 == 0) obs.ranges[k % obs.ranges.size()] = std::numeric_limits<double>::quiet_NaN();
    const Action c{rng.uniform(-2.0, 2.0), rng.uniform(-0.1, 0.34)};
    const Action a = shield.filter(obs, c);
    ASSERT_DOUBLE_EQ(a.omega, c.omega);
    ASSERT_LE(a.v, c.v);
    if (c.v > 0.0) ASSERT_GE(a.v, 0.0);
  }
}

TEST(SafetyShield, RespectsTheBrakingLimit) {
  auto s = std::make_shared<Scenario>(*planner_scene("[]"));
  s->robot.max_linear_accel = 0.5;  // 0.05 m/s per 0.1 s step
  SafetyShield shield(s->robot, s->lidar, s->sim.dt, on());
  Observation obs = open_observation(*s, 2.0, 0.0);
  obs.ranges[4] = obs.ranges[5] = 0.13;
  // The robot cannot drop from 0.3 m/s below 0.25 m/s within one step: that is the least it gets.
  EXPECT_NEAR(shield.filter(obs, {0.0, 0.3}, 0.3).v, 0.25, 1e-12);
  // Braking distance counts: farther than the horizon alone would need, v is already lowered.
  obs.ranges[4] = obs.ranges[5] = 0.28;
  SafetyShield unlimited(planner_scene("[]")->robot, s->lidar, s->sim.dt, on());
  EXPECT_LT(shield.filter(obs, {0.0, 0.3}, 0.3).v, unlimited.filter(obs, {0.0, 0.3}).v);
}

TEST(SafetyShield, RefusesAReadingCountThatIsNotTheSensors) {
  const auto s = planner_scene("[]");
  SafetyShield shield(s->robot, s->lidar, s->sim.dt, on());
  Observation obs = open_observation(*s, 1.0, 0.0);
  obs.ranges.pop_back();
  EXPECT_THROW(shield.filter(obs, {0.0, 0.3}), InputError);
}

TEST(SafetyShield, ConfigErrorsNameTheKey) {
  for (const char* text :
       {"horizon: 0.0", "horizon: .nan", "margin: -0.001", "margin: 2.0", "speed_samples: 0",
        "enabled: maybe", "steer_samples: -1", "steer_weight: -1", "recovery_after: -1",
        "recovery_steps: 0", "recovery_speed: -0.1", "recovery_free: .nan",
        "recovery_min_free: -0.1"}) {
    try {
      const auto c = config_from_yaml_text<SafetyShieldConfig>(text, "shield.yaml");
      validate_safety_shield_config(c, "shield.yaml");
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      const std::string key = std::string(text).substr(0, std::string(text).find(':'));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("shield.yaml"), std::string::npos) << e.what();
    }
  }
}

TEST(ShieldedPolicy, TellsThePolicyWhatWasSentAndCountsPerEpisode) {
  const auto s = planner_scene("[]");
  Constant inner({0.0, 0.34});
  ShieldedPolicy shielded(inner, s->robot, s->lidar, s->sim.dt, on());
  Observation obs = open_observation(*s, 2.0, 0.0);
  obs.ranges[4] = obs.ranges[5] = 0.14;
  const Action a = shielded.act(obs);
  EXPECT_LT(a.v, 0.34);
  EXPECT_DOUBLE_EQ(inner.executed_.v, a.v);
  EXPECT_EQ(shielded.episode_interventions(), 1);
  shielded.reset();
  EXPECT_EQ(shielded.episode_interventions(), 0);
  EXPECT_EQ(shielded.name(), "constant");
}

TEST(ShieldedPolicy, TurnsACollisionIntoAStopAgainstAWall) {
  const auto s = wide_scene("[{box: {x: 0.0, y: 0.0, width: 0.2, height: 3.0, yaw: 0.0}}]");
  Constant straight({0.0, 0.34});
  EXPECT_EQ(roll_out(s, straight).trajectory.outcome, Outcome::kCollision);
  ShieldedPolicy shielded(straight, s->robot, s->lidar, s->sim.dt, on());
  const auto r = roll_out(s, shielded);
  EXPECT_EQ(r.trajectory.outcome, Outcome::kTimeout);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_GT(shielded.episode_interventions(), 0);
}

TEST(ShieldedPolicy, RecoveryFreesARobotHeldAgainstAWall) {
  // A constant policy driving straight at a wall between it and the goal: the shield alone holds
  // it there for the whole episode; with recovery the robot turns away, gets around the wall and
  // never collides.
  const auto s = wide_scene("[{box: {x: 0.0, y: 0.0, width: 0.2, height: 1.0, yaw: 0.0}}]");
  Constant straight({0.0, 0.34});
  ShieldedPolicy held(straight, s->robot, s->lidar, s->sim.dt, on());
  const auto stuck = roll_out(s, held);
  EXPECT_EQ(stuck.trajectory.outcome, Outcome::kTimeout);
  EXPECT_EQ(held.episode_recoveries(), 0);
  EXPECT_LT(stuck.trajectory.poses.back().x, -0.1);  // in front of the wall
  SafetyShieldConfig c = on();
  c.recovery_after = 10;
  ShieldedPolicy freed(straight, s->robot, s->lidar, s->sim.dt, c);
  const auto r = roll_out(s, freed);
  EXPECT_NE(r.trajectory.outcome, Outcome::kCollision);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_GT(freed.episode_recoveries(), 0);
  double furthest = -10.0;
  for (const Pose2& p : r.trajectory.poses) furthest = std::max(furthest, p.x);
  EXPECT_GT(furthest, 0.2);  // past the wall
  freed.reset();
  EXPECT_EQ(freed.episode_recoveries(), 0);
}

TEST(SafetyShield, RecoveryTurnsTowardTheFreeDirectionNearestTheGoal) {
  const auto s = wide_scene("[]");
  SafetyShieldConfig c = on();
  c.recovery_after = 3;
  c.recovery_steps = 2;
  SafetyShield shield(s->robot, s->lidar, s->sim.dt, c);
  Observation obs = open_observation(*s, 2.0, 0.0);  // goal ahead, a wall ahead 0.15 m away
  for (std::size_t k = 0; k < obs.ranges.size(); ++k) {
    const double angle = -kPi + k * kPi / 180.0;
    if (std::abs(angle) < 0.9) obs.ranges[k] = 0.15 / std::cos(angle);
  }
  for (int i = 0; i < 3; ++i) EXPECT_LT(shield.filter(obs, {0.0, 0.3}).v, 0.03);  // held
  EXPECT_EQ(shield.recoveries(), 1);
  // The recovery: in place (the free direction is > 0.2 rad off), toward the nearer free side.
  const Action turn = shield.filter(obs, {0.0, 0.3});
  EXPECT_DOUBLE_EQ(turn.v, 0.0);
  EXPECT_NE(turn.omega, 0.0);
  shield.filter(obs, {0.0, 0.3});
  // Over: the policy's command again (held, and counting toward the next recovery).
  EXPECT_LT(shield.filter(obs, {0.0, 0.3}).v, 0.03);
  EXPECT_EQ(shield.recoveries(), 1);
  shield.reset();
  for (int i = 0; i < 2; ++i) shield.filter(obs, {0.0, 0.3});
  EXPECT_EQ(shield.recoveries(), 1);  // reset forgot the held steps
}

// At the mouth of a passage barely wider than the robot the only long clear runs lead back: a
// corridor 0.6 m wide whose end is an arc 0.45 m around the robot, the goal beyond it. Every
// direction ahead is clear for 0.45 - (radius + margin) = 0.305 m, less than recovery_free (0.6
// m), straight ahead gaining the most toward the goal; only the way back has 0.6 m. Without
// recovery_min_free (0) the recovery turns the robot around; with it, drives it straight ahead.
TEST(SafetyShield, RecoveryDrivesTowardTheGoalWhereOnlyTheWayBackIsLong) {
  const auto s = wide_scene("[]");
  Observation obs = open_observation(*s, 2.0, 0.0);  // goal straight ahead
  for (std::size_t k = 0; k < obs.ranges.size(); ++k) {
    const double angle = -kPi + k * kPi / 180.0;
    const double end = 0.45 * std::abs(std::sin(angle)) < 0.3 && std::cos(angle) > 0.0 ? 0.45 : 1e9;
    const double side = std::abs(std::sin(angle)) > 1e-9 ? 0.3 / std::abs(std::sin(angle)) : 1e9;
    obs.ranges[k] = std::min({end, side, obs.ranges[k]});
  }
  auto recovery = [&](double min_free) {
    SafetyShieldConfig c = on();
    c.recovery_after = 3;
    c.recovery_min_free = min_free;
    SafetyShield shield(s->robot, s->lidar, s->sim.dt, c);
    for (int i = 0; i < 3; ++i) shield.filter(obs, {0.0, 0.0});  // standing: held
    EXPECT_EQ(shield.recoveries(), 1);
    return shield.filter(obs, {0.0, 0.0});
  };
  const SafetyShieldConfig defaults;
  const Action ahead = recovery(defaults.recovery_min_free);
  EXPECT_DOUBLE_EQ(ahead.v, defaults.recovery_speed);
  EXPECT_NEAR(ahead.omega, 0.0, 1e-9);
  const Action back = recovery(0.0);
  EXPECT_DOUBLE_EQ(back.v, 0.0);  // turning in place toward the way back
  EXPECT_GT(std::abs(back.omega), 1.0);
}

// The generalist's sensor (108 beams, 3.33 degrees apart) at the origin facing +x, and a spike
// (a 40-degree polygon tip, or a box corner) pointing at the robot between the beams at 0 and
// 3.33 degrees, its tip `tip` metres away.
Observation spike_observation(const std::string& obstacle, std::shared_ptr<const Scenario>& s) {
  s = std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\nstart: {x: 0.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 1.5, y: 1.5}\nlidar: {beams: 108, angle_min_deg: -180.0, angle_max_deg: "
      "176.6666666666667, range_max: 3.5}\nobstacles: [" +
          obstacle + "]\n",
      "spike"));
  Observation obs = open_observation(*s, 2.0, 0.0);
  Rng rng(1);
  scan(*s, Pose2{0.0, 0.0, 0.0}, 0.0, obs.ranges.data(), rng);
  return obs;
}

std::string spike_polygon(double tip, double half_angle) {
  const double a = 1.6666666666666667 * kPi / 180.0;  // between the beams at 0 and 3.33 degrees
  const Vec2 t{tip * std::cos(a), tip * std::sin(a)};
  const Vec2 p{t.x + 0.3 * std::cos(a + half_angle), t.y + 0.3 * std::sin(a + half_angle)};
  const Vec2 q{t.x + 0.3 * std::cos(a - half_angle), t.y + 0.3 * std::sin(a - half_angle)};
  char text[200];
  std::snprintf(text, sizeof(text),
                "{polygon: {points: [[%.6f, %.6f], [%.6f, %.6f], [%.6f, %.6f]]}}", t.x, t.y, p.x,
                p.y, q.x, q.y);
  return text;
}

// Driving straight at a spike whose tip lies between two beams: every hit point is farther than
// the tip, and an arc that keeps the margin from the hits alone comes within it of the tip. The
// shield's corner points (the faces' lines met between the beams) stop it; a command that keeps
// the margin from the true tip still passes.
TEST(SafetyShield, ACornerBetweenTwoBeamsIsKeptClearOf) {
  for (const double half : {20.0, 45.0}) {  // a polygon spike and a right-angled corner
    std::shared_ptr<const Scenario> s;
    const double tip = 0.2;
    const Observation obs = spike_observation(spike_polygon(tip, half * kPi / 180.0), s);
    double nearest_hit = 9.0;
    for (double r : obs.ranges) nearest_hit = std::min(nearest_hit, r);
    ASSERT_GT(nearest_hit, tip + 0.003) << half;  // the tip is between the beams
    SafetyShieldConfig c = on(0.3, 0.0265);       // keeps the centre 0.1315 m from every point
    SafetyShield shield(s->robot, s->lidar, s->sim.dt, c);
    shield.filter(obs, {0.0, s->robot.v_max});  // takes in the hit points within reach of v_max
    // Straight ahead for 0.3 s (no acceleration limit): the centre ends `travel` metres on.
    auto v_for = [&](double travel) { return travel / 0.3; };
    ASSERT_LE(v_for(tip - 0.1315 + 0.002), s->robot.v_max);
    const double clear = 0.1315;
    // Within the margin of the tip, outside it of every hit: unsafe only with the corner points.
    const double inside = tip - clear + 0.002;
    ASSERT_GT(nearest_hit - inside, clear) << half;
    EXPECT_FALSE(shield.safe(0.0, v_for(inside))) << half << " deg spike, travel " << inside;
    // A millimetre and a half short of the margin from the tip: safe.
    EXPECT_TRUE(shield.safe(0.0, v_for(tip - clear - 0.0015))) << half;
  }
}

// A flat wall and circles get no points in front of their surfaces beyond a fraction of a
// millimetre: the corner points do not close the 0.27-0.28 m passages of cellular worlds.
TEST(SafetyShield, CornerPointsStayOnFlatWallsAndCircles) {
  for (const char* obstacle : {"{box: {x: 0.32, y: 0.0, width: 0.2, height: 2.0, yaw: 0.3}}",
                               "{circle: {x: 0.225, y: 0.01, radius: 0.075}}",
                               "{circle: {x: 0.3, y: -0.05, radius: 0.15}}"}) {
    std::shared_ptr<const Scenario> s;
    const Observation obs = spike_observation(obstacle, s);
    SafetyShield shield(s->robot, s->lidar, s->sim.dt, on(0.3, 0.0265));
    shield.filter(obs, {0.0, s->robot.v_max});
    // The largest straight travel the shield allows, against the exact one for the true surface.
    const double most = 0.3 * s->robot.v_max;
    double allowed = 0.0;
    for (double travel = 0.0; travel < most; travel += 0.0002) {
      if (!shield.safe(0.0, travel / 0.3)) break;
      allowed = travel;
    }
    double exact = 0.0;
    for (double travel = 0.0; travel < most; travel += 0.0002) {
      bool clear = true;
      for (double u = 0.0; u <= travel + 1e-12 && clear; u += 0.0002) {
        const double d = clearance(*s, {u, 0.0}, 0.0);
        clear = d >= 0.1315;
      }
      if (!clear) break;
      exact = travel;
    }
    ASSERT_LT(exact, most - 0.001) << obstacle;      // the surface limits the travel
    EXPECT_LE(allowed, exact + 0.0005) << obstacle;  // never past the true surface's margin
    EXPECT_GE(allowed, exact - 0.0012) << obstacle;  // and at most ~1 mm short of it
  }
}

// Random commands among circles, boxes and a polygon seen by a 360-beam scan: without the shield
// they collide; with it no episode may end in a collision (contact, or a reading below the
// paper's c_o = 0.13 m, which the default margin keeps), and the robot stays off every surface.
TEST(ShieldedPolicy, RandomCommandsNeverCollideWithStaticObstacles) {
  const auto s = wide_scene(
      "[{circle: {x: 0.0, y: 0.3, radius: 0.15}}, {circle: {x: -0.4, y: -0.6, radius: 0.1}},"
      " {circle: {x: 0.8, y: -0.2, radius: 0.25}}, {box: {x: 0.3, y: 1.0, width: 0.8, height: 0.2,"
      " yaw: 0.6}}, {polygon: {points: [[-1.2, 0.8], [-0.6, 0.9], [-0.9, 1.4]]}}]",
      "sim: {dt: 0.1}\nmax_steps: 300\n");
  int unshielded_collisions = 0, interventions = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Wild raw(s->robot, seed);
    unshielded_collisions += roll_out(s, raw).trajectory.outcome == Outcome::kCollision;
    Wild inner(s->robot, seed);
    SafetyShieldConfig c = on();
    c.steer_samples = seed % 2 == 0 ? 15 : 0;  // both modes
    ShieldedPolicy shielded(inner, s->robot, s->lidar, s->sim.dt, c);
    const auto r = roll_out(s, shielded);
    EXPECT_NE(r.trajectory.outcome, Outcome::kCollision)
        << "seed " << seed << " at " << r.trajectory.poses.back().x << ", "
        << r.trajectory.poses.back().y << " step " << r.trajectory.steps();
    EXPECT_GT(r.min_clearance, 0.0) << "seed " << seed;
    interventions += shielded.episode_interventions();
  }
  EXPECT_GE(unshielded_collisions, 6);
  EXPECT_GT(interventions, 0);
}

}  // namespace
}  // namespace sacnav

namespace sacnav {
namespace {

// A mover crossing the straight line to the goal just when a robot driving it at full speed gets
// there (x = 0 at t = 3 s): the static shield lets it collide at the crossing. At 0.5 m/s the
// mover check keeps the robot clear of it more than a second longer, but not to the end: the
// cheapest clear candidate turns away along the mover's path and the mover catches up. At
// 0.3 m/s it does not help at all (collision at 3.3 s against 3.4 s): known limits
// (safety_shield.hpp, docs/SCENARIOS.md), not hidden by this test.
std::shared_ptr<const Scenario> crossing_scene(double speed) {
  return std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\nstart: {x: -1.02, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 1.5, y: 0.0}\n"
      "lidar: {beams: 108, angle_min_deg: -180.0, angle_max_deg: 176.6666667, range_max: 3.5}\n"
      "obstacles: [{circle: {x: 0.0, y: " +
          std::to_string(1.02 / 0.34 * speed) +
          ", radius: 0.2}, motion: {type: linear, velocity: [0.0, " + std::to_string(-speed) +
          "]}}]\n",
      "shield_test"));
}

/// Full speed, turning toward the goal.
class Seek final : public Policy {
 public:
  Action act(const Observation& obs) override {
    return {std::clamp(3.0 * obs.goal_angle, -2.0, 2.0), 0.34};
  }
  std::string name() const override { return "seek"; }
};

TEST(ShieldedPolicy, TrackedMoversKeepTheRobotClearOfAFastCrossingLonger) {
  for (double speed : {0.2, 0.3, 0.4, 0.5}) {
    const auto s = crossing_scene(speed);
    Seek straight;
    const auto raw = roll_out(s, straight);
    ASSERT_EQ(raw.trajectory.outcome, Outcome::kCollision);
    EXPECT_TRUE(raw.trajectory.collision_moving);
    SafetyShieldConfig static_only = on(0.3, 0.03);
    static_only.steer_samples = 21;
    ShieldedPolicy without(straight, s->robot, s->lidar, s->sim.dt, static_only);
    const auto a = roll_out(s, without);
    ASSERT_EQ(a.trajectory.outcome, Outcome::kCollision);
    SafetyShieldConfig movers = static_only;
    movers.mover_horizon = 1.5;
    ShieldedPolicy with(straight, s->robot, s->lidar, s->sim.dt, movers);
    const auto b = roll_out(s, with);
    EXPECT_GT(with.episode_interventions(), 0);
    EXPECT_EQ(b.trajectory.outcome, Outcome::kGoal) << speed;
  }
}

/// Stands still, turning nowhere: whatever comes at it.
class Stand final : public Policy {
 public:
  Action act(const Observation&) override { return {0.0, 0.0}; }
  std::string name() const override { return "stand"; }
};

TEST(ShieldedPolicy, ARevolvingDoorsSweepIsLeftInTime) {
  // A robot standing 0.55 m from the pivot of a 1.0 m door that turns at 0.8 rad/s: the door's
  // end reaches it after about 1.9 s. The static shield lets it stand (standing is safe against
  // a static scan); the mover check without rotating lines does not see the door as moving
  // (it is wider than max_extent); with them the robot leaves the sweep in time.
  const auto s = std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 4.0, height: 4.0}\nstart: {x: -0.55, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 1.5, y: 1.7}\n"
      "lidar: {beams: 108, angle_min_deg: -180.0, angle_max_deg: 176.6666667, range_max: 3.5}\n"
      "obstacles: [{box: {x: 0.0, y: 0.0, width: 1.0, height: 0.08, yaw: 1.6}, motion: {type: "
      "rotate, yaw_rate: 0.8}}]\n",
      "shield_test"));
  Stand stand;
  const auto raw = roll_out(s, stand);
  ASSERT_EQ(raw.trajectory.outcome, Outcome::kCollision);
  EXPECT_TRUE(raw.trajectory.collision_moving);
  SafetyShieldConfig movers = on(0.3, 0.03);
  movers.steer_samples = 21;
  movers.mover_horizon = 1.5;
  SafetyShieldConfig without = movers;
  without.tracker.line_max_extent = 0.0;
  ShieldedPolicy blind(stand, s->robot, s->lidar, s->sim.dt, without);
  const auto a = roll_out(s, blind);
  EXPECT_EQ(a.trajectory.outcome, Outcome::kCollision);
  ShieldedPolicy seeing(stand, s->robot, s->lidar, s->sim.dt, movers);
  const auto b = roll_out(s, seeing);
  EXPECT_NE(b.trajectory.outcome, Outcome::kCollision)
      << "collision at step " << b.trajectory.steps();
  EXPECT_GT(seeing.episode_interventions(), 0);
}

TEST(SafetyShield, WithoutTrackedMoversTheMoverCheckChangesNothing) {
  // Walls only (no small objects the tracker could take for movers): mover_horizon > 0 gives the
  // commands of the static shield, step for step.
  const auto s = wide_scene(
      "[{box: {x: 0.0, y: 0.3, width: 0.2, height: 1.5, yaw: 0.0}},"
      " {box: {x: 1.0, y: -1.0, width: 1.5, height: 0.2, yaw: 0.5}}]");
  SafetyShieldConfig a = on(0.3, 0.03);
  a.steer_samples = 21;
  a.recovery_after = 10;
  SafetyShieldConfig b = a;
  b.mover_horizon = 1.5;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Wild wa(s->robot, seed), wb(s->robot, seed);
    ShieldedPolicy pa(wa, s->robot, s->lidar, s->sim.dt, a);
    ShieldedPolicy pb(wb, s->robot, s->lidar, s->sim.dt, b);
    const auto ra = roll_out(s, pa), rb = roll_out(s, pb);
    ASSERT_EQ(ra.trajectory.actions.size(), rb.trajectory.actions.size()) << seed;
    for (std::size_t k = 0; k < ra.trajectory.actions.size(); ++k) {
      ASSERT_EQ(ra.trajectory.actions[k].omega, rb.trajectory.actions[k].omega) << k;
      ASSERT_EQ(ra.trajectory.actions[k].v, rb.trajectory.actions[k].v) << k;
    }
  }
}

}  // namespace
}  // namespace sacnav
