# The generalist as deployed among moving obstacles (docs/SCENARIOS.md "Moving obstacles: the
# shield with a tracker"): configs/eval/deploy.yaml plus the shield's moving-obstacle check, a
# tracker on the same scan (planners/mover_tracker.hpp, its defaults) extrapolated for 1.5 s.
# Chosen on the dynamic validation worlds (scenario generate --family mixed --count 40 --seed
# 500000 --moving 4; seed 2000), never the dynamic test set.
#   sacnav eval --policy models/generalist-dynamic.sacnav --eval-config configs/eval/deploy-movers.yaml ...
shield: {enabled: true, horizon: 0.3, margin: 0.03, steer_samples: 21, steer_weight: 1.0,
         recovery_after: 10, mover_horizon: 1.5, mover_margin: 0.05}
plan_sight_margin: 0.05
