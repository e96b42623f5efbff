# The generalist as deployed among moving obstacles (docs/SCENARIOS.md "Moving obstacles: the
# shield with a tracker"): configs/eval/deploy.yaml plus the shield's moving-obstacle check, a
# tracker on the same scan (planners/mover_tracker.hpp, its defaults) extrapolated for 1.5 s.
# Chosen on the dynamic validation worlds (scenario generate --family mixed --count 40 --seed
# 500000 --moving 4; seed 2000), never the dynamic test set.
#   sacnav eval --policy models/generalist-dynamic.sacnav --eval-config configs/eval/deploy-movers.yaml ...
# margin 0.0265 as in deploy.yaml (2026-12-25, with the exact arcs and corner points): on the 480
# dynamic validation episodes, mapped plan, 435 goals / 26 collisions with the old shield at 0.03,
# 433 / 26 with the new one at 0.0265 (431 / 29 at 0.03).
shield: {enabled: true, horizon: 0.3, margin: 0.0265, steer_samples: 21, steer_weight: 1.0,
         recovery_after: 10, mover_horizon: 1.5, mover_margin: 0.05}
plan_sight_margin: 0.05
