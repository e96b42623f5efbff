# Paper IV.D, Fig. 17: 6 m x 6 m, discrete cylinders + a straight wall + a U.
# Start (-2, 2), goal (2, -2). The wall and the U lie across the diagonal; the U opens toward the
# start.
name: mixed_1
description: 6 x 6 m arena with cylinders, a wall and a U across the diagonal (paper Fig. 17)
arena: {width: 6.0, height: 6.0}
start: {x: -2.0, y: 2.0, yaw: 0.0}
goal: {x: 2.0, y: -2.0}
obstacles:
  - box: {x: -1.0, y: 1.0, width: 1.4, height: 0.1, yaw: 0.785398163}     # wall across the diagonal
  - box: {x: 1.25, y: -1.25, width: 1.2, height: 0.1, yaw: 0.785398163}   # U back wall
  - box: {x: 1.32, y: -0.47, width: 1.0, height: 0.1, yaw: -0.785398163}  # U arm
  - box: {x: 0.47, y: -1.32, width: 1.0, height: 0.1, yaw: -0.785398163}  # U arm
  - circle: {x: -2.0, y: 0.2, radius: 0.15}
  - circle: {x: 0.2, y: 2.0, radius: 0.15}
  - circle: {x: -0.2, y: 0.1, radius: 0.2}
  - circle: {x: -1.2, y: -1.0, radius: 0.15}
  - circle: {x: 1.2, y: 1.0, radius: 0.15}
  - circle: {x: 2.2, y: 0.4, radius: 0.15}
  - circle: {x: -0.4, y: -2.2, radius: 0.15}
