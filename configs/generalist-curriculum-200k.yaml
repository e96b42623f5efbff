# The curriculum's effect (issue 11 item 2): configs/generalist-algos-200k.yaml with PER-SAC (the
# better replay there) and the world curriculum on, from the easiest quarter of the 400 training
# worlds (worlds.csv statistics, `combined`), a quarter more whenever the training success over
# the last 100 episodes at a stage reaches 0.7. Compared against the same config without the
# curriculum (`--algo per-sac`, three seeds, docs/GENERALIZATION.md). Needs the training worlds:
#   sacnav scenario generate --family mixed --count 400 --seed 1 --out runs/worlds-train
#   sacnav train --config configs/generalist-curriculum-200k.yaml --seed 1 --out runs/curriculum/seed-1
algo: per-sac
scenario: runs/worlds-train
env: nav
steps: 200000
warmup_steps: 5000
updates_per_step: 1
update_every: 2
buffer_capacity: 1000000
eval_every: 200
eval_episodes: 1
eval_sampled: 1
checkpoint_every: 50
threads: 1
sac:
  hidden: [256, 256]
  batch_size: 128
nav:
  reward: {preset: geodesic, goal_reward: 100, collision_reward: -100, progress_gain: 10, step_cost: 0.02, geodesic_cell: 0.025}
  start_goal: sampled
  fixed_pair_probability: 0.25
  require_reachable: true
  min_separation: 1.0
  observation: {preset: generalist}
# Held-out validation worlds for the periodic evaluations (policy_best.sacnav, evals.csv).
eval_worlds:
  count: 20
  seed_begin: 500000
  generator: {family: mixed}
curriculum: {enabled: true, difficulty: combined, start_fraction: 0.25, step_fraction: 0.25,
             success_threshold: 0.7, window: 100}
keep_policies: true
