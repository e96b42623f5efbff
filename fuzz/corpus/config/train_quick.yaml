checkpoint_every: 5
eval_every: 5
nav:
  max_steps: 300
sac:
  hidden:
  - 64
  - 64
warmup_steps: 500
