# The generalist planner (issue 11): SAC on a distribution of generated worlds with sampled
# start/goal pairs, geodesic reward shaping and the generalist observation (36 sectors over 360
# deg, 3 stacked scans, previous command, arena-free goal distance). Training worlds: seeds 1-400
# of the mixed family (tools/make-training-worlds.sh writes them to runs/worlds-train); validation
# and test worlds use seeds >= 500000 and are never drawn here.
#   sacnav train --config configs/generalist.yaml --seed 1 --out runs/generalist/seed-1
algo: sac
env: nav
scenario: runs/worlds-train
steps: 600000
warmup_steps: 5000
updates_per_step: 1
buffer_capacity: 1000000
eval_every: 100
eval_episodes: 10
checkpoint_every: 25
threads: 1
sac:
  hidden: [256, 256]
  batch_size: 256
nav:
  reward: {preset: geodesic, goal_reward: 100, collision_reward: -100, progress_gain: 10, step_cost: 0.02}
  start_goal: sampled
  fixed_pair_probability: 0.25
  require_reachable: true
  min_separation: 1.0
  observation: {preset: generalist}
