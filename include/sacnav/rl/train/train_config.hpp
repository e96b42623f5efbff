#pragma once
// Settings of one training run (the run folder's config.yaml), validated once at the boundary.
// Torch-free header.
#include <cstdint>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/planners/safety_shield.hpp"
#include "sacnav/rl/agents/agents.hpp"
#include "sacnav/rl/replay/replay_settings.hpp"
#include "sacnav/rl/train/curriculum.hpp"
#include "sacnav/worlds/generator.hpp"

namespace sacnav {

/// Generator seeds from here on are held out: [500000, 900000) validation, 900000.. test
/// (scenarios/test).
inline constexpr std::int64_t kFirstHeldOutWorldSeed = 100000;
inline constexpr std::int64_t kFirstValidationWorldSeed = 500000;
inline constexpr std::int64_t kFirstTestWorldSeed = 900000;

/// Training worlds beyond `scenario`: more files and folders and generated worlds. Each episode
/// draws one world uniformly (from the env's generator: resume-safe) and, with env sampling, a
/// start/goal pair in it. Generated worlds use seeds [seed_begin, seed_begin + count), which must
/// stay below kFirstHeldOutWorldSeed: validation and test sets use seeds from there on.
struct WorldsConfig {
  std::string paths;           ///< comma-separated scenario files and folders (may be empty)
  int count{0};                ///< generated worlds (0: none)
  std::int64_t seed_begin{0};  ///< generator seed of the first generated world
  GeneratorConfig generator;   ///< family and parameters (sacnav/worlds/generator.hpp)

  void visit(FieldVisitor& v) {
    v.field("paths", paths);
    v.field("count", count, "worlds");
    v.field("seed_begin", seed_begin, "");
    v.section("generator", generator);
  }
};

/// Held-out validation worlds for the periodic evaluations (env nav). Empty (no paths, count 0):
/// the periodic evaluations run on the training worlds (at most the first 20). Generated worlds
/// use seeds [seed_begin, seed_begin + count) inside [kFirstValidationWorldSeed,
/// kFirstTestWorldSeed): never a training or a test world.
struct EvalWorldsConfig {
  std::string paths;                                   ///< comma-separated files and folders
  int count{0};                                        ///< generated validation worlds
  std::int64_t seed_begin{kFirstValidationWorldSeed};  ///< generator seed of the first one
  GeneratorConfig generator;                           ///< family and parameters

  void visit(FieldVisitor& v) {
    v.field("paths", paths);
    v.field("count", count, "worlds");
    v.field("seed_begin", seed_begin, "");
    v.section("generator", generator);
  }
  bool empty() const { return paths.empty() && count == 0; }
};

/// Settings of one training run. Defaults: the paper's setup where it gives one. The agent
/// sections (sac, ...) come from AgentSections (sacnav/rl/agents/agents.hpp).
struct TrainConfig : AgentSections {
  std::string algo{"sac"};  ///< algorithm_names(): sac, td3, with per- / ep-per- replay prefixes
  std::string env{"nav"};   ///< nav (a scenario file) or pendulum (Gymnasium Pendulum-v1)
  std::string scenario;     ///< scenario file, folder or comma-separated list (env nav)
  std::int64_t seed{1};     ///< seeds every random stream of the run
  int episodes{0};          ///< budget in episodes (0: use steps)
  std::int64_t steps{0};    ///< budget in environment steps (transitions), checked at episode ends
  std::int64_t warmup_steps{1000};  ///< uniform random actions before the first update
  int updates_per_step{1};          ///< gradient steps per update round after warm-up
  int update_every{1};  ///< environment steps between update rounds (UTD = updates_per_step / it)
  /// Steps per stored transition (n-step returns, bootstrapped with sac.gamma^n); 1 = one-step.
  /// Tails cut by a time limit are dropped (docs/ALGORITHMS.md).
  int n_step{1};
  /// Training environments stepped in lockstep (one batched actor forward per lockstep). Steps
  /// count transitions (N per lockstep): steps, warmup_steps, update_every and the update-to-data
  /// ratio mean the same for every N.
  int envs{1};
  std::int64_t buffer_capacity{1000000};  ///< transitions
  int eval_every{10};         ///< episodes between deterministic evaluations (0: only at the end)
  int eval_episodes{1};       ///< fixed start/goal episodes per world and evaluation
  int eval_sampled{0};        ///< sampled start/goal pairs per world and evaluation (env nav)
  int checkpoint_every{10};   ///< episodes between checkpoints (0: only at the end / on signal)
  bool keep_policies{false};  ///< also write policies/step-<total steps>.sacnav at every evaluation
  int threads{1};             ///< LibTorch intra-op and OpenBLAS threads
  std::string device{"cpu"};  ///< cpu or cuda
  EnvConfig nav;              ///< environment settings (env nav)
  ReplaySettings replay;      ///< PER, TD priority, experience pool (sacnav/rl/replay/...)
  WorldsConfig worlds;        ///< more training worlds (env nav)
  /// Safety shield between the policy and the robot in training, as part of the environment
  /// (the stored action is the policy's; the executed one is the shield's), in the periodic
  /// evaluations too. Off by default (sacnav/planners/safety_shield.hpp, docs/ALGORITHMS.md).
  SafetyShieldConfig shield;
  EvalWorldsConfig eval_worlds;  ///< held-out validation worlds for periodic evaluations
  /// Easy-to-hard curriculum over the training worlds (sacnav/rl/train/curriculum.hpp). Off by
  /// default.
  CurriculumConfig curriculum;

  void visit(FieldVisitor& v);
};
/// The algorithms `train` knows (sacnav/rl/train/algorithms.hpp).
const std::vector<std::string>& algorithm_names();
/// Throws InputError naming `source`, the key and the value for any out-of-range field (replay,
/// agent and environment sections included).
void validate_train_config(const TrainConfig& config, const std::string& source);
/// Reads out_dir/config.yaml for --resume.
TrainConfig load_run_config(const std::string& out_dir);

}  // namespace sacnav
