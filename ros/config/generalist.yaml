# sacnav_planner with the generalist policy (models/generalist.sacnav, docs/ROS.md "The generalist
# planner on ROS"):
#   roslaunch sacnav_ros planner.launch policy:=$PWD/models/generalist.sacnav \
#     config:=$PWD/ros/config/generalist.yaml
# The policy file records its sensor (the generalist observation preset: 108 rays over 360 deg,
# reduced to 36 sectors by minimum inside the policy, 3 stacked scans, the previous command); the
# node refuses to start unless lidar/* below match it (it names the parameter). The node turns any
# laser (e.g. 360 beams, 1 deg apart) into those 108 readings, each the minimum of the laser's beams
# within half a ray spacing (1.67 deg) of the ray: sector_half_width_deg 0 keeps that default.
lidar:
  beams: 108
  angle_min_deg: -180.0
  angle_max_deg: 176.66666666666669  # -180 + 107 * 360 / 108
  range_max: 3.5
# Sub-goal distance along a global plan on the plan topic (nav_msgs/Path), as in
# `sacnav eval --global-plan shortest`; the sub-goal kept where the scan shows a straight, clear
# line to it (0.05 m beyond the radius), as in configs/eval/deploy.yaml.
plan_lookahead: 1.0
plan_sight_margin: 0.05
# Inside a passage narrower than 2 x 0.155 m, the farthest plan point keeping 0.025 m beyond the
# radius (configs/eval/deploy.yaml). Checked with this file's shield margin (0.04) in the
# evaluator's explored plan, validation worlds, seed 2000: goals 276 -> 280 of 320 (cellular),
# 348 -> 350 of 360.
plan_sight_narrow_margin: 0.025
# The safety shield with its recovery, as in configs/eval/deploy.yaml (docs/PLANNERS.md "Safety
# shield", docs/GENERALIZATION.md "As deployed"): the shield keeps the robot off obstacles; after
# 10 control steps (1 s) barely moving it turns toward the free direction nearest the goal. The
# margin stays 0.04 m here (the evaluator's 0.0265 assumes exact readings; a real lidar is noisier).
shield: {enabled: true, horizon: 0.3, margin: 0.04, steer_samples: 21, steer_weight: 1.0,
         recovery_after: 10}
