// One plan of the explored planner (ExploredPlanner::plan: A* on the 5 cm grid), the call the ROS
// node makes in its scan callback with `global_plan: explored` and the evaluator with
// `--global-plan explored`. Map: a box of W x W/2 metres (the node's map is the box around robot
// and goal plus explored_map_margin, 10 m, on every side) with random circles (radius 0.1-0.3 m,
// one per 4 m^2, a fixed seed) whose outlines are marked as seen, and a plan from the middle of the
// left edge to the middle of the right one. Args: {W metres, wall}: wall 1 adds a wall across the
// middle, open only in its top metre, so A* searches much of the left half before going round (a
// dead end seen late; the slow case).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/env/explored_plan.hpp"

namespace sacnav {
namespace {

void BM_ExploredPlan(benchmark::State& state) {
  const double width = static_cast<double>(state.range(0)), height = 0.5 * width;
  ExploredPlanner planner(width, height, 0.105);
  const Vec2 from{-0.5 * width + 0.5, 0.0}, goal{0.5 * width - 0.5, 0.0};
  planner.reset(goal);
  Rng rng(7);
  std::vector<double> x, y;
  const int circles = static_cast<int>(width * height / 4.0);
  for (int i = 0; i < circles; ++i) {
    const double cx = rng.uniform(-0.5 * width + 1.5, 0.5 * width - 1.5);
    const double cy = rng.uniform(-0.5 * height + 0.5, 0.5 * height - 0.5);
    const double r = rng.uniform(0.1, 0.3);
    for (int k = 0; k < 24; ++k) {
      const double a = 2.0 * kPi * k / 24;
      x.push_back(cx + r * std::cos(a));
      y.push_back(cy + r * std::sin(a));
    }
  }
  if (state.range(1) == 1) {
    for (double wy = -0.5 * height; wy <= 0.5 * height - 1.0; wy += 0.02) {
      x.push_back(0.0);
      y.push_back(wy);
    }
  }
  planner.observe(x.data(), y.data(), static_cast<int>(x.size()));
  std::vector<Vec2> path;
  if (!planner.plan(from, path)) state.SkipWithError("no path");
  for (auto _ : state) {
    planner.plan(from, path);
    benchmark::DoNotOptimize(path.data());
  }
  state.counters["nodes"] = (std::floor(width / 0.05) + 1) * (std::floor(height / 0.05) + 1);
  state.counters["marked_cells"] = planner.marked_cells();
  state.counters["path_points"] = static_cast<double>(path.size());
}
BENCHMARK(BM_ExploredPlan)->ArgsProduct({{10, 20, 40}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sacnav
