# The generalist-paper-obs policy as deployed: configs/eval/deploy.yaml with the shield margin its
# sensor needs. Its 10 beams over the front 180 degrees are 20 degrees apart (7 cm at 0.2 m): the
# shield adds no corner points between such beams (docs/PLANNERS.md) and the surface between two
# hits can be centimetres nearer than both, so the 0.0265 m that the generalist's 108 beams allow
# collides. Chosen on validation only (seed 2000, known-map plan, goals / collisions): the 360
# episodes 0.0265: 346 / 14, 0.03: 353 / 6, 0.04: 352 / 3; cellular 320: 269 / 51, 292 / 26,
# 286 / 1. Everything below is deploy.yaml's, margin 0.04.
#   sacnav eval --policy models/generalist-paper-obs.sacnav --eval-config configs/eval/deploy-paper-obs.yaml ...
# The generalist as deployed (docs/GENERALIZATION.md "As deployed"), chosen on validation worlds
# (seed 2000 on generator seeds 500000- and 700000-, never the test set): the safety shield of
# configs/eval/shield.yaml with its recovery (after 10 steps barely moving, 1 s), and with
# --global-plan shortest the sub-goal kept in the scan's line of sight (0.05 m beyond the radius).
# margin 0.0265 (2026-12-25; 0.03 before, 0.04 until 2026-12-17 12:40): since the shield checks
# its arcs exactly and adds the convex corners that lie between two beams (docs/PLANNERS.md), the
# centre keeps radius 0.105 + 0.0265 = 0.1315 m from every point, 1.5 mm beyond the collision
# reading c_o = 0.13 m for what the scan cannot resolve between beams (0.025 collided at box and
# polygon corners). With the sampled arcs 0.03 was the smallest that kept c_o between samples.
# Chosen on validation only (seed 2000; old shield 0.03 -> new shield 0.0265, goals): known map
# cellular 313 -> 317 of 320, the 360 episodes 358 -> 358; explored 289 -> 295 and 353 -> 353;
# no collision in any of the four (0.025: 7 collisions; new shield at 0.0275: 316, 358, 294, 352;
# at 0.03: 311, 358). The 0.27-0.28 m passages of cellular worlds are what the tighter margin opens.
# On a robot with a noisy lidar keep more (ros/config/generalist.yaml: 0.04).
#   sacnav eval --policy models/generalist.sacnav --eval-config configs/eval/deploy.yaml ...
#   SHIELD=configs/eval/deploy.yaml tools/evaluate-generalization.sh OUT POLICY...
shield: {enabled: true, horizon: 0.3, margin: 0.04, steer_samples: 21, steer_weight: 1.0,
         recovery_after: 10}
plan_sight_margin: 0.05
# plan_sight_narrow_margin 0.025 (2026-12-25): inside a passage narrower than 2 x (0.105 + 0.05) m
# no plan point keeps plan_sight_margin, and the sub-goal was the plain lookahead point past the
# passage's walls (the robot turned back at 0.30 m gaps of cellular worlds); now the farthest
# point that keeps 0.025 m. Validation only (seed 2000), goals: known-map plan, cellular 320
# episodes 306 -> 313 (0.015: 311, 0.03: 310, 0.035: 311, 0.04: 310, 0: 310), the 360 episodes
# 357 -> 358; explored plan 287 -> 289 and 353 -> 353. Not in deploy-movers.yaml: on the 480
# dynamic validation episodes collisions 26 -> 30 (mapped), 31 -> 34 (explored).
plan_sight_narrow_margin: 0.025
# plan_clearance 0.07 (0.1, the default, until 2026-12-24): the metres both plans (shortest,
# explored) keep beyond the radius where the world allows; chosen on the validation worlds
# (360 episodes, seed 2000; explored: 350 -> 351 goals, SPL 0.844 -> 0.864; shortest 352 -> 353,
# SPL 0.911 -> 0.918; clearance 0.03 / 0.05 gave 348 / 350 goals; docs/GENERALIZATION.md).
plan_clearance: 0.07
# plan_narrow_clearance 0.035 (2026-12-24, fourth session; before: none, the known-map plan fell
# back from 0.07 straight to the exact radius and took 0.274 m diagonal gaps of cellular worlds
# that a robot kept 0.135 m from every point cannot drive through): where 0.07 finds no path the
# plans keep 0.035 m (gaps >= 0.28 m) before the exact radius. Chosen on validation worlds only:
# 80 cellular worlds (scenario generate --family cellular --count 80 --seed 600000, 320 episodes,
# --sampled 3, seed 2000), shortest plan: none 291 goals, 0.03 288, 0.035 306, 0.04 304, 0.05 298;
# the 360 validation episodes: 353 -> 355; the explored plan (narrow tier 0.02 -> 0.035) the same
# episodes on both sets (351 / 360, 283 / 320); steps [0.05, 0.035] and [0.06, 0.05, 0.035] 308.
# docs/GENERALIZATION.md.
plan_narrow_clearance: [0.035]
# plan_stuck_steps 100 (2026-12-24, fourth session): with the explored plan, 10 s without 5 cm of
# progress along the plan close the passage 0.3 m ahead on the map and plan again (a passage the
# map shows open that the shielded robot cannot drive through never asks for a new plan otherwise).
# Validation only: cellular 283 -> 286 (50 steps) / 287 (100) of 320 goals, the 360 episodes
# 351 -> 353 (SPL 0.864 -> 0.867).
# Since 2026-12-24 (fifth session) the known-map plan (--global-plan shortest) is watched too: the
# plan is made again from where the robot stands with the passages it failed to pass closed
# (0.1 m discs). Validation, shortest: cellular 306 -> 306 of 320 (5 won, 5 lost; 200 steps: 306,
# 3 / 3), the 360 episodes 355 -> 357 (2 won, none lost; 200 steps: the same).
plan_stuck_steps: 100
