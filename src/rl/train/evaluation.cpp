// The evaluate step: see evaluation.hpp.
#include "rl/train/evaluation.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "sacnav/eval/world_eval.hpp"

namespace sacnav::training {

EvaluateStep::EvaluateStep(const TrainConfig& config, std::uint64_t eval_seed,
                           const std::vector<std::shared_ptr<const Scenario>>& training_worlds)
    : config_(config), eval_seed_(eval_seed) {
  if (config.env != "nav") return;
  worlds_ = load_validation_worlds(config);
  if (worlds_.empty()) {
    const std::size_t n =
        std::min<std::size_t>(training_worlds.size(), kMaxTrainingWorldsEvaluated);
    worlds_.assign(training_worlds.begin(), training_worlds.begin() + static_cast<long>(n));
  }
}

PeriodicEvaluation EvaluateStep::run(const PolicyFile& file, std::string* eval_json) const {
  if (config_.env != "nav") return run_pendulum(file, eval_json);
  // The deployable policy on every evaluation world, each with the same seeds.
  MlpPolicy policy(file);
  EvalConfig eval;
  eval.fixed_episodes = config_.eval_episodes;
  eval.sampled_episodes = config_.eval_sampled;
  eval.seed = static_cast<std::int64_t>(eval_seed_ >> 1);  // non-negative
  eval.record_trajectories = false;
  eval.shield = config_.shield;  // the policy is evaluated as it trains
  const WorldsResult result = evaluate_worlds(worlds_, policy, config_.nav, eval);
  const EvalSummary& all = result.aggregate.all;
  PeriodicEvaluation e;
  e.episodes = all.episodes;
  e.success_rate = all.success.rate;
  e.collision_rate = all.collision.rate;
  e.timeout_rate = all.timeout.rate;
  e.spl = all.spl.mean;
  double steps = 0.0;
  int n = 0;
  for (const EvalResult& world : result.worlds) {
    for (const EpisodeRecord& record : world.episodes) {
      steps += record.metrics.steps;
      ++n;
    }
  }
  e.mean_steps = n > 0 ? steps / n : 0.0;
  e.mean_return = std::numeric_limits<double>::quiet_NaN();
  if (eval_json != nullptr) *eval_json = worlds_result_to_json(result);
  return e;
}

PeriodicEvaluation EvaluateStep::run_pendulum(const PolicyFile& file,
                                              std::string* eval_json) const {
  // Pendulum has no goal: the deterministic policy's return over fixed seeds.
  MlpPolicy policy(file);
  PendulumEnv env(eval_seed_);
  std::vector<float> obs(static_cast<std::size_t>(env.obs_dim()));
  std::vector<float> action(static_cast<std::size_t>(env.action_dim()));
  PeriodicEvaluation e;
  nlohmann::json episodes = nlohmann::json::array();
  const int count = config_.eval_episodes;
  for (int k = 0; k < count; ++k) {
    env.rng().reseed(eval_seed_ + static_cast<std::uint64_t>(k));
    env.reset();
    double ret = 0.0;
    int steps = 0;
    for (;;) {
      env.observe(obs.data());
      policy.act_normalized(obs.data(), action.data());
      const TrainingEnv::Step s = env.step(action.data());
      ret += s.reward;
      ++steps;
      if (s.terminated || s.truncated) break;
    }
    e.mean_return += ret / count;
    e.mean_steps += double(steps) / count;
    e.timeout_rate += 1.0 / count;
    episodes.push_back({{"index", k}, {"return", ret}, {"steps", steps}, {"outcome", "timeout"}});
  }
  e.episodes = count;
  if (eval_json != nullptr) {
    nlohmann::json j = {{"format", "sacnav-eval-return-1"}, {"env", "pendulum"},
                        {"policy", policy.name()},          {"episodes", episodes},
                        {"mean_return", e.mean_return},     {"mean_steps", e.mean_steps}};
    *eval_json = j.dump(2) + "\n";
  }
  return e;
}

bool BestEvaluation::offer(const PeriodicEvaluation& e, bool nav) {
  const double offered = nav ? e.spl : e.mean_return;
  if (known &&
      (success_rate > e.success_rate || (success_rate == e.success_rate && !(offered > score)))) {
    return false;
  }
  known = true;
  success_rate = e.success_rate;
  score = offered;
  return true;
}

void BestEvaluation::save(rl::ByteWriter& w) const {
  w.pod<std::uint8_t>(known ? 1 : 0);
  w.pod(success_rate);
  w.pod(score);
}

void BestEvaluation::load(rl::ByteReader& r) {
  known = r.pod<std::uint8_t>() != 0;
  success_rate = r.pod<double>();
  score = r.pod<double>();
}

}  // namespace sacnav::training
