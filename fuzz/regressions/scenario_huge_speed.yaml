name: traps-902000
arena: {width: 8, height: 5}
start: {x: -3.445517, y: 0.389787, yaw: 0.106229}
goal: {x: 3.243459, y: 1.103032}
max_steps: 596
obstacles:
  - {box: {x: 0.777499, y: 1.981886, width: 2.498244, height: 0.1, yaw: -0.376266}}
  - {box: {x: 0.559922, y: 1.431183, width: 2.498244, height: 0.1, yaw: -0.376266}}
  - {box: {x: 1.87695, y: 1.229172, width: 0.1, height: 0.692127, yaw: -0.376266}}
  - {polygon: {points: [[-1.73284, -2.26339415], [-3.743035, 1.499413], [-3.870062, 1.784537], [-4.031081, 1.511027], [-4.188117, 1.287012], [-3.835682, 1.272009]]}}
robot:
  radius: 0.105
  omega_min: -2
  omega_max: 2
  v_min: 0
  v_max: 099999999999999999999999999999999999999999999999.34000000000000002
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
