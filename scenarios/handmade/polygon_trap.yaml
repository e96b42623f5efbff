name: polygon_trap
description: 7 x 7 m, a concave polygon (a C open toward the start) between start and goal, rotated boxes around
arena: {width: 7.0, height: 7.0}
start: {x: -2.8, y: 0.0, yaw: 0.0}
goal: {x: 2.8, y: 0.0}
obstacles:
  - polygon: {points: [[0.0, -1.5], [1.2, -1.5], [1.2, 1.5], [0.0, 1.5], [0.0, 1.2], [0.9, 1.2], [0.9, -1.2], [0.0, -1.2]]}
  - box: {x: -1.0, y: 2.2, width: 1.5, height: 0.15, yaw: 0.6}
  - box: {x: -1.0, y: -2.2, width: 1.5, height: 0.15, yaw: -0.6}
  - box: {x: 2.2, y: 2.0, width: 0.6, height: 0.6, yaw: 0.3}
  - box: {x: 2.0, y: -1.8, width: 0.5, height: 0.9, yaw: 1.0}
  - circle: {x: -1.8, y: 0.9, radius: 0.3}
