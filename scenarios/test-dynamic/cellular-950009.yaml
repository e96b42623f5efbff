name: cellular-950009
arena: {width: 11.5, height: 4.5}
start: {x: -5.125, y: 0.164266, yaw: -0.033928}
goal: {x: 5.125, y: -0.18363}
max_steps: 922
obstacles:
  - {circle: {x: -1.425, y: -2.175, radius: 0.075}}
  - {circle: {x: -1.275, y: -2.175, radius: 0.075}}
  - {circle: {x: 3.375, y: -2.175, radius: 0.075}}
  - {circle: {x: 3.525, y: -2.175, radius: 0.075}}
  - {circle: {x: -1.425, y: -2.025, radius: 0.075}}
  - {circle: {x: -1.275, y: -2.025, radius: 0.075}}
  - {circle: {x: 3.375, y: -2.025, radius: 0.075}}
  - {circle: {x: 3.525, y: -2.025, radius: 0.075}}
  - {circle: {x: 3.675, y: -2.025, radius: 0.075}}
  - {circle: {x: -2.175, y: -1.875, radius: 0.075}}
  - {circle: {x: -2.025, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.375, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.525, y: -1.875, radius: 0.075}}
  - {circle: {x: -3.375, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.225, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.075, y: -1.725, radius: 0.075}}
  - {circle: {x: -2.025, y: -1.725, radius: 0.075}}
  - {circle: {x: -3.375, y: -1.575, radius: 0.075}}
  - {circle: {x: -3.225, y: -1.575, radius: 0.075}}
  - {circle: {x: -0.375, y: -1.425, radius: 0.075}}
  - {circle: {x: -0.225, y: -1.425, radius: 0.075}}
  - {circle: {x: -0.375, y: -1.275, radius: 0.075}}
  - {circle: {x: -0.225, y: -1.275, radius: 0.075}}
  - {circle: {x: -0.075, y: -1.275, radius: 0.075}}
  - {circle: {x: 0.825, y: -1.275, radius: 0.075}}
  - {circle: {x: 0.975, y: -1.275, radius: 0.075}}
  - {circle: {x: 1.125, y: -1.275, radius: 0.075}}
  - {circle: {x: 1.725, y: -1.275, radius: 0.075}}
  - {circle: {x: 1.875, y: -1.275, radius: 0.075}}
  - {circle: {x: 2.025, y: -1.275, radius: 0.075}}
  - {circle: {x: 2.175, y: -1.275, radius: 0.075}}
  - {circle: {x: 2.325, y: -1.275, radius: 0.075}}
  - {circle: {x: 2.475, y: -1.275, radius: 0.075}}
  - {circle: {x: 3.225, y: -1.275, radius: 0.075}}
  - {circle: {x: 3.375, y: -1.275, radius: 0.075}}
  - {circle: {x: -0.375, y: -1.125, radius: 0.075}}
  - {circle: {x: -0.225, y: -1.125, radius: 0.075}}
  - {circle: {x: -0.075, y: -1.125, radius: 0.075}}
  - {circle: {x: 0.075, y: -1.125, radius: 0.075}}
  - {circle: {x: 0.975, y: -1.125, radius: 0.075}}
  - {circle: {x: 1.125, y: -1.125, radius: 0.075}}
  - {circle: {x: 1.575, y: -1.125, radius: 0.075}}
  - {circle: {x: 1.725, y: -1.125, radius: 0.075}}
  - {circle: {x: 2.175, y: -1.125, radius: 0.075}}
  - {circle: {x: 2.325, y: -1.125, radius: 0.075}}
  - {circle: {x: 2.475, y: -1.125, radius: 0.075}}
  - {circle: {x: 2.625, y: -1.125, radius: 0.075}}
  - {circle: {x: 3.075, y: -1.125, radius: 0.075}}
  - {circle: {x: 3.225, y: -1.125, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.975, radius: 0.075}}
  - {circle: {x: -1.125, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.225, y: -0.975, radius: 0.075}}
  - {circle: {x: 0.075, y: -0.975, radius: 0.075}}
  - {circle: {x: 1.575, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.025, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.175, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.475, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.625, y: -0.975, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.825, radius: 0.075}}
  - {circle: {x: -0.225, y: -0.825, radius: 0.075}}
  - {circle: {x: -0.075, y: -0.825, radius: 0.075}}
  - {circle: {x: 0.075, y: -0.825, radius: 0.075}}
  - {circle: {x: 1.575, y: -0.825, radius: 0.075}}
  - {circle: {x: 1.875, y: -0.825, radius: 0.075}}
  - {circle: {x: 2.025, y: -0.825, radius: 0.075}}
  - {circle: {x: 3.675, y: -0.825, radius: 0.075}}
  - {circle: {x: 3.825, y: -0.825, radius: 0.075}}
  - {circle: {x: -3.975, y: -0.675, radius: 0.075}}
  - {circle: {x: -0.075, y: -0.675, radius: 0.075}}
  - {circle: {x: 0.075, y: -0.675, radius: 0.075}}
  - {circle: {x: 1.575, y: -0.675, radius: 0.075}}
  - {circle: {x: 1.875, y: -0.675, radius: 0.075}}
  - {circle: {x: 3.825, y: -0.675, radius: 0.075}}
  - {circle: {x: -3.975, y: -0.525, radius: 0.075}}
  - {circle: {x: -3.825, y: -0.525, radius: 0.075}}
  - {circle: {x: 0.075, y: -0.525, radius: 0.075}}
  - {circle: {x: 1.575, y: -0.525, radius: 0.075}}
  - {circle: {x: 1.875, y: -0.525, radius: 0.075}}
  - {circle: {x: -3.825, y: -0.375, radius: 0.075}}
  - {circle: {x: -1.875, y: -0.375, radius: 0.075}}
  - {circle: {x: -1.725, y: -0.375, radius: 0.075}}
  - {circle: {x: -1.575, y: -0.375, radius: 0.075}}
  - {circle: {x: 1.575, y: -0.375, radius: 0.075}}
  - {circle: {x: 1.875, y: -0.375, radius: 0.075}}
  - {circle: {x: -1.875, y: -0.225, radius: 0.075}}
  - {circle: {x: -1.725, y: -0.225, radius: 0.075}}
  - {circle: {x: -1.575, y: -0.225, radius: 0.075}}
  - {circle: {x: -1.425, y: -0.225, radius: 0.075}}
  - {circle: {x: 1.575, y: -0.225, radius: 0.075}}
  - {circle: {x: 1.875, y: -0.225, radius: 0.075}}
  - {circle: {x: -1.725, y: -0.075, radius: 0.075}}
  - {circle: {x: -1.575, y: -0.075, radius: 0.075}}
  - {circle: {x: -1.425, y: -0.075, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.075, radius: 0.075}}
  - {circle: {x: -0.825, y: -0.075, radius: 0.075}}
  - {circle: {x: -0.675, y: -0.075, radius: 0.075}}
  - {circle: {x: 1.575, y: -0.075, radius: 0.075}}
  - {circle: {x: 1.725, y: -0.075, radius: 0.075}}
  - {circle: {x: 1.875, y: -0.075, radius: 0.075}}
  - {circle: {x: -2.925, y: 0.075, radius: 0.075}}
  - {circle: {x: -1.575, y: 0.075, radius: 0.075}}
  - {circle: {x: -1.425, y: 0.075, radius: 0.075}}
  - {circle: {x: -1.275, y: 0.075, radius: 0.075}}
  - {circle: {x: -1.125, y: 0.075, radius: 0.075}}
  - {circle: {x: -0.975, y: 0.075, radius: 0.075}}
  - {circle: {x: -0.825, y: 0.075, radius: 0.075}}
  - {circle: {x: -0.675, y: 0.075, radius: 0.075}}
  - {circle: {x: -0.525, y: 0.075, radius: 0.075}}
  - {circle: {x: 1.575, y: 0.075, radius: 0.075}}
  - {circle: {x: 1.725, y: 0.075, radius: 0.075}}
  - {circle: {x: -3.075, y: 0.225, radius: 0.075}}
  - {circle: {x: -2.925, y: 0.225, radius: 0.075}}
  - {circle: {x: -1.425, y: 0.225, radius: 0.075}}
  - {circle: {x: -1.275, y: 0.225, radius: 0.075}}
  - {circle: {x: -0.825, y: 0.225, radius: 0.075}}
  - {circle: {x: -0.675, y: 0.225, radius: 0.075}}
  - {circle: {x: -3.225, y: 0.375, radius: 0.075}}
  - {circle: {x: -3.075, y: 0.375, radius: 0.075}}
  - {circle: {x: -2.925, y: 0.375, radius: 0.075}}
  - {circle: {x: -1.275, y: 0.375, radius: 0.075}}
  - {circle: {x: -1.125, y: 0.375, radius: 0.075}}
  - {circle: {x: -0.975, y: 0.375, radius: 0.075}}
  - {circle: {x: -0.825, y: 0.375, radius: 0.075}}
  - {circle: {x: -3.375, y: 0.525, radius: 0.075}}
  - {circle: {x: -3.225, y: 0.525, radius: 0.075}}
  - {circle: {x: -3.075, y: 0.525, radius: 0.075}}
  - {circle: {x: -2.925, y: 0.525, radius: 0.075}}
  - {circle: {x: -3.375, y: 0.675, radius: 0.075}}
  - {circle: {x: -3.225, y: 0.675, radius: 0.075}}
  - {circle: {x: -3.075, y: 0.675, radius: 0.075}}
  - {circle: {x: -2.025, y: 0.825, radius: 0.075}}
  - {circle: {x: -1.875, y: 0.825, radius: 0.075}}
  - {circle: {x: -2.025, y: 0.975, radius: 0.075}}
  - {circle: {x: -1.875, y: 0.975, radius: 0.075}}
  - {circle: {x: -1.725, y: 0.975, radius: 0.075}}
  - {circle: {x: 1.425, y: 0.975, radius: 0.075}}
  - {circle: {x: -3.825, y: 1.125, radius: 0.075}}
  - {circle: {x: -3.675, y: 1.125, radius: 0.075}}
  - {circle: {x: -1.875, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.275, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.425, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.575, y: 1.125, radius: 0.075}}
  - {circle: {x: -3.825, y: 1.275, radius: 0.075}}
  - {circle: {x: -3.675, y: 1.275, radius: 0.075}}
  - {circle: {x: -2.475, y: 1.275, radius: 0.075}}
  - {circle: {x: -0.675, y: 1.275, radius: 0.075}}
  - {circle: {x: -0.525, y: 1.275, radius: 0.075}}
  - {circle: {x: -0.075, y: 1.275, radius: 0.075}}
  - {circle: {x: 0.075, y: 1.275, radius: 0.075}}
  - {circle: {x: 1.125, y: 1.275, radius: 0.075}}
  - {circle: {x: 1.275, y: 1.275, radius: 0.075}}
  - {circle: {x: 1.425, y: 1.275, radius: 0.075}}
  - {circle: {x: 1.575, y: 1.275, radius: 0.075}}
  - {circle: {x: -2.625, y: 1.425, radius: 0.075}}
  - {circle: {x: -2.475, y: 1.425, radius: 0.075}}
  - {circle: {x: -0.675, y: 1.425, radius: 0.075}}
  - {circle: {x: -0.075, y: 1.425, radius: 0.075}}
  - {circle: {x: 0.075, y: 1.425, radius: 0.075}}
  - {circle: {x: 1.125, y: 1.425, radius: 0.075}}
  - {circle: {x: 1.275, y: 1.425, radius: 0.075}}
  - {circle: {x: 1.425, y: 1.425, radius: 0.075}}
  - {circle: {x: 2.775, y: 1.425, radius: 0.075}}
  - {circle: {x: 2.625, y: 1.575, radius: 0.075}}
  - {circle: {x: 2.775, y: 1.575, radius: 0.075}}
  - {circle: {x: 3.675, y: 1.575, radius: 0.075}}
  - {circle: {x: 2.475, y: 1.725, radius: 0.075}}
  - {circle: {x: 2.625, y: 1.725, radius: 0.075}}
  - {circle: {x: 2.775, y: 1.725, radius: 0.075}}
  - {circle: {x: 3.525, y: 1.725, radius: 0.075}}
  - {circle: {x: 3.675, y: 1.725, radius: 0.075}}
  - {circle: {x: 2.625, y: 1.875, radius: 0.075}}
  - {circle: {x: 2.775, y: 1.875, radius: 0.075}}
  - {circle: {x: 3.375, y: 1.875, radius: 0.075}}
  - {circle: {x: 3.525, y: 1.875, radius: 0.075}}
  - {circle: {x: 3.675, y: 1.875, radius: 0.075}}
  - {circle: {x: 0.525, y: 2.025, radius: 0.075}}
  - {circle: {x: 0.675, y: 2.025, radius: 0.075}}
  - {circle: {x: 3.375, y: 2.025, radius: 0.075}}
  - {circle: {x: 3.525, y: 2.025, radius: 0.075}}
  - {circle: {x: 3.675, y: 2.025, radius: 0.075}}
  - {circle: {x: 0.525, y: 2.175, radius: 0.075}}
  - {circle: {x: 0.675, y: 2.175, radius: 0.075}}
  - {circle: {x: 3.525, y: 2.175, radius: 0.075}}
  - {circle: {x: 3.662767, y: -0.070135, radius: 0.238193}, motion: {type: linear, velocity: [-0.189842, 0.223079], region: {x_min: 1.864529, y_min: -0.872451, x_max: 4.11702, y_max: 0.563767}}}
  - {circle: {x: -1.695249, y: -0.919085, radius: 0.246168}, motion: {type: waypoints, points: [[-1.611954, -0.873714]], speed: 0.331036, mode: loop, pause: 0.442615}}
  - {box: {x: -2.299034, y: -0.125358, width: 0.717087, height: 0.08, yaw: 1.625411}, motion: {type: rotate, yaw_rate: 0.451773}}
  - {circle: {x: 2.72846, y: 1.534695, radius: 0.198587}, motion: {type: waypoints, points: [[2.791629, 1.321548], [2.416577, 1.305317]], speed: 0.473332, mode: ping_pong, pause: 0.003306}}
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
