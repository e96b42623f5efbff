#include "sacnav/eval/world_eval.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <utility>

#include "eval/eval_json.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

/// Runs every world with the policy `policy_for` gives for it (valid until its next call).
WorldsResult run_worlds(const std::vector<std::shared_ptr<const Scenario>>& worlds,
                        const std::function<Policy&(const Scenario&)>& policy_for,
                        const EnvConfig& env_config, const EvalConfig& config,
                        const WorldProgress& progress) {
  if (worlds.empty()) throw InputError("evaluate_worlds: no world to evaluate");
  validate_eval_config(config, "evaluation config");
  WorldsResult result;
  result.config = config;
  const int total = static_cast<int>(worlds.size());
  for (int k = 0; k < total; ++k) {
    SACNAV_DEMAND(worlds[k] != nullptr);
    std::shared_ptr<const Scenario> world = worlds[k];
    Policy* policy = &policy_for(*world);
    // A policy trained with its own sensor runs every world with it.
    LidarConfig lidar;
    if (policy->required_lidar(lidar)) {
      auto fitted = std::make_shared<Scenario>(*world);
      fitted->lidar = lidar;
      fitted->compile();
      validate_scenario(*fitted);
      world = fitted;
      policy = &policy_for(*world);
      result.policy_sensor = true;
      result.sensor = lidar;
    }
    if (k == 0) result.policy = policy->name();
    result.worlds.push_back(evaluate(world, *policy, env_config, config));
    result.world_families.push_back(world_family(world->name));
    if (progress) progress(k + 1, total, result.worlds.back());
  }
  summarize_worlds(result);
  return result;
}

nlohmann::json group_to_json(const WorldGroupSummary& group) {
  return {{"name", group.name},
          {"worlds", group.worlds},
          {"summary",
           {{"fixed", eval_json::summary(group.fixed)},
            {"sampled", eval_json::summary(group.sampled)},
            {"all", eval_json::summary(group.all)}}}};
}

}  // namespace

std::string world_family(const std::string& world_name) {
  return world_name.substr(0, world_name.find('-'));
}

WorldsResult evaluate_worlds(const std::vector<std::shared_ptr<const Scenario>>& worlds,
                             Policy& policy, const EnvConfig& env_config, const EvalConfig& config,
                             const WorldProgress& progress) {
  return run_worlds(
      worlds, [&policy](const Scenario&) -> Policy& { return policy; }, env_config, config,
      progress);
}

WorldsResult evaluate_worlds(const std::vector<std::shared_ptr<const Scenario>>& worlds,
                             const PolicyFactory& make_policy, const EnvConfig& env_config,
                             const EvalConfig& config, const WorldProgress& progress) {
  std::unique_ptr<Policy> current;
  return run_worlds(
      worlds,
      [&](const Scenario& world) -> Policy& {
        current = make_policy(world);
        SACNAV_DEMAND(current != nullptr);
        return *current;
      },
      env_config, config, progress);
}

void summarize_worlds(WorldsResult& result) {
  SACNAV_DEMAND(result.world_families.size() == result.worlds.size());
  // Pointers to every episode's metrics, per set, overall and per family.
  struct Pool {
    int worlds{0};
    std::vector<const EpisodeMetrics*> fixed, sampled, all;
  };
  Pool overall;
  std::map<std::string, Pool> families;
  for (std::size_t w = 0; w < result.worlds.size(); ++w) {
    Pool& family = families[result.world_families[w]];
    ++family.worlds;
    ++overall.worlds;
    for (const EpisodeRecord& record : result.worlds[w].episodes) {
      for (Pool* pool : {&overall, &family}) {
        (record.set == "fixed" ? pool->fixed : pool->sampled).push_back(&record.metrics);
        pool->all.push_back(&record.metrics);
      }
    }
  }

  // A bootstrap stream of its own: the fourth split of the seed (evaluate() uses the first three).
  Rng master(static_cast<std::uint64_t>(result.config.seed));
  for (int k = 0; k < 3; ++k) master.split();
  Rng bootstrap = master.split();
  const double c = result.config.confidence;
  const int b = result.config.bootstrap_resamples;
  auto summarize = [&](const std::string& name, const Pool& pool) {
    WorldGroupSummary group;
    group.name = name;
    group.worlds = pool.worlds;
    group.fixed = summarize_episodes(pool.fixed, c, b, bootstrap);
    group.sampled = summarize_episodes(pool.sampled, c, b, bootstrap);
    group.all = summarize_episodes(pool.all, c, b, bootstrap);
    return group;
  };
  result.families.clear();
  for (const auto& [name, pool] : families) result.families.push_back(summarize(name, pool));
  result.aggregate = summarize("all", overall);
}

std::string worlds_result_to_json(const WorldsResult& result) {
  using nlohmann::json;
  json worlds = json::array();
  for (std::size_t w = 0; w < result.worlds.size(); ++w) {
    const EvalResult& r = result.worlds[w];
    worlds.push_back({{"name", r.scenario},
                      {"source", r.scenario_source},
                      {"family", result.world_families[w]},
                      {"summary",
                       {{"fixed", eval_json::summary(r.fixed)},
                        {"sampled", eval_json::summary(r.sampled)},
                        {"all", eval_json::summary(r.all)}}},
                      {"episodes", eval_json::episodes(r.episodes)}});
  }
  json families = json::array();
  for (const WorldGroupSummary& group : result.families) families.push_back(group_to_json(group));
  json sensor = {{"source", result.policy_sensor ? "policy" : "scenario"}};
  if (result.policy_sensor) {
    sensor["lidar"] = {{"beams", result.sensor.beams},
                       {"angle_min_deg", result.sensor.angle_min_deg},
                       {"angle_max_deg", result.sensor.angle_max_deg},
                       {"range_max", result.sensor.range_max},
                       {"noise_stddev", result.sensor.noise_stddev}};
  }
  const json root = {{"format", "sacnav-eval-worlds-1"},
                     {"policy", result.policy},
                     {"config", eval_json::config(result.config)},
                     {"sensor", sensor},
                     {"worlds", worlds},
                     {"families", families},
                     {"aggregate", group_to_json(result.aggregate)}};
  return root.dump(1) + "\n";
}

}  // namespace sacnav
