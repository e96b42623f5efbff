# The generalist planner with the paper's observation (issue 11, models/generalist-paper-obs.sacnav):
# everything as configs/generalist.yaml (SAC, generated worlds, sampled pairs, geodesic reward)
# but the paper's observation, for the observation ablation of docs/GENERALIZATION.md. Worlds: the
# mixed family, generator seeds 1-400 (made at the start of the run, ~10 s; ~3 min before the
# shortest-path graph's broad phase of 2026-12-24); validation and test
# worlds use seeds >= 500000 and are never drawn here (validate_train_config refuses >= 100000).
#   sacnav train --config configs/generalist-paper-obs.yaml --seed 1 --out runs/generalist-paper-obs/sac/seed-1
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
  # The paper's observation (10 beams over the front 180 deg, theta, D) with one distance scale
  # for every world (the 6 m paper scenes' diagonal), so the policy file holds the scale it saw.
  observation: {preset: paper, distance_scale: 8.485}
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
