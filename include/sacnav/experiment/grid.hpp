#pragma once
// The expanded grid of an experiment: one entry per unit of work (a training run with the
// evaluation of its policy, or a classical baseline evaluated on one scene), each with a stable
// id derived from what it is (algorithm/scene/seed), never from its position in a list.
#include <cstdint>
#include <string>
#include <vector>

#include "sacnav/core/hash.hpp"
#include "sacnav/experiment/experiment_config.hpp"
#include "sacnav/rl/train/trainer.hpp"

namespace sacnav {

enum class GridRunKind { kTrain, kBaseline };

/// One unit of work of the grid and where its files live.
struct GridRun {
  int index{0};     ///< position in the expanded grid (`--task K`, the Slurm array index)
  std::string id;   ///< stable id: <algo>/<scene>/seed-<n> or baselines/<planner>/<scene>
  std::string tag;  ///< the id as one file name: '/' replaced by "__"
  GridRunKind kind{GridRunKind::kTrain};
  std::string algo;        ///< training runs
  std::string planner;     ///< baselines
  std::string scene;       ///< scene name (the file name without .yaml)
  std::string scene_file;  ///< the scenario file the grid was expanded from
  std::int64_t seed{0};
  std::string
      dir;  ///< run folder: <root>/<algo>/<scene>/seed-<n> or <root>/baselines/<planner>/<scene>
  std::string request;   ///< training runs: the resolved TrainConfig file the worker starts from
  std::string log;       ///< worker log (training, or the baseline evaluation)
  std::string eval_log;  ///< training runs: log of the evaluation of the trained policy
  TrainConfig train;     ///< training runs: resolved settings
};

/// The expanded grid.
struct Grid {
  ExperimentConfig config;
  std::string source;         ///< the experiment file
  std::string root;           ///< <out>/<name>
  std::vector<GridRun> runs;  ///< training runs (scene, seed, algorithm innermost), then baselines
  int eval_sampled{20};
  std::int64_t eval_seed{1000};
};

/// The scenario file of a scene entry: a bare name is a paper scene in `paper_scenes_dir`; a
/// relative path is taken relative to `config_dir` when it exists there.
std::string resolve_scene_file(const std::string& scene, const std::string& config_dir,
                               const std::string& paper_scenes_dir);
/// "scenarios/paper/u_shape.yaml" -> "u_shape".
std::string scene_name_of(const std::string& file);

/// Expands a validated config into its runs. `out_root` replaces config.out when not empty.
Grid expand_grid(const ExperimentConfig& config, const std::string& source,
                 const std::string& paper_scenes_dir, const std::string& out_root = "");

/// A share of the grid: shard `index` (1-based) of `count`.
struct Shard {
  int index{1};
  int count{1};
};
/// Parses "I/N" (1 <= I <= N); InputError naming the option and the value otherwise.
Shard parse_shard(const std::string& text, const std::string& option = "--shard");
/// True if the run belongs to the shard: fnv1a64(id) mod count == index - 1, so the assignment
/// depends only on the run's id, not on the order or the size of the grid.
bool in_shard(const GridRun& run, const Shard& shard);

}  // namespace sacnav
