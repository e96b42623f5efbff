#pragma once
// Environments as the training loop sees them: actions in network units [-1, 1]^A, a
// normalized observation, an episode end with its outcome. Torch-free header.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/eval/shortest_path.hpp"
#include "sacnav/planners/safety_shield.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/rl/train/curriculum.hpp"
#include "sacnav/rl/train/train_config.hpp"

namespace sacnav {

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
  /// Fills the policy file's observation and action description (sensor, scaling, ranges).
  virtual void describe(PolicyFile& file) const = 0;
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
  void describe(PolicyFile& file) const override;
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
/// The validation worlds of config.eval_worlds (empty if none), sensors as above.
std::vector<std::shared_ptr<const Scenario>> load_validation_worlds(const TrainConfig& config);

/// NavEnv with actions scaled from [-1, 1] to [omega_min, omega_max] x [v_min, v_max]. With
/// several worlds, reset() draws one uniformly from the env's generator.
class NavTrainingEnv : public TrainingEnv {
 public:
  NavTrainingEnv(std::shared_ptr<const Scenario> scenario, const EnvConfig& config,
                 std::uint64_t seed);
  NavTrainingEnv(std::vector<std::shared_ptr<const Scenario>> worlds, const EnvConfig& config,
                 std::uint64_t seed);
  /// With `shield.enabled`, every command passes the safety shield before the env steps (the
  /// previous-command input then holds the shield's command, as on the robot). Throws InputError
  /// naming shield.margin when it would let the centre closer than the collision reading.
  NavTrainingEnv(std::vector<std::shared_ptr<const Scenario>> worlds, const EnvConfig& config,
                 std::uint64_t seed, const SafetyShieldConfig& shield);
  int obs_dim() const override { return env_.observation_size(); }
  int action_dim() const override { return NavEnv::kActionSize; }
  void reset() override;
  void observe(float* out) const override { env_.normalized_observation(out); }
  Step step(const float* action) override;
  Rng& rng() override { return env_.rng(); }
  void describe(PolicyFile& file) const override;
  NavEnv& env() { return env_; }
  int world_count() const { return static_cast<int>(worlds_.size()); }
  /// From the next reset() on, worlds are drawn through `curriculum` (shared by the run's
  /// environments; its record() is the trainer's): among its active() easiest worlds, still
  /// one draw of the env's generator. Null: uniform over all worlds.
  void set_curriculum(std::shared_ptr<const WorldCurriculum> curriculum) {
    curriculum_ = std::move(curriculum);
  }
  /// The easiest-worlds count the last reset() drew among (0 before the first; resume state).
  int drawn_among() const { return drawn_among_; }
  /// Makes the next reset() draw among `count` worlds instead of the curriculum's active() (a
  /// resumed episode in flight redraws as it first did).
  void pin_next_draw(int count) { pinned_ = count; }

 private:
  std::vector<std::shared_ptr<const Scenario>> worlds_;
  NavEnv env_;
  // Global planners of the worlds seen so far (nav.plan_probability > 0), built on first use.
  std::map<const Scenario*, std::unique_ptr<GlobalPlanner>> planners_;
  SafetyShieldConfig shield_config_;
  std::map<const Scenario*, std::unique_ptr<SafetyShield>> shields_;  ///< per world, first use
  SafetyShield* shield_{nullptr};  ///< the current world's (set by reset(), with the shield on)
  std::shared_ptr<const WorldCurriculum> curriculum_;
  int drawn_among_{0}, pinned_{0};
};

}  // namespace sacnav
