// TrainConfig's fields and their validation (every field, once, before any work starts).
#include "sacnav/rl/train/train_config.hpp"

#include <algorithm>

#include "sacnav/core/error.hpp"
#include "sacnav/rl/train/algorithms.hpp"

namespace sacnav {

void TrainConfig::visit(FieldVisitor& v) {
  v.choice("algo", algo, algorithm_names());
  v.choice("env", env, {"nav", "pendulum"});
  v.field("scenario", scenario);
  v.field("seed", seed, "");
  v.field("episodes", episodes, "episodes (0 = use steps)");
  v.field("steps", steps, "environment steps");
  v.field("warmup_steps", warmup_steps, "steps of random actions");
  v.field("updates_per_step", updates_per_step, "gradient steps per update round");
  v.field("update_every", update_every, "environment steps per update round");
  v.field("n_step", n_step, "environment steps per stored transition (n-step return)");
  v.field("envs", envs, "training environments stepped in lockstep");
  v.field("buffer_capacity", buffer_capacity, "transitions");
  v.field("eval_every", eval_every, "episodes");
  v.field("eval_episodes", eval_episodes, "fixed start/goal episodes per world");
  v.field("eval_sampled", eval_sampled, "sampled start/goal pairs per world");
  v.field("checkpoint_every", checkpoint_every, "episodes");
  v.field("keep_policies", keep_policies);
  v.field("threads", threads, "threads");
  v.choice("device", device, {"cpu", "cuda"});
  visit_agents(v);
  v.section("nav", nav);
  v.section("replay", replay);
  v.section("worlds", worlds);
  v.section("eval_worlds", eval_worlds);
  v.section("shield", shield);
  v.section("curriculum", curriculum);
}

namespace {

std::string allowed_list(const std::vector<std::string>& names) {
  std::string allowed;
  for (const std::string& a : names) allowed += (allowed.empty() ? "" : ", ") + a;
  return allowed;
}

}  // namespace

void validate_train_config(const TrainConfig& c, const std::string& source) {
  auto bad = [&](const std::string& key, const std::string& value, const std::string& why) {
    throw InputError(source + ": " + key + " = " + value + ": " + why);
  };
  const auto& algos = algorithm_names();
  if (std::find(algos.begin(), algos.end(), c.algo) == algos.end()) {
    bad("algo", "'" + c.algo + "'", "unknown algorithm (allowed: " + allowed_list(algos) + ")");
  }
  if (c.env != "nav" && c.env != "pendulum")
    bad("env", "'" + c.env + "'", "allowed: nav, pendulum");
  if (c.device != "cpu" && c.device != "cuda") {
    bad("device", "'" + c.device + "'", "allowed: cpu, cuda");
  }
  if (c.env == "nav" && c.scenario.empty() && c.worlds.paths.empty() && c.worlds.count == 0) {
    bad("scenario", "''", "env nav needs a scenario file, folder or list, or worlds.count > 0");
  }
  if (c.worlds.count < 0 || c.worlds.count > 100000) {
    bad("worlds.count", std::to_string(c.worlds.count), "must be in [0, 100000]");
  }
  if (c.worlds.count > 0) {
    if (c.worlds.seed_begin < 0 || c.worlds.seed_begin + c.worlds.count > kFirstHeldOutWorldSeed) {
      bad("worlds.seed_begin", std::to_string(c.worlds.seed_begin),
          "training worlds must use seeds [0, " + std::to_string(kFirstHeldOutWorldSeed) +
              "): larger seeds are held out for validation and test sets");
    }
    validate_generator_config(c.worlds.generator, source + " (worlds.generator)");
  }
  if (c.eval_worlds.count < 0 || c.eval_worlds.count > 10000) {
    bad("eval_worlds.count", std::to_string(c.eval_worlds.count), "must be in [0, 10000]");
  }
  if (c.eval_worlds.count > 0) {
    if (c.eval_worlds.seed_begin < kFirstValidationWorldSeed ||
        c.eval_worlds.seed_begin + c.eval_worlds.count > kFirstTestWorldSeed) {
      bad("eval_worlds.seed_begin", std::to_string(c.eval_worlds.seed_begin),
          "validation worlds must use seeds [" + std::to_string(kFirstValidationWorldSeed) + ", " +
              std::to_string(kFirstTestWorldSeed) +
              "): smaller seeds are training worlds, larger ones the test set");
    }
    validate_generator_config(c.eval_worlds.generator, source + " (eval_worlds.generator)");
  }
  if (!c.eval_worlds.empty() && c.env != "nav") {
    bad("eval_worlds", "(set)", "validation worlds need env nav");
  }
  if (c.episodes < 0) bad("episodes", std::to_string(c.episodes), "must be >= 0");
  if (c.steps < 0) bad("steps", std::to_string(c.steps), "must be >= 0");
  if (c.episodes == 0 && c.steps == 0) bad("episodes", "0", "give a budget: episodes or steps");
  if (c.warmup_steps < 0) bad("warmup_steps", std::to_string(c.warmup_steps), "must be >= 0");
  if (c.updates_per_step < 0 || c.updates_per_step > 1000) {
    bad("updates_per_step", std::to_string(c.updates_per_step), "must be in [0, 1000]");
  }
  if (c.update_every < 1 || c.update_every > 1000) {
    bad("update_every", std::to_string(c.update_every), "must be in [1, 1000]");
  }
  if (c.n_step < 1 || c.n_step > 100) {
    bad("n_step", std::to_string(c.n_step), "must be in [1, 100]");
  }
  if (c.envs < 1 || c.envs > 256) bad("envs", std::to_string(c.envs), "must be in [1, 256]");
  if (c.buffer_capacity < 1 || c.buffer_capacity > 1000000000) {
    bad("buffer_capacity", std::to_string(c.buffer_capacity), "must be in [1, 1e9]");
  }
  if (c.eval_every < 0) bad("eval_every", std::to_string(c.eval_every), "must be >= 0");
  if (c.eval_episodes < 0) bad("eval_episodes", std::to_string(c.eval_episodes), "must be >= 0");
  if (c.eval_sampled < 0) bad("eval_sampled", std::to_string(c.eval_sampled), "must be >= 0");
  if (c.eval_episodes + (c.env == "nav" ? c.eval_sampled : 0) < 1) {
    bad("eval_episodes", std::to_string(c.eval_episodes),
        "no evaluation episodes (eval_episodes + eval_sampled must be >= 1)");
  }
  if (c.checkpoint_every < 0)
    bad("checkpoint_every", std::to_string(c.checkpoint_every), "must be >= 0");
  if (c.threads < 1 || c.threads > 1024) {
    bad("threads", std::to_string(c.threads), "must be in [1, 1024]");
  }
  validate_sac_config(c.sac, source);
  if (std::find(algos.begin(), algos.end(), c.algo) != algos.end()) {
    validate_agent_settings(c, source);
    ReplaySettings replay = c.replay;
    const bool entropy = algorithm_has_entropy(c.algo);
    resolve_replay_settings(replay, c.algo, entropy);
    validate_replay_settings(replay, c.algo, c.sac.batch_size, source, entropy);
  }
  if (c.env == "nav") validate_env_config(c.nav, source);
  validate_safety_shield_config(c.shield, source);
  validate_curriculum_config(c.curriculum, source);
  if (c.curriculum.enabled && c.env != "nav") {
    bad("curriculum.enabled", "true", "a world curriculum needs env nav");
  }
}

TrainConfig load_run_config(const std::string& out_dir) {
  const std::string path = out_dir + "/config.yaml";
  TrainConfig c = config_from_yaml_file<TrainConfig>(path);
  validate_train_config(c, path);
  return c;
}

}  // namespace sacnav
