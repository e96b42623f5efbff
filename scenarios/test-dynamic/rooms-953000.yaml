name: rooms-953000
arena: {width: 8, height: 6}
start: {x: 0.629447, y: 2.038547, yaw: -3.069478}
goal: {x: -2.617552, y: 1.803984}
max_steps: 796
obstacles:
  - {box: {x: 1.314696, y: -0.958067, width: 0.1, height: 4.183867, yaw: 0}}
  - {box: {x: 1.314696, y: 2.491853, width: 0.1, height: 1.116295, yaw: 0}}
  - {box: {x: -1.086702, y: -2.880218, width: 0.1, height: 0.339564, yaw: 0}}
  - {box: {x: -1.086702, y: 0.499799, width: 0.1, height: 5.100401, yaw: 0}}
  - {box: {x: -0.554633, y: -0.178454, width: 0.488098, height: 0.458714, yaw: -1.764855}}
  - {circle: {x: -2.931426, y: -1.204355, radius: 0.23061}}
  - {circle: {x: 0.748905, y: 2.78278, radius: 0.162422}}
  - {circle: {x: 1.825525, y: -0.635407, radius: 0.133619}}
  - {circle: {x: 2.728268, y: 0.446723, radius: 0.23887}}
  - {circle: {x: 1.045414, y: 0.255958, radius: 0.261839}}
  - {circle: {x: 0.240432, y: 1.158271, radius: 0.19514}}
  - {box: {x: -3.862218, y: -1.92351, width: 0.512371, height: 0.233011, yaw: -2.892651}}
  - {polygon: {points: [[3.451851, 0.970551], [3.749219, 1.135846], [3.486274, 1.32597]]}}
  - {box: {x: -0.82155, y: -1.513046, width: 0.575122, height: 0.280773, yaw: -0.699473}}
  - {polygon: {points: [[1.216545, 2.542429], [1.158488, 2.468331], [1.217317, 2.327169], [1.299985, 2.313698], [1.400577, 2.441353], [1.296297, 2.556965]]}}
  - {circle: {x: 2.09402, y: -1.128144, radius: 0.170855}}
  - {circle: {x: -2.531309, y: -1.248933, radius: 0.140004}, motion: {type: linear, velocity: [0.002369, 0.318003], region: {x_min: -3.487975, y_min: -1.983815, x_max: -1.843621, y_max: -0.634918}}}
  - {circle: {x: 1.434173, y: -1.784272, radius: 0.105818}, motion: {type: linear, velocity: [-0.021244, 0.1078], region: {x_min: -0.031056, y_min: -2.714329, x_max: 2.759377, y_max: -1.616784}}}
  - {circle: {x: -1.686463, y: -0.119763, radius: 0.166107}, motion: {type: waypoints, points: [[-1.502682, -0.982391]], speed: 0.461667, mode: ping_pong, pause: 0.088428}}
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
