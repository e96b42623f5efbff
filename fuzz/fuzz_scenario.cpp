// libFuzzer harness: the scenario loader and validator (YAML text in). A scenario that loads must
// write back to YAML that loads to the same scenario, and must simulate a few steps with finite
// readings.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sacnav/core/error.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/sim/scenario.hpp"
#include "sacnav/sim/sim.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sacnav::Scenario scenario;
  try {
    scenario = sacnav::parse_scenario(text, "fuzz.yaml");
  } catch (const sacnav::InputError&) {
    return 0;  // refused with a message: fine
  }
  // Round trip: what we write, we read back to the same thing.
  const std::string written = sacnav::scenario_to_yaml(scenario);
  const sacnav::Scenario again = sacnav::parse_scenario(written, "roundtrip.yaml");
  if (sacnav::scenario_to_yaml(again) != written) std::abort();
  if (again.obstacles.size() != scenario.obstacles.size()) std::abort();
  // A few steps; the scan of a long-range lidar with many beams is bounded by the validator.
  if (scenario.lidar.beams > 2000) return 0;
  sacnav::Rng rng(1);
  sacnav::SimState state;
  sacnav::reset_state(scenario, state, scenario.start, rng);
  for (int k = 0; k < 5; ++k) {
    sacnav::step(scenario, state, {scenario.robot.omega_max, scenario.robot.v_max}, rng);
    for (double r : state.ranges) {
      if (!(r >= 0.0 && r <= scenario.lidar.range_max)) std::abort();
    }
    if (!std::isfinite(state.pose.x) || !std::isfinite(state.pose.y)) std::abort();
  }
  return 0;
}
