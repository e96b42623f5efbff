name: traps-902009
arena: {width: 8, height: 5}
start: {x: -3.004628, y: 0.793871, yaw: 0.030322}
goal: {x: 2.988313, y: 0.975643}
max_steps: 531
obstacles:
  - {box: {x: -0.45531, y: 2.511886, width: 1.765212, height: 0.1, yaw: 0.155732}}
  - {box: {x: -0.286712, y: 1.438034, width: 1.765212, height: 0.1, yaw: 0.155732}}
  - {box: {x: 0.550309, y: 2.11961, width: 0.1, height: 1.187007, yaw: 0.155732}}
  - {box: {x: -0.062454, y: 1.850751, width: 1.361321, height: 0.1, yaw: 0.303029}}
  - {box: {x: 0.20322, y: 1.001023, width: 1.361321, height: 0.1, yaw: 0.303029}}
  - {box: {x: 0.767752, y: 1.643925, width: 0.1, height: 0.990292, yaw: 0.303029}}
  - {box: {x: -2.963228, y: -0.30669, width: 0.557565, height: 0.321116, yaw: 2.607606}}
  - {box: {x: -2.620358, y: -0.243215, width: 0.355409, height: 0.146707, yaw: 0.134184}}
  - {circle: {x: -3.134168, y: -2.301738, radius: 0.259787}}
  - {box: {x: 2.58313, y: -2.240321, width: 0.681444, height: 0.595475, yaw: 2.501583}}
  - {polygon: {points: [[1.408753, -1.66781], [1.525024, -1.502881], [1.708895, -1.492716], [1.563553, -1.354759], [1.42113, -1.196344], [1.383304, -1.368161], [1.249167, -1.527366]]}}
  - {box: {x: 3.235319, y: -0.972126, width: 0.52514, height: 0.426234, yaw: -0.069597}}
  - {circle: {x: -2.905471, y: 2.473022, radius: 0.261239}}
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
