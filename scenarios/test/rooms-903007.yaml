name: rooms-903007
arena: {width: 8, height: 6}
start: {x: -1.640477, y: -2.090845, yaw: 0.759714}
goal: {x: 0.222203, y: -0.321471}
max_steps: 500
obstacles:
  - {box: {x: -0.947294, y: -1.72605, width: 0.1, height: 2.647901, yaw: 0}}
  - {box: {x: -0.947294, y: 1.678929, width: 0.1, height: 2.742143, yaw: 0}}
  - {box: {x: 1.125323, y: -1.983561, width: 0.1, height: 2.132878, yaw: 0}}
  - {box: {x: 1.125323, y: 1.400335, width: 0.1, height: 3.299331, yaw: 0}}
  - {circle: {x: -0.532808, y: -2.357556, radius: 0.125165}}
  - {circle: {x: -2.997867, y: 2.907724, radius: 0.222372}}
  - {box: {x: -3.171518, y: -2.930668, width: 0.392462, height: 0.122343, yaw: -0.815822}}
  - {box: {x: -3.131539, y: 2.484144, width: 0.503609, height: 0.42626, yaw: -0.618472}}
  - {polygon: {points: [[2.868633, 1.476898], [2.738014, 1.174961], [3.23538, 1.167317]]}}
  - {circle: {x: -2.899819, y: -0.176722, radius: 0.109018}}
  - {box: {x: 3.126386, y: 2.412837, width: 0.252881, height: 0.246135, yaw: -2.866469}}
  - {circle: {x: 1.963444, y: 2.600223, radius: 0.278577}}
  - {box: {x: -3.291988, y: -2.535665, width: 0.316544, height: 0.238762, yaw: 1.341215}}
  - {box: {x: -0.452702, y: 2.602303, width: 0.214281, height: 0.102114, yaw: -2.23254}}
  - {polygon: {points: [[0.852216, 2.104676], [1.001549, 2.099769], [1.045702, 2.185461], [0.967544, 2.300682], [0.900718, 2.30329], [0.814674, 2.176456]]}}
  - {circle: {x: 3.644797, y: -2.652387, radius: 0.255438}}
  - {box: {x: -3.873076, y: -2.431812, width: 0.588033, height: 0.469504, yaw: -0.817877}}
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
