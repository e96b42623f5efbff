name: office
description: 8 x 6 m, four rooms joined by 0.6-0.8 m doors and a corridor
arena: {width: 8.0, height: 6.0}
start: {x: -3.2, y: 2.2, yaw: 0.0}
goal: {x: 3.2, y: -2.2}
obstacles:
  - box: {x: -2.4, y: 0.0, width: 3.2, height: 0.1, yaw: 0.0}
  - box: {x: 2.4, y: 0.0, width: 3.2, height: 0.1, yaw: 0.0}
  - box: {x: 0.0, y: 1.9, width: 0.1, height: 2.2, yaw: 0.0}
  - box: {x: 0.0, y: -1.9, width: 0.1, height: 2.2, yaw: 0.0}
  - box: {x: -2.0, y: 1.5, width: 0.8, height: 0.5, yaw: 0.0}
  - box: {x: 2.5, y: -1.4, width: 0.6, height: 0.6, yaw: 0.5}
  - circle: {x: 1.6, y: 2.0, radius: 0.3}
  - circle: {x: -1.5, y: -2.0, radius: 0.25}
