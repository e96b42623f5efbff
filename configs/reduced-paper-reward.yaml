# configs/reduced.yaml's obstacle_free runs with the paper's own reward (Eq. 11) and episodes of at
# most 1000 steps: 2 x 64 networks, 300 episodes, 3 seeds, the three algorithms. Evidence for
# docs/REPRODUCTION.md on what the paper's reward does (on `discrete` SAC with this reward reached
# the goal in none of its first 291 episodes, so the obstacle scenes use the progress reward).
#   sacnav experiment configs/reduced-paper-reward.yaml
name: reduced-paper-reward
out: runs
algorithms: [sac, per-sac, ep-per-sac]
scenes: [obstacle_free]
seeds: [1, 2, 3]
baselines: [apf, dwa]
eval_sampled: 50
episodes: 300
threads: 1
jobs: 0
train:
  sac: {hidden: [64, 64], gamma: 0.99, batch_size: 256, actor_lr: 0.0003, critic_lr: 0.0003}
  eval_every: 10
  checkpoint_every: 10
