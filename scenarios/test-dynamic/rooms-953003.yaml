name: rooms-953003
arena: {width: 8, height: 6}
start: {x: -1.78648, y: 1.316855, yaw: -0.528015}
goal: {x: 3.350144, y: -1.679101}
max_steps: 578
obstacles:
  - {box: {x: -1.071339, y: -2.028987, width: 0.1, height: 2.042025, yaw: 0}}
  - {box: {x: -1.071339, y: 1.461198, width: 0.1, height: 3.177604, yaw: 0}}
  - {box: {x: 1.63786, y: -1.867904, width: 0.1, height: 2.364193, yaw: 0}}
  - {box: {x: 1.63786, y: 1.493768, width: 0.1, height: 3.112463, yaw: 0}}
  - {box: {x: 3.906657, y: -0.722986, width: 0.505652, height: 0.350866, yaw: -1.873292}}
  - {circle: {x: 0.42921, y: -0.76808, radius: 0.13105}}
  - {polygon: {points: [[-0.839773, 2.372056], [-0.693635, 2.580269], [-0.915351, 2.673376], [-0.999285, 2.493646]]}}
  - {polygon: {points: [[-2.098341, -0.085939], [-2.163794, 0.077768], [-2.494474, 0.079987], [-2.561314, -0.064394], [-2.513351, -0.22598], [-2.16491, -0.246334]]}}
  - {box: {x: -0.553104, y: 0.260579, width: 0.367921, height: 0.264853, yaw: -0.311502}}
  - {polygon: {points: [[0.19102, 2.677751], [0.393265, 2.62512], [0.574379, 2.765606], [0.318458, 3.115741], [0.105419, 2.917997]]}}
  - {box: {x: 2.099764, y: 0.147233, width: 0.210593, height: 0.067687, yaw: 2.451581}}
  - {circle: {x: -3.616798, y: 2.57806, radius: 0.198566}}
  - {circle: {x: 2.477638, y: -0.783803, radius: 0.112599}}
  - {box: {x: -1.167322, y: -1.846621, width: 0.387828, height: 0.385419, yaw: -2.768814}}
  - {circle: {x: 0.556232, y: 1.545974, radius: 0.154893}}
  - {polygon: {points: [[-0.187211, -0.748496], [-0.044041, -0.731481], [-0.002191, -0.641839], [-0.138695, -0.512634], [-0.246556, -0.596861]]}}
  - {box: {x: -3.589055, y: -0.998896, width: 0.453096, height: 0.343243, yaw: -0.101254}}
  - {circle: {x: 2.899064, y: -2.401873, radius: 0.240909}}
  - {box: {x: 1.046883, y: 1.051708, width: 0.200263, height: 0.173938, yaw: 1.776097}}
  - {circle: {x: -0.326603, y: -2.438306, radius: 0.153078}, motion: {type: linear, velocity: [-0.227254, -0.000178], region: {x_min: -1.546834, y_min: -2.628291, x_max: 1.052173, y_max: -0.650575}}}
  - {circle: {x: 2.474461, y: -0.907608, radius: 0.184507}, motion: {type: waypoints, points: [[2.298145, 0.062894], [1.060102, 0.888649]], speed: 0.160729, mode: loop, pause: 0.948793}}
  - {circle: {x: -2.780985, y: -1.91065, radius: 0.121493}, motion: {type: waypoints, points: [[-3.453985, -1.011433]], speed: 0.326234, mode: loop, pause: 0.096873}}
  - {circle: {x: 2.13517, y: -0.801785, radius: 0.116078}, motion: {type: waypoints, points: [[2.144906, 0.316037]], speed: 0.260449, mode: ping_pong, pause: 0.260481}}
  - {circle: {x: 1.222946, y: -0.537401, radius: 0.22741}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.346466, turn_rate_min: -1.167305, turn_rate_max: 1.167305, change_interval: 1, region: {x_min: 0.944473, y_min: -1.244505, x_max: 2.215561, y_max: 0.168041}}}
  - {circle: {x: 3.541146, y: -0.433686, radius: 0.179125}, motion: {type: waypoints, points: [[3.640042, -0.241953], [2.89139, 0.487992]], speed: 0.195732, mode: loop, pause: 0.939638}}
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
