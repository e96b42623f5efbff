#pragma once
// The collect step of the training loop (internal to the train room): N training environments
// stepped in lockstep. One lockstep: every environment observes, the actor acts for all of them
// in one batched forward (Agent::act_batch; Agent::act when N = 1, so a one-environment run is
// exactly the single-environment trainer), every environment steps in index order, and each
// transition goes through that environment's n-step queue into the replay. Each environment has
// its own seeded stream (its worlds, starts and goals) and its own episode; the loop keeps the
// episode bookkeeping. No allocation in the lockstep.
#include <memory>
#include <vector>

#include "rl/train/n_step.hpp"
#include "sacnav/rl/agents/agent.hpp"
#include "sacnav/rl/replay/experience_replay.hpp"
#include "sacnav/rl/train/training_env.hpp"

namespace sacnav::training {

class CollectStep {
 public:
  /// `envs` (at least one, equal dimensions); n-step transitions of `n_step` steps, discount
  /// `gamma` per step.
  CollectStep(std::vector<std::unique_ptr<TrainingEnv>> envs, int n_step, double gamma);

  int size() const { return static_cast<int>(envs_.size()); }
  TrainingEnv& env(int i) { return *envs_[i]; }
  const TrainingEnv& env(int i) const { return *envs_[i]; }

  /// Starts an episode in environment i (drawing from its stream) with an empty n-step queue.
  void begin_episode(int i);
  /// One lockstep over every environment: uniform random actions from `action_rng` (env order)
  /// while `random`, else the agent's exploration actions (noise from `action_rng`).
  void step(Agent& agent, bool random, Rng& action_rng, ExperienceReplay& replay);
  /// The last lockstep's step result and action (action_dim floats) of environment i.
  const TrainingEnv::Step& result(int i) const { return results_[i]; }
  const float* action(int i) const { return actions_.data() + static_cast<std::size_t>(i) * act_; }
  /// Rebuilds environment i's episode in flight (resume): reset from `start`, then `actions`
  /// replayed, its n-step queue with them (nothing is added to the replay: it holds them).
  void rebuild(int i, const Rng::State& start, const std::vector<float>& actions);

 private:
  std::vector<std::unique_ptr<TrainingEnv>> envs_;
  std::vector<NStepQueue> queues_;
  int obs_, act_;
  std::vector<float> obs_buffer_, actions_, next_obs_;  // N x obs, N x action, obs
  std::vector<TrainingEnv::Step> results_;
};

}  // namespace sacnav::training
