// The uniform-grid broad phase (SceneGeometry::grid) gives bit-for-bit the results of the
// brute-force search: scans, single rays, collisions and clearances on generated dense worlds,
// with temporary obstacles too.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "sacnav/sim/sim.hpp"
#include "sacnav/worlds/generator.hpp"

namespace sacnav {
namespace {

/// Generated once per test program (the exact solvability check is the slow part).
const std::vector<Scenario>& dense_worlds() {
  static const std::vector<Scenario> worlds = [] {
    std::vector<Scenario> list;
    GeneratorConfig c;
    c.family = "cellular";
    c.cellular.columns = 40;
    list.push_back(generate_world(c, 1));
    c.cellular.shape = "box";
    list.push_back(generate_world(c, 2));
    c.family = "clutter";
    c.clutter.width = 5.0;
    c.clutter.height = 4.0;
    c.clutter.density = 0.15;
    c.clutter.size_min = 0.08;
    c.clutter.size_max = 0.2;
    list.push_back(generate_world(c, 3));
    c.family = "traps";
    list.push_back(generate_world(c, 4));
    c.family = "rooms";
    list.push_back(generate_world(c, 5));
    // A clutter world where a third of the obstacles come and go.
    c.family = "clutter";
    Scenario temporary = generate_world(c, 6);
    for (std::size_t i = 0; i < temporary.obstacles.size(); i += 3) {
      temporary.obstacles[i].appear_at = 2.0 + 0.1 * static_cast<double>(i % 7);
      if (i % 2 == 0) temporary.obstacles[i].vanish_at = 6.0 + 0.1 * static_cast<double>(i % 5);
    }
    temporary.compile();
    list.push_back(temporary);
    return list;
  }();
  return worlds;
}

Scenario without_grid(const Scenario& s) {
  Scenario brute = s;
  brute.geometry.grid = SceneGeometry::Grid{};
  return brute;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(BroadPhase, DenseWorldsGetAGridAndSmallScenesDoNot) {
  for (const Scenario& s : dense_worlds()) EXPECT_FALSE(s.geometry.grid.empty()) << s.name;
  const Scenario paper =
      load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/obstacle_free.yaml");
  EXPECT_TRUE(paper.geometry.grid.empty());
}

TEST(BroadPhase, ScansMatchBruteForceBitForBit) {
  long rays = 0;
  for (Scenario s : dense_worlds()) {
    for (const double range_max : {3.5, 12.0}) {
      s.lidar.beams = 360;
      s.lidar.angle_min_deg = -180.0;
      s.lidar.angle_max_deg = 179.0;
      s.lidar.range_max = range_max;
      s.compile();
      const Scenario brute = without_grid(s);
      Rng rng(17);
      std::vector<double> fast(360), slow(360);
      for (int k = 0; k < 60; ++k) {
        // Poses over the whole arena (inside obstacles too) and a few just outside it.
        const double margin = k % 10 == 0 ? 0.2 : 0.0;
        const Pose2 pose{rng.uniform(-s.half_width() - margin, s.half_width() + margin),
                         rng.uniform(-s.half_height() - margin, s.half_height() + margin),
                         rng.uniform(-kPi, kPi)};
        const double time = rng.uniform(0.0, 10.0);
        Rng unused(0);
        scan(s, pose, time, fast.data(), unused);
        scan(brute, pose, time, slow.data(), unused);
        for (int i = 0; i < 360; ++i) {
          ASSERT_TRUE(same_bits(fast[i], slow[i]))
              << s.name << " pose (" << pose.x << ", " << pose.y << ", " << pose.yaw << ") beam "
              << i << ": " << fast[i] << " vs " << slow[i];
        }
        rays += 360;
      }
    }
  }
  EXPECT_GE(rays, 10000);
}

TEST(BroadPhase, SingleRaysMatchBruteForceBitForBit) {
  for (const Scenario& s : dense_worlds()) {
    const Scenario brute = without_grid(s);
    Rng rng(5);
    for (int k = 0; k < 3000; ++k) {
      const Vec2 origin{rng.uniform(-s.half_width(), s.half_width()),
                        rng.uniform(-s.half_height(), s.half_height())};
      const double angle = k % 50 == 0 ? kPi / 2.0 * static_cast<double>(k % 4)  // axis-aligned
                                       : rng.uniform(-kPi, kPi);
      const Vec2 dir{std::cos(angle), std::sin(angle)};
      const double time = rng.uniform(0.0, 10.0);
      const double max_range = k % 3 == 0 ? 100.0 : rng.uniform(0.1, 5.0);
      const double a = cast_ray(s, origin, dir, time, max_range);
      const double b = cast_ray(brute, origin, dir, time, max_range);
      ASSERT_TRUE(same_bits(a, b)) << s.name << " ray " << k << ": " << a << " vs " << b;
    }
  }
}

TEST(BroadPhase, CollisionsAndClearanceMatchBruteForce) {
  for (const Scenario& s : dense_worlds()) {
    const Scenario brute = without_grid(s);
    Rng rng(9);
    int collisions = 0;
    for (int k = 0; k < 20000; ++k) {
      const Vec2 p{rng.uniform(-s.half_width(), s.half_width()),
                   rng.uniform(-s.half_height(), s.half_height())};
      const double radius = k % 4 == 0 ? 0.0 : rng.uniform(0.01, 0.5);
      const double time = rng.uniform(0.0, 10.0);
      const bool hit = disc_in_collision(s, p, radius, time);
      ASSERT_EQ(hit, disc_in_collision(brute, p, radius, time)) << s.name << " point " << k;
      collisions += hit ? 1 : 0;
      if (k % 4 == 1) {
        const double a = clearance(s, p, time), b = clearance(brute, p, time);
        ASSERT_TRUE(same_bits(a, b)) << s.name << " clearance " << k << ": " << a << " vs " << b;
      }
    }
    EXPECT_GT(collisions, 100) << s.name;  // the test visits obstacles, not only free floor
  }
}

TEST(BroadPhase, SteppingMatchesBruteForce) {
  for (const Scenario& s : dense_worlds()) {
    const Scenario brute = without_grid(s);
    SimState a, b;
    Rng rng_a(3), rng_b(3), actions(4);
    reset_state(s, a, s.start, rng_a);
    reset_state(brute, b, brute.start, rng_b);
    for (int k = 0; k < 2000; ++k) {
      const Action act{actions.uniform(-2.0, 2.0), actions.uniform(0.0, 0.34)};
      step(s, a, act, rng_a);
      step(brute, b, act, rng_b);
      ASSERT_EQ(a.collided, b.collided);
      ASSERT_TRUE(same_bits(a.pose.x, b.pose.x) && same_bits(a.pose.y, b.pose.y));
      for (std::size_t i = 0; i < a.ranges.size(); ++i)
        ASSERT_TRUE(same_bits(a.ranges[i], b.ranges[i]));
      if (a.collided) {
        reset_state(s, a, s.start, rng_a);
        reset_state(brute, b, brute.start, rng_b);
      }
    }
  }
}

}  // namespace
}  // namespace sacnav
