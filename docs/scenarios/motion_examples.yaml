# The four motion types of docs/SCENARIOS.md ("Moving obstacles"), one obstacle each, in a 6 x 4 m
# room with one static pillar. Animated in docs/scenarios/motion_examples.gif.
name: motion_examples
arena: {width: 6.0, height: 4.0}
start: {x: -2.5, y: -1.5, yaw: 0.0}
goal: {x: 2.5, y: 1.5}
obstacles:
  - circle: {x: 0.0, y: 0.0, radius: 0.2}                  # static pillar
  # linear: constant velocity, bouncing inside its region (default: the arena)
  - circle: {x: -1.5, y: 0.5, radius: 0.2}
    motion: {type: linear, velocity: [0.3, 0.2], region: {x_min: -2.5, y_min: -0.5, x_max: -0.5, y_max: 1.5}}
  # waypoints: from its own position through the points, back and forth, resting 1 s at each
  - circle: {x: 0.8, y: -1.4, radius: 0.2}
    motion: {type: waypoints, points: [[2.2, -1.4], [2.2, 0.4]], speed: 0.3, mode: ping_pong, pause: 1.0}
  # random_walk: speed and turn rate drawn every change_interval from the episode's generator
  - circle: {x: 1.0, y: 1.0, radius: 0.15}
    motion: {type: random_walk, speed_min: 0.1, speed_max: 0.3, turn_rate_min: -1.0, turn_rate_max: 1.0, change_interval: 1.0, region: {x_min: 0.3, y_min: 0.3, x_max: 2.0, y_max: 1.9}}
  # rotate: a revolving door turning about its centre
  - box: {x: -0.9, y: -1.1, width: 1.0, height: 0.08, yaw: 0.0}
    motion: {type: rotate, yaw_rate: 0.6}
