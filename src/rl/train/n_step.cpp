// n-step transitions: see n_step.hpp.
#include "rl/train/n_step.hpp"

#include <algorithm>

namespace sacnav::training {

NStepQueue::NStepQueue(int n, double gamma, int obs_dim, int action_dim)
    : n_(n),
      obs_dim_(obs_dim),
      action_dim_(action_dim),
      gamma_(gamma),
      obs_(static_cast<std::size_t>(n) * obs_dim),
      action_(static_cast<std::size_t>(n) * action_dim),
      reward_(n) {}

void NStepQueue::emit_front(const float* next_obs, bool terminal, ExperienceReplay* replay) {
  // R = sum_{i<k} gamma^i r_i in double, rounded once (k = 1: R = r_0 exactly, -0 included).
  double ret = reward_[slot(0)], discount = 1.0;
  for (int i = 1; i < count_; ++i) {
    discount *= gamma_;
    ret += discount * reward_[slot(i)];
  }
  if (replay != nullptr) {
    const std::size_t f = static_cast<std::size_t>(front_);
    replay->add(obs_.data() + f * obs_dim_, action_.data() + f * action_dim_,
                static_cast<float>(ret), next_obs, terminal);
  }
  ++emitted_;
}

void NStepQueue::push(const float* obs, const float* action, double reward, const float* next_obs,
                      bool terminated, bool truncated, ExperienceReplay* replay) {
  const std::size_t back = static_cast<std::size_t>(slot(count_));
  std::copy(obs, obs + obs_dim_, obs_.begin() + back * obs_dim_);
  std::copy(action, action + action_dim_, action_.begin() + back * action_dim_);
  reward_[back] = reward;
  ++count_;
  if (terminated) {
    // Every tail ends in the terminal state: d = 1, no bootstrap.
    while (count_ > 0) {
      emit_front(next_obs, true, replay);
      pop_front();
    }
    clear();
    return;
  }
  if (count_ == n_) {
    emit_front(next_obs, false, replay);
    pop_front();
  }
  if (truncated) {
    // The incomplete tails would need gamma^k, k < n: dropped.
    dropped_ += count_;
    clear();
  }
}

}  // namespace sacnav::training
