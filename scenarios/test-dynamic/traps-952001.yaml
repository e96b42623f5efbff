name: traps-952001
arena: {width: 8, height: 5}
start: {x: -3.000814, y: -0.49093, yaw: 0.334799}
goal: {x: 3.390715, y: 1.732658}
max_steps: 599
obstacles:
  - {box: {x: 0.228507, y: 1.214004, width: 0.844217, height: 0.1, yaw: 1.34403}}
  - {box: {x: -0.684012, y: 0.991355, width: 0.1, height: 1.678199, yaw: 1.34403}}
  - {box: {x: 0.950622, y: 0.299517, width: 1.217799, height: 0.1, yaw: -0.488917}}
  - {box: {x: 0.410119, y: -0.716469, width: 1.217799, height: 0.1, yaw: -0.488917}}
  - {box: {x: 1.262075, y: -0.517941, width: 0.1, height: 1.250813, yaw: -0.488917}}
  - {box: {x: 0.07421, y: -0.210159, width: 1.694775, height: 0.1, yaw: 0.676668}}
  - {box: {x: 0.422224, y: -0.643462, width: 1.694775, height: 0.1, yaw: 0.676668}}
  - {box: {x: 0.947877, y: 0.135133, width: 0.1, height: 0.655756, yaw: 0.676668}}
  - {circle: {x: 0.58028, y: 0.404493, radius: 0.235047}}
  - {box: {x: -1.532576, y: -2.409555, width: 0.639766, height: 0.267679, yaw: -1.702563}}
  - {circle: {x: -2.700363, y: 1.420661, radius: 0.15134}}
  - {polygon: {points: [[-3.271872, 1.258518], [-3.411735, 1.219744], [-3.459659, 1.134448], [-3.424963, 1.000356], [-3.219125, 0.969175], [-3.159727, 1.168953]]}}
  - {circle: {x: 1.036947, y: 1.847445, radius: 0.204665}}
  - {circle: {x: -1.576917, y: 0.629422, radius: 0.308309}}
  - {circle: {x: -2.127682, y: 0.125172, radius: 0.320165}}
  - {circle: {x: -0.041017, y: 1.875609, radius: 0.20751}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.385121, turn_rate_min: -0.54038, turn_rate_max: 0.54038, change_interval: 1, region: {x_min: -1.132115, y_min: -0.635502, x_max: 1.068099, y_max: 2.110514}}}
  - {circle: {x: 0.798768, y: 0.652388, radius: 0.199253}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.116099, turn_rate_min: -0.540884, turn_rate_max: 0.540884, change_interval: 1, region: {x_min: -0.26296, y_min: -1.022238, x_max: 1.794697, y_max: 1.764196}}}
  - {circle: {x: -1.758331, y: 2.161208, radius: 0.105253}, motion: {type: waypoints, points: [[-0.971953, 1.055799]], speed: 0.176197, mode: loop, pause: 0.061982}}
  - {circle: {x: -0.037525, y: 1.854314, radius: 0.222525}, motion: {type: linear, velocity: [0.236281, 0.321615], region: {x_min: -0.720164, y_min: 0.451421, x_max: 1.092986, y_max: 2.316565}}}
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
