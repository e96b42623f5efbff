name: rooms-953005
arena: {width: 8, height: 6}
start: {x: 3.326641, y: -1.085909, yaw: 2.425361}
goal: {x: 0.410887, y: 1.452028}
max_steps: 500
obstacles:
  - {box: {x: -3.768059, y: -0.439036, width: 0.563883, height: 0.1, yaw: 0}}
  - {box: {x: -2.219503, y: -0.439036, width: 1.0902, height: 0.1, yaw: 0}}
  - {box: {x: -1.724403, y: 0.4261, width: 0.1, height: 1.830272, yaw: 0}}
  - {box: {x: -1.724403, y: 2.56093, width: 0.1, height: 0.97814, yaw: 0}}
  - {box: {x: -1.580701, y: -0.439036, width: 0.387403, height: 0.1, yaw: 0}}
  - {box: {x: 0.2764, y: -0.439036, width: 1.709476, height: 0.1, yaw: 0}}
  - {box: {x: 1.081138, y: 0.567172, width: 0.1, height: 2.112416, yaw: 0}}
  - {box: {x: 1.081138, y: 2.654609, width: 0.1, height: 0.790782, yaw: 0}}
  - {box: {x: 1.708744, y: -0.439036, width: 1.355211, height: 0.1, yaw: 0}}
  - {box: {x: 3.58713, y: -0.439036, width: 0.925741, height: 0.1, yaw: 0}}
  - {box: {x: -1.724403, y: -1.719518, width: 0.1, height: 2.660964, yaw: 0}}
  - {box: {x: 1.081138, y: -1.719518, width: 0.1, height: 2.660964, yaw: 0}}
  - {box: {x: 2.329681, y: 0.25803, width: 0.428441, height: 0.242666, yaw: 2.899762}}
  - {circle: {x: 2.650232, y: 0.118676, radius: 0.133961}}
  - {circle: {x: -0.945573, y: -1.901785, radius: 0.296299}}
  - {circle: {x: 1.168716, y: -1.078706, radius: 0.158589}}
  - {circle: {x: 2.785462, y: 1.257983, radius: 0.123728}}
  - {circle: {x: 1.399911, y: 0.484019, radius: 0.261978}}
  - {circle: {x: -3.749727, y: 0.417854, radius: 0.103215}}
  - {box: {x: 3.051027, y: 0.033932, width: 0.221, height: 0.17268, yaw: 1.140821}}
  - {circle: {x: 0.860695, y: 2.30408, radius: 0.100858}}
  - {polygon: {points: [[-2.144318, 0.919462], [-2.238668, 1.01925], [-2.432374, 0.995676], [-2.464379, 0.739613], [-2.316986, 0.665928], [-2.139911, 0.795231]]}}
  - {circle: {x: -2.250669, y: 2.623598, radius: 0.118581}}
  - {circle: {x: -3.503983, y: -1.149052, radius: 0.196523}}
  - {polygon: {points: [[0.369675, 0.126057], [0.642672, 0.190039], [0.510142, 0.364163]]}}
  - {box: {x: -0.1229, y: -2.237497, width: 0.595862, height: 0.286252, yaw: 1.646777}}
  - {circle: {x: 2.617657, y: 0.685932, radius: 0.271358}}
  - {circle: {x: -1.489514, y: -0.726102, radius: 0.161354}, motion: {type: waypoints, points: [[-1.252029, -0.149483], [-1.27836, -0.382276]], speed: 0.192252, mode: ping_pong, pause: 0.904456}}
  - {circle: {x: -1.844824, y: 2.370223, radius: 0.120056}, motion: {type: waypoints, points: [[-1.828656, 0.548898], [-2.215858, 2.354278], [-1.792508, 2.489989]], speed: 0.169385, mode: ping_pong, pause: 0.511559}}
  - {circle: {x: -0.427458, y: -1.45357, radius: 0.104252}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.492946, turn_rate_min: -0.750001, turn_rate_max: 0.750001, change_interval: 1, region: {x_min: -1.724331, y_min: -2.991567, x_max: 0.596257, y_max: -0.472306}}}
  - {circle: {x: -1.140966, y: 1.015434, radius: 0.22232}, motion: {type: linear, velocity: [-0.106712, 0.395694], region: {x_min: -1.954015, y_min: -0.230553, x_max: -0.766749, y_max: 2.629443}}}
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
