// Geodesic distance field (include/sacnav/env/distance_field.hpp): the per-world cost (rasterize
// and propagate), the per-episode cost (a new goal), the per-step cost (one lookup), and the
// error against the exact shortest path, on the paper scenes and a dense 6.5 x 15 m world.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/env/distance_field.hpp"
#include "sacnav/eval/shortest_path.hpp"

namespace sacnav {
namespace {

const char* const kScenes[] = {"obstacle_free", "discrete", "one_shape", "u_shape",
                               "mixed_1",       "mixed_2",  "lab",       "dense"};
constexpr int kSceneCount = 8;

/// 6.5 x 15 m with 120 cylinders and 60 boxes (a fixed draw), start and goal at the two ends.
Scenario dense_world() {
  Scenario s;
  s.name = "dense";
  s.source = "bench";
  s.arena_width = 6.5;
  s.arena_height = 15.0;
  s.start = {0.0, -6.8, 1.5707963};
  s.goal = {0.0, 6.8};
  Rng rng(20261213);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  for (int k = 0; k < 180; ++k) {
    Obstacle o;
    const Vec2 c{uniform(-3.0, 3.0), uniform(-6.2, 6.2)};
    if (k < 120) {
      o.kind = Obstacle::Kind::kCircle;
      o.circle = {c, uniform(0.08, 0.25)};
    } else {
      o.kind = Obstacle::Kind::kBox;
      o.box_center = c;
      o.box_width = uniform(0.1, 0.9);
      o.box_height = uniform(0.1, 0.3);
      o.box_yaw = uniform(-kPi, kPi);
      o.polygon = box_polygon(c, o.box_width, o.box_height, o.box_yaw);
    }
    s.obstacles.push_back(o);
  }
  s.compile();
  return s;
}

std::shared_ptr<const Scenario> load(int index) {
  if (std::string(kScenes[index]) == "dense")
    return std::make_shared<const Scenario>(dense_world());
  return std::make_shared<const Scenario>(load_scenario(
      std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + kScenes[index] + ".yaml"));
}

/// Free points with `margin` metres of room beyond the robot radius, on a 0.1 m lattice.
std::vector<Vec2> free_points(const Scenario& s, double margin) {
  std::vector<Vec2> points;
  for (double x = -s.half_width() + 0.05; x < s.half_width(); x += 0.1) {
    for (double y = -s.half_height() + 0.05; y < s.half_height(); y += 0.1) {
      if (!disc_in_collision(s, {x, y}, s.robot.radius + margin, 0.0)) points.push_back({x, y});
    }
  }
  return points;
}

/// The whole build for a new world: rasterization and propagation from the scene's goal.
void geodesic_build(benchmark::State& state, int scene) {
  const auto scenario = load(scene);
  for (auto _ : state) {
    const GeodesicField field(*scenario, scenario->robot.radius);
    benchmark::DoNotOptimize(field.reached_node_count());
  }
  const GeodesicField field(*scenario, scenario->robot.radius);
  state.counters["nodes"] = field.columns() * field.rows();
}

/// set_goal: the per-episode cost when only the goal changes (goals cycle over free points).
void geodesic_set_goal(benchmark::State& state, int scene) {
  const auto scenario = load(scene);
  GeodesicField field(*scenario, scenario->robot.radius);
  const std::vector<Vec2> goals = free_points(*scenario, 0.05);
  std::size_t k = 0;
  for (auto _ : state) {
    field.set_goal(goals[(k += 97) % goals.size()]);
    benchmark::DoNotOptimize(field.reached_node_count());
  }
}

/// distance(): the per-step cost (random points in the arena, obstacles included).
void geodesic_lookup(benchmark::State& state, int scene) {
  const auto scenario = load(scene);
  const GeodesicField field(*scenario, scenario->robot.radius);
  Rng rng(7);
  std::vector<Vec2> points(4096);
  for (Vec2& p : points) {
    p = {(rng.uniform() - 0.5) * scenario->arena_width,
         (rng.uniform() - 0.5) * scenario->arena_height};
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.distance(points[k++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}

/// Error against ShortestPathGraph from every free point (5 cm of room) to the scene's goal, for
/// the cell size in metres given as range(0) millimetres. Reported as counters (metres).
void geodesic_error(benchmark::State& state, int scene) {
  const auto scenario = load(scene);
  const double cell = static_cast<double>(state.range(0)) / 1000.0;
  const ShortestPathGraph graph(*scenario, scenario->robot.radius);
  const std::vector<Vec2> points = free_points(*scenario, 0.05);
  std::vector<double> errors;
  std::vector<double> relative;
  for (auto _ : state) {
    const GeodesicField field(*scenario, scenario->robot.radius, cell);
    errors.clear();
    relative.clear();
    for (const Vec2& p : points) {
      const ShortestPath exact = graph.find(p, scenario->goal);
      if (!exact.found) continue;
      const double e = field.distance(p) - exact.length;
      errors.push_back(std::abs(e));
      if (exact.length > 0.5) relative.push_back(e / exact.length);
    }
  }
  double sum = 0.0;
  for (double e : errors) sum += e;
  std::sort(errors.begin(), errors.end());
  std::sort(relative.begin(), relative.end());
  state.counters["points"] = static_cast<double>(errors.size());
  state.counters["mean_abs_m"] = sum / static_cast<double>(errors.size());
  state.counters["p95_abs_m"] = errors[errors.size() * 95 / 100];
  state.counters["max_abs_m"] = errors.back();
  state.counters["rel_min"] = relative.empty() ? 0.0 : relative.front();
  state.counters["rel_max"] = relative.empty() ? 0.0 : relative.back();
}

const bool registered = [] {
  for (int s = 0; s < kSceneCount; ++s) {
    const std::string scene = kScenes[s];
    benchmark::RegisterBenchmark(("BM_GeodesicBuild/" + scene).c_str(), [s](benchmark::State& st) {
      geodesic_build(st, s);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_GeodesicSetGoal/" + scene).c_str(),
                                 [s](benchmark::State& st) { geodesic_set_goal(st, s); })
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_GeodesicLookup/" + scene).c_str(),
                                 [s](benchmark::State& st) { geodesic_lookup(st, s); });
    // The exact reference takes ~40 ms per query in the dense world (6 min for its 4936 points):
    // its error is measured on request only (docs/BENCHMARKS.md).
    if (scene == "dense") continue;
    benchmark::RegisterBenchmark(("BM_GeodesicError/" + scene).c_str(),
                                 [s](benchmark::State& st) { geodesic_error(st, s); })
        ->Arg(50)
        ->Arg(25)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace sacnav
