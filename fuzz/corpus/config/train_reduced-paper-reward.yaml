checkpoint_every: 10
eval_every: 10
sac:
  actor_lr: 0.0003
  batch_size: 256
  critic_lr: 0.0003
  gamma: 0.99
  hidden:
  - 64
  - 64
