// ros_global_plan: the global plan `sacnav eval --global-plan shortest` gives a scenario (the
// exact shortest path from the scenario's start to its goal, keeping `--clearance` metres beyond
// the robot radius where the world allows; GlobalPlanner), written as a nav_msgs/Path message in
// YAML, for `rostopic pub -l /plan nav_msgs/Path -f FILE` or the end-to-end test
// (tests/ros/e2e_generalist_test.py). No ROS needed.
//   ros_global_plan SCENARIO.yaml [--clearance 0.1] [--frame map] [--spacing 0.05]
// Exit 2 on bad input (file, option) or when the goal is unreachable.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "sacnav/eval/shortest_path.hpp"
#include "sacnav/sim/scenario.hpp"

namespace {

int usage(const char* message) {
  std::fprintf(stderr,
               "ros_global_plan: %s\nusage: ros_global_plan SCENARIO.yaml [--clearance M] "
               "[--frame FRAME] [--spacing M]\n",
               message);
  return 2;
}

bool parse_metres(const char* text, double& value) {
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value) && value >= 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path;
  std::string frame = "map";
  double clearance = 0.1;  // metres, EvalConfig::plan_clearance's default
  double spacing = 0.05;   // metres between poses on straight segments (0 = corners only)
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--clearance" && has_value) {
      if (!parse_metres(argv[++i], clearance)) return usage("--clearance: expected metres >= 0");
    } else if (arg == "--spacing" && has_value) {
      if (!parse_metres(argv[++i], spacing)) return usage("--spacing: expected metres >= 0");
    } else if (arg == "--frame" && has_value) {
      frame = argv[++i];
    } else if (!arg.empty() && arg[0] != '-' && scenario_path.empty()) {
      scenario_path = arg;
    } else {
      return usage(("unexpected argument '" + arg + "'").c_str());
    }
  }
  if (scenario_path.empty()) return usage("no scenario file");

  try {
    const sacnav::Scenario scenario = sacnav::load_scenario(scenario_path);
    const sacnav::GlobalPlanner planner(scenario, clearance, 0.0);
    const sacnav::ShortestPath path =
        planner.plan({scenario.start.x, scenario.start.y}, scenario.goal);
    if (!path.found) {
      std::fprintf(stderr, "ros_global_plan: %s: the goal is unreachable\n", scenario_path.c_str());
      return 2;
    }
    // Straight segments are split so that a plan follower sees poses every `spacing` metres,
    // as a grid-based global planner would publish them.
    std::vector<sacnav::Vec2> points{path.points.front()};
    for (std::size_t k = 1; k < path.points.size(); ++k) {
      const sacnav::Vec2 a = path.points[k - 1];
      const sacnav::Vec2 b = path.points[k];
      const double length = std::hypot(b.x - a.x, b.y - a.y);
      const int pieces = spacing > 0.0 ? static_cast<int>(std::ceil(length / spacing)) : 1;
      for (int j = 1; j <= pieces; ++j) {
        const double t = static_cast<double>(j) / pieces;
        points.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
      }
    }
    std::printf("# %s: global plan, %.4f m, clearance %.3g m beyond the robot radius\n",
                scenario_path.c_str(), path.length, clearance);
    std::printf("header: {frame_id: %s}\nposes:\n", frame.c_str());
    for (const sacnav::Vec2& p : points) {
      std::printf(
          "- {header: {frame_id: %s}, pose: {position: {x: %.6f, y: %.6f, z: 0.0}, "
          "orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}}}\n",
          frame.c_str(), p.x, p.y);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ros_global_plan: %s\n", e.what());
    return 2;
  }
}
