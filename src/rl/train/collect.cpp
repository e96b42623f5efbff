// The collect step: see collect.hpp.
#include "rl/train/collect.hpp"

namespace sacnav::training {

CollectStep::CollectStep(std::vector<std::unique_ptr<TrainingEnv>> envs, int n_step, double gamma)
    : envs_(std::move(envs)), obs_(envs_.at(0)->obs_dim()), act_(envs_.at(0)->action_dim()) {
  queues_.reserve(envs_.size());
  for (std::size_t i = 0; i < envs_.size(); ++i) queues_.emplace_back(n_step, gamma, obs_, act_);
  obs_buffer_.assign(envs_.size() * obs_, 0.0f);
  actions_.assign(envs_.size() * act_, 0.0f);
  next_obs_.assign(obs_, 0.0f);
  results_.resize(envs_.size());
}

void CollectStep::begin_episode(int i) {
  queues_[i].clear();
  envs_[i]->reset();
}

void CollectStep::step(Agent& agent, bool random, Rng& action_rng, ExperienceReplay& replay) {
  const int n = size();
  // Observe every environment.
  for (int i = 0; i < n; ++i) envs_[i]->observe(obs_buffer_.data() + std::size_t(i) * obs_);
  // Act: uniform warm-up actions, or one actor forward for all environments.
  if (random) {
    for (float& a : actions_) a = static_cast<float>(action_rng.uniform(-1.0, 1.0));
  } else if (n == 1) {
    agent.act(obs_buffer_.data(), actions_.data(), false, action_rng);
  } else {
    agent.act_batch(obs_buffer_.data(), n, actions_.data(), false, action_rng);
  }
  // Step in index order; each transition through the environment's n-step queue.
  for (int i = 0; i < n; ++i) {
    const float* obs = obs_buffer_.data() + std::size_t(i) * obs_;
    const float* action = actions_.data() + std::size_t(i) * act_;
    results_[i] = envs_[i]->step(action);
    envs_[i]->observe(next_obs_.data());
    queues_[i].push(obs, action, results_[i].reward, next_obs_.data(), results_[i].terminated,
                    results_[i].truncated, &replay);
  }
}

void CollectStep::rebuild(int i, const Rng::State& start, const std::vector<float>& actions) {
  TrainingEnv& env = *envs_[i];
  float* obs = obs_buffer_.data() + std::size_t(i) * obs_;
  env.rng().set_state(start);
  begin_episode(i);
  for (std::size_t k = 0; k < actions.size(); k += act_) {
    env.observe(obs);
    const TrainingEnv::Step s = env.step(actions.data() + k);
    env.observe(next_obs_.data());
    queues_[i].push(obs, actions.data() + k, s.reward, next_obs_.data(), s.terminated, s.truncated,
                    nullptr);
  }
}

}  // namespace sacnav::training
