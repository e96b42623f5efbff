name: cellular-950004
arena: {width: 11.5, height: 4.5}
start: {x: -5.125, y: 0.080095, yaw: 0.039749}
goal: {x: 5.125, y: 0.487732}
max_steps: 907
obstacles:
  - {circle: {x: 2.925, y: -2.025, radius: 0.075}}
  - {circle: {x: 3.075, y: -2.025, radius: 0.075}}
  - {circle: {x: 3.225, y: -2.025, radius: 0.075}}
  - {circle: {x: -3.825, y: -1.875, radius: 0.075}}
  - {circle: {x: -3.675, y: -1.875, radius: 0.075}}
  - {circle: {x: -2.025, y: -1.875, radius: 0.075}}
  - {circle: {x: -1.875, y: -1.875, radius: 0.075}}
  - {circle: {x: 2.925, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.075, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.225, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.375, y: -1.875, radius: 0.075}}
  - {circle: {x: -3.975, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.825, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.675, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.525, y: -1.725, radius: 0.075}}
  - {circle: {x: -1.875, y: -1.725, radius: 0.075}}
  - {circle: {x: 1.275, y: -1.725, radius: 0.075}}
  - {circle: {x: 1.425, y: -1.725, radius: 0.075}}
  - {circle: {x: 3.075, y: -1.725, radius: 0.075}}
  - {circle: {x: 3.225, y: -1.725, radius: 0.075}}
  - {circle: {x: 3.375, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.825, y: -1.575, radius: 0.075}}
  - {circle: {x: -3.675, y: -1.575, radius: 0.075}}
  - {circle: {x: -3.525, y: -1.575, radius: 0.075}}
  - {circle: {x: 1.425, y: -1.575, radius: 0.075}}
  - {circle: {x: -0.975, y: -1.125, radius: 0.075}}
  - {circle: {x: -0.825, y: -1.125, radius: 0.075}}
  - {circle: {x: -0.075, y: -1.125, radius: 0.075}}
  - {circle: {x: -1.125, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.975, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.825, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.225, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.075, y: -0.975, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.825, radius: 0.075}}
  - {circle: {x: -1.125, y: -0.825, radius: 0.075}}
  - {circle: {x: -0.975, y: -0.825, radius: 0.075}}
  - {circle: {x: 0.825, y: -0.525, radius: 0.075}}
  - {circle: {x: 0.975, y: -0.525, radius: 0.075}}
  - {circle: {x: 3.525, y: -0.525, radius: 0.075}}
  - {circle: {x: 3.675, y: -0.525, radius: 0.075}}
  - {circle: {x: -0.375, y: -0.375, radius: 0.075}}
  - {circle: {x: -0.225, y: -0.375, radius: 0.075}}
  - {circle: {x: 0.825, y: -0.375, radius: 0.075}}
  - {circle: {x: 0.975, y: -0.375, radius: 0.075}}
  - {circle: {x: 3.675, y: -0.375, radius: 0.075}}
  - {circle: {x: -0.525, y: -0.225, radius: 0.075}}
  - {circle: {x: -0.375, y: -0.225, radius: 0.075}}
  - {circle: {x: -0.225, y: -0.225, radius: 0.075}}
  - {circle: {x: 0.825, y: -0.225, radius: 0.075}}
  - {circle: {x: -0.525, y: -0.075, radius: 0.075}}
  - {circle: {x: -0.375, y: -0.075, radius: 0.075}}
  - {circle: {x: 1.575, y: -0.075, radius: 0.075}}
  - {circle: {x: 1.725, y: -0.075, radius: 0.075}}
  - {circle: {x: 1.875, y: -0.075, radius: 0.075}}
  - {circle: {x: 2.025, y: -0.075, radius: 0.075}}
  - {circle: {x: 2.175, y: -0.075, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.075, radius: 0.075}}
  - {circle: {x: 1.575, y: 0.075, radius: 0.075}}
  - {circle: {x: 2.025, y: 0.075, radius: 0.075}}
  - {circle: {x: 2.175, y: 0.075, radius: 0.075}}
  - {circle: {x: -2.175, y: 0.225, radius: 0.075}}
  - {circle: {x: -2.025, y: 0.225, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.225, radius: 0.075}}
  - {circle: {x: 1.575, y: 0.225, radius: 0.075}}
  - {circle: {x: 1.725, y: 0.225, radius: 0.075}}
  - {circle: {x: 1.875, y: 0.225, radius: 0.075}}
  - {circle: {x: 2.025, y: 0.225, radius: 0.075}}
  - {circle: {x: -2.175, y: 0.375, radius: 0.075}}
  - {circle: {x: -2.025, y: 0.375, radius: 0.075}}
  - {circle: {x: -4.275, y: 0.825, radius: 0.075}}
  - {circle: {x: -4.125, y: 0.825, radius: 0.075}}
  - {circle: {x: -4.125, y: 0.975, radius: 0.075}}
  - {circle: {x: -3.975, y: 0.975, radius: 0.075}}
  - {circle: {x: -2.175, y: 0.975, radius: 0.075}}
  - {circle: {x: -2.025, y: 0.975, radius: 0.075}}
  - {circle: {x: -1.875, y: 0.975, radius: 0.075}}
  - {circle: {x: -1.575, y: 0.975, radius: 0.075}}
  - {circle: {x: -1.425, y: 0.975, radius: 0.075}}
  - {circle: {x: -1.275, y: 0.975, radius: 0.075}}
  - {circle: {x: -3.975, y: 1.125, radius: 0.075}}
  - {circle: {x: -2.325, y: 1.125, radius: 0.075}}
  - {circle: {x: -2.175, y: 1.125, radius: 0.075}}
  - {circle: {x: -1.875, y: 1.125, radius: 0.075}}
  - {circle: {x: -1.725, y: 1.125, radius: 0.075}}
  - {circle: {x: -1.575, y: 1.125, radius: 0.075}}
  - {circle: {x: -1.275, y: 1.125, radius: 0.075}}
  - {circle: {x: -2.325, y: 1.275, radius: 0.075}}
  - {circle: {x: -2.175, y: 1.275, radius: 0.075}}
  - {circle: {x: -1.425, y: 1.275, radius: 0.075}}
  - {circle: {x: -1.275, y: 1.275, radius: 0.075}}
  - {circle: {x: -2.925, y: 1.425, radius: 0.075}}
  - {circle: {x: -2.175, y: 1.425, radius: 0.075}}
  - {circle: {x: -2.025, y: 1.425, radius: 0.075}}
  - {circle: {x: -1.575, y: 1.425, radius: 0.075}}
  - {circle: {x: -1.425, y: 1.425, radius: 0.075}}
  - {circle: {x: 0.075, y: 1.425, radius: 0.075}}
  - {circle: {x: 0.225, y: 1.425, radius: 0.075}}
  - {circle: {x: 0.375, y: 1.425, radius: 0.075}}
  - {circle: {x: -3.075, y: 1.575, radius: 0.075}}
  - {circle: {x: -2.925, y: 1.575, radius: 0.075}}
  - {circle: {x: -2.025, y: 1.575, radius: 0.075}}
  - {circle: {x: -1.875, y: 1.575, radius: 0.075}}
  - {circle: {x: -1.725, y: 1.575, radius: 0.075}}
  - {circle: {x: -1.575, y: 1.575, radius: 0.075}}
  - {circle: {x: -0.075, y: 1.575, radius: 0.075}}
  - {circle: {x: 0.075, y: 1.575, radius: 0.075}}
  - {circle: {x: 0.375, y: 1.575, radius: 0.075}}
  - {circle: {x: 0.525, y: 1.575, radius: 0.075}}
  - {circle: {x: -3.075, y: 1.725, radius: 0.075}}
  - {circle: {x: -2.925, y: 1.725, radius: 0.075}}
  - {circle: {x: -1.875, y: 1.725, radius: 0.075}}
  - {circle: {x: -1.725, y: 1.725, radius: 0.075}}
  - {circle: {x: -0.075, y: 1.725, radius: 0.075}}
  - {circle: {x: 0.075, y: 1.725, radius: 0.075}}
  - {circle: {x: 0.225, y: 1.725, radius: 0.075}}
  - {circle: {x: 0.525, y: 1.725, radius: 0.075}}
  - {circle: {x: 0.675, y: 1.725, radius: 0.075}}
  - {circle: {x: -3.075, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.925, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.225, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.375, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.525, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.675, y: 1.875, radius: 0.075}}
  - {circle: {x: -3.075, y: 2.025, radius: 0.075}}
  - {circle: {x: -2.925, y: 2.025, radius: 0.075}}
  - {circle: {x: 0.525, y: 2.025, radius: 0.075}}
  - {circle: {x: 0.675, y: 2.025, radius: 0.075}}
  - {circle: {x: -2.925, y: 2.175, radius: 0.075}}
  - {box: {x: -0.458187, y: 0.656341, width: 1.13718, height: 0.08, yaw: -1.939583}, motion: {type: rotate, yaw_rate: -0.504199}}
  - {circle: {x: -3.383148, y: 0.483293, radius: 0.154836}, motion: {type: waypoints, points: [[-3.376267, 0.709052], [-3.599213, -0.738261]], speed: 0.383608, mode: ping_pong, pause: 0.511685}}
  - {circle: {x: 2.844165, y: -0.221052, radius: 0.164665}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.135511, turn_rate_min: -0.787818, turn_rate_max: 0.787818, change_interval: 1, region: {x_min: 2.333188, y_min: -1.138739, x_max: 3.691039, y_max: 0.844719}}}
robot:
  radius: 0.105
  omega_min: -2
  omega_max: 2
  v_min: 0
  v_max: 0.34000000000000002
  max_linear_accel: 0
  max_angular_accel: 0
lidar:
  beams: 10
  angle_min_deg: -90
  angle_max_deg: 90
  range_max: 3.5
  noise_stddev: 0
sim:
  dt: 0.10000000000000001
