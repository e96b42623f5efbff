name: cellular-950002
arena: {width: 11.5, height: 4.5}
start: {x: -5.125, y: 0.566265, yaw: -0.162533}
goal: {x: 5.125, y: -1.114529}
max_steps: 921
obstacles:
  - {circle: {x: -0.675, y: -2.175, radius: 0.075}}
  - {circle: {x: -0.525, y: -2.175, radius: 0.075}}
  - {circle: {x: -0.825, y: -2.025, radius: 0.075}}
  - {circle: {x: -0.675, y: -2.025, radius: 0.075}}
  - {circle: {x: -0.525, y: -2.025, radius: 0.075}}
  - {circle: {x: -0.375, y: -2.025, radius: 0.075}}
  - {circle: {x: -0.825, y: -1.875, radius: 0.075}}
  - {circle: {x: -0.675, y: -1.875, radius: 0.075}}
  - {circle: {x: -0.525, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.525, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.675, y: -1.875, radius: 0.075}}
  - {circle: {x: 1.575, y: -1.725, radius: 0.075}}
  - {circle: {x: 1.725, y: -1.725, radius: 0.075}}
  - {circle: {x: 3.525, y: -1.725, radius: 0.075}}
  - {circle: {x: 3.675, y: -1.725, radius: 0.075}}
  - {circle: {x: 3.825, y: -1.725, radius: 0.075}}
  - {circle: {x: 1.425, y: -1.575, radius: 0.075}}
  - {circle: {x: 1.575, y: -1.575, radius: 0.075}}
  - {circle: {x: 1.725, y: -1.575, radius: 0.075}}
  - {circle: {x: 3.525, y: -1.575, radius: 0.075}}
  - {circle: {x: 3.675, y: -1.575, radius: 0.075}}
  - {circle: {x: 3.825, y: -1.575, radius: 0.075}}
  - {circle: {x: 3.975, y: -1.575, radius: 0.075}}
  - {circle: {x: 1.575, y: -1.425, radius: 0.075}}
  - {circle: {x: 3.675, y: -1.425, radius: 0.075}}
  - {circle: {x: 3.825, y: -1.425, radius: 0.075}}
  - {circle: {x: 3.975, y: -1.425, radius: 0.075}}
  - {circle: {x: -3.075, y: -1.125, radius: 0.075}}
  - {circle: {x: -2.925, y: -1.125, radius: 0.075}}
  - {circle: {x: -2.925, y: -0.975, radius: 0.075}}
  - {circle: {x: -2.775, y: -0.975, radius: 0.075}}
  - {circle: {x: -1.125, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.975, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.825, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.925, y: -0.975, radius: 0.075}}
  - {circle: {x: 3.075, y: -0.975, radius: 0.075}}
  - {circle: {x: 4.275, y: -0.975, radius: 0.075}}
  - {circle: {x: -2.775, y: -0.825, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.825, radius: 0.075}}
  - {circle: {x: -1.125, y: -0.825, radius: 0.075}}
  - {circle: {x: -0.825, y: -0.825, radius: 0.075}}
  - {circle: {x: 2.925, y: -0.825, radius: 0.075}}
  - {circle: {x: 4.125, y: -0.825, radius: 0.075}}
  - {circle: {x: 4.275, y: -0.825, radius: 0.075}}
  - {circle: {x: -1.425, y: -0.675, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.675, radius: 0.075}}
  - {circle: {x: -0.975, y: -0.675, radius: 0.075}}
  - {circle: {x: -0.825, y: -0.675, radius: 0.075}}
  - {circle: {x: 4.125, y: -0.675, radius: 0.075}}
  - {circle: {x: 4.275, y: -0.675, radius: 0.075}}
  - {circle: {x: -2.625, y: -0.525, radius: 0.075}}
  - {circle: {x: -1.425, y: -0.525, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.525, radius: 0.075}}
  - {circle: {x: -1.125, y: -0.525, radius: 0.075}}
  - {circle: {x: -0.975, y: -0.525, radius: 0.075}}
  - {circle: {x: -2.775, y: -0.375, radius: 0.075}}
  - {circle: {x: -2.625, y: -0.375, radius: 0.075}}
  - {circle: {x: 3.675, y: -0.375, radius: 0.075}}
  - {circle: {x: 3.825, y: -0.375, radius: 0.075}}
  - {circle: {x: 3.975, y: -0.375, radius: 0.075}}
  - {circle: {x: -3.675, y: -0.225, radius: 0.075}}
  - {circle: {x: -3.525, y: -0.225, radius: 0.075}}
  - {circle: {x: -3.375, y: -0.225, radius: 0.075}}
  - {circle: {x: 3.225, y: -0.225, radius: 0.075}}
  - {circle: {x: 3.375, y: -0.225, radius: 0.075}}
  - {circle: {x: 3.525, y: -0.225, radius: 0.075}}
  - {circle: {x: 3.675, y: -0.225, radius: 0.075}}
  - {circle: {x: 3.975, y: -0.225, radius: 0.075}}
  - {circle: {x: 4.125, y: -0.225, radius: 0.075}}
  - {circle: {x: -3.675, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.525, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.375, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.225, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.075, y: -0.075, radius: 0.075}}
  - {circle: {x: 3.225, y: -0.075, radius: 0.075}}
  - {circle: {x: 3.975, y: -0.075, radius: 0.075}}
  - {circle: {x: 4.125, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.525, y: 0.075, radius: 0.075}}
  - {circle: {x: -3.375, y: 0.075, radius: 0.075}}
  - {circle: {x: -3.225, y: 0.075, radius: 0.075}}
  - {circle: {x: 3.225, y: 0.075, radius: 0.075}}
  - {circle: {x: 3.375, y: 0.075, radius: 0.075}}
  - {circle: {x: 3.525, y: 0.075, radius: 0.075}}
  - {circle: {x: 3.675, y: 0.075, radius: 0.075}}
  - {circle: {x: 3.825, y: 0.075, radius: 0.075}}
  - {circle: {x: 3.975, y: 0.075, radius: 0.075}}
  - {circle: {x: -1.275, y: 0.225, radius: 0.075}}
  - {circle: {x: -2.175, y: 0.375, radius: 0.075}}
  - {circle: {x: -2.025, y: 0.375, radius: 0.075}}
  - {circle: {x: -1.275, y: 0.375, radius: 0.075}}
  - {circle: {x: -1.125, y: 0.375, radius: 0.075}}
  - {circle: {x: 2.475, y: 0.375, radius: 0.075}}
  - {circle: {x: -2.025, y: 0.525, radius: 0.075}}
  - {circle: {x: 1.125, y: 0.525, radius: 0.075}}
  - {circle: {x: 1.275, y: 0.525, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.525, radius: 0.075}}
  - {circle: {x: 2.325, y: 0.525, radius: 0.075}}
  - {circle: {x: 2.475, y: 0.525, radius: 0.075}}
  - {circle: {x: 0.975, y: 0.675, radius: 0.075}}
  - {circle: {x: 1.125, y: 0.675, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.675, radius: 0.075}}
  - {circle: {x: 2.175, y: 0.675, radius: 0.075}}
  - {circle: {x: 2.325, y: 0.675, radius: 0.075}}
  - {circle: {x: 2.475, y: 0.675, radius: 0.075}}
  - {circle: {x: 0.975, y: 0.825, radius: 0.075}}
  - {circle: {x: 1.125, y: 0.825, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.175, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.325, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.475, y: 0.825, radius: 0.075}}
  - {circle: {x: 1.125, y: 0.975, radius: 0.075}}
  - {circle: {x: 1.275, y: 0.975, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.975, radius: 0.075}}
  - {circle: {x: 1.875, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.025, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.175, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.325, y: 0.975, radius: 0.075}}
  - {circle: {x: 1.725, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.875, y: 1.125, radius: 0.075}}
  - {circle: {x: 2.175, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.875, y: 1.275, radius: 0.075}}
  - {circle: {x: 2.025, y: 1.275, radius: 0.075}}
  - {circle: {x: 2.175, y: 1.275, radius: 0.075}}
  - {circle: {x: -0.225, y: 1.425, radius: 0.075}}
  - {circle: {x: -0.225, y: 1.575, radius: 0.075}}
  - {circle: {x: -0.075, y: 1.575, radius: 0.075}}
  - {circle: {x: 3.075, y: 1.575, radius: 0.075}}
  - {circle: {x: 3.225, y: 1.575, radius: 0.075}}
  - {circle: {x: -0.225, y: 1.725, radius: 0.075}}
  - {circle: {x: -0.075, y: 1.725, radius: 0.075}}
  - {circle: {x: 0.075, y: 1.725, radius: 0.075}}
  - {circle: {x: 2.775, y: 1.725, radius: 0.075}}
  - {circle: {x: 2.925, y: 1.725, radius: 0.075}}
  - {circle: {x: 3.075, y: 1.725, radius: 0.075}}
  - {circle: {x: -2.475, y: 1.875, radius: 0.075}}
  - {circle: {x: -1.875, y: 1.875, radius: 0.075}}
  - {circle: {x: -1.725, y: 1.875, radius: 0.075}}
  - {circle: {x: -0.225, y: 1.875, radius: 0.075}}
  - {circle: {x: -0.075, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.075, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.225, y: 1.875, radius: 0.075}}
  - {circle: {x: 2.625, y: 1.875, radius: 0.075}}
  - {circle: {x: 2.775, y: 1.875, radius: 0.075}}
  - {circle: {x: 2.925, y: 1.875, radius: 0.075}}
  - {circle: {x: 3.075, y: 1.875, radius: 0.075}}
  - {circle: {x: 3.675, y: 1.875, radius: 0.075}}
  - {circle: {x: 3.825, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.475, y: 2.025, radius: 0.075}}
  - {circle: {x: -2.325, y: 2.025, radius: 0.075}}
  - {circle: {x: -2.025, y: 2.025, radius: 0.075}}
  - {circle: {x: -1.875, y: 2.025, radius: 0.075}}
  - {circle: {x: -0.075, y: 2.025, radius: 0.075}}
  - {circle: {x: 0.075, y: 2.025, radius: 0.075}}
  - {circle: {x: 0.225, y: 2.025, radius: 0.075}}
  - {circle: {x: 2.625, y: 2.025, radius: 0.075}}
  - {circle: {x: 2.775, y: 2.025, radius: 0.075}}
  - {circle: {x: 2.925, y: 2.025, radius: 0.075}}
  - {circle: {x: 3.675, y: 2.025, radius: 0.075}}
  - {circle: {x: -2.475, y: 2.175, radius: 0.075}}
  - {circle: {x: 0.075, y: 2.175, radius: 0.075}}
  - {circle: {x: 0.225, y: 2.175, radius: 0.075}}
  - {circle: {x: 2.775, y: 2.175, radius: 0.075}}
  - {circle: {x: 2.558874, y: -0.858008, radius: 0.223955}, motion: {type: waypoints, points: [[2.217302, -0.738772], [3.613454, -0.539789]], speed: 0.420658, mode: ping_pong, pause: 0.010755}}
  - {circle: {x: -1.417211, y: -0.707494, radius: 0.225534}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.305568, turn_rate_min: -0.683457, turn_rate_max: 0.683457, change_interval: 1, region: {x_min: -2.935786, y_min: -1.453208, x_max: -0.757543, y_max: 1.285636}}}
  - {circle: {x: 3.396484, y: -1.210175, radius: 0.171719}, motion: {type: linear, velocity: [-0.3489, 0.126038], region: {x_min: 2.784433, y_min: -1.657784, x_max: 3.968338, y_max: 1.303855}}}
  - {circle: {x: 3.228816, y: -0.472495, radius: 0.131528}, motion: {type: linear, velocity: [0.174124, 0.227538], region: {x_min: 1.700671, y_min: -1.711569, x_max: 4.6008, y_max: 0.642199}}}
  - {circle: {x: 3.63734, y: -1.09251, radius: 0.245092}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.315909, turn_rate_min: -1.417106, turn_rate_max: 1.417106, change_interval: 1, region: {x_min: 2.489942, y_min: -1.609589, x_max: 4.305362, y_max: 0.905788}}}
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
