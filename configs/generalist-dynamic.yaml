# The generalist planner among moving obstacles (issue 15 item 4): configs/generalist.yaml with
# 4 moving obstacles in every training world (the generator's `moving` section: linear, waypoint,
# random-walk circles and revolving doors at 0.1-0.5 m/s, kept away from start and goal; the
# dynamic test set scenarios/test-dynamic has 3-6 per world, seeds >= 950000, never drawn here).
# The 3 stacked scans are the policy's memory of how obstacles move.
#   sacnav train --config configs/generalist-dynamic.yaml --seed 1 --out runs/generalist-dynamic/sac/seed-1
algo: sac
env: nav
steps: 1500000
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
worlds:
  count: 400
  seed_begin: 1
  generator: {family: mixed, moving: {count: 4}}
# Held-out validation worlds for the periodic evaluations (policy_best.sacnav, evals.csv).
eval_worlds:
  count: 20
  seed_begin: 500000
  generator: {family: mixed, moving: {count: 4}}
keep_policies: true
