// Classical planners' decision time per control step (act() on observations recorded along the
// planner's own episodes, sampled start/goal pairs) and exact shortest-path queries per scene.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "sacnav/eval/shortest_path.hpp"
#include "sacnav/experiment/paper_scenes.hpp"
#include "sacnav/planners/planner_factory.hpp"

#include "../dense_worlds.hpp"

namespace sacnav {
namespace {

const std::string kPaperScenes = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper";

/// The paper's scenes (the registry, scenarios/paper/SCENES).
const std::vector<std::string>& scenes() {
  static const std::vector<std::string> names = paper_scene_names(kPaperScenes);
  return names;
}

std::shared_ptr<const Scenario> load(int index) {
  return std::make_shared<const Scenario>(
      load_scenario(kPaperScenes + "/" + scenes()[std::size_t(index)] + ".yaml"));
}

/// act() on up to 4096 observations met by the planner itself; the planner is reset at each
/// recorded episode start, as in evaluation.
void planner_act(benchmark::State& state, const std::string& name, int scene) {
  const auto scenario = load(scene);
  auto planner = make_planner(name, *scenario, PlannerConfig{});
  EnvConfig config;
  config.start_goal = StartGoalMode::kSampled;
  config.max_steps = 300;
  NavEnv env(scenario, config);
  std::vector<Observation> observations;
  std::vector<char> starts;
  for (std::uint64_t seed = 1; observations.size() < 4096; ++seed) {
    const Observation* obs = &env.reset(seed);
    planner->reset();
    for (bool first = true;; first = false) {
      observations.push_back(*obs);
      starts.push_back(first ? 1 : 0);
      if (env.step(planner->act(*obs)).outcome != Outcome::kRunning) break;
      if (observations.size() >= 4096) break;
      obs = &env.observation();
    }
  }
  std::size_t i = 0;
  planner->reset();
  for (auto _ : state) {
    const std::size_t k = i++ % observations.size();
    if (starts[k]) planner->reset();
    const Action a = planner->act(observations[k]);
    benchmark::DoNotOptimize(a);
  }
  state.SetItemsProcessed(state.iterations());
}

/// The paper scenes, then the generated dense worlds (bench/dense_worlds.hpp).
std::shared_ptr<const Scenario> load_any(int index) {
  const int paper = static_cast<int>(scenes().size());
  return index < paper ? load(index)
                       : std::make_shared<const Scenario>(bench::dense_world(index - paper));
}

/// One shortest-path query from the scene's start to its goal, graph built once.
void shortest_path_query(benchmark::State& state, int scene) {
  const auto scenario = load_any(scene);
  const ShortestPathGraph graph(*scenario, scenario->robot.radius);
  const Vec2 start{scenario->start.x, scenario->start.y};
  for (auto _ : state) {
    const ShortestPath path = graph.find(start, scenario->goal);
    benchmark::DoNotOptimize(path.length);
  }
  state.counters["nodes"] = graph.node_count();
}

/// Building the graph (bitangents between every pair of circles).
void shortest_path_build(benchmark::State& state, int scene) {
  const auto scenario = load_any(scene);
  for (auto _ : state) {
    const ShortestPathGraph graph(*scenario, scenario->robot.radius);
    benchmark::DoNotOptimize(graph.node_count());
  }
}

const bool registered = [] {
  for (int s = 0; s < int(scenes().size()); ++s) {
    const std::string& scene = scenes()[std::size_t(s)];
    for (const std::string& name : planner_names()) {
      benchmark::RegisterBenchmark((std::string("BM_PlannerAct/") + name + "/" + scene).c_str(),
                                   [name, s](benchmark::State& st) { planner_act(st, name, s); });
    }
  }
  const int paper = static_cast<int>(scenes().size());
  for (int s = 0; s < paper + bench::kDenseWorldCount; ++s) {
    // Generated worlds by name only when run (generating them takes a moment).
    const std::string scene = s < paper ? scenes()[std::size_t(s)]
                                        : (s == paper ? "generated-cellular" : "generated-clutter");
    benchmark::RegisterBenchmark((std::string("BM_ShortestPathQuery/") + scene).c_str(),
                                 [s](benchmark::State& st) { shortest_path_query(st, s); });
    benchmark::RegisterBenchmark((std::string("BM_ShortestPathBuild/") + scene).c_str(),
                                 [s](benchmark::State& st) { shortest_path_build(st, s); });
  }
  return true;
}();

}  // namespace
}  // namespace sacnav
