// Simulator and environment throughput on one core: env steps per second per paper scene with the
// paper's 10 beams and with a 360-beam scan, and raw rays per second; env steps on generated dense
// worlds (~300 obstacles) with the grid broad phase and with brute force.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "sacnav/env/nav_env.hpp"
#include "sacnav/sim/sim.hpp"

#include "dense_worlds.hpp"

namespace sacnav {
namespace {

const char* const kScenes[] = {"obstacle_free", "discrete", "one_shape", "u_shape",
                               "mixed_1",       "mixed_2",  "lab"};

Scenario load(int index, int beams) {
  Scenario s = load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + kScenes[index] +
                             ".yaml");
  if (beams != 10) {
    s.lidar.beams = beams;
    s.lidar.angle_min_deg = -180.0;
    s.lidar.angle_max_deg = 179.0;
    s.compile();
  }
  return s;
}

using bench::dense_world;

/// Steps the env with a fixed pseudo-random action sequence; episodes that end are reset (sampled
/// start/goal so that the robot visits the whole scene rather than one corridor).
void env_steps_in(benchmark::State& state, std::shared_ptr<const Scenario> scenario) {
  EnvConfig config;
  config.start_goal = StartGoalMode::kSampled;
  NavEnv env(scenario, config);
  env.reset(1);
  Rng rng(2);
  std::vector<Action> actions(4096);
  for (auto& a : actions) a = {rng.uniform(-2.0, 2.0), rng.uniform(0.0, 0.34)};
  std::size_t i = 0;
  std::int64_t resets = 0;
  for (auto _ : state) {
    const StepResult r = env.step(actions[i++ & 4095]);
    benchmark::DoNotOptimize(r.reward);
    if (r.outcome != Outcome::kRunning) {
      env.reset();
      ++resets;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episodes"] = static_cast<double>(resets);
}

void env_steps(benchmark::State& state, int scene, int beams) {
  env_steps_in(state, std::make_shared<const Scenario>(load(scene, beams)));
}

/// sim::step on a generated dense world with a random action sequence; reset to the start on
/// collision.
void dense_sim_steps(benchmark::State& state, int world) {
  const Scenario& s = dense_world(world);
  SimState sim;
  Rng rng(2);
  reset_state(s, sim, s.start, rng);
  std::vector<Action> actions(4096);
  for (auto& a : actions) a = {rng.uniform(-2.0, 2.0), rng.uniform(0.0, 0.34)};
  std::size_t i = 0;
  for (auto _ : state) {
    step(s, sim, actions[i++ & 4095], rng);
    benchmark::DoNotOptimize(sim.ranges.data());
    if (sim.collided) reset_state(s, sim, s.start, rng);
  }
  state.SetItemsProcessed(state.iterations());
}

/// A generated dense world; `brute_force` drops the grid broad phase (the search before it).
void dense_env_steps(benchmark::State& state, int world, bool brute_force) {
  Scenario s = dense_world(world);
  if (brute_force) s.geometry.grid = SceneGeometry::Grid{};
  state.counters["obstacles"] = static_cast<double>(s.obstacles.size());
  env_steps_in(state, std::make_shared<const Scenario>(std::move(s)));
}

/// mixed_1 (6 x 6 m, the paper's largest scene) with 10 moving obstacles: 4 linear, 2 waypoint
/// paths, 2 random walks, 2 revolving doors (issue 15).
Scenario moving_scene() {
  Scenario s = load(4, 10);
  const Scenario movers = parse_scenario(R"(
name: movers
arena: {width: 6.0, height: 6.0}
start: {x: -2.0, y: 2.0, yaw: 0.0}
goal: {x: 2.0, y: -2.0}
obstacles:
  - circle: {x: 0.0, y: -2.5, radius: 0.2}
    motion: {type: linear, velocity: [0.4, 0.3]}
  - circle: {x: -2.5, y: 0.0, radius: 0.2}
    motion: {type: linear, velocity: [-0.3, 0.45]}
  - circle: {x: 1.0, y: 1.0, radius: 0.15}
    motion: {type: linear, velocity: [0.5, -0.1]}
  - circle: {x: 0.0, y: 0.3, radius: 0.25}
    motion: {type: linear, velocity: [0.2, 0.2]}
  - circle: {x: -1.0, y: -1.0, radius: 0.2}
    motion: {type: waypoints, points: [[1.0, -1.0], [1.0, 1.0]], speed: 0.4}
  - circle: {x: 2.4, y: 2.4, radius: 0.15}
    motion: {type: waypoints, points: [[0.5, 2.4]], speed: 0.5, mode: ping_pong, pause: 0.5}
  - circle: {x: -1.5, y: -2.0, radius: 0.2}
    motion: {type: random_walk, speed_min: 0.1, speed_max: 0.5, turn_rate_min: -1.0, turn_rate_max: 1.0}
  - circle: {x: 1.5, y: 0.0, radius: 0.2}
    motion: {type: random_walk, speed_min: 0.1, speed_max: 0.5, turn_rate_min: -1.0, turn_rate_max: 1.0}
  - box: {x: 0.0, y: 1.5, width: 0.8, height: 0.08}
    motion: {type: rotate, yaw_rate: 0.8}
  - box: {x: -2.0, y: -0.5, width: 1.0, height: 0.08}
    motion: {type: rotate, yaw_rate: -0.6}
)",
                                         "bench movers");
  s.obstacles.insert(s.obstacles.end(), movers.obstacles.begin(), movers.obstacles.end());
  validate_scenario(s);
  s.compile();
  return s;
}

/// BM_EnvStepMoving: the env step of BM_EnvStep/mixed_1 with the 10 moving obstacles;
/// BM_SimStepMoving: the simulator step alone (reset to the start on collision).
void moving_env_steps(benchmark::State& state) {
  env_steps_in(state, std::make_shared<const Scenario>(moving_scene()));
}

void moving_sim_steps(benchmark::State& state) {
  const Scenario s = moving_scene();
  SimState sim;
  Rng rng(2);
  reset_state(s, sim, s.start, rng);
  std::vector<Action> actions(4096);
  for (auto& a : actions) a = {rng.uniform(-2.0, 2.0), rng.uniform(0.0, 0.34)};
  std::size_t i = 0;
  std::int64_t collisions = 0;
  for (auto _ : state) {
    step(s, sim, actions[i++ & 4095], rng);
    benchmark::DoNotOptimize(sim.ranges.data());
    if (sim.collided) {
      collisions += sim.collided_moving ? 1 : 0;
      reset_state(s, sim, s.start, rng);
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["moving_collisions"] = static_cast<double>(collisions);
}

/// Rays per second: a 360-beam scan alone from random poses, counted per ray.
void rays(benchmark::State& state, int scene) {
  const Scenario s = load(scene, 360);
  Rng rng(3);
  std::vector<Pose2> poses(1024);
  for (auto& p : poses) {
    p = {rng.uniform(-0.4 * s.arena_width, 0.4 * s.arena_width),
         rng.uniform(-0.4 * s.arena_height, 0.4 * s.arena_height), rng.uniform(-kPi, kPi)};
  }
  std::vector<double> out(360);
  std::size_t i = 0;
  for (auto _ : state) {
    scan(s, poses[i++ & 1023], 0.0, out.data(), rng);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * 360);
}

// Named BM_EnvStep/<scene>, BM_EnvStep360/<scene>, BM_Rays360/<scene>.
const int kRegistered = [] {
  for (int i = 0; i < 7; ++i) {
    const std::string scene = kScenes[i];
    benchmark::RegisterBenchmark(("BM_EnvStep/" + scene).c_str(), [i](benchmark::State& st) {
      env_steps(st, i, 10);
    })->MinWarmUpTime(0.2);
    benchmark::RegisterBenchmark(("BM_EnvStep360/" + scene).c_str(), [i](benchmark::State& st) {
      env_steps(st, i, 360);
    })->MinWarmUpTime(0.2);
    benchmark::RegisterBenchmark(("BM_Rays360/" + scene).c_str(), [i](benchmark::State& st) {
      rays(st, i);
    })->MinWarmUpTime(0.2);
  }
  // BM_SimStepDense/<world>: the simulator step alone (no env, no resets but after collisions).
  for (int w = 0; w < 2; ++w) {
    benchmark::RegisterBenchmark(
        (std::string("BM_SimStepDense/") + (w == 0 ? "cellular" : "clutter")).c_str(),
        [w](benchmark::State& st) { dense_sim_steps(st, w); })
        ->MinWarmUpTime(0.2);
  }
  benchmark::RegisterBenchmark("BM_EnvStepMoving/mixed_1+10", moving_env_steps)->MinWarmUpTime(0.2);
  benchmark::RegisterBenchmark("BM_SimStepMoving/mixed_1+10", moving_sim_steps)->MinWarmUpTime(0.2);
  // BM_EnvStepDense/<world> and BM_EnvStepDenseBrute/<world>: 10 beams, generated worlds.
  const char* const worlds[] = {"cellular", "clutter"};
  for (int w = 0; w < 2; ++w) {
    benchmark::RegisterBenchmark((std::string("BM_EnvStepDense/") + worlds[w]).c_str(),
                                 [w](benchmark::State& st) { dense_env_steps(st, w, false); })
        ->MinWarmUpTime(0.2);
    benchmark::RegisterBenchmark((std::string("BM_EnvStepDenseBrute/") + worlds[w]).c_str(),
                                 [w](benchmark::State& st) { dense_env_steps(st, w, true); })
        ->MinWarmUpTime(0.2);
  }
  return 0;
}();

}  // namespace
}  // namespace sacnav
