#pragma once
// The evaluate step of the training loop (internal to the train room): the deployable policy
// (the agent's actor exported to an in-memory MlpPolicy, exactly what ships) on the validation
// worlds through the one evaluator (src/eval: evaluate_worlds), or on Pendulum by its return;
// and the best-policy choice, whose state is part of the checkpoint.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rl/binary_io.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/rl/train/trainer.hpp"

namespace sacnav::training {

/// Periodic evaluations run on at most this many training worlds when no eval_worlds are given.
inline constexpr int kMaxTrainingWorldsEvaluated = 20;

class EvaluateStep {
 public:
  /// `training_worlds`: the run's worlds (env nav), used when config.eval_worlds is empty.
  EvaluateStep(const TrainConfig& config, std::uint64_t eval_seed,
               const std::vector<std::shared_ptr<const Scenario>>& training_worlds);
  /// Evaluates `policy`; fills `eval_json` (if given) with the evaluator's eval.json text.
  PeriodicEvaluation run(const PolicyFile& policy, std::string* eval_json) const;
  int world_count() const { return static_cast<int>(worlds_.size()); }

 private:
  PeriodicEvaluation run_pendulum(const PolicyFile& policy, std::string* eval_json) const;
  const TrainConfig& config_;
  std::uint64_t eval_seed_;
  std::vector<std::shared_ptr<const Scenario>> worlds_;
};

/// The best periodic evaluation so far: highest success rate, then highest SPL (nav) or mean
/// return (pendulum); the earlier one wins ties.
struct BestEvaluation {
  bool known{false};
  double success_rate{0.0};
  double score{0.0};
  /// True (and remembers it) if `e` beats the best so far.
  bool offer(const PeriodicEvaluation& e, bool nav);
  void save(rl::ByteWriter& w) const;
  void load(rl::ByteReader& r);
};

}  // namespace sacnav::training
