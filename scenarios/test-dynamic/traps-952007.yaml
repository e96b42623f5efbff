name: traps-952007
arena: {width: 8, height: 5}
start: {x: -3.175492, y: -0.984376, yaw: 0.30569}
goal: {x: 3.056928, y: 0.982464}
max_steps: 583
obstacles:
  - {box: {x: 0.248158, y: -0.462916, width: 1.862664, height: 0.1, yaw: 0.852625}}
  - {box: {x: 0.627609, y: -0.794494, width: 1.862664, height: 0.1, yaw: 0.852625}}
  - {box: {x: 1.083608, y: 0.110248, width: 0.1, height: 0.603912, yaw: 0.852625}}
  - {box: {x: -1.47866, y: -0.509517, width: 1.605689, height: 0.1, yaw: 0.665755}}
  - {box: {x: -0.854961, y: -1.303665, width: 1.605689, height: 0.1, yaw: 0.665755}}
  - {box: {x: -0.496091, y: -0.379828, width: 0.1, height: 1.109788, yaw: 0.665755}}
  - {box: {x: -0.250124, y: 0.025046, width: 1.876837, height: 0.1, yaw: 0.080592}}
  - {box: {x: -0.208675, y: -0.488144, width: 1.876837, height: 0.1, yaw: 0.080592}}
  - {box: {x: 0.755811, y: -0.151977, width: 0.1, height: 0.614861, yaw: 0.080592}}
  - {box: {x: 0.633208, y: 0.014498, width: 0.295917, height: 0.220763, yaw: 1.349022}}
  - {circle: {x: -0.414237, y: -0.080786, radius: 0.164363}}
  - {polygon: {points: [[-3.574121, -1.962036], [-3.621707, -1.84675], [-3.569789, -1.722887], [-3.699557, -1.775397], [-3.834996, -1.788021], [-3.763719, -1.864655], [-3.721878, -1.997574]]}}
  - {circle: {x: -3.116823, y: 0.430214, radius: 0.218634}}
  - {circle: {x: 0.990762, y: 0.708228, radius: 0.109195}}
  - {circle: {x: 1.254954, y: -1.820612, radius: 0.274953}}
  - {circle: {x: -0.961617, y: 2.30504, radius: 0.239302}}
  - {circle: {x: 2.233264, y: -1.753478, radius: 0.196864}}
  - {polygon: {points: [[0.038614, 0.475125], [-0.046226, 0.593772], [-0.114733, 0.689458], [-0.180538, 0.551776], [-0.223051, 0.408162], [-0.114371, 0.474333]]}}
  - {circle: {x: 2.140854, y: -1.955667, radius: 0.227551}}
  - {circle: {x: -1.336786, y: 0.5675, radius: 0.22726}}
  - {circle: {x: 2.089633, y: -0.99216, radius: 0.137072}, motion: {type: linear, velocity: [0.19671, -0.303117], region: {x_min: 1.916684, y_min: -1.808109, x_max: 3.558799, y_max: -0.002201}}}
  - {circle: {x: -1.684248, y: -1.302369, radius: 0.160545}, motion: {type: linear, velocity: [0.178623, 0.26701], region: {x_min: -2.535947, y_min: -2.063268, x_max: 0.019221, y_max: 0.241648}}}
  - {circle: {x: -0.81882, y: 0.709074, radius: 0.122066}, motion: {type: linear, velocity: [0.203679, 0.049959], region: {x_min: -1.511801, y_min: -1.086041, x_max: 0.096731, y_max: 1.059365}}}
  - {circle: {x: 0.194924, y: -0.530438, radius: 0.217621}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.302931, turn_rate_min: -1.055686, turn_rate_max: 1.055686, change_interval: 1, region: {x_min: -0.913273, y_min: -1.804793, x_max: 1.076792, y_max: 0.701576}}}
  - {circle: {x: 0.544732, y: 1.331555, radius: 0.229148}, motion: {type: waypoints, points: [[0.95478, 0.463649], [1.050371, -0.136949], [0.816561, 0.641252]], speed: 0.249592, mode: loop, pause: 0.830242}}
  - {circle: {x: 1.152505, y: 0.489903, radius: 0.165404}, motion: {type: linear, velocity: [0.382713, 0.009601], region: {x_min: 0.194735, y_min: -1.088876, x_max: 1.558545, y_max: 1.380573}}}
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
