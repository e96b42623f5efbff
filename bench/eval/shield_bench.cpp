// The safety shield's time per control step (filter()), without and with the moving-obstacle
// check (its scan tracker and the candidate search), on observations recorded along episodes of
// a goal-seeking command in a world with moving obstacles and the generalist's sensor.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/env/nav_env.hpp"
#include "sacnav/planners/safety_shield.hpp"

namespace sacnav {
namespace {

/// A dynamic test world (movers among clutter) with the generalist's 108 rays over 360 deg.
std::shared_ptr<const Scenario> dynamic_world() {
  Scenario s =
      load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/test-dynamic/clutter-951000.yaml");
  s.lidar.beams = 108;
  s.lidar.angle_min_deg = -180.0;
  s.lidar.angle_max_deg = -180.0 + 107 * 360.0 / 108;
  s.lidar.range_max = 3.5;
  s.compile();
  return std::make_shared<const Scenario>(std::move(s));
}

void shield_filter(benchmark::State& state, double mover_horizon, bool lines) {
  const auto scenario = dynamic_world();
  EnvConfig config;
  config.start_goal = StartGoalMode::kSampled;
  NavEnv env(scenario, config);
  // 4096 observations with the command a goal seeker sends at each.
  std::vector<Observation> observations;
  std::vector<Action> commands;
  for (std::uint64_t seed = 1; observations.size() < 4096; ++seed) {
    const Observation* obs = &env.reset(seed);
    for (;;) {
      const Action a{std::clamp(3.0 * obs->goal_angle, -2.0, 2.0), 0.34};
      observations.push_back(*obs);
      commands.push_back(a);
      if (env.step(a).outcome != Outcome::kRunning || observations.size() >= 4096) break;
      obs = &env.observation();
    }
  }
  SafetyShieldConfig c;
  c.enabled = true;
  c.margin = 0.03;
  c.steer_samples = 21;
  c.recovery_after = 10;
  c.mover_horizon = mover_horizon;
  if (!lines) c.tracker.line_max_extent = 0.0;  // no rotating segments (revolving doors)
  SafetyShield shield(scenario->robot, scenario->lidar, scenario->sim.dt, c);
  std::size_t i = 0;
  long movers = 0, rotating = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % observations.size();
    if (k == 0) shield.reset();
    const Action a = shield.filter(observations[k], commands[k]);
    benchmark::DoNotOptimize(a);
    movers += static_cast<long>(shield.movers().size());
    rotating += static_cast<long>(shield.rotating().size());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["movers_per_step"] =
      benchmark::Counter(static_cast<double>(movers) / static_cast<double>(state.iterations()));
  state.counters["rotating_per_step"] =
      benchmark::Counter(static_cast<double>(rotating) / static_cast<double>(state.iterations()));
}

BENCHMARK_CAPTURE(shield_filter, static_only, 0.0, true);
BENCHMARK_CAPTURE(shield_filter, with_movers, 1.5, true);
BENCHMARK_CAPTURE(shield_filter, with_movers_no_lines, 1.5, false);

}  // namespace
}  // namespace sacnav
