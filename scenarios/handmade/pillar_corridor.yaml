name: pillar_corridor
description: 10 x 3 m corridor with two rows of pillars and a staggered wall
arena: {width: 10.0, height: 3.0}
start: {x: -4.5, y: 0.0, yaw: 0.0}
goal: {x: 4.5, y: 0.0}
obstacles:
  - circle: {x: -3.0, y: 0.6, radius: 0.2}
  - circle: {x: -3.0, y: -0.6, radius: 0.2}
  - circle: {x: -1.5, y: 0.0, radius: 0.25}
  - circle: {x: 0.0, y: 0.8, radius: 0.2}
  - circle: {x: 0.0, y: -0.8, radius: 0.2}
  - box: {x: 1.5, y: 0.6, width: 0.2, height: 1.8, yaw: 0.0}
  - box: {x: 3.0, y: -0.6, width: 0.2, height: 1.8, yaw: 0.0}
