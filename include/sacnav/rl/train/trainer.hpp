#pragma once
// Training loop for SAC (and, through ExperienceReplay, PER-SAC / EP-PER-SAC): environment
// stepping, warm-up, gradient steps, per-episode logging, periodic deterministic evaluation,
// atomic checkpoints with every RNG state, resume, SIGINT/SIGTERM handling. Torch-free header.
//
// Run folder (DESIGN.md results layout): config.yaml (resolved), meta.json, episodes.csv (one row
// per training episode), evals.csv (one row per periodic evaluation), eval.json (final
// evaluation), policy.sacnav (torch-free policy file, final), policy_best.sacnav (the policy of the
// best periodic evaluation), checkpoint/state.bin.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/rl/replay_buffer.hpp"
#include "sacnav/rl/replay_settings.hpp"
#include "sacnav/rl/sac_agent.hpp"
#include "sacnav/worlds/generator.hpp"

namespace sacnav {

/// Training worlds beyond `scenario`: more files and folders and generated worlds. Each episode
/// draws one world uniformly (from the env's generator: resume-safe) and, with env sampling, a
/// start/goal pair in it. Generated worlds use seeds [seed_begin, seed_begin + count), which must
/// stay below kFirstHeldOutWorldSeed: validation and test sets use seeds from there on.
struct WorldsConfig {
  std::string paths;            ///< comma-separated scenario files and folders (may be empty)
  int count{0};                 ///< generated worlds (0: none)
  std::int64_t seed_begin{0};   ///< generator seed of the first generated world
  GeneratorConfig generator;    ///< family and parameters (sacnav/worlds/generator.hpp)

  void visit(FieldVisitor& v) {
    v.field("paths", paths);
    v.field("count", count, "worlds");
    v.field("seed_begin", seed_begin, "");
    v.section("generator", generator);
  }
};
/// Generator seeds from here on are held out: 500000.. validation, 900000.. test (scenarios/test).
inline constexpr std::int64_t kFirstHeldOutWorldSeed = 100000;

/// Settings of one training run. Defaults: the paper's setup where it gives one.
struct TrainConfig {
  std::string algo{"sac"};  ///< sac (uniform replay); per-sac / ep-per-sac via ReplayFactory
  std::string env{"nav"};   ///< nav (a scenario file) or pendulum (Gymnasium Pendulum-v1)
  std::string scenario;     ///< scenario file, folder or comma-separated list (env nav)
  std::int64_t seed{1};     ///< seeds every random stream of the run
  int episodes{0};          ///< budget in episodes (0: use steps)
  std::int64_t steps{0};    ///< budget in environment steps, checked at episode ends
  std::int64_t warmup_steps{1000};        ///< uniform random actions before the first update
  int updates_per_step{1};                ///< gradient steps per update round after warm-up
  int update_every{1};  ///< environment steps between update rounds (UTD = updates_per_step / it)
  std::int64_t buffer_capacity{1000000};  ///< transitions
  int eval_every{10};         ///< episodes between deterministic evaluations (0: only at the end)
  int eval_episodes{1};       ///< episodes per evaluation (nav fixed start/goal: 1 suffices)
  int checkpoint_every{10};   ///< episodes between checkpoints (0: only at the end / on signal)
  bool keep_policies{false};  ///< also write policies/step-<total steps>.sacnav at every evaluation
  int threads{1};             ///< LibTorch intra-op and OpenBLAS threads
  std::string device{"cpu"};  ///< cpu or cuda
  SacConfig sac;
  EnvConfig nav;          ///< environment settings (env nav)
  ReplaySettings replay;  ///< PER, TD priority, experience pool (sacnav/rl/replay_settings.hpp)
  WorldsConfig worlds;    ///< more training worlds (env nav)

  void visit(FieldVisitor& v) {
    v.choice("algo", algo, {"sac", "per-sac", "ep-per-sac"});
    v.choice("env", env, {"nav", "pendulum"});
    v.field("scenario", scenario);
    v.field("seed", seed, "");
    v.field("episodes", episodes, "episodes (0 = use steps)");
    v.field("steps", steps, "environment steps");
    v.field("warmup_steps", warmup_steps, "steps of random actions");
    v.field("updates_per_step", updates_per_step, "gradient steps per update round");
    v.field("update_every", update_every, "environment steps per update round");
    v.field("buffer_capacity", buffer_capacity, "transitions");
    v.field("eval_every", eval_every, "episodes");
    v.field("eval_episodes", eval_episodes, "episodes");
    v.field("checkpoint_every", checkpoint_every, "episodes");
    v.field("keep_policies", keep_policies);
    v.field("threads", threads, "threads");
    v.choice("device", device, {"cpu", "cuda"});
    v.section("sac", sac);
    v.section("nav", nav);
    v.section("replay", replay);
    v.section("worlds", worlds);
  }
};
/// The algorithms `train` knows.
const std::vector<std::string>& algorithm_names();
void validate_train_config(const TrainConfig& config, const std::string& source);

/// One row of episodes.csv.
struct EpisodeRecord {
  int episode{0};  ///< 1-based
  int steps{0};
  double episode_return{0.0};
  std::string outcome;  ///< goal, collision, timeout (nav); timeout (pendulum)
  bool success{false};
  double alpha{0.0}, entropy{0.0}, critic_loss{0.0}, actor_loss{0.0}, q_mean{0.0};  ///< means
  int updates_in_episode{0};
  std::int64_t buffer_size{0}, total_steps{0}, total_updates{0};
  double wall_time{0.0};  ///< seconds since the run started (summed over resumed parts)
  std::vector<std::pair<std::string, double>> extra;  ///< replay-specific columns
};

/// What the trainer needs from experience replay. Uniform replay is built in; prioritized replay
/// and the experience pool plug in through a ReplayFactory.
class ExperienceReplay {
 public:
  virtual ~ExperienceReplay() = default;
  virtual void add(const float* obs, const float* action, float reward, const float* next_obs,
                   bool terminal) = 0;
  virtual std::int64_t size() const = 0;
  /// Fills `batch` (including batch.weight). `progress` in [0, 1]: fraction of the budget done.
  virtual void sample(Batch& batch, Rng& rng, double progress) = 0;
  /// Called after each gradient step with that step's per-sample terms.
  virtual void after_update(const Batch& batch, const PerSampleTerms& terms,
                            const UpdateStats& stats) {
    (void)batch, (void)terms, (void)stats;
  }
  /// Called at the end of every training episode (before its row is written).
  virtual void end_episode(const EpisodeRecord& record) { (void)record; }
  /// Extra episodes.csv columns (fixed names, in order).
  virtual std::vector<std::pair<std::string, double>> columns() const { return {}; }
  /// True if the SAC update must also evaluate the target critics at (s, a).
  virtual bool needs_target_q_on_batch() const { return false; }
  /// True if the actor and temperature losses take a batch of their own (sample_actor).
  virtual bool samples_actor_batch() const { return false; }
  /// Fills `batch` for the actor and temperature losses (uniform, weights 1); called after
  /// sample() when samples_actor_batch().
  virtual void sample_actor(Batch& batch, Rng& rng) { (void)batch, (void)rng; }
  virtual void save(std::vector<char>& out) const = 0;
  virtual void load(const char* data, std::size_t length, const std::string& source) = 0;
};
using ReplayFactory = std::function<std::unique_ptr<ExperienceReplay>(
    const TrainConfig& config, const std::string& config_source, int obs_dim, int action_dim)>;
/// Uniform replay over a ReplayBuffer (algo sac).
std::unique_ptr<ExperienceReplay> make_uniform_replay(int obs_dim, int action_dim,
                                                      std::int64_t capacity);

/// An environment as the trainer sees it: actions in network units [-1, 1]^A.
class TrainingEnv {
 public:
  struct Step {
    double reward{0.0};
    bool terminated{false};  ///< no bootstrap
    bool truncated{false};   ///< time limit (bootstrap)
    const char* outcome{"running"};
    bool success{false};
  };
  virtual ~TrainingEnv() = default;
  virtual int obs_dim() const = 0;
  virtual int action_dim() const = 0;
  /// Starts an episode drawing from rng() (deterministic given its state).
  virtual void reset() = 0;
  virtual void observe(float* out) const = 0;
  virtual Step step(const float* action) = 0;
  virtual Rng& rng() = 0;
};

/// Gymnasium Pendulum-v1: g = 10, m = l = 1, dt = 0.05, max torque 2, max speed 8, 200 steps;
/// observation (cos th, sin th, th_dot); reward -(th^2 + 0.1 th_dot^2 + 0.001 u^2).
class PendulumEnv : public TrainingEnv {
 public:
  explicit PendulumEnv(std::uint64_t seed = 0) : rng_(seed) {}
  int obs_dim() const override { return 3; }
  int action_dim() const override { return 1; }
  void reset() override;
  void observe(float* out) const override;
  Step step(const float* action) override;
  Rng& rng() override { return rng_; }
  double theta() const { return theta_; }
  double theta_dot() const { return theta_dot_; }
  void set_state(double theta, double theta_dot) { theta_ = theta, theta_dot_ = theta_dot; }

 private:
  Rng rng_;
  double theta_{0.0}, theta_dot_{0.0};
  int steps_{0};
};

/// The training worlds of a config: `scenario` and worlds.paths expanded, then the generated
/// worlds, each with the observation preset's sensor applied. Throws InputError naming the key.
std::vector<std::shared_ptr<const Scenario>> load_training_worlds(const TrainConfig& config);

/// NavEnv with actions scaled from [-1, 1] to [omega_min, omega_max] x [v_min, v_max]. With
/// several worlds, reset() draws one uniformly from the env's generator.
class NavTrainingEnv : public TrainingEnv {
 public:
  NavTrainingEnv(std::shared_ptr<const Scenario> scenario, const EnvConfig& config,
                 std::uint64_t seed);
  NavTrainingEnv(std::vector<std::shared_ptr<const Scenario>> worlds, const EnvConfig& config,
                 std::uint64_t seed);
  int obs_dim() const override { return env_.observation_size(); }
  int action_dim() const override { return NavEnv::kActionSize; }
  void reset() override;
  void observe(float* out) const override { env_.normalized_observation(out); }
  Step step(const float* action) override;
  Rng& rng() override { return env_.rng(); }
  NavEnv& env() { return env_; }
  int world_count() const { return static_cast<int>(worlds_.size()); }

 private:
  std::vector<std::shared_ptr<const Scenario>> worlds_;
  NavEnv env_;
};

/// Called after each training episode (progress display).
struct TrainProgress {
  const EpisodeRecord* record{nullptr};
  int episodes_done{0};
  std::int64_t steps_done{0};
  double budget_fraction{0.0};  ///< of episodes or steps
  double recent_success{0.0};   ///< over the last 20 episodes
  double updates_per_second{0.0};
};

struct TrainOptions {
  std::string out_dir;
  std::string config_source{"command line"};
  std::string commit{"unknown"};
  std::string version{"unknown"};
  bool resume{false};
  ReplayFactory replay_factory;  ///< empty: uniform replay, algo must be sac
  std::function<void(const TrainProgress&)> on_episode;
  bool handle_signals{true};  ///< SIGINT/SIGTERM: checkpoint and stop
};

enum class TrainStatus { kFinished, kInterrupted };

/// Runs (or resumes) a training run in options.out_dir. Throws InputError for bad config or a
/// truncated/foreign checkpoint, NumericalError on NaN (the last checkpoint is kept).
TrainStatus train(const TrainConfig& config, const TrainOptions& options);
/// Reads out_dir/config.yaml for --resume.
TrainConfig load_run_config(const std::string& out_dir);

}  // namespace sacnav
