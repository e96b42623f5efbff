# The generalist-paper-obs policy as deployed: configs/eval/deploy.yaml's keys and values (the
# reasons for each are given there) with the shield margin its sensor needs. Its 10 beams over the
# front 180 degrees are 20 degrees apart (7 cm at 0.2 m): the shield adds no corner points between
# such beams (docs/PLANNERS.md) and the surface between two hits can be centimetres nearer than
# both, so the 0.0265 m that the generalist's 108 beams allow collides. Chosen on validation only
# (seed 2000, known-map plan, goals / collisions): the 360 episodes 0.0265: 346 / 14, 0.03: 353 / 6,
# 0.04: 352 / 3; cellular 320: 269 / 51, 292 / 26, 286 / 1. Keep the other keys equal to deploy.yaml's.
#   sacnav eval --policy models/generalist-paper-obs.sacnav --eval-config configs/eval/deploy-paper-obs.yaml ...
shield: {enabled: true, horizon: 0.3, margin: 0.04, steer_samples: 21, steer_weight: 1.0,
         recovery_after: 10}
plan_sight_margin: 0.05
plan_sight_narrow_margin: 0.025
plan_clearance: 0.07
plan_narrow_clearance: [0.035]
plan_stuck_steps: 100
