// Guards the simulator against silent behaviour changes (after Box2D's test_determinism.c): a fixed
// scripted run through every paper scene, hashed. If a change to the simulator is intended, update
// the constant and say why in the commit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sacnav/sim/sim.hpp"

namespace sacnav {
namespace {

std::uint64_t fnv1a(std::uint64_t hash, double value) {
  unsigned char bytes[sizeof(double)];
  std::memcpy(bytes, &value, sizeof value);
  for (unsigned char b : bytes) {
    hash ^= b;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::uint64_t scripted_run_hash(Scenario s, double noise) {
  s.lidar.noise_stddev = noise;
  SimState st;
  Rng rng(1234);
  reset_state(s, st, s.start, rng);
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (int i = 0; i < 400; ++i) {
    // A deterministic wandering script: sinusoidal turning, speed from the front reading.
    const double omega = 1.5 * std::sin(0.05 * i) + rng.uniform(-0.5, 0.5);
    const double v = st.ranges[st.ranges.size() / 2] > 0.4 ? 0.3 : 0.05;
    step(s, st, {omega, v}, rng);
    if (st.collided) reset_state(s, st, s.start, rng);
    hash = fnv1a(hash, st.pose.x);
    hash = fnv1a(hash, st.pose.y);
    hash = fnv1a(hash, st.pose.yaw);
    for (double r : st.ranges) hash = fnv1a(hash, r);
    // Moving obstacles (none in the paper scenes: their hash is unchanged).
    for (const Pose2& p : st.obstacle_poses) {
      hash = fnv1a(hash, p.x);
      hash = fnv1a(hash, p.y);
      hash = fnv1a(hash, p.yaw);
    }
  }
  return hash;
}

std::uint64_t scripted_run_hash(const std::string& scene, double noise) {
  return scripted_run_hash(
      load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + scene + ".yaml"), noise);
}

/// mixed_1 with one moving obstacle of every kind.
Scenario moving_scene() {
  Scenario s = load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/mixed_1.yaml");
  const Scenario movers = parse_scenario(R"(
name: movers
arena: {width: 6.0, height: 6.0}
start: {x: -2.0, y: 2.0, yaw: 0.0}
goal: {x: 2.0, y: -2.0}
obstacles:
  - circle: {x: 0.0, y: -2.2, radius: 0.2}
    motion: {type: linear, velocity: [0.4, 0.3]}
  - circle: {x: -2.0, y: -1.0, radius: 0.15}
    motion: {type: waypoints, points: [[-1.0, -1.0], [-1.0, 0.0]], speed: 0.5, pause: 0.5, mode: ping_pong}
  - box: {x: 2.0, y: 1.5, width: 0.8, height: 0.1}
    motion: {type: rotate, yaw_rate: 0.7}
  - circle: {x: 1.0, y: 2.0, radius: 0.2}
    motion: {type: random_walk, speed_min: 0.1, speed_max: 0.4, turn_rate_min: -1.0, turn_rate_max: 1.0}
)",
                                         "movers");
  s.obstacles.insert(s.obstacles.end(), movers.obstacles.begin(), movers.obstacles.end());
  validate_scenario(s);
  s.compile();
  return s;
}

TEST(Determinism, SameSeedSameTrajectory) {
  EXPECT_EQ(scripted_run_hash("mixed_1", 0.02), scripted_run_hash("mixed_1", 0.02));
}

TEST(Determinism, ScriptedRunHashIsStable) {
  std::uint64_t combined = 0;
  for (const char* scene :
       {"obstacle_free", "discrete", "one_shape", "u_shape", "mixed_1", "mixed_2", "lab"}) {
    combined ^=
        scripted_run_hash(scene, 0.01) + 0x9e3779b97f4a7c15ULL + (combined << 6) + (combined >> 2);
  }
  EXPECT_EQ(combined, 0x2a94ea67993b24faULL) << std::hex << "hash 0x" << combined;
}

TEST(Determinism, MovingSceneSameSeedSameTrajectory) {
  EXPECT_EQ(scripted_run_hash(moving_scene(), 0.02), scripted_run_hash(moving_scene(), 0.02));
}

TEST(Determinism, MovingSceneHashIsStable) {
  const std::uint64_t hash = scripted_run_hash(moving_scene(), 0.01);
  EXPECT_EQ(hash, 0xa16f37a99469f7e7ULL) << std::hex << "hash 0x" << hash;
}

}  // namespace
}  // namespace sacnav
