name: mixed-904013
arena: {width: 8, height: 5}
start: {x: -3.153121, y: -0.362435, yaw: 0.265907}
goal: {x: 3.084945, y: 1.336544}
max_steps: 571
obstacles:
  - {box: {x: 0.167769, y: 1.294392, width: 1.317677, height: 0.1, yaw: 0.299309}}
  - {box: {x: 0.350899, y: 0.70093, width: 1.317677, height: 0.1, yaw: 0.299309}}
  - {box: {x: 0.936658, y: 1.206669, width: 0.1, height: 0.721075, yaw: 0.299309}}
  - {circle: {x: 2.949063, y: -1.930394, radius: 0.189121}}
  - {circle: {x: 3.28984, y: -0.00537, radius: 0.340805}}
  - {circle: {x: -3.865876, y: -0.168569, radius: 0.172327}}
  - {circle: {x: 3.707288, y: 0.449216, radius: 0.14334}}
  - {box: {x: 1.552684, y: 2.239235, width: 0.397757, height: 0.379177, yaw: -0.117152}}
  - {box: {x: -3.717854, y: 1.722784, width: 0.262598, height: 0.213449, yaw: -0.32899}}
  - {circle: {x: 1.096421, y: 2.489697, radius: 0.186008}}
  - {polygon: {points: [[-0.863697, 1.985683], [-0.50083, 1.604937], [-0.257064, 1.910624]]}}
  - {circle: {x: 2.366149, y: -0.643968, radius: 0.297532}}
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
