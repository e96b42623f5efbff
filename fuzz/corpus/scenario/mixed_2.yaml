# Paper IV.D, Fig. 19: 6 m x 6 m, another layout of cylinders, a wall and a U.
# Start (-2, 2), goal (2, 0): a wall blocks the way out of the start corner, and the goal sits
# behind the back wall of a U that opens toward the start.
name: mixed_2
description: 6 x 6 m arena, second mixed layout (paper Fig. 19)
arena: {width: 6.0, height: 6.0}
start: {x: -2.0, y: 2.0, yaw: 0.0}
goal: {x: 2.0, y: 0.0}
obstacles:
  - box: {x: -0.8, y: 1.2, width: 0.1, height: 1.8, yaw: 0.0}    # wall
  - box: {x: 1.45, y: 0.3, width: 0.1, height: 1.5, yaw: 0.0}    # U back wall
  - box: {x: 1.0, y: 1.0, width: 0.9, height: 0.1, yaw: 0.0}     # U upper arm
  - box: {x: 1.0, y: -0.4, width: 0.9, height: 0.1, yaw: 0.0}    # U lower arm
  - circle: {x: 0.0, y: -1.5, radius: 0.15}
  - circle: {x: -1.5, y: -0.5, radius: 0.2}
  - circle: {x: 0.2, y: 2.1, radius: 0.15}
  - circle: {x: -0.1, y: 0.2, radius: 0.15}
  - circle: {x: 2.2, y: 1.9, radius: 0.15}
  - circle: {x: 1.2, y: -1.8, radius: 0.15}
  - circle: {x: -2.2, y: -2.0, radius: 0.15}
