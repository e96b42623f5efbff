name: traps-952009
arena: {width: 8, height: 5}
start: {x: -3.233002, y: -1.196061, yaw: 0.428816}
goal: {x: 3.213993, y: 1.751436}
max_steps: 643
obstacles:
  - {box: {x: -1.062879, y: 0.51396, width: 1.584051, height: 0.1, yaw: -0.254151}}
  - {box: {x: -1.259572, y: -0.243225, width: 1.584051, height: 0.1, yaw: -0.254151}}
  - {box: {x: -0.346249, y: -0.076338, width: 0.1, height: 0.882315, yaw: -0.254151}}
  - {box: {x: 0.176951, y: 1.387909, width: 2.12808, height: 0.1, yaw: -0.184726}}
  - {box: {x: 0.069658, y: 0.81371, width: 2.12808, height: 0.1, yaw: -0.184726}}
  - {box: {x: 1.218391, y: 0.896186, width: 0.1, height: 0.684138, yaw: -0.184726}}
  - {circle: {x: 2.039374, y: 0.938194, radius: 0.217988}}
  - {circle: {x: 0.681058, y: -1.643043, radius: 0.307027}}
  - {circle: {x: -1.61058, y: -2.49178, radius: 0.274199}}
  - {box: {x: 2.817648, y: -0.572627, width: 0.521538, height: 0.384442, yaw: -0.573906}}
  - {box: {x: 0.702199, y: 1.01428, width: 0.628122, height: 0.262197, yaw: -0.054229}}
  - {box: {x: -2.089471, y: 0.046566, width: 0.323893, height: 0.240175, yaw: 2.600338}}
  - {box: {x: -1.694491, y: -0.163921, width: 0.494624, height: 0.223263, yaw: -1.227697}}
  - {circle: {x: -2.08328, y: -0.680811, radius: 0.198421}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.149359, turn_rate_min: -1.107512, turn_rate_max: 1.107512, change_interval: 1, region: {x_min: -2.545686, y_min: -1.005708, x_max: -1.26753, y_max: 0.790248}}}
  - {circle: {x: 3.266721, y: -0.545692, radius: 0.192163}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.327498, turn_rate_min: -1.11551, turn_rate_max: 1.11551, change_interval: 1, region: {x_min: 2.464634, y_min: -2.112305, x_max: 3.997175, y_max: -0.24938}}}
  - {circle: {x: 1.557105, y: 0.591518, radius: 0.224059}, motion: {type: waypoints, points: [[2.34642, 1.382877], [1.473999, 1.818185], [0.637356, -0.078934]], speed: 0.172867, mode: loop, pause: 0.71509}}
  - {circle: {x: -2.556191, y: 1.718575, radius: 0.138783}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.440444, turn_rate_min: -1.492064, turn_rate_max: 1.492064, change_interval: 1, region: {x_min: -3.546151, y_min: 0.331029, x_max: -0.888442, y_max: 1.896967}}}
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
