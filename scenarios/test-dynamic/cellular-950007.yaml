name: cellular-950007
arena: {width: 11.5, height: 4.5}
start: {x: -5.125, y: -0.303447, yaw: -0.12558}
goal: {x: 5.125, y: -1.597451}
max_steps: 924
obstacles:
  - {circle: {x: 4.425, y: -2.175, radius: 0.075}}
  - {circle: {x: -2.175, y: -2.025, radius: 0.075}}
  - {circle: {x: -2.025, y: -2.025, radius: 0.075}}
  - {circle: {x: 2.925, y: -2.025, radius: 0.075}}
  - {circle: {x: 3.075, y: -2.025, radius: 0.075}}
  - {circle: {x: 4.275, y: -2.025, radius: 0.075}}
  - {circle: {x: 4.425, y: -2.025, radius: 0.075}}
  - {circle: {x: -2.325, y: -1.875, radius: 0.075}}
  - {circle: {x: -2.175, y: -1.875, radius: 0.075}}
  - {circle: {x: -2.025, y: -1.875, radius: 0.075}}
  - {circle: {x: 2.775, y: -1.875, radius: 0.075}}
  - {circle: {x: 2.925, y: -1.875, radius: 0.075}}
  - {circle: {x: 3.075, y: -1.875, radius: 0.075}}
  - {circle: {x: 2.775, y: -1.725, radius: 0.075}}
  - {circle: {x: 2.925, y: -1.725, radius: 0.075}}
  - {circle: {x: 2.625, y: -1.575, radius: 0.075}}
  - {circle: {x: 2.025, y: -1.425, radius: 0.075}}
  - {circle: {x: 2.175, y: -1.425, radius: 0.075}}
  - {circle: {x: 2.325, y: -1.425, radius: 0.075}}
  - {circle: {x: 2.475, y: -1.425, radius: 0.075}}
  - {circle: {x: 2.025, y: -1.275, radius: 0.075}}
  - {circle: {x: 2.475, y: -1.275, radius: 0.075}}
  - {circle: {x: -0.825, y: -1.125, radius: 0.075}}
  - {circle: {x: -0.675, y: -1.125, radius: 0.075}}
  - {circle: {x: 2.025, y: -1.125, radius: 0.075}}
  - {circle: {x: 2.475, y: -1.125, radius: 0.075}}
  - {circle: {x: -0.975, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.825, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.675, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.025, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.175, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.325, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.475, y: -0.975, radius: 0.075}}
  - {circle: {x: 2.925, y: -0.975, radius: 0.075}}
  - {circle: {x: 3.075, y: -0.975, radius: 0.075}}
  - {circle: {x: -0.975, y: -0.825, radius: 0.075}}
  - {circle: {x: -0.825, y: -0.825, radius: 0.075}}
  - {circle: {x: -0.675, y: -0.825, radius: 0.075}}
  - {circle: {x: 3.075, y: -0.825, radius: 0.075}}
  - {circle: {x: -0.825, y: -0.675, radius: 0.075}}
  - {circle: {x: -1.125, y: -0.225, radius: 0.075}}
  - {circle: {x: 0.225, y: -0.225, radius: 0.075}}
  - {circle: {x: -1.425, y: -0.075, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.075, radius: 0.075}}
  - {circle: {x: 0.225, y: -0.075, radius: 0.075}}
  - {circle: {x: 0.375, y: -0.075, radius: 0.075}}
  - {circle: {x: -1.575, y: 0.075, radius: 0.075}}
  - {circle: {x: -1.425, y: 0.075, radius: 0.075}}
  - {circle: {x: 0.225, y: 0.075, radius: 0.075}}
  - {circle: {x: 0.375, y: 0.075, radius: 0.075}}
  - {circle: {x: 2.475, y: 0.075, radius: 0.075}}
  - {circle: {x: 2.625, y: 0.075, radius: 0.075}}
  - {circle: {x: 0.225, y: 0.225, radius: 0.075}}
  - {circle: {x: 0.375, y: 0.225, radius: 0.075}}
  - {circle: {x: 2.475, y: 0.225, radius: 0.075}}
  - {circle: {x: 2.625, y: 0.225, radius: 0.075}}
  - {circle: {x: -3.825, y: 0.375, radius: 0.075}}
  - {circle: {x: -3.675, y: 0.375, radius: 0.075}}
  - {circle: {x: -0.975, y: 0.375, radius: 0.075}}
  - {circle: {x: -0.825, y: 0.375, radius: 0.075}}
  - {circle: {x: -3.675, y: 0.525, radius: 0.075}}
  - {circle: {x: -3.525, y: 0.525, radius: 0.075}}
  - {circle: {x: -0.975, y: 0.525, radius: 0.075}}
  - {circle: {x: -0.825, y: 0.525, radius: 0.075}}
  - {circle: {x: -0.525, y: 0.525, radius: 0.075}}
  - {circle: {x: -3.675, y: 0.675, radius: 0.075}}
  - {circle: {x: -3.525, y: 0.675, radius: 0.075}}
  - {circle: {x: -3.375, y: 0.675, radius: 0.075}}
  - {circle: {x: -2.775, y: 0.675, radius: 0.075}}
  - {circle: {x: -0.825, y: 0.675, radius: 0.075}}
  - {circle: {x: -0.675, y: 0.675, radius: 0.075}}
  - {circle: {x: -0.525, y: 0.675, radius: 0.075}}
  - {circle: {x: -0.375, y: 0.675, radius: 0.075}}
  - {circle: {x: -0.225, y: 0.675, radius: 0.075}}
  - {circle: {x: 2.775, y: 0.675, radius: 0.075}}
  - {circle: {x: -3.675, y: 0.825, radius: 0.075}}
  - {circle: {x: -3.525, y: 0.825, radius: 0.075}}
  - {circle: {x: -0.825, y: 0.825, radius: 0.075}}
  - {circle: {x: -0.675, y: 0.825, radius: 0.075}}
  - {circle: {x: -0.525, y: 0.825, radius: 0.075}}
  - {circle: {x: -0.225, y: 0.825, radius: 0.075}}
  - {circle: {x: -0.075, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.625, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.775, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.925, y: 0.825, radius: 0.075}}
  - {circle: {x: 3.975, y: 0.825, radius: 0.075}}
  - {circle: {x: 4.125, y: 0.825, radius: 0.075}}
  - {circle: {x: -0.825, y: 0.975, radius: 0.075}}
  - {circle: {x: -0.675, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.625, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.775, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.925, y: 0.975, radius: 0.075}}
  - {circle: {x: 3.825, y: 0.975, radius: 0.075}}
  - {circle: {x: 3.975, y: 0.975, radius: 0.075}}
  - {circle: {x: 4.125, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.625, y: 1.125, radius: 0.075}}
  - {circle: {x: 2.775, y: 1.125, radius: 0.075}}
  - {circle: {x: 3.825, y: 1.125, radius: 0.075}}
  - {circle: {x: 3.975, y: 1.125, radius: 0.075}}
  - {circle: {x: 4.125, y: 1.125, radius: 0.075}}
  - {circle: {x: -2.025, y: 1.575, radius: 0.075}}
  - {circle: {x: -3.525, y: 1.725, radius: 0.075}}
  - {circle: {x: -3.375, y: 1.725, radius: 0.075}}
  - {circle: {x: -2.175, y: 1.725, radius: 0.075}}
  - {circle: {x: -2.025, y: 1.725, radius: 0.075}}
  - {circle: {x: -1.875, y: 1.725, radius: 0.075}}
  - {circle: {x: -0.975, y: 1.725, radius: 0.075}}
  - {circle: {x: -3.675, y: 1.875, radius: 0.075}}
  - {circle: {x: -3.525, y: 1.875, radius: 0.075}}
  - {circle: {x: -3.375, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.325, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.175, y: 1.875, radius: 0.075}}
  - {circle: {x: -1.875, y: 1.875, radius: 0.075}}
  - {circle: {x: -1.725, y: 1.875, radius: 0.075}}
  - {circle: {x: -1.125, y: 1.875, radius: 0.075}}
  - {circle: {x: -0.975, y: 1.875, radius: 0.075}}
  - {circle: {x: -0.825, y: 1.875, radius: 0.075}}
  - {circle: {x: 1.125, y: 1.875, radius: 0.075}}
  - {circle: {x: 1.275, y: 1.875, radius: 0.075}}
  - {circle: {x: 3.075, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.175, y: 2.025, radius: 0.075}}
  - {circle: {x: -2.025, y: 2.025, radius: 0.075}}
  - {circle: {x: -1.875, y: 2.025, radius: 0.075}}
  - {circle: {x: -0.975, y: 2.025, radius: 0.075}}
  - {circle: {x: -0.825, y: 2.025, radius: 0.075}}
  - {circle: {x: -0.675, y: 2.025, radius: 0.075}}
  - {circle: {x: 1.125, y: 2.025, radius: 0.075}}
  - {circle: {x: 2.925, y: 2.025, radius: 0.075}}
  - {circle: {x: 3.075, y: 2.025, radius: 0.075}}
  - {circle: {x: -3.741375, y: 0.680359, radius: 0.238639}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.114476, turn_rate_min: -1.218486, turn_rate_max: 1.218486, change_interval: 1, region: {x_min: -4.152011, y_min: -1.23713, x_max: -3.122443, y_max: 1.709092}}}
  - {box: {x: 4.006422, y: -0.355253, width: 0.695638, height: 0.08, yaw: -1.826714}, motion: {type: rotate, yaw_rate: -0.882842}}
  - {circle: {x: -0.553112, y: -0.721519, radius: 0.171703}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.254015, turn_rate_min: -1.152017, turn_rate_max: 1.152017, change_interval: 1, region: {x_min: -2.737684, y_min: -1.545732, x_max: -0.224644, y_max: 0.692399}}}
  - {circle: {x: 3.370164, y: 1.157732, radius: 0.2189}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.166892, turn_rate_min: -1.049796, turn_rate_max: 1.049796, change_interval: 1, region: {x_min: 2.170548, y_min: 0.132429, x_max: 3.63642, y_max: 2.037006}}}
  - {circle: {x: 2.846064, y: 1.671188, radius: 0.231555}, motion: {type: waypoints, points: [[3.576655, 1.609508], [3.832294, -0.368937], [3.129093, 0.138839]], speed: 0.158369, mode: loop, pause: 0.586967}}
  - {circle: {x: 1.550463, y: -1.072533, radius: 0.157325}, motion: {type: waypoints, points: [[1.405716, -0.603932], [2.436392, -0.657957]], speed: 0.262359, mode: loop, pause: 0.242798}}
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
