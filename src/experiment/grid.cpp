#include "sacnav/experiment/grid.hpp"

#include <sys/stat.h>

#include <cctype>

#include "experiment/files.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {

namespace {

bool file_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string tag_of(const std::string& id) {
  std::string tag;
  for (const char c : id) {
    if (c == '/') {
      tag += "__";
    } else {
      tag += c;
    }
  }
  return tag;
}

}  // namespace

std::string resolve_scene_file(const std::string& scene, const std::string& config_dir,
                               const std::string& paper_scenes_dir) {
  if (scene.find('/') == std::string::npos && scene.find(".yaml") == std::string::npos) {
    return paper_scenes_dir + "/" + scene + ".yaml";
  }
  if (!scene.empty() && scene[0] == '/') return scene;
  const std::string relative = config_dir + "/" + scene;
  return file_exists(relative) ? relative : scene;
}

std::string scene_name_of(const std::string& file) {
  std::string base = file.substr(file.find_last_of('/') + 1);
  const auto dot = base.rfind(".yaml");
  return dot == std::string::npos ? base : base.substr(0, dot);
}

Grid expand_grid(const ExperimentConfig& config, const std::string& source,
                 const std::string& paper_scenes_dir, const std::string& out_root) {
  Grid grid;
  grid.config = config;
  grid.source = source;
  // Absolute: the folder is named in job scripts and claim records read from other folders.
  grid.root = experiment_detail::absolute_path((out_root.empty() ? config.out : out_root) + "/" +
                                               config.name);
  grid.eval_sampled = config.eval_sampled;
  grid.eval_seed = config.eval_seed;
  const std::string config_dir = folder_of(source);
  const bool by_steps = config.steps > 0;

  // Training runs scene by scene and seed by seed with the algorithms innermost: a grid stopped
  // part-way has complete comparisons for the scenes it did.
  for (const std::string& scene : config.scenes) {
    const std::string file = resolve_scene_file(scene, config_dir, paper_scenes_dir);
    const std::string name = scene_name_of(file);
    for (const std::int64_t seed : config.seeds) {
      for (const std::string& algo : config.algorithms) {
        GridRun run;
        run.index = static_cast<int>(grid.runs.size());
        run.kind = GridRunKind::kTrain;
        run.algo = algo;
        run.scene = name;
        run.scene_file = file;
        run.seed = seed;
        run.id = algo + "/" + name + "/seed-" + std::to_string(seed);
        run.tag = tag_of(run.id);
        run.dir = grid.root + "/" + run.id;
        run.request = grid.root + "/requests/" + run.tag + ".yaml";
        run.log = grid.root + "/logs/" + run.tag + ".log";
        run.eval_log = grid.root + "/logs/" + run.tag + ".eval.log";
        const auto found = config.algorithm_configs.find(algo);
        TrainConfig c = found != config.algorithm_configs.end() ? found->second : config.train;
        c.threads = config.threads;
        c.algo = algo;
        c.env = "nav";
        c.scenario = file;
        c.seed = seed;
        const auto per_scene = config.episodes_per_scene.find(scene_name_of(scene));
        const std::int64_t episodes =
            per_scene != config.episodes_per_scene.end() ? per_scene->second : config.episodes;
        c.episodes = by_steps ? 0 : static_cast<int>(episodes);
        c.steps = by_steps ? config.steps : 0;
        validate_train_config(c, source);
        run.train = c;
        grid.runs.push_back(run);
      }
    }
  }
  // Baselines: every planner on every scene.
  for (const std::string& planner : config.baselines) {
    for (const std::string& scene : config.scenes) {
      const std::string file = resolve_scene_file(scene, config_dir, paper_scenes_dir);
      GridRun run;
      run.index = static_cast<int>(grid.runs.size());
      run.kind = GridRunKind::kBaseline;
      run.planner = planner;
      run.scene = scene_name_of(file);
      run.scene_file = file;
      run.id = "baselines/" + planner + "/" + run.scene;
      run.tag = tag_of(run.id);
      run.dir = grid.root + "/" + run.id;
      run.log = grid.root + "/logs/" + run.tag + ".eval.log";
      grid.runs.push_back(run);
    }
  }
  return grid;
}

Shard parse_shard(const std::string& text, const std::string& option) {
  const auto slash = text.find('/');
  const auto bad = [&](const std::string& why) {
    throw InputError("option " + option + ": '" + text + "': " + why);
  };
  const auto is_number = [](const std::string& s) {
    if (s.empty() || s.size() > 9) return false;
    for (const char c : s) {
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    }
    return true;
  };
  if (slash == std::string::npos) bad("expected I/N (shard I of N, 1 <= I <= N)");
  const std::string i = text.substr(0, slash), n = text.substr(slash + 1);
  if (!is_number(i) || !is_number(n)) bad("expected I/N with positive integers I and N");
  Shard shard{std::stoi(i), std::stoi(n)};
  if (shard.count < 1) bad("N must be >= 1");
  if (shard.index < 1 || shard.index > shard.count) {
    bad("I must be between 1 and N = " + std::to_string(shard.count));
  }
  return shard;
}

bool in_shard(const GridRun& run, const Shard& shard) {
  return fnv1a64(run.id) % static_cast<std::uint64_t>(shard.count) ==
         static_cast<std::uint64_t>(shard.index - 1);
}

}  // namespace sacnav
