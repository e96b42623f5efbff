name: rooms-903026
arena: {width: 8, height: 6}
start: {x: 2.720154, y: -1.477515, yaw: 2.274051}
goal: {x: -0.313904, y: 2.100945}
max_steps: 510
obstacles:
  - {box: {x: 1.728398, y: -0.616338, width: 0.1, height: 4.867324, yaw: 0}}
  - {box: {x: 1.728398, y: 2.865317, width: 0.1, height: 0.369366, yaw: 0}}
  - {box: {x: -0.953849, y: -0.945366, width: 0.1, height: 4.209268, yaw: 0}}
  - {box: {x: -0.953849, y: 2.44295, width: 0.1, height: 1.2141, yaw: 0}}
  - {box: {x: -2.955286, y: -0.561385, width: 0.387009, height: 0.385695, yaw: 1.723252}}
  - {circle: {x: -1.262799, y: 1.533773, radius: 0.247318}}
  - {circle: {x: -1.658367, y: -0.730491, radius: 0.13856}}
  - {box: {x: 2.157688, y: 1.383716, width: 0.276987, height: 0.095834, yaw: 0.658318}}
  - {box: {x: -2.832132, y: -1.281206, width: 0.346629, height: 0.203126, yaw: 0.32748}}
  - {circle: {x: 2.375102, y: -0.404092, radius: 0.292301}}
  - {circle: {x: 0.541401, y: -0.624319, radius: 0.254345}}
  - {circle: {x: -3.741497, y: -0.933899, radius: 0.23835}}
  - {box: {x: -2.735446, y: -0.106253, width: 0.241214, height: 0.188664, yaw: 1.758168}}
  - {circle: {x: 1.933431, y: -0.525118, radius: 0.127075}}
  - {box: {x: 1.276076, y: 1.172261, width: 0.231008, height: 0.169539, yaw: -0.158509}}
  - {polygon: {points: [[1.693098, 0.535449], [1.454242, 0.270926], [1.777052, 0.024609], [1.965434, 0.34135]]}}
  - {box: {x: 2.658477, y: 0.754326, width: 0.36218, height: 0.282351, yaw: 1.336597}}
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
