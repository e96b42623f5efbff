name: mixed-904019
arena: {width: 8, height: 5}
start: {x: -3.240876, y: 0.626567, yaw: 0.17966}
goal: {x: 3.084839, y: 1.77543}
max_steps: 589
obstacles:
  - {box: {x: 0.006125, y: 2.273143, width: 1.53776, height: 0.1, yaw: 0.610524}}
  - {box: {x: 0.581238, y: 1.451199, width: 1.53776, height: 0.1, yaw: 0.610524}}
  - {box: {x: 0.964629, y: 2.331632, width: 0.1, height: 1.103168, yaw: 0.610524}}
  - {box: {x: -1.398733, y: 1.599601, width: 1.619097, height: 0.1, yaw: 0.385591}}
  - {box: {x: -1.125343, y: 0.926079, width: 1.619097, height: 0.1, yaw: 0.385591}}
  - {box: {x: -0.465601, y: 1.586122, width: 0.1, height: 0.826893, yaw: 0.385591}}
  - {circle: {x: 1.804037, y: 1.579433, radius: 0.257377}}
  - {box: {x: -1.844237, y: 1.129383, width: 0.520897, height: 0.36397, yaw: -2.069082}}
  - {polygon: {points: [[3.464507, 0.697779], [3.804807, 0.852719], [3.328635, 1.094879]]}}
  - {circle: {x: -1.407816, y: 2.11172, radius: 0.191206}}
  - {circle: {x: -2.042456, y: 0.529566, radius: 0.255847}}
  - {box: {x: 1.857688, y: -2.295754, width: 0.285171, height: 0.219427, yaw: -1.089622}}
  - {circle: {x: 0.061286, y: -1.128017, radius: 0.137266}}
  - {circle: {x: -2.195534, y: 1.025025, radius: 0.238197}}
  - {polygon: {points: [[1.80454, -0.200342], [2.074241, 0.251111], [1.502172, 0.175872]]}}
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
