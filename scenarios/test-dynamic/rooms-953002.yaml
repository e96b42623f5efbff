name: rooms-953002
arena: {width: 8, height: 6}
start: {x: 1.670884, y: 0.159774, yaw: -3.076103}
goal: {x: -3.268742, y: -0.164186}
max_steps: 500
obstacles:
  - {box: {x: -0.363966, y: -1.203684, width: 0.1, height: 3.692632, yaw: 0}}
  - {box: {x: -0.363966, y: 2.146027, width: 0.1, height: 1.807946, yaw: 0}}
  - {circle: {x: 1.193489, y: 2.30065, radius: 0.181254}}
  - {polygon: {points: [[3.462983, -2.618613], [3.706788, -2.654333], [3.777311, -2.430551], [3.528897, -2.330063]]}}
  - {circle: {x: -2.949876, y: 1.944087, radius: 0.298153}}
  - {box: {x: -0.571531, y: -2.835582, width: 0.467013, height: 0.193742, yaw: 0.009695}}
  - {circle: {x: -3.051417, y: 1.521009, radius: 0.27844}}
  - {box: {x: 0.47733, y: -2.566098, width: 0.434775, height: 0.212417, yaw: -0.063048}}
  - {circle: {x: -2.975883, y: -1.366858, radius: 0.292475}}
  - {polygon: {points: [[0.36113, 2.714844], [0.212581, 2.865177], [0.083285, 2.594596]]}}
  - {circle: {x: 2.754397, y: 1.699329, radius: 0.122122}}
  - {circle: {x: -2.526741, y: 0.006666, radius: 0.130477}}
  - {circle: {x: 0.231213, y: 0.148218, radius: 0.141147}}
  - {box: {x: 3.210677, y: -2.876031, width: 0.298153, height: 0.121524, yaw: 3.140636}}
  - {box: {x: -1.781764, y: 0.427776, width: 0.386746, height: 0.264461, yaw: -0.765628}}
  - {circle: {x: -1.676566, y: 2.009191, radius: 0.140692}, motion: {type: waypoints, points: [[-1.709908, 2.231185], [-1.131483, 2.088177], [-1.036517, 1.618024]], speed: 0.189463, mode: ping_pong, pause: 0.899913}}
  - {box: {x: 0.118262, y: 1.618754, width: 1.151905, height: 0.08, yaw: -1.105101}, motion: {type: rotate, yaw_rate: -0.888119}}
  - {circle: {x: 0.618408, y: 2.014887, radius: 0.155148}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.432361, turn_rate_min: -0.449736, turn_rate_max: 0.449736, change_interval: 1, region: {x_min: 0.37121, y_min: 1.655298, x_max: 1.621154, y_max: 2.868891}}}
  - {circle: {x: -0.842207, y: 0.342889, radius: 0.116872}, motion: {type: linear, velocity: [-0.24341, 0.089204], region: {x_min: -1.328812, y_min: 0.057502, x_max: 0.440592, y_max: 2.405358}}}
  - {circle: {x: -0.754467, y: 0.015306, radius: 0.243372}, motion: {type: waypoints, points: [[-0.867443, 1.158479]], speed: 0.453042, mode: ping_pong, pause: 0.615118}}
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
