name: rooms-903029
arena: {width: 8, height: 6}
start: {x: 2.388062, y: 2.395716, yaw: -1.360596}
goal: {x: 3.131529, y: -1.088989}
max_steps: 500
obstacles:
  - {box: {x: 1.375035, y: -0.026123, width: 0.1, height: 0.361144, yaw: 0}}
  - {box: {x: 1.375035, y: 1.925414, width: 0.1, height: 2.249171, yaw: 0}}
  - {box: {x: -0.95024, y: -2.51071, width: 0.1, height: 1.078579, yaw: 0}}
  - {box: {x: -0.95024, y: -0.6104, width: 0.1, height: 1.007411, yaw: 0}}
  - {box: {x: -3.548045, y: -0.156695, width: 1.003911, height: 0.1, yaw: 0}}
  - {box: {x: -1.60317, y: -0.156695, width: 1.40586, height: 0.1, yaw: 0}}
  - {box: {x: 1.375035, y: -2.453591, width: 0.1, height: 1.192818, yaw: 0}}
  - {box: {x: 1.375035, y: -0.646124, width: 0.1, height: 1.078858, yaw: 0}}
  - {box: {x: -0.300443, y: -0.156695, width: 1.399594, height: 0.1, yaw: 0}}
  - {box: {x: 1.286545, y: -0.156695, width: 0.276979, height: 0.1, yaw: 0}}
  - {box: {x: -0.95024, y: 0.220079, width: 0.1, height: 0.853547, yaw: 0}}
  - {box: {x: -0.95024, y: 2.232275, width: 0.1, height: 1.635449, yaw: 0}}
  - {box: {x: 1.562585, y: -0.156695, width: 0.4751, height: 0.1, yaw: 0}}
  - {box: {x: 3.373309, y: -0.156695, width: 1.353382, height: 0.1, yaw: 0}}
  - {box: {x: 3.667381, y: 1.193953, width: 0.571623, height: 0.5265, yaw: 0.102955}}
  - {box: {x: 0.551815, y: -0.446526, width: 0.505362, height: 0.271944, yaw: -0.489881}}
  - {circle: {x: -2.153084, y: 0.570636, radius: 0.21188}}
  - {box: {x: -3.649718, y: 0.656136, width: 0.222781, height: 0.084138, yaw: -1.523894}}
  - {circle: {x: 3.462896, y: 1.18993, radius: 0.247619}}
  - {polygon: {points: [[-0.307992, 0.269176], [-0.265571, 0.029571], [-0.092806, -0.029912], [0.087284, 0.129207], [-0.017363, 0.364835]]}}
  - {circle: {x: -2.580155, y: 1.311607, radius: 0.122388}}
  - {box: {x: 1.614006, y: -1.576741, width: 0.386788, height: 0.287568, yaw: 2.075913}}
  - {circle: {x: -1.733389, y: 0.316374, radius: 0.170293}}
  - {circle: {x: 0.094665, y: -1.789185, radius: 0.117752}}
  - {circle: {x: 0.307992, y: 0.864364, radius: 0.144473}}
  - {box: {x: 3.937101, y: 2.852464, width: 0.281345, height: 0.129136, yaw: 1.408612}}
  - {circle: {x: 1.317796, y: 0.45121, radius: 0.286972}}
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
