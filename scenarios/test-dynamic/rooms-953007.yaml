name: rooms-953007
arena: {width: 8, height: 6}
start: {x: 0.196019, y: 0.888688, yaw: -1.786821}
goal: {x: -0.344622, y: -1.574938}
max_steps: 500
obstacles:
  - {box: {x: -3.573726, y: -0.019878, width: 0.952549, height: 0.1, yaw: 0}}
  - {box: {x: -1.75706, y: -0.019878, width: 1.133036, height: 0.1, yaw: 0}}
  - {box: {x: -1.240542, y: -2.921601, width: 0.1, height: 0.256799, yaw: 0}}
  - {box: {x: -1.240542, y: -0.944239, width: 0.1, height: 1.948722, yaw: 0}}
  - {box: {x: -1.240542, y: 0.186124, width: 0.1, height: 0.512005, yaw: 0}}
  - {box: {x: -1.240542, y: 2.081359, width: 0.1, height: 1.937282, yaw: 0}}
  - {box: {x: 1.012359, y: -2.737351, width: 0.1, height: 0.625299, yaw: 0}}
  - {box: {x: 1.012359, y: -0.800739, width: 0.1, height: 1.661723, yaw: 0}}
  - {box: {x: -0.872101, y: -0.019878, width: 0.836881, height: 0.1, yaw: 0}}
  - {box: {x: 0.664972, y: -0.019878, width: 0.794775, height: 0.1, yaw: 0}}
  - {box: {x: 1.012359, y: 0.415978, width: 0.1, height: 0.971713, yaw: 0}}
  - {box: {x: 1.012359, y: 2.361932, width: 0.1, height: 1.376135, yaw: 0}}
  - {box: {x: 2.50618, y: -0.019878, width: 3.087641, height: 0.1, yaw: 0}}
  - {polygon: {points: [[3.796236, 0.109177], [3.588363, -0.150103], [4.03593, -0.30515]]}}
  - {box: {x: -0.669081, y: -0.359148, width: 0.463167, height: 0.400166, yaw: -0.43386}}
  - {polygon: {points: [[3.027834, -2.785281], [3.174717, -2.88815], [3.238579, -2.82709], [3.135278, -2.675647]]}}
  - {circle: {x: -0.027756, y: 1.99404, radius: 0.274454}}
  - {circle: {x: -0.040735, y: -0.517797, radius: 0.252713}}
  - {polygon: {points: [[3.237933, 1.477419], [3.279314, 1.553278], [3.172641, 1.671399], [3.064677, 1.543326]]}}
  - {box: {x: -3.193068, y: 2.283718, width: 0.544109, height: 0.520166, yaw: -1.536482}}
  - {box: {x: 0.30984, y: 2.259385, width: 0.468813, height: 0.437409, yaw: 2.604296}}
  - {circle: {x: -3.766371, y: -1.148127, radius: 0.221738}}
  - {box: {x: -0.72687, y: 0.157187, width: 0.262724, height: 0.251328, yaw: -2.501699}}
  - {box: {x: -1.590902, y: 2.313735, width: 0.602627, height: 0.08, yaw: 2.42589}, motion: {type: rotate, yaw_rate: 0.540296}}
  - {circle: {x: 2.130706, y: 1.302836, radius: 0.203359}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.118427, turn_rate_min: -0.556075, turn_rate_max: 0.556075, change_interval: 1, region: {x_min: 1.303015, y_min: -0.454444, x_max: 2.927095, y_max: 1.601842}}}
  - {circle: {x: -2.237627, y: 0.783062, radius: 0.143534}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.146046, turn_rate_min: -0.953072, turn_rate_max: 0.953072, change_interval: 1, region: {x_min: -3.209944, y_min: -0.733267, x_max: -1.268007, y_max: 1.662934}}}
  - {box: {x: -3.276058, y: -0.037015, width: 0.699205, height: 0.08, yaw: 3.096609}, motion: {type: rotate, yaw_rate: 0.31045}}
  - {circle: {x: 2.287253, y: -1.521252, radius: 0.200841}, motion: {type: waypoints, points: [[3.025496, -1.204026]], speed: 0.223097, mode: loop, pause: 0.030818}}
  - {box: {x: 3.326886, y: 1.111059, width: 0.996327, height: 0.08, yaw: -0.324838}, motion: {type: rotate, yaw_rate: -0.532498}}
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
