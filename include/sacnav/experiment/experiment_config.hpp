#pragma once
// An experiment: a grid of training runs (algorithms x scenes x seeds), evaluations of the trained
// policies and classical baselines, read from one YAML file (configs/*.yaml) through the same
// field visitor as every other config: unknown keys are errors naming the key path.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/rl/train/trainer.hpp"

namespace sacnav {

/// A visitor that also reads and writes lists of names and of 64-bit integers (the experiment
/// file's `algorithms: [sac, per-sac]`, `seeds: [1, 2]`). The experiment's own YAML reader and
/// writer implement it; ExperimentConfig::visit refuses any other visitor for those fields.
class ListFieldVisitor : public FieldVisitor {
 public:
  virtual void field(const char* key, std::vector<std::string>& value) = 0;
  virtual void field(const char* key, std::vector<std::int64_t>& value, const char* unit) = 0;
  using FieldVisitor::field;
};

/// Settings of one experiment. Defaults are the program's: an empty list or name is an error
/// caught by validate_experiment_config.
struct ExperimentConfig {
  std::string name;                     ///< results go to <out>/<name>
  std::string out{"runs"};              ///< results root folder
  std::vector<std::string> algorithms;  ///< sac, per-sac, ep-per-sac
  std::vector<std::string> scenes;  ///< paper scene names or scenario files (relative to the file)
  std::vector<std::int64_t> seeds;  ///< one training run per seed
  std::vector<std::string> baselines;  ///< classical planners evaluated on every scene: apf, dwa
  int jobs{0};                         ///< worker processes (0 = core count)
  int threads{1};                      ///< LibTorch threads per run
  std::int64_t episodes{0};            ///< episodes per run (exactly one of episodes, steps)
  std::int64_t steps{0};               ///< environment steps per run
  std::map<std::string, std::int64_t> episodes_per_scene;  ///< per-scene episode budgets
  int eval_sampled{20};          ///< sampled start/goal pairs per evaluation (plus the fixed pair)
  std::int64_t eval_seed{1000};  ///< seed of the evaluation episodes
  double stale_after{600.0};     ///< seconds without a heartbeat after which a run's claim is stale
  TrainConfig train;             ///< base training settings of every run
  /// Training settings per algorithm: `train` with that algorithm's overrides applied.
  std::map<std::string, TrainConfig> algorithm_configs;

  /// Lists its fields. Reading: `train` is read first, then each algorithm's overrides on top of
  /// a copy of it. Writing: every algorithm's resolved settings.
  void visit(FieldVisitor& v);
};

/// Reads an experiment file (InputError naming the file and the key path on bad input) and
/// validates it, including every run's training settings and every scene file.
/// `paper_scenes_dir` holds the paper's scenes, used for bare scene names (`u_shape`).
ExperimentConfig load_experiment_config(const std::string& path,
                                        const std::string& paper_scenes_dir);
/// Validates a config read from `source` (InputError naming it and the key).
void validate_experiment_config(const ExperimentConfig& config, const std::string& source);
/// Writes every field (lists included) as YAML.
std::string experiment_config_to_yaml(const ExperimentConfig& config);
/// Reads experiment YAML text (no validation).
ExperimentConfig experiment_config_from_yaml_text(const std::string& text,
                                                  const std::string& source);

}  // namespace sacnav
