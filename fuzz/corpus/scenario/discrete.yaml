# Paper IV.B, Fig. 10: discrete cylinders. Start (-1, -1), goal (1, 1).
name: discrete
description: 4 x 4 m arena with eight cylinders, one on the start-goal line (paper Fig. 10)
arena: {width: 4.0, height: 4.0}
start: {x: -1.0, y: -1.0, yaw: 0.0}
goal: {x: 1.0, y: 1.0}
obstacles:
  - circle: {x: 0.0, y: 0.0, radius: 0.2}
  - circle: {x: -0.55, y: -0.35, radius: 0.15}
  - circle: {x: 0.5, y: 0.45, radius: 0.15}
  - circle: {x: -0.6, y: 0.6, radius: 0.15}
  - circle: {x: 0.6, y: -0.6, radius: 0.15}
  - circle: {x: 1.25, y: 0.1, radius: 0.15}
  - circle: {x: -1.25, y: -0.1, radius: 0.15}
  - circle: {x: 0.15, y: 1.3, radius: 0.15}
