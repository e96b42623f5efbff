# Paper IV.C, Fig. 14: a U open toward the start, the goal behind its back wall.
# Start (-1, 0), goal (1, 0). The U is 1.5 m wide inside-out and 0.85 m deep.
name: u_shape
description: 4 x 4 m arena, a U-shaped trap open toward the start (paper Fig. 14)
arena: {width: 4.0, height: 4.0}
start: {x: -1.0, y: 0.0, yaw: 0.0}
goal: {x: 1.0, y: 0.0}
obstacles:
  - box: {x: 0.4, y: 0.0, width: 0.1, height: 1.5, yaw: 0.0}     # back wall
  - box: {x: 0.0, y: 0.7, width: 0.8, height: 0.1, yaw: 0.0}     # upper arm
  - box: {x: 0.0, y: -0.7, width: 0.8, height: 0.1, yaw: 0.0}    # lower arm
