name: traps-952010
arena: {width: 8, height: 5}
start: {x: -2.862534, y: 1.47755, yaw: -0.015178}
goal: {x: 3.35992, y: 1.383101}
max_steps: 621
obstacles:
  - {box: {x: 0.937534, y: 1.263572, width: 1.230363, height: 0.1, yaw: 0.004171}}
  - {box: {x: 0.319132, y: 2.034435, width: 0.1, height: 1.546871, yaw: 0.004171}}
  - {box: {x: -0.794506, y: 1.959861, width: 1.707396, height: 0.1, yaw: 0.74723}}
  - {box: {x: -0.314619, y: 1.441869, width: 1.707396, height: 0.1, yaw: 0.74723}}
  - {box: {x: 0.108367, y: 2.315027, width: 0.1, height: 0.806122, yaw: 0.74723}}
  - {box: {x: -0.788427, y: 0.585554, width: 0.548263, height: 0.212872, yaw: -3.063437}}
  - {box: {x: -2.629854, y: -1.855811, width: 0.574588, height: 0.265791, yaw: -0.962098}}
  - {box: {x: -2.713982, y: 0.451759, width: 0.678506, height: 0.675119, yaw: 3.06172}}
  - {box: {x: 2.80493, y: -0.288735, width: 0.381608, height: 0.157044, yaw: 1.087552}}
  - {polygon: {points: [[0.624884, -0.1192], [0.463662, -0.060403], [0.285387, 0.065993], [0.241634, -0.144145], [0.140724, -0.281076], [0.350311, -0.27282], [0.529253, -0.379368]]}}
  - {polygon: {points: [[-1.436165, 0.388829], [-1.246096, 0.241485], [-1.115397, 0.375774], [-1.256476, 0.560873]]}}
  - {polygon: {points: [[1.930972, 1.549933], [1.64701, 1.624451], [1.354855, 1.750075], [1.476842, 1.435134], [1.735269, 1.186677]]}}
  - {circle: {x: -3.543045, y: 1.500233, radius: 0.130531}}
  - {circle: {x: 0.16347, y: -1.380883, radius: 0.138953}}
  - {circle: {x: -0.777961, y: 0.1764, radius: 0.174821}}
  - {box: {x: 2.014501, y: 0.034962, width: 0.666067, height: 0.08, yaw: -0.760209}, motion: {type: rotate, yaw_rate: 0.625842}}
  - {circle: {x: 1.744279, y: -1.160196, radius: 0.218824}, motion: {type: linear, velocity: [0.238868, -0.084097], region: {x_min: 1.067844, y_min: -1.535109, x_max: 2.600844, y_max: 0.516464}}}
  - {circle: {x: 1.983848, y: -1.337369, radius: 0.154743}, motion: {type: waypoints, points: [[2.33162, -1.627155]], speed: 0.410444, mode: ping_pong, pause: 0.824531}}
  - {circle: {x: 1.496294, y: -2.126317, radius: 0.155396}, motion: {type: waypoints, points: [[0.924301, -1.86152]], speed: 0.328461, mode: loop, pause: 0.752077}}
  - {circle: {x: 3.014689, y: -1.229215, radius: 0.228154}, motion: {type: linear, velocity: [0.074638, -0.396919], region: {x_min: 1.792254, y_min: -2.207665, x_max: 3.651287, y_max: -0.027959}}}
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
