name: rooms-903016
arena: {width: 8, height: 6}
start: {x: 2.771285, y: 1.827565, yaw: -3.106359}
goal: {x: -2.12769, y: 1.654883}
max_steps: 589
obstacles:
  - {box: {x: -1.376878, y: -1.86392, width: 0.1, height: 2.37216, yaw: 0}}
  - {box: {x: -1.376878, y: 1.48271, width: 0.1, height: 3.13458, yaw: 0}}
  - {box: {x: 1.597165, y: -0.988779, width: 0.1, height: 4.122443, yaw: 0}}
  - {box: {x: 1.597165, y: 2.451611, width: 0.1, height: 1.196777, yaw: 0}}
  - {box: {x: -2.18504, y: -2.587003, width: 0.203017, height: 0.152888, yaw: 1.83181}}
  - {box: {x: -1.163067, y: 2.58487, width: 0.52679, height: 0.518688, yaw: 2.525505}}
  - {circle: {x: 2.736241, y: -1.993365, radius: 0.247896}}
  - {circle: {x: 1.392359, y: 1.893456, radius: 0.293367}}
  - {circle: {x: 1.177904, y: 0.236956, radius: 0.228499}}
  - {polygon: {points: [[0.72115, -1.997498], [0.904619, -1.778206], [0.535319, -1.710074]]}}
  - {circle: {x: 3.233078, y: 2.594779, radius: 0.204036}}
  - {polygon: {points: [[-3.155422, 2.411341], [-3.14633, 2.151566], [-2.805158, 2.105416], [-2.797999, 2.465193]]}}
  - {circle: {x: -2.55291, y: 0.267443, radius: 0.107519}}
  - {circle: {x: 1.795367, y: 2.166911, radius: 0.123015}}
  - {circle: {x: -2.739429, y: -0.485549, radius: 0.206339}}
  - {polygon: {points: [[-0.351401, 1.084258], [-0.223159, 0.887042], [-0.103659, 0.894045], [0.004613, 1.08525], [-0.046294, 1.186932], [-0.23301, 1.229307]]}}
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
