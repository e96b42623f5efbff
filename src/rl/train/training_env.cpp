// Training environments: Gymnasium's Pendulum-v1 and the navigation env over one or many worlds.
#include "sacnav/rl/train/training_env.hpp"

#include <algorithm>
#include <cmath>

#include "sacnav/core/error.hpp"
#include "sacnav/env/scenario_paths.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

namespace {
constexpr double kPendulumPi = 3.14159265358979323846;
// Python's ((x + pi) % (2 pi)) - pi: the remainder takes the divisor's sign.
double angle_normalize(double x) {
  double r = std::fmod(x + kPendulumPi, 2.0 * kPendulumPi);
  if (r < 0.0) r += 2.0 * kPendulumPi;
  return r - kPendulumPi;
}
}  // namespace

void PendulumEnv::reset() {
  theta_ = rng_.uniform(-kPendulumPi, kPendulumPi);
  theta_dot_ = rng_.uniform(-1.0, 1.0);
  steps_ = 0;
}

void PendulumEnv::observe(float* out) const {
  out[0] = static_cast<float>(std::cos(theta_));
  out[1] = static_cast<float>(std::sin(theta_));
  out[2] = static_cast<float>(theta_dot_);
}

TrainingEnv::Step PendulumEnv::step(const float* action) {
  // Gymnasium's Pendulum-v1 (classic_control/pendulum.py), cost from the state before the step.
  constexpr double g = 10.0, m = 1.0, l = 1.0, dt = 0.05, max_speed = 8.0, max_torque = 2.0;
  const double u = std::clamp(static_cast<double>(action[0]) * max_torque, -max_torque, max_torque);
  const double th = angle_normalize(theta_);
  const double cost = th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
  double new_dot =
      theta_dot_ + (3.0 * g / (2.0 * l) * std::sin(theta_) + 3.0 / (m * l * l) * u) * dt;
  new_dot = std::clamp(new_dot, -max_speed, max_speed);
  theta_ = theta_ + new_dot * dt;
  theta_dot_ = new_dot;
  ++steps_;
  Step s;
  s.reward = -cost;
  s.truncated = steps_ >= 200;
  s.outcome = s.truncated ? "timeout" : "running";
  return s;
}

NavTrainingEnv::NavTrainingEnv(std::shared_ptr<const Scenario> scenario, const EnvConfig& config,
                               std::uint64_t seed)
    : env_(std::move(scenario), config) {
  env_.rng().reseed(seed);
}

NavTrainingEnv::NavTrainingEnv(std::vector<std::shared_ptr<const Scenario>> worlds,
                               const EnvConfig& config, std::uint64_t seed)
    : NavTrainingEnv(std::move(worlds), config, seed, SafetyShieldConfig{}) {}

NavTrainingEnv::NavTrainingEnv(std::vector<std::shared_ptr<const Scenario>> worlds,
                               const EnvConfig& config, std::uint64_t seed,
                               const SafetyShieldConfig& shield)
    : worlds_(std::move(worlds)), env_(worlds_.at(0), config), shield_config_(shield) {
  env_.rng().reseed(seed);
  for (const auto& world : worlds_) {
    check_shield_margin(shield, world->robot.radius, config.reward.obstacle_threshold,
                        "world " + world->name);
  }
}

void NavTrainingEnv::reset() {
  // One world: the env's stream is exactly the single-scene trainer's.
  if (curriculum_ && worlds_.size() > 1) {
    drawn_among_ = pinned_ > 0 ? pinned_ : curriculum_->active();
    pinned_ = 0;
    env_.set_scenario(worlds_[curriculum_->draw(env_.rng(), drawn_among_)]);
  } else if (worlds_.size() > 1) {
    drawn_among_ = static_cast<int>(worlds_.size());
    env_.set_scenario(worlds_[env_.rng().below(worlds_.size())]);
  }
  env_.reset();
  if (shield_config_.enabled) {  // the world's shield (its robot and sensor), fresh per episode
    std::unique_ptr<SafetyShield>& shield = shields_[&env_.scenario()];
    if (!shield) {
      const Scenario& s = env_.scenario();
      shield = std::make_unique<SafetyShield>(s.robot, s.lidar, s.sim.dt, shield_config_);
    }
    shield_ = shield.get();
    shield_->reset();
  }
  // Training with sub-goals: the draw only exists when enabled, so other runs keep their stream.
  const EnvConfig& c = env_.config();
  if (c.plan_probability > 0.0 && env_.rng().uniform(0.0, 1.0) < c.plan_probability) {
    std::unique_ptr<GlobalPlanner>& planner = planners_[&env_.scenario()];
    if (!planner) planner = std::make_unique<GlobalPlanner>(env_.scenario(), c.plan_clearance);
    const ShortestPath plan = planner->plan({env_.start().x, env_.start().y}, env_.goal());
    if (plan.found) env_.set_global_plan(plan.points, c.plan_lookahead);
  }
}

std::vector<std::shared_ptr<const Scenario>> load_training_worlds(const TrainConfig& config) {
  std::vector<std::shared_ptr<const Scenario>> worlds;
  auto add = [&](Scenario scenario) {
    apply_observation_sensor(config.nav.observation, scenario);
    worlds.push_back(std::make_shared<const Scenario>(std::move(scenario)));
  };
  std::string list = config.scenario;
  if (!config.worlds.paths.empty()) list += (list.empty() ? "" : ",") + config.worlds.paths;
  if (!list.empty()) {
    for (const std::string& path : expand_scenario_paths(list, "scenario")) {
      add(load_scenario(path));
    }
  }
  for (int i = 0; i < config.worlds.count; ++i) {
    add(generate_world(config.worlds.generator,
                       static_cast<std::uint64_t>(config.worlds.seed_begin + i)));
  }
  if (worlds.empty()) throw InputError("scenario: env nav needs a scenario or worlds.count > 0");
  return worlds;
}

std::vector<std::shared_ptr<const Scenario>> load_validation_worlds(const TrainConfig& config) {
  std::vector<std::shared_ptr<const Scenario>> worlds;
  auto add = [&](Scenario scenario) {
    apply_observation_sensor(config.nav.observation, scenario);
    worlds.push_back(std::make_shared<const Scenario>(std::move(scenario)));
  };
  if (!config.eval_worlds.paths.empty()) {
    for (const std::string& path :
         expand_scenario_paths(config.eval_worlds.paths, "eval_worlds.paths")) {
      add(load_scenario(path));
    }
  }
  for (int i = 0; i < config.eval_worlds.count; ++i) {
    add(generate_world(config.eval_worlds.generator,
                       static_cast<std::uint64_t>(config.eval_worlds.seed_begin + i)));
  }
  return worlds;
}

TrainingEnv::Step NavTrainingEnv::step(const float* action) {
  const RobotConfig& robot = env_.scenario().robot;
  auto scale = [](float a, double lo, double hi) {
    return lo + 0.5 * (static_cast<double>(a) + 1.0) * (hi - lo);
  };
  Action command;
  command.omega = scale(action[0], robot.omega_min, robot.omega_max);
  command.v = scale(action[1], robot.v_min, robot.v_max);
  if (shield_ != nullptr) command = shield_->filter(env_.observation(), command, env_.state().v);
  const StepResult r = env_.step(command);
  Step s;
  s.reward = r.reward;
  s.terminated = r.terminated;
  s.truncated = r.truncated;
  s.outcome = outcome_name(r.outcome);
  s.success = r.outcome == Outcome::kGoal;
  return s;
}

void PendulumEnv::describe(PolicyFile& file) const {
  // 3 inputs (not a range scan; "beams" = inputs - 2 keeps the file consistent).
  file.beams = obs_dim() - 2;
  file.action_low = {-2.0};
  file.action_high = {2.0};
}

void NavTrainingEnv::describe(PolicyFile& file) const {
  const Scenario& s = env_.scenario();
  file.beams = s.lidar.beams;
  file.range_max = s.lidar.range_max;
  file.distance_scale = env_.distance_scale();
  file.observation = env_.config().observation;
  file.sensor_known = true;
  file.angle_min_deg = s.lidar.angle_min_deg;
  file.angle_max_deg = s.lidar.angle_max_deg;
  file.action_low = {s.robot.omega_min, s.robot.v_min};
  file.action_high = {s.robot.omega_max, s.robot.v_max};
}

}  // namespace sacnav
