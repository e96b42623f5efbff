name: rooms-953006
arena: {width: 8, height: 6}
start: {x: 0.431562, y: 1.701034, yaw: -0.481418}
goal: {x: 2.363524, y: 0.691749}
max_steps: 587
obstacles:
  - {box: {x: -0.964762, y: -2.251405, width: 0.1, height: 1.59719, yaw: 0}}
  - {box: {x: -0.964762, y: 1.092055, width: 0.1, height: 3.91589, yaw: 0}}
  - {box: {x: 1.632797, y: -2.448062, width: 0.1, height: 1.203875, yaw: 0}}
  - {box: {x: 1.632797, y: 0.879796, width: 0.1, height: 4.340409, yaw: 0}}
  - {circle: {x: 2.240676, y: 2.342531, radius: 0.226216}}
  - {circle: {x: -0.646237, y: -1.486982, radius: 0.158454}}
  - {circle: {x: 3.527721, y: 0.510065, radius: 0.223468}}
  - {box: {x: 0.437961, y: -0.799532, width: 0.550338, height: 0.398419, yaw: -1.341867}}
  - {box: {x: 3.561474, y: -0.860925, width: 0.274734, height: 0.270229, yaw: 0.201048}}
  - {circle: {x: 0.9393, y: -0.695239, radius: 0.256784}}
  - {box: {x: -3.888183, y: 2.003295, width: 0.311901, height: 0.260894, yaw: -1.494288}}
  - {polygon: {points: [[3.017994, 0.630707], [3.363115, 0.470185], [3.179775, 0.778985]]}}
  - {box: {x: 0.951464, y: -1.734521, width: 0.30111, height: 0.158162, yaw: -1.225881}}
  - {box: {x: 1.403663, y: -0.508892, width: 0.293127, height: 0.220861, yaw: 3.097696}}
  - {box: {x: -3.793366, y: -0.47582, width: 0.394837, height: 0.171962, yaw: 1.31494}}
  - {box: {x: -3.133076, y: 0.727615, width: 0.560683, height: 0.322015, yaw: 0.388303}}
  - {box: {x: 0.329944, y: -0.778849, width: 0.201624, height: 0.184661, yaw: -2.025584}}
  - {box: {x: -1.011901, y: -1.732758, width: 0.381731, height: 0.141824, yaw: -2.89861}}
  - {circle: {x: -2.742082, y: -1.190928, radius: 0.130108}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.407594, turn_rate_min: -0.351343, turn_rate_max: 0.351343, change_interval: 1, region: {x_min: -3.451007, y_min: -2.436188, x_max: -2.238343, y_max: 0.132996}}}
  - {circle: {x: 1.559256, y: -2.118577, radius: 0.102836}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.38697, turn_rate_min: -0.643817, turn_rate_max: 0.643817, change_interval: 1, region: {x_min: 1.366057, y_min: -2.930397, x_max: 2.681439, y_max: -1.432009}}}
  - {box: {x: -2.616096, y: -2.493488, width: 0.806289, height: 0.08, yaw: -0.874307}, motion: {type: rotate, yaw_rate: 0.610252}}
  - {circle: {x: -1.767008, y: 2.355193, radius: 0.19267}, motion: {type: waypoints, points: [[-2.139891, 1.754705], [-1.718586, 1.683501], [-2.552015, 1.347737]], speed: 0.33, mode: loop, pause: 0.707384}}
  - {circle: {x: -2.769298, y: 1.96604, radius: 0.150081}, motion: {type: linear, velocity: [0.16663, -0.092751], region: {x_min: -3.363499, y_min: 1.466556, x_max: -1.324365, y_max: 2.710155}}}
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
