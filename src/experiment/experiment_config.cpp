#include "sacnav/experiment/experiment_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <utility>

#include "core/yaml_archive.hpp"
#include "sacnav/experiment/grid.hpp"
#include "sacnav/planners/planner_factory.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

namespace {

/// YamlReader plus lists: list keys are looked up in the mapping of the current section and
/// marked as consumed, so the reader's unknown-key check still covers them.
class ExperimentYamlReader final : public ListFieldVisitor {
 public:
  ExperimentYamlReader(const YAML::Node& root, std::string source)
      : inner_(root, source), source_(std::move(source)) {
    nodes_.push_back(root);
  }
  void field(const char* key, double& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  void field(const char* key, int& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  void field(const char* key, std::int64_t& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  void field(const char* key, bool& value) override { inner_.field(key, value); }
  void field(const char* key, std::string& value) override { inner_.field(key, value); }
  void field(const char* key, std::vector<int>& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  void field(const char* key, std::vector<double>& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  bool begin_section(const char* key) override {
    if (!inner_.begin_section(key)) return false;
    const YAML::Node& map = nodes_.back();
    nodes_.push_back(map[key]);
    paths_.push_back(path(key));
    return true;
  }
  void end_section() override {
    inner_.end_section();
    nodes_.pop_back();
    paths_.pop_back();
  }
  void choice(const char* key, std::string& value,
              const std::vector<std::string>& allowed) override {
    inner_.choice(key, value, allowed);
  }
  void field(const char* key, std::vector<std::string>& value) override {
    const YAML::Node list = lookup(key);
    if (!list.IsDefined()) return;
    if (!list.IsSequence()) fail(path(key), "a list of names", list);
    value.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsScalar()) fail(path(key) + "[" + std::to_string(i) + "]", "a name", list[i]);
      value.push_back(list[i].Scalar());
    }
  }
  void field(const char* key, std::vector<std::int64_t>& value, const char*) override {
    const YAML::Node list = lookup(key);
    if (!list.IsDefined()) return;
    if (!list.IsSequence()) fail(path(key), "a list of integers", list);
    value.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string item = path(key) + "[" + std::to_string(i) + "]";
      if (!list[i].IsScalar()) fail(item, "an integer", list[i]);
      try {
        value.push_back(list[i].as<std::int64_t>());
      } catch (const YAML::Exception&) {
        fail(item, "an integer", list[i]);
      }
    }
  }
  void finish() { inner_.finish(); }

 private:
  YAML::Node lookup(const char* key) {
    inner_.accept_key(key);
    const YAML::Node& map = nodes_.back();
    if (!map.IsDefined() || !map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node child = map[key];
    if (!child.IsDefined() || child.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
    return child;
  }
  std::string path(const char* key) const {
    return paths_.empty() ? std::string(key) : paths_.back() + "." + key;
  }
  [[noreturn]] void fail(const std::string& key_path, const char* expected,
                         const YAML::Node& node) const {
    throw InputError(source_ + ": key '" + key_path + "': expected " + expected + ", got " +
                     detail::describe(node));
  }
  detail::YamlReader inner_;
  std::string source_;
  std::vector<YAML::Node> nodes_;
  std::vector<std::string> paths_;
};

/// YamlWriter plus lists (written into the mapping of the current section).
class ExperimentYamlWriter final : public ListFieldVisitor {
 public:
  ExperimentYamlWriter() { nodes_.push_back(inner_.root()); }
  void field(const char* key, double& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  void field(const char* key, int& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  void field(const char* key, std::int64_t& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  void field(const char* key, bool& value) override { inner_.field(key, value); }
  void field(const char* key, std::string& value) override { inner_.field(key, value); }
  void field(const char* key, std::vector<int>& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  void field(const char* key, std::vector<double>& value, const char* unit) override {
    inner_.field(key, value, unit);
  }
  bool begin_section(const char* key) override {
    inner_.begin_section(key);
    YAML::Node parent = nodes_.back();
    nodes_.push_back(parent[key]);
    return true;
  }
  void end_section() override {
    inner_.end_section();
    nodes_.pop_back();
  }
  void choice(const char* key, std::string& value,
              const std::vector<std::string>& allowed) override {
    inner_.choice(key, value, allowed);
  }
  void field(const char* key, std::vector<std::string>& value) override {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto& v : value) list.push_back(v);
    list.SetStyle(YAML::EmitterStyle::Flow);
    YAML::Node parent = nodes_.back();
    parent[key] = list;
  }
  void field(const char* key, std::vector<std::int64_t>& value, const char*) override {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto v : value) list.push_back(v);
    list.SetStyle(YAML::EmitterStyle::Flow);
    YAML::Node parent = nodes_.back();
    parent[key] = list;
  }
  std::string str() const { return inner_.str(); }

 private:
  detail::YamlWriter inner_;
  std::vector<YAML::Node> nodes_;
};

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

}  // namespace

void ExperimentConfig::visit(FieldVisitor& v) {
  auto* lists = dynamic_cast<ListFieldVisitor*>(&v);
  SACNAV_DEMAND(lists != nullptr);  // only the experiment's own reader and writer list fields
  v.field("name", name);
  v.field("out", out);
  lists->field("algorithms", algorithms);
  lists->field("scenes", scenes);
  lists->field("seeds", seeds, "");
  lists->field("baselines", baselines);
  v.field("jobs", jobs, "processes (0 = core count)");
  v.field("threads", threads, "LibTorch threads per run");
  v.field("episodes", episodes, "episodes per run");
  v.field("steps", steps, "environment steps per run");
  // Per-scene budgets: the keys are the scenes (any other key is unknown).
  if (v.begin_section("episodes_per_scene")) {
    for (const auto& scene : scenes) {
      const std::string key = scene_name_of(scene);
      std::int64_t value = episodes_per_scene.count(key) ? episodes_per_scene[key] : 0;
      v.field(key.c_str(), value, "episodes");
      if (value != 0) episodes_per_scene[key] = value;
    }
    v.end_section();
  }
  v.field("eval_sampled", eval_sampled, "sampled start/goal pairs per evaluation");
  v.field("eval_seed", eval_seed, "seed of the evaluation episodes");
  v.field("stale_after", stale_after, "seconds without a heartbeat before a claim is stale");
  v.section("train", train);
  // Each algorithm starts from `train` (when reading: no entry yet), then its overrides.
  for (const auto& algo : algorithms) {
    if (algorithm_configs.count(algo) == 0) algorithm_configs[algo] = train;
  }
  if (v.begin_section("algorithm_overrides")) {
    for (const auto& algo : algorithms) v.section(algo.c_str(), algorithm_configs[algo]);
    v.end_section();
  }
}

ExperimentConfig experiment_config_from_yaml_text(const std::string& text,
                                                  const std::string& source) {
  const YAML::Node root = detail::parse_yaml(text, source);
  if (!root.IsMap()) throw InputError(source + ": expected a mapping at the top level");
  ExperimentYamlReader reader(root, source);
  ExperimentConfig config;
  config.visit(reader);
  reader.finish();
  return config;
}

std::string experiment_config_to_yaml(const ExperimentConfig& config) {
  ExperimentConfig copy = config;
  ExperimentYamlWriter writer;
  copy.visit(writer);
  return writer.str();
}

void validate_experiment_config(const ExperimentConfig& e, const std::string& path) {
  const auto bad = [&path](const std::string& key, const std::string& why) {
    throw InputError(path + ": key '" + key + "': " + why);
  };
  if (e.name.empty()) bad("name", "missing or empty");
  if (e.name.find('/') != std::string::npos) bad("name", "'" + e.name + "' must not contain '/'");
  if (e.jobs < 0) bad("jobs", "must be >= 0, got " + std::to_string(e.jobs));
  if (e.threads < 1) bad("threads", "must be >= 1, got " + std::to_string(e.threads));
  if ((e.episodes > 0) == (e.steps > 0)) {
    throw InputError(path + ": give exactly one of 'episodes' and 'steps' (> 0)");
  }
  if (e.episodes < 0) bad("episodes", "must be > 0");
  if (e.steps < 0) bad("steps", "must be > 0");
  if (e.algorithms.empty()) bad("algorithms", "missing or empty (expected a list of names)");
  if (e.scenes.empty()) bad("scenes", "missing or empty (expected a list of scenes)");
  if (e.seeds.empty()) bad("seeds", "missing or empty (expected a list of integers)");
  for (const auto& a : e.algorithms) {
    // The registries: every algorithm `sacnav train --algo` accepts, every classical planner.
    const std::vector<std::string>& algorithms = algorithm_names();
    if (std::find(algorithms.begin(), algorithms.end(), a) == algorithms.end()) {
      bad("algorithms", "unknown algorithm '" + a + "' (expected " + join(algorithms) + ")");
    }
  }
  for (const auto& p : e.baselines) {
    const std::vector<std::string> planners = planner_names();
    if (std::find(planners.begin(), planners.end(), p) == planners.end()) {
      bad("baselines", "unknown planner '" + p + "' (expected " + join(planners) + ")");
    }
  }
  for (const auto& [scene, value] : e.episodes_per_scene) {
    if (value <= 0) {
      bad("episodes_per_scene." + scene,
          "expected a positive integer, got " + std::to_string(value));
    }
  }
  if (e.eval_sampled < 0) bad("eval_sampled", "must be >= 0");
  if (!(e.stale_after > 0)) bad("stale_after", "must be > 0 seconds");
  const auto unique = [&bad](auto list, const char* key) {
    std::sort(list.begin(), list.end());
    if (std::adjacent_find(list.begin(), list.end()) != list.end()) {
      bad(key, "lists an entry twice");
    }
  };
  unique(e.algorithms, "algorithms");
  unique(e.seeds, "seeds");
  unique(e.baselines, "baselines");
  std::vector<std::string> scene_names;
  for (const auto& s : e.scenes) scene_names.push_back(scene_name_of(s));
  unique(scene_names, "scenes");
}

ExperimentConfig load_experiment_config(const std::string& path,
                                        const std::string& paper_scenes_dir) {
  ExperimentConfig config = experiment_config_from_yaml_text(read_text_file(path), path);
  validate_experiment_config(config, path);
  // Every scene must load: an impossible scene stops the grid before it starts.
  for (const auto& scene : config.scenes) {
    try {
      load_scenario(resolve_scene_file(scene, folder_of(path), paper_scenes_dir));
    } catch (const InputError& error) {
      throw InputError(path + ": key 'scenes': scene '" + scene + "': " + error.what());
    }
  }
  return config;
}

}  // namespace sacnav
