// Writes the seed inputs of fuzz/corpus/ that are not plain repository files: the default and a
// few varied configs (fuzz_config: one selector byte, then YAML), valid replay checkpoint sections
// (fuzz_replay) and LaserScans (fuzz_scan). Usage: fuzz_make_corpus CORPUS_DIR
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/eval/evaluator.hpp"
#include "sacnav/worlds/generator.hpp"
#if __has_include("sacnav/rl/replay/replay_buffer.hpp")
#include "sacnav/rl/replay/prioritized_replay.hpp"
#include "sacnav/rl/replay/replay_buffer.hpp"
#else
#include "sacnav/rl/prioritized_replay.hpp"
#include "sacnav/rl/replay_buffer.hpp"
#endif

namespace {
void write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}
template <class T>
void append(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string dir = argv[1];
  // fuzz_config: 0 EnvConfig, 1 EvalConfig, 2 GeneratorConfig.
  sacnav::EnvConfig env;
  write(dir + "/config/env_default.yaml", std::string(1, '\0') + sacnav::config_to_yaml(env));
  env.reward.preset = sacnav::RewardPreset::kGeodesic;
  env.start_goal = sacnav::StartGoalMode::kSampled;
  env.observation = sacnav::observation_preset(sacnav::ObservationPreset::kGeneralist);
  write(dir + "/config/env_generalist.yaml", std::string(1, '\0') + sacnav::config_to_yaml(env));
  write(dir + "/config/eval_default.yaml",
        std::string(1, '\1') + sacnav::config_to_yaml(sacnav::EvalConfig{}));
  for (const std::string& family : sacnav::world_families()) {
    sacnav::GeneratorConfig generator;
    generator.family = family;
    write(dir + "/config/generator_" + family + ".yaml",
          std::string(1, '\2') + sacnav::config_to_yaml(generator));
  }
  // fuzz_replay: u32 buffer-section length, the buffer section, the PER section.
  for (int fill : {0, 3, 8, 13}) {
    sacnav::ReplayBuffer buffer(3, 2, 8);
    sacnav::PrioritizedReplay per(buffer, sacnav::PerConfig{});
    for (int k = 0; k < fill; ++k) {
      const float obs[3] = {1.0f * k, 2.0f, 3.0f}, action[2] = {0.5f, -0.5f};
      per.add(obs, action, 0.1f * k, obs, k % 4 == 0);
    }
    if (fill > 4) per.set_capacity(5);
    std::vector<char> a, b;
    buffer.save(a);
    per.save(b);
    std::string bytes;
    append(bytes, static_cast<std::uint32_t>(a.size()));
    bytes.append(a.begin(), a.end());
    bytes.append(b.begin(), b.end());
    write(dir + "/replay/fill_" + std::to_string(fill) + ".bin", bytes);
  }
  // fuzz_scan: beams, lidar angles and range (float), half width, then the scan (double) and
  // float ranges.
  sacnav::Rng rng(5);
  for (int beams : {1, 10, 360}) {
    std::string bytes;
    append(bytes, static_cast<std::uint8_t>(10));
    append(bytes, -90.0f);
    append(bytes, 90.0f);
    append(bytes, 3.5f);
    append(bytes, 0.0f);
    append(bytes, -3.14159);
    append(bytes, 2 * 3.14159 / beams);
    append(bytes, 0.12);
    append(bytes, 3.5);
    append(bytes, 0.0);
    for (int i = 0; i < beams; ++i) append(bytes, static_cast<float>(rng.uniform(0.0, 4.0)));
    write(dir + "/scan/beams_" + std::to_string(beams) + ".bin", bytes);
  }
  return 0;
}
