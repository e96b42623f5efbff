name: cellular-950000
arena: {width: 11.5, height: 4.5}
start: {x: -5.125, y: 0.579702, yaw: 0.047148}
goal: {x: 5.125, y: 1.06333}
max_steps: 912
obstacles:
  - {circle: {x: -3.075, y: -2.175, radius: 0.075}}
  - {circle: {x: -2.925, y: -2.175, radius: 0.075}}
  - {circle: {x: -2.775, y: -2.175, radius: 0.075}}
  - {circle: {x: -4.275, y: -2.025, radius: 0.075}}
  - {circle: {x: -4.125, y: -2.025, radius: 0.075}}
  - {circle: {x: -3.975, y: -2.025, radius: 0.075}}
  - {circle: {x: -3.825, y: -2.025, radius: 0.075}}
  - {circle: {x: -3.675, y: -2.025, radius: 0.075}}
  - {circle: {x: -3.525, y: -2.025, radius: 0.075}}
  - {circle: {x: -2.925, y: -2.025, radius: 0.075}}
  - {circle: {x: -2.775, y: -2.025, radius: 0.075}}
  - {circle: {x: -2.625, y: -2.025, radius: 0.075}}
  - {circle: {x: -0.825, y: -2.025, radius: 0.075}}
  - {circle: {x: -4.275, y: -1.875, radius: 0.075}}
  - {circle: {x: -3.525, y: -1.875, radius: 0.075}}
  - {circle: {x: -2.775, y: -1.875, radius: 0.075}}
  - {circle: {x: -0.975, y: -1.875, radius: 0.075}}
  - {circle: {x: -0.825, y: -1.875, radius: 0.075}}
  - {circle: {x: -0.675, y: -1.875, radius: 0.075}}
  - {circle: {x: 0.975, y: -1.875, radius: 0.075}}
  - {circle: {x: 1.125, y: -1.875, radius: 0.075}}
  - {circle: {x: -4.275, y: -1.725, radius: 0.075}}
  - {circle: {x: -4.125, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.975, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.825, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.675, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.525, y: -1.725, radius: 0.075}}
  - {circle: {x: -0.975, y: -1.725, radius: 0.075}}
  - {circle: {x: -0.675, y: -1.725, radius: 0.075}}
  - {circle: {x: 0.975, y: -1.725, radius: 0.075}}
  - {circle: {x: -0.975, y: -1.575, radius: 0.075}}
  - {circle: {x: -0.825, y: -1.575, radius: 0.075}}
  - {circle: {x: -0.675, y: -1.575, radius: 0.075}}
  - {circle: {x: 3.375, y: -1.575, radius: 0.075}}
  - {circle: {x: 3.525, y: -1.575, radius: 0.075}}
  - {circle: {x: 3.975, y: -1.575, radius: 0.075}}
  - {circle: {x: 4.125, y: -1.575, radius: 0.075}}
  - {circle: {x: 4.275, y: -1.575, radius: 0.075}}
  - {circle: {x: -0.975, y: -1.425, radius: 0.075}}
  - {circle: {x: -0.825, y: -1.425, radius: 0.075}}
  - {circle: {x: 3.225, y: -1.425, radius: 0.075}}
  - {circle: {x: 3.375, y: -1.425, radius: 0.075}}
  - {circle: {x: 3.525, y: -1.425, radius: 0.075}}
  - {circle: {x: 3.675, y: -1.425, radius: 0.075}}
  - {circle: {x: 3.825, y: -1.425, radius: 0.075}}
  - {circle: {x: 3.975, y: -1.425, radius: 0.075}}
  - {circle: {x: 4.275, y: -1.425, radius: 0.075}}
  - {circle: {x: -0.975, y: -1.275, radius: 0.075}}
  - {circle: {x: 3.675, y: -1.275, radius: 0.075}}
  - {circle: {x: 3.825, y: -1.275, radius: 0.075}}
  - {circle: {x: 4.125, y: -1.275, radius: 0.075}}
  - {circle: {x: 4.275, y: -1.275, radius: 0.075}}
  - {circle: {x: -4.125, y: -1.125, radius: 0.075}}
  - {circle: {x: -3.975, y: -1.125, radius: 0.075}}
  - {circle: {x: -3.825, y: -1.125, radius: 0.075}}
  - {circle: {x: 3.825, y: -1.125, radius: 0.075}}
  - {circle: {x: 3.975, y: -1.125, radius: 0.075}}
  - {circle: {x: 4.125, y: -1.125, radius: 0.075}}
  - {circle: {x: -4.275, y: -0.975, radius: 0.075}}
  - {circle: {x: -4.125, y: -0.975, radius: 0.075}}
  - {circle: {x: -3.975, y: -0.975, radius: 0.075}}
  - {circle: {x: -3.825, y: -0.975, radius: 0.075}}
  - {circle: {x: -2.325, y: -0.975, radius: 0.075}}
  - {circle: {x: -2.175, y: -0.975, radius: 0.075}}
  - {circle: {x: -2.025, y: -0.975, radius: 0.075}}
  - {circle: {x: -1.875, y: -0.975, radius: 0.075}}
  - {circle: {x: -4.425, y: -0.825, radius: 0.075}}
  - {circle: {x: -4.275, y: -0.825, radius: 0.075}}
  - {circle: {x: -4.125, y: -0.825, radius: 0.075}}
  - {circle: {x: -3.975, y: -0.825, radius: 0.075}}
  - {circle: {x: -2.175, y: -0.825, radius: 0.075}}
  - {circle: {x: -2.025, y: -0.825, radius: 0.075}}
  - {circle: {x: -1.875, y: -0.825, radius: 0.075}}
  - {circle: {x: -1.725, y: -0.825, radius: 0.075}}
  - {circle: {x: -4.425, y: -0.675, radius: 0.075}}
  - {circle: {x: -4.275, y: -0.675, radius: 0.075}}
  - {circle: {x: -4.125, y: -0.675, radius: 0.075}}
  - {circle: {x: -2.025, y: -0.675, radius: 0.075}}
  - {circle: {x: -1.875, y: -0.675, radius: 0.075}}
  - {circle: {x: -4.425, y: -0.525, radius: 0.075}}
  - {circle: {x: -4.275, y: -0.525, radius: 0.075}}
  - {circle: {x: -2.925, y: -0.375, radius: 0.075}}
  - {circle: {x: -2.775, y: -0.375, radius: 0.075}}
  - {circle: {x: -2.775, y: -0.225, radius: 0.075}}
  - {circle: {x: -2.625, y: -0.225, radius: 0.075}}
  - {circle: {x: 4.275, y: -0.075, radius: 0.075}}
  - {circle: {x: 4.125, y: 0.075, radius: 0.075}}
  - {circle: {x: 4.275, y: 0.075, radius: 0.075}}
  - {circle: {x: 4.275, y: 0.225, radius: 0.075}}
  - {circle: {x: -1.275, y: 0.525, radius: 0.075}}
  - {circle: {x: -1.125, y: 0.525, radius: 0.075}}
  - {circle: {x: -0.975, y: 0.525, radius: 0.075}}
  - {circle: {x: -0.825, y: 0.525, radius: 0.075}}
  - {circle: {x: -0.675, y: 0.525, radius: 0.075}}
  - {circle: {x: 1.875, y: 0.525, radius: 0.075}}
  - {circle: {x: -1.425, y: 0.675, radius: 0.075}}
  - {circle: {x: -1.275, y: 0.675, radius: 0.075}}
  - {circle: {x: -0.675, y: 0.675, radius: 0.075}}
  - {circle: {x: -0.525, y: 0.675, radius: 0.075}}
  - {circle: {x: 1.875, y: 0.675, radius: 0.075}}
  - {circle: {x: 2.025, y: 0.675, radius: 0.075}}
  - {circle: {x: -1.425, y: 0.825, radius: 0.075}}
  - {circle: {x: -0.525, y: 0.825, radius: 0.075}}
  - {circle: {x: -0.375, y: 0.825, radius: 0.075}}
  - {circle: {x: -1.425, y: 0.975, radius: 0.075}}
  - {circle: {x: -1.275, y: 0.975, radius: 0.075}}
  - {circle: {x: -0.525, y: 0.975, radius: 0.075}}
  - {circle: {x: -0.375, y: 0.975, radius: 0.075}}
  - {circle: {x: 3.225, y: 0.975, radius: 0.075}}
  - {circle: {x: 3.375, y: 0.975, radius: 0.075}}
  - {circle: {x: -1.275, y: 1.125, radius: 0.075}}
  - {circle: {x: -1.125, y: 1.125, radius: 0.075}}
  - {circle: {x: -0.825, y: 1.125, radius: 0.075}}
  - {circle: {x: -0.675, y: 1.125, radius: 0.075}}
  - {circle: {x: -0.525, y: 1.125, radius: 0.075}}
  - {circle: {x: 3.075, y: 1.125, radius: 0.075}}
  - {circle: {x: 3.225, y: 1.125, radius: 0.075}}
  - {circle: {x: 3.375, y: 1.125, radius: 0.075}}
  - {circle: {x: -1.125, y: 1.275, radius: 0.075}}
  - {circle: {x: -0.975, y: 1.275, radius: 0.075}}
  - {circle: {x: -0.825, y: 1.275, radius: 0.075}}
  - {circle: {x: -0.375, y: 1.575, radius: 0.075}}
  - {circle: {x: -0.525, y: 1.725, radius: 0.075}}
  - {circle: {x: -0.375, y: 1.725, radius: 0.075}}
  - {circle: {x: 1.575, y: 1.725, radius: 0.075}}
  - {circle: {x: 1.725, y: 1.725, radius: 0.075}}
  - {circle: {x: -3.825, y: 1.875, radius: 0.075}}
  - {circle: {x: -3.675, y: 1.875, radius: 0.075}}
  - {circle: {x: -0.525, y: 1.875, radius: 0.075}}
  - {circle: {x: -0.375, y: 1.875, radius: 0.075}}
  - {circle: {x: 1.575, y: 1.875, radius: 0.075}}
  - {circle: {x: 1.725, y: 1.875, radius: 0.075}}
  - {circle: {x: -3.825, y: 2.025, radius: 0.075}}
  - {circle: {x: -3.675, y: 2.025, radius: 0.075}}
  - {circle: {x: 1.575, y: 2.025, radius: 0.075}}
  - {circle: {x: 1.725, y: 2.025, radius: 0.075}}
  - {circle: {x: 1.725, y: 2.175, radius: 0.075}}
  - {circle: {x: -0.838869, y: 0.318719, radius: 0.237537}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.312963, turn_rate_min: -0.692156, turn_rate_max: 0.692156, change_interval: 1, region: {x_min: -1.35801, y_min: -0.261258, x_max: 0.681522, y_max: 0.964142}}}
  - {circle: {x: 2.546657, y: -1.018196, radius: 0.219217}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.203631, turn_rate_min: -1.345034, turn_rate_max: 1.345034, change_interval: 1, region: {x_min: 2.035985, y_min: -1.346624, x_max: 4.123961, y_max: 0.222853}}}
  - {box: {x: -0.798043, y: -0.976336, width: 1.021531, height: 0.08, yaw: -1.987647}, motion: {type: rotate, yaw_rate: -0.679193}}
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
