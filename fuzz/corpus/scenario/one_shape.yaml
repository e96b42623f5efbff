# Paper IV.C, Fig. 13: a straight ("1"-shaped) wall across the start-goal line.
# Start (-1.5, 0), goal (1.5, 0); 1 m gaps between the wall ends and the arena walls.
name: one_shape
description: 4 x 4 m arena, a 2 m wall across the line from start to goal (paper Fig. 13)
arena: {width: 4.0, height: 4.0}
start: {x: -1.5, y: 0.0, yaw: 0.0}
goal: {x: 1.5, y: 0.0}
obstacles:
  - box: {x: 0.0, y: 0.0, width: 0.1, height: 2.0, yaw: 0.0}
