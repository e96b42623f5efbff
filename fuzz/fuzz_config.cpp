// libFuzzer harness: the YAML config readers (FieldVisitor) and validators of EnvConfig,
// EvalConfig, GeneratorConfig and TrainConfig (sacnav::train_config, torch-free). The first byte
// picks the struct; a config that reads must write YAML that reads back to the same YAML.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sacnav/core/config.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/eval/evaluator.hpp"
#include "sacnav/rl/train/train_config.hpp"
#include "sacnav/worlds/generator.hpp"

namespace {

template <class T, class Validate>
void check(const std::string& text, Validate validate) {
  T config;
  try {
    config = sacnav::config_from_yaml_text<T>(text, "fuzz.yaml");
  } catch (const sacnav::InputError&) {
    return;
  }
  const std::string written = sacnav::config_to_yaml(config);
  const T again = sacnav::config_from_yaml_text<T>(written, "roundtrip.yaml");
  if (sacnav::config_to_yaml(again) != written) std::abort();
  try {
    validate(config);
  } catch (const sacnav::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4) {
    case 0:
      check<sacnav::EnvConfig>(
          text, [](const sacnav::EnvConfig& c) { sacnav::validate_env_config(c, "fuzz.yaml"); });
      break;
    case 1:
      check<sacnav::EvalConfig>(
          text, [](const sacnav::EvalConfig& c) { sacnav::validate_eval_config(c, "fuzz.yaml"); });
      break;
    case 2:
      check<sacnav::GeneratorConfig>(text, [](const sacnav::GeneratorConfig& c) {
        sacnav::validate_generator_config(c, "fuzz.yaml");
      });
      break;
    default:
      check<sacnav::TrainConfig>(text, [](const sacnav::TrainConfig& c) {
        sacnav::validate_train_config(c, "fuzz.yaml");
      });
      break;
  }
  return 0;
}
