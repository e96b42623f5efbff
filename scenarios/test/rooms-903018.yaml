name: rooms-903018
arena: {width: 8, height: 6}
start: {x: -1.001272, y: 1.986872, yaw: -1.993301}
goal: {x: -2.871195, y: -2.172398}
max_steps: 567
obstacles:
  - {box: {x: -1.727898, y: -2.169186, width: 0.1, height: 1.761629, yaw: 0}}
  - {box: {x: -1.727898, y: -0.309745, width: 0.1, height: 0.569779, yaw: 0}}
  - {box: {x: 1.253743, y: 0.823681, width: 0.1, height: 1.897072, yaw: 0}}
  - {box: {x: 1.253743, y: 2.699702, width: 0.1, height: 0.700595, yaw: 0}}
  - {box: {x: -0.76306, y: -0.074855, width: 2.029676, height: 0.1, yaw: 0}}
  - {box: {x: 1.169949, y: -0.074855, width: 0.267589, height: 0.1, yaw: 0}}
  - {box: {x: 1.479111, y: -0.074855, width: 0.550735, height: 0.1, yaw: 0}}
  - {box: {x: 3.328534, y: -0.074855, width: 1.442932, height: 0.1, yaw: 0}}
  - {box: {x: -1.727898, y: 0.308245, width: 0.1, height: 0.8662, yaw: 0}}
  - {box: {x: -1.727898, y: 2.185561, width: 0.1, height: 1.728877, yaw: 0}}
  - {box: {x: 1.253743, y: -2.245716, width: 0.1, height: 1.608568, yaw: 0}}
  - {box: {x: 1.253743, y: -0.379926, width: 0.1, height: 0.710142, yaw: 0}}
  - {box: {x: -2.863949, y: -0.074855, width: 2.372102, height: 0.1, yaw: 0}}
  - {box: {x: 0.838992, y: 0.762812, width: 0.291563, height: 0.119071, yaw: -1.599481}}
  - {circle: {x: 3.515413, y: -1.563219, radius: 0.249855}}
  - {circle: {x: -3.353313, y: -1.367737, radius: 0.298193}}
  - {polygon: {points: [[4.005516, -1.575362], [3.86216, -1.196919], [3.668813, -1.503747]]}}
  - {circle: {x: -1.087109, y: -1.417176, radius: 0.251344}}
  - {circle: {x: -0.553025, y: -2.622813, radius: 0.183103}}
  - {circle: {x: -0.123357, y: 0.181617, radius: 0.166595}}
  - {circle: {x: -3.147732, y: 0.97747, radius: 0.246685}}
  - {circle: {x: 2.293113, y: 0.474332, radius: 0.192967}}
  - {circle: {x: -3.863351, y: -0.313534, radius: 0.200028}}
  - {polygon: {points: [[2.35756, -2.846664], [2.521615, -2.780562], [2.591568, -2.61913], [2.506968, -2.43501], [2.21973, -2.428642], [2.155036, -2.725016]]}}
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
