name: cellular-950013
arena: {width: 11.5, height: 4.5}
start: {x: -5.125, y: -1.517968, yaw: 0.109281}
goal: {x: 5.125, y: -0.393358}
max_steps: 914
obstacles:
  - {circle: {x: -0.375, y: -2.175, radius: 0.075}}
  - {circle: {x: -0.225, y: -2.175, radius: 0.075}}
  - {circle: {x: 3.675, y: -2.175, radius: 0.075}}
  - {circle: {x: -0.375, y: -2.025, radius: 0.075}}
  - {circle: {x: -0.225, y: -2.025, radius: 0.075}}
  - {circle: {x: 3.525, y: -2.025, radius: 0.075}}
  - {circle: {x: 3.675, y: -2.025, radius: 0.075}}
  - {circle: {x: 3.825, y: -2.025, radius: 0.075}}
  - {circle: {x: -0.225, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.525, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.675, y: -1.875, radius: 0.075}}
  - {circle: {x: -3.825, y: -1.425, radius: 0.075}}
  - {circle: {x: -3.675, y: -1.425, radius: 0.075}}
  - {circle: {x: -3.525, y: -1.425, radius: 0.075}}
  - {circle: {x: -3.375, y: -1.425, radius: 0.075}}
  - {circle: {x: -3.225, y: -1.425, radius: 0.075}}
  - {circle: {x: -3.075, y: -1.425, radius: 0.075}}
  - {circle: {x: -3.675, y: -1.275, radius: 0.075}}
  - {circle: {x: -3.525, y: -1.275, radius: 0.075}}
  - {circle: {x: -3.375, y: -1.275, radius: 0.075}}
  - {circle: {x: -3.225, y: -1.275, radius: 0.075}}
  - {circle: {x: -2.325, y: -1.275, radius: 0.075}}
  - {circle: {x: -2.175, y: -1.275, radius: 0.075}}
  - {circle: {x: -3.525, y: -1.125, radius: 0.075}}
  - {circle: {x: -3.375, y: -1.125, radius: 0.075}}
  - {circle: {x: -2.325, y: -1.125, radius: 0.075}}
  - {circle: {x: -2.175, y: -1.125, radius: 0.075}}
  - {circle: {x: -2.025, y: -1.125, radius: 0.075}}
  - {circle: {x: -1.275, y: -1.125, radius: 0.075}}
  - {circle: {x: -1.125, y: -1.125, radius: 0.075}}
  - {circle: {x: -0.975, y: -1.125, radius: 0.075}}
  - {circle: {x: 0.375, y: -1.125, radius: 0.075}}
  - {circle: {x: 0.525, y: -1.125, radius: 0.075}}
  - {circle: {x: -2.325, y: -0.975, radius: 0.075}}
  - {circle: {x: -2.025, y: -0.975, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.975, radius: 0.075}}
  - {circle: {x: -1.125, y: -0.975, radius: 0.075}}
  - {circle: {x: 0.225, y: -0.975, radius: 0.075}}
  - {circle: {x: 0.375, y: -0.975, radius: 0.075}}
  - {circle: {x: 0.525, y: -0.975, radius: 0.075}}
  - {circle: {x: -2.325, y: -0.825, radius: 0.075}}
  - {circle: {x: -2.175, y: -0.825, radius: 0.075}}
  - {circle: {x: -2.025, y: -0.825, radius: 0.075}}
  - {circle: {x: 0.225, y: -0.825, radius: 0.075}}
  - {circle: {x: 0.375, y: -0.825, radius: 0.075}}
  - {circle: {x: -3.675, y: -0.675, radius: 0.075}}
  - {circle: {x: -3.525, y: -0.675, radius: 0.075}}
  - {circle: {x: -3.375, y: -0.675, radius: 0.075}}
  - {circle: {x: -2.175, y: -0.675, radius: 0.075}}
  - {circle: {x: -2.025, y: -0.675, radius: 0.075}}
  - {circle: {x: -3.825, y: -0.525, radius: 0.075}}
  - {circle: {x: -3.675, y: -0.525, radius: 0.075}}
  - {circle: {x: -3.375, y: -0.525, radius: 0.075}}
  - {circle: {x: -3.225, y: -0.525, radius: 0.075}}
  - {circle: {x: -3.075, y: -0.525, radius: 0.075}}
  - {circle: {x: -3.825, y: -0.375, radius: 0.075}}
  - {circle: {x: -3.675, y: -0.375, radius: 0.075}}
  - {circle: {x: -3.075, y: -0.375, radius: 0.075}}
  - {circle: {x: -2.925, y: -0.375, radius: 0.075}}
  - {circle: {x: -3.675, y: -0.225, radius: 0.075}}
  - {circle: {x: -3.525, y: -0.225, radius: 0.075}}
  - {circle: {x: -2.925, y: -0.225, radius: 0.075}}
  - {circle: {x: -1.425, y: -0.225, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.225, radius: 0.075}}
  - {circle: {x: -3.525, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.375, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.225, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.075, y: -0.075, radius: 0.075}}
  - {circle: {x: -2.925, y: -0.075, radius: 0.075}}
  - {circle: {x: -1.425, y: -0.075, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.075, radius: 0.075}}
  - {circle: {x: -0.075, y: 0.075, radius: 0.075}}
  - {circle: {x: 0.075, y: 0.075, radius: 0.075}}
  - {circle: {x: 1.125, y: 0.075, radius: 0.075}}
  - {circle: {x: 1.275, y: 0.075, radius: 0.075}}
  - {circle: {x: 0.075, y: 0.225, radius: 0.075}}
  - {circle: {x: 1.125, y: 0.225, radius: 0.075}}
  - {circle: {x: 1.275, y: 0.225, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.225, radius: 0.075}}
  - {circle: {x: 1.875, y: 0.225, radius: 0.075}}
  - {circle: {x: 2.025, y: 0.225, radius: 0.075}}
  - {circle: {x: 1.275, y: 0.375, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.375, radius: 0.075}}
  - {circle: {x: 1.575, y: 0.375, radius: 0.075}}
  - {circle: {x: 1.725, y: 0.375, radius: 0.075}}
  - {circle: {x: 1.875, y: 0.375, radius: 0.075}}
  - {circle: {x: 2.025, y: 0.375, radius: 0.075}}
  - {circle: {x: 2.175, y: 0.375, radius: 0.075}}
  - {circle: {x: 3.075, y: 0.375, radius: 0.075}}
  - {circle: {x: 3.225, y: 0.375, radius: 0.075}}
  - {circle: {x: 3.375, y: 0.375, radius: 0.075}}
  - {circle: {x: 3.525, y: 0.375, radius: 0.075}}
  - {circle: {x: 3.675, y: 0.375, radius: 0.075}}
  - {circle: {x: 3.825, y: 0.375, radius: 0.075}}
  - {circle: {x: 3.975, y: 0.375, radius: 0.075}}
  - {circle: {x: 4.125, y: 0.375, radius: 0.075}}
  - {circle: {x: 0.375, y: 0.525, radius: 0.075}}
  - {circle: {x: 0.525, y: 0.525, radius: 0.075}}
  - {circle: {x: 1.275, y: 0.525, radius: 0.075}}
  - {circle: {x: 2.175, y: 0.525, radius: 0.075}}
  - {circle: {x: 3.075, y: 0.525, radius: 0.075}}
  - {circle: {x: 3.225, y: 0.525, radius: 0.075}}
  - {circle: {x: 4.125, y: 0.525, radius: 0.075}}
  - {circle: {x: 4.275, y: 0.525, radius: 0.075}}
  - {circle: {x: -2.925, y: 0.675, radius: 0.075}}
  - {circle: {x: -2.775, y: 0.675, radius: 0.075}}
  - {circle: {x: -2.625, y: 0.675, radius: 0.075}}
  - {circle: {x: 0.525, y: 0.675, radius: 0.075}}
  - {circle: {x: 0.675, y: 0.675, radius: 0.075}}
  - {circle: {x: 1.275, y: 0.675, radius: 0.075}}
  - {circle: {x: 2.175, y: 0.675, radius: 0.075}}
  - {circle: {x: 2.625, y: 0.675, radius: 0.075}}
  - {circle: {x: 3.225, y: 0.675, radius: 0.075}}
  - {circle: {x: 3.375, y: 0.675, radius: 0.075}}
  - {circle: {x: 4.275, y: 0.675, radius: 0.075}}
  - {circle: {x: -3.225, y: 0.825, radius: 0.075}}
  - {circle: {x: -3.075, y: 0.825, radius: 0.075}}
  - {circle: {x: -2.925, y: 0.825, radius: 0.075}}
  - {circle: {x: -2.625, y: 0.825, radius: 0.075}}
  - {circle: {x: -2.475, y: 0.825, radius: 0.075}}
  - {circle: {x: 1.275, y: 0.825, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.025, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.175, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.475, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.625, y: 0.825, radius: 0.075}}
  - {circle: {x: 3.375, y: 0.825, radius: 0.075}}
  - {circle: {x: 3.525, y: 0.825, radius: 0.075}}
  - {circle: {x: 3.675, y: 0.825, radius: 0.075}}
  - {circle: {x: 4.125, y: 0.825, radius: 0.075}}
  - {circle: {x: 4.275, y: 0.825, radius: 0.075}}
  - {circle: {x: -3.075, y: 0.975, radius: 0.075}}
  - {circle: {x: -2.925, y: 0.975, radius: 0.075}}
  - {circle: {x: -2.475, y: 0.975, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.025, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.625, y: 0.975, radius: 0.075}}
  - {circle: {x: 3.675, y: 0.975, radius: 0.075}}
  - {circle: {x: 3.825, y: 0.975, radius: 0.075}}
  - {circle: {x: 3.975, y: 0.975, radius: 0.075}}
  - {circle: {x: 4.125, y: 0.975, radius: 0.075}}
  - {circle: {x: -2.925, y: 1.125, radius: 0.075}}
  - {circle: {x: -2.775, y: 1.125, radius: 0.075}}
  - {circle: {x: -2.625, y: 1.125, radius: 0.075}}
  - {circle: {x: -2.475, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.425, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.575, y: 1.125, radius: 0.075}}
  - {circle: {x: 2.025, y: 1.125, radius: 0.075}}
  - {circle: {x: 3.825, y: 1.125, radius: 0.075}}
  - {circle: {x: 3.975, y: 1.125, radius: 0.075}}
  - {circle: {x: -2.775, y: 1.275, radius: 0.075}}
  - {circle: {x: -2.625, y: 1.275, radius: 0.075}}
  - {circle: {x: 1.575, y: 1.275, radius: 0.075}}
  - {circle: {x: 1.725, y: 1.275, radius: 0.075}}
  - {circle: {x: 1.875, y: 1.275, radius: 0.075}}
  - {circle: {x: 2.025, y: 1.275, radius: 0.075}}
  - {circle: {x: 1.725, y: 1.425, radius: 0.075}}
  - {circle: {x: 1.875, y: 1.425, radius: 0.075}}
  - {circle: {x: -2.175, y: 1.725, radius: 0.075}}
  - {circle: {x: 0.375, y: 1.725, radius: 0.075}}
  - {circle: {x: 0.525, y: 1.725, radius: 0.075}}
  - {circle: {x: 0.675, y: 1.725, radius: 0.075}}
  - {circle: {x: -2.325, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.175, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.375, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.525, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.675, y: 1.875, radius: 0.075}}
  - {circle: {x: 3.525, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.175, y: 2.025, radius: 0.075}}
  - {circle: {x: 0.525, y: 2.025, radius: 0.075}}
  - {circle: {x: 0.975, y: 2.025, radius: 0.075}}
  - {circle: {x: 1.125, y: 2.025, radius: 0.075}}
  - {circle: {x: 3.375, y: 2.025, radius: 0.075}}
  - {circle: {x: 3.525, y: 2.025, radius: 0.075}}
  - {circle: {x: 3.675, y: 2.025, radius: 0.075}}
  - {circle: {x: 0.975, y: 2.175, radius: 0.075}}
  - {circle: {x: 1.125, y: 2.175, radius: 0.075}}
  - {circle: {x: 3.375, y: 2.175, radius: 0.075}}
  - {circle: {x: 3.525, y: 2.175, radius: 0.075}}
  - {circle: {x: 0.507567, y: -0.70042, radius: 0.112086}, motion: {type: linear, velocity: [0.170057, -0.04819], region: {x_min: -1.363404, y_min: -1.354938, x_max: 1.105753, y_max: 1.471697}}}
  - {box: {x: 4.690356, y: -1.575006, width: 0.897101, height: 0.08, yaw: 2.110265}, motion: {type: rotate, yaw_rate: -0.674926}}
  - {circle: {x: -1.620057, y: 0.065007, radius: 0.242414}, motion: {type: waypoints, points: [[-0.757994, -0.484004], [-0.60862, -0.574604]], speed: 0.318278, mode: ping_pong, pause: 0.651768}}
  - {circle: {x: 1.841703, y: -1.1499, radius: 0.176107}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.343557, turn_rate_min: -0.80242, turn_rate_max: 0.80242, change_interval: 1, region: {x_min: 1.049476, y_min: -1.679365, x_max: 2.541767, y_max: 0.282922}}}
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
