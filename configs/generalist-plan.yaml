# The generalist planner trained with sub-goals (issue 11 item 10): configs/generalist.yaml with
# half of the episodes following the world's shortest path as a global plan (the observation's
# goal is then the sub-goal 1 m ahead on it, as with `sacnav eval --global-plan shortest`; the
# reward and the episode end stay on the real goal). The same policy serves both modes.
#   sacnav train --config configs/generalist-plan.yaml --seed 1 --out runs/generalist-plan/sac/seed-1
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
  plan_probability: 0.5
  plan_lookahead: 1.0
  plan_clearance: 0.1
worlds:
  count: 400
  seed_begin: 1
  generator: {family: mixed}
# Held-out validation worlds for the periodic evaluations (policy_best.sacnav, evals.csv).
eval_worlds:
  count: 20
  seed_begin: 500000
  generator: {family: mixed}
keep_policies: true
