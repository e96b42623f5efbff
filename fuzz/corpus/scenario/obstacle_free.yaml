# Paper IV.A, Fig. 7: 4 m x 4 m, no obstacles. Start (-1, 0), goal (1, 0).
name: obstacle_free
description: 4 x 4 m arena without obstacles (paper Fig. 7)
arena: {width: 4.0, height: 4.0}
start: {x: -1.0, y: 0.0, yaw: 0.0}
goal: {x: 1.0, y: 0.0}
obstacles: []
