// The experiment file through the field visitor, grid expansion and sharding.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "sacnav/experiment/experiment_config.hpp"
#include "sacnav/experiment/grid.hpp"
#include "sacnav/experiment/slurm.hpp"
#include "sacnav/planners/planner_factory.hpp"
#include "sacnav/rl/train/train_config.hpp"

namespace sacnav {
namespace {

const std::string kScenes = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper";

const char* kText =
    "name: g\n"
    "algorithms: [sac, ep-per-sac]\n"
    "scenes: [obstacle_free, u_shape]\n"
    "seeds: [1, 2, 3]\n"
    "baselines: [dwa]\n"
    "episodes: 30\n"
    "episodes_per_scene: {u_shape: 50}\n"
    "stale_after: 30\n"
    "train: {warmup_steps: 100, sac: {hidden: [16, 16]}}\n"
    "algorithm_overrides: {ep-per-sac: {warmup_steps: 7}}\n";

TEST(ExperimentConfig, ReadsListsSectionsAndOverrides) {
  const ExperimentConfig c = experiment_config_from_yaml_text(kText, "g.yaml");
  EXPECT_EQ(c.algorithms, (std::vector<std::string>{"sac", "ep-per-sac"}));
  EXPECT_EQ(c.seeds, (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(c.episodes_per_scene.at("u_shape"), 50);
  EXPECT_EQ(c.episodes_per_scene.count("obstacle_free"), 0u);
  EXPECT_DOUBLE_EQ(c.stale_after, 30.0);
  EXPECT_EQ(c.algorithm_configs.at("sac").warmup_steps, 100);
  EXPECT_EQ(c.algorithm_configs.at("ep-per-sac").warmup_steps, 7);
  EXPECT_EQ(c.algorithm_configs.at("ep-per-sac").sac.hidden, (std::vector<int>{16, 16}));
}

TEST(ExperimentConfig, RoundTripsThroughYaml) {
  const ExperimentConfig c = experiment_config_from_yaml_text(kText, "g.yaml");
  const std::string written = experiment_config_to_yaml(c);
  const ExperimentConfig back = experiment_config_from_yaml_text(written, "written");
  EXPECT_EQ(experiment_config_to_yaml(back), written);
  EXPECT_EQ(back.algorithm_configs.at("ep-per-sac").warmup_steps, 7);
  EXPECT_EQ(back.episodes_per_scene.at("u_shape"), 50);
}

TEST(ExperimentConfig, DefaultsAreTheProgramsDefaults) {
  const ExperimentConfig c;
  EXPECT_EQ(c.out, "runs");
  EXPECT_EQ(c.jobs, 0);
  EXPECT_EQ(c.threads, 1);
  EXPECT_EQ(c.eval_sampled, 20);
  EXPECT_EQ(c.eval_seed, 1000);
  EXPECT_DOUBLE_EQ(c.stale_after, 600.0);
  const TrainConfig program_defaults;
  EXPECT_EQ(config_to_yaml(c.train), config_to_yaml(program_defaults));
}

TEST(ExperimentConfig, UnknownKeysAndBadValuesNameTheKeyPath) {
  const auto error_of = [](const std::string& text) {
    try {
      ExperimentConfig c = experiment_config_from_yaml_text(text, "bad.yaml");
      validate_experiment_config(c, "bad.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string base = "name: x\nalgorithms: [sac]\nscenes: [u_shape]\nseeds: [1]\n";
  EXPECT_NE(error_of(base + "episodes: 2\nalgorithm_overrides: {sac: {sac: {gama: 1}}}\n")
                .find("'algorithm_overrides.sac.sac.gama'"),
            std::string::npos);
  EXPECT_NE(error_of(base + "episodes: 2\nepisodes_per_scene: {discrete: 3}\n")
                .find("'episodes_per_scene.discrete'"),
            std::string::npos);
  EXPECT_NE(error_of(base + "episodes: 2\nalgorithm_overrides: {td3: {}}\n")
                .find("'algorithm_overrides.td3'"),
            std::string::npos);
  EXPECT_NE(error_of("name: x\nalgorithms: sac\n").find("'algorithms': expected a list"),
            std::string::npos);
  EXPECT_NE(
      error_of("name: x\nalgorithms: [sac]\nscenes: [u_shape]\nepisodes: 2\nseeds: [1, one]\n")
          .find("'seeds[1]'"),
      std::string::npos);
  EXPECT_NE(error_of(base + "episodes: 2\nstale_after: 0\n").find("stale_after"),
            std::string::npos);
  EXPECT_NE(error_of(base).find("episodes"), std::string::npos);
  EXPECT_NE(error_of("name: x\nalgorithms: [sac]\nscenes: [u_shape]\nepisodes: 2\nseeds: [1, 1]\n")
                .find("'seeds'"),
            std::string::npos);
}

// Algorithm and planner names come from the registries (algorithm_names(), planner_names()):
// every --algo name is accepted, an unknown one is refused with the registry's list.
TEST(ExperimentConfig, AlgorithmsAndBaselinesAreTheRegistries) {
  const auto check = [](const std::string& algorithms, const std::string& baselines) {
    ExperimentConfig c = experiment_config_from_yaml_text(
        "name: x\nscenes: [u_shape]\nseeds: [1]\nepisodes: 2\nalgorithms: " + algorithms +
            "\nbaselines: " + baselines + "\n",
        "r.yaml");
    validate_experiment_config(c, "r.yaml");
  };
  std::string all;
  for (const std::string& a : algorithm_names()) all += (all.empty() ? "" : ", ") + a;
  std::string planners;
  for (const std::string& p : planner_names()) planners += (planners.empty() ? "" : ", ") + p;
  EXPECT_NO_THROW(check("[" + all + "]", "[" + planners + "]"));
  EXPECT_NE(all.find("ep-per-td3"), std::string::npos);
  try {
    check("[sac, no-such-algo]", "[]");
    ADD_FAILURE() << "no-such-algo accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-algo"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(all), std::string::npos) << e.what();
  }
  try {
    check("[sac]", "[teb]");
    ADD_FAILURE() << "teb accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(planners), std::string::npos) << e.what();
  }
}

Grid grid_of(const std::string& text) {
  const ExperimentConfig c = experiment_config_from_yaml_text(text, "/tmp/g.yaml");
  validate_experiment_config(c, "/tmp/g.yaml");
  return expand_grid(c, "/tmp/g.yaml", kScenes, "/tmp/out");
}

TEST(Grid, RunIdsComeFromAlgorithmSceneAndSeed) {
  const Grid g = grid_of(kText);
  ASSERT_EQ(g.runs.size(), 2u * 2u * 3u + 2u);
  EXPECT_EQ(g.root, "/tmp/out/g");
  EXPECT_EQ(g.runs[0].id, "sac/obstacle_free/seed-1");
  EXPECT_EQ(g.runs[1].id, "ep-per-sac/obstacle_free/seed-1");
  EXPECT_EQ(g.runs[0].dir, "/tmp/out/g/sac/obstacle_free/seed-1");
  EXPECT_EQ(g.runs[0].tag, "sac__obstacle_free__seed-1");
  EXPECT_EQ(g.runs.back().id, "baselines/dwa/u_shape");
  EXPECT_EQ(g.runs.back().kind, GridRunKind::kBaseline);
  std::set<std::string> ids;
  for (const auto& r : g.runs) ids.insert(r.id);
  EXPECT_EQ(ids.size(), g.runs.size());
  // Budgets and settings resolved per run.
  EXPECT_EQ(g.runs[0].train.episodes, 30);
  EXPECT_EQ(g.runs[6].scene, "u_shape");
  EXPECT_EQ(g.runs[6].train.episodes, 50);
  EXPECT_EQ(g.runs[1].train.warmup_steps, 7);
  EXPECT_EQ(g.runs[1].train.algo, "ep-per-sac");
  EXPECT_EQ(g.runs[0].train.seed, 1);
  EXPECT_EQ(g.runs[0].train.scenario, kScenes + "/obstacle_free.yaml");
}

TEST(Shard, EveryRunInExactlyOneShard) {
  const Grid g = grid_of(kText);
  for (int n = 1; n <= 5; ++n) {
    for (const auto& run : g.runs) {
      int count = 0;
      for (int i = 1; i <= n; ++i) count += in_shard(run, Shard{i, n}) ? 1 : 0;
      EXPECT_EQ(count, 1) << run.id << " n=" << n;
    }
  }
}

TEST(Shard, AssignmentDependsOnTheIdNotThePosition) {
  // Adding a seed and an algorithm moves runs in the list but not between shards.
  const Grid small = grid_of(kText);
  std::string text = kText;
  text.replace(text.find("seeds: [1, 2, 3]"), 16, "seeds: [0, 1, 2, 3, 4]");
  text.replace(text.find("[sac, ep-per-sac]"), 17, "[per-sac, sac, ep-per-sac]");
  const Grid big = grid_of(text);
  int moved = 0;
  for (const auto& run : small.runs) {
    const auto same = std::find_if(big.runs.begin(), big.runs.end(),
                                   [&](const GridRun& r) { return r.id == run.id; });
    ASSERT_NE(same, big.runs.end());
    moved += same->index != run.index ? 1 : 0;
    for (int n = 2; n <= 4; ++n) {
      for (int i = 1; i <= n; ++i) EXPECT_EQ(in_shard(run, {i, n}), in_shard(*same, {i, n}));
    }
  }
  EXPECT_GT(moved, 0);
  // Standard FNV-1a 64 test vectors.
  EXPECT_EQ(fnv1a64(""), 14695981039346656037ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
}

TEST(Shard, ParsesIOfNAndRejectsTheRest) {
  EXPECT_EQ(parse_shard("2/3").index, 2);
  EXPECT_EQ(parse_shard("2/3").count, 3);
  for (const char* bad : {"3/2", "0/0", "0/2", "1/0", "1", "a/b", "-1/2", "1/2/3", ""}) {
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
  }
  try {
    parse_shard("3/2");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("3/2"), std::string::npos);
  }
}

TEST(Slurm, TimeEstimateFromMeasuredUpdateCosts) {
  EXPECT_NEAR(update_cost_ms({512, 512, 512}, 256), 49.4, 1e-9);
  EXPECT_NEAR(update_cost_ms({256, 256}, 256), 6.9, 1e-9);
  EXPECT_NEAR(update_cost_ms({64, 64}, 256), 0.73, 1e-9);
  EXPECT_NEAR(update_cost_ms({512, 512, 512}, 128), 24.7, 1e-9);
  const double between = update_cost_ms({128, 128}, 256);
  EXPECT_GT(between, 0.73);
  EXPECT_LT(between, 6.9);
  EXPECT_GE(update_cost_ms({16, 16}, 64), 0.3);
  // The paper's run: 800 episodes of at most 1000 steps at 49.4 ms per update: ~11 h.
  GridRun run;
  run.train.episodes = 800;
  run.train.nav.max_steps = 1000;
  run.train.sac.hidden = {512, 512, 512};
  run.train.warmup_steps = 1000;
  const double hours = estimate_run_seconds(run) / 3600.0;
  EXPECT_GT(hours, 10.9);
  EXPECT_LT(hours, 11.2);
  EXPECT_EQ(slurm_time(59), "0-00:01:00");
  EXPECT_EQ(slurm_time(3601), "0-01:01:00");
  EXPECT_EQ(slurm_time(86400 + 7200), "1-02:00:00");
}

}  // namespace
}  // namespace sacnav
