#pragma once
// The n-step part of the collect step (internal to the train room): the last n steps of one
// episode, emitted into the replay as n-step transitions (Sutton & Barto 7.1; Rainbow, Hessel
// et al. 2018):
//
//   (s_t, a_t, R_t = sum_{i<k} gamma^i r_{t+i}, s_{t+k}, d)
//
// with k = n while the episode runs. The agent bootstraps with gamma^n (make_agent passes
// sac.gamma^n as the agent's discount), so every stored transition must cover exactly n steps
// or end in a termination:
//   - termination (goal, collision) within the n steps: the shorter tails k < n are flushed with
//     d = 1; nothing is bootstrapped, so their discount does not matter;
//   - truncation (time limit): the incomplete tails (k < n, the last n - 1 steps of the episode)
//     are dropped, because the agent's fixed gamma^n would bootstrap them with the wrong
//     discount. n = 1 drops nothing and is the one-step replay exactly.
// The queue is rebuilt on resume by replaying the episode's actions (push with no replay).
// No allocation after construction.
#include <vector>

#include "sacnav/rl/replay/experience_replay.hpp"

namespace sacnav::training {

class NStepQueue {
 public:
  /// `n` >= 1 steps per transition, discount `gamma` per step.
  NStepQueue(int n, double gamma, int obs_dim, int action_dim);

  /// Appends the step (obs, action) -> (reward, next_obs) and adds the transitions it completes
  /// to `replay` (none if `replay` is null: rebuilding the queue of a resumed episode). At the
  /// episode's end (terminated or truncated) the queue is empty afterwards.
  void push(const float* obs, const float* action, double reward, const float* next_obs,
            bool terminated, bool truncated, ExperienceReplay* replay);
  /// Steps waiting for their n-step return (at most n - 1 between pushes).
  int size() const { return count_; }
  void clear() { front_ = 0, count_ = 0; }
  /// Transitions added to the replay / incomplete tails dropped at truncations, since creation.
  long long emitted() const { return emitted_; }
  long long dropped() const { return dropped_; }

 private:
  // Adds the transition that starts at the queue's front: its k = count_ rewards, next_obs, d.
  void emit_front(const float* next_obs, bool terminal, ExperienceReplay* replay);
  void pop_front() { front_ = (front_ + 1) % n_, --count_; }
  int slot(int i) const { return (front_ + i) % n_; }

  int n_, obs_dim_, action_dim_;
  double gamma_;
  int front_{0}, count_{0};
  std::vector<float> obs_, action_;  // n x obs_dim, n x action_dim (ring)
  std::vector<double> reward_;       // n (ring)
  long long emitted_{0}, dropped_{0};
};

}  // namespace sacnav::training
