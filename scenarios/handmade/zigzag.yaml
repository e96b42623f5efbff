name: zigzag
description: 9 x 5 m, four long walls alternately open at the top and the bottom
arena: {width: 9.0, height: 5.0}
start: {x: -4.0, y: 0.0, yaw: 0.0}
goal: {x: 4.0, y: 0.0}
obstacles:
  - box: {x: -2.4, y: 0.6, width: 0.12, height: 3.8, yaw: 0.0}
  - box: {x: -0.8, y: -0.6, width: 0.12, height: 3.8, yaw: 0.0}
  - box: {x: 0.8, y: 0.6, width: 0.12, height: 3.8, yaw: 0.0}
  - box: {x: 2.4, y: -0.6, width: 0.12, height: 3.8, yaw: 0.0}
