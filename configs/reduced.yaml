# The paper's grid at the scale a 2-core machine finishes in about an hour and a half: the paper's
# six scenes, three algorithms, gamma, batch and learning rates (Table I), with five stated
# reductions: 2 x 64 networks instead of 3 x 512 (about 120x less work per update), 3 seeds
# instead of 5, 400 training episodes instead of 800 on the five obstacle scenes (300 on
# obstacle_free, as in the paper), episodes of at most 500 steps instead of 1000, and the shaped
# `progress` reward instead of the paper's Eq. 11 (with Eq. 11, SAC reached the
# goal of `discrete` in none of its first 291 episodes: it learns to face the goal and wait; see
# docs/REPRODUCTION.md). Runs are ordered scene by scene, so a grid stopped part-way has complete
# comparisons for the scenes it finished.
#   sacnav experiment configs/reduced.yaml        (continue later with the same command)
name: reduced
out: runs
algorithms: [sac, per-sac, ep-per-sac]
scenes: [obstacle_free, discrete, one_shape, u_shape, mixed_1, mixed_2]
seeds: [1, 2, 3]
baselines: [apf, dwa]
eval_sampled: 50
episodes: 400
episodes_per_scene: {obstacle_free: 300}
threads: 1
jobs: 0
train:
  sac: {hidden: [64, 64], gamma: 0.99, batch_size: 256, actor_lr: 0.0003, critic_lr: 0.0003}
  eval_every: 10
  checkpoint_every: 10
  nav: {max_steps: 500, reward: {preset: progress}}
