name: traps-952003
arena: {width: 8, height: 5}
start: {x: -3.290665, y: -1.153863, yaw: 0.067811}
goal: {x: 3.263434, y: -0.708742}
max_steps: 586
obstacles:
  - {box: {x: 1.327404, y: -0.283996, width: 1.224091, height: 0.1, yaw: -1.37727}}
  - {box: {x: 1.860086, y: 0.444087, width: 0.1, height: 1.325528, yaw: -1.37727}}
  - {box: {x: 0.148613, y: -2.442349, width: 0.379043, height: 0.227349, yaw: -3.018432}}
  - {circle: {x: -0.153854, y: -2.099528, radius: 0.306976}}
  - {circle: {x: 2.548707, y: 2.408503, radius: 0.100972}}
  - {polygon: {points: [[3.262532, -1.982947], [3.041712, -2.137394], [3.265815, -2.195899]]}}
  - {polygon: {points: [[0.126993, -1.298636], [0.277815, -1.135762], [0.461279, -1.238694], [0.356933, -1.03313], [0.440626, -0.851245], [0.250035, -0.966945], [0.017309, -0.917985], [0.155186, -1.059885]]}}
  - {polygon: {points: [[-0.816591, 1.523833], [-0.724519, 1.811275], [-0.668867, 2.116721], [-0.922244, 1.920353], [-1.127702, 1.716108]]}}
  - {box: {x: 1.050346, y: 2.440935, width: 0.666041, height: 0.278249, yaw: -0.267434}}
  - {circle: {x: -0.344124, y: -2.118328, radius: 0.267098}}
  - {polygon: {points: [[-1.041128, 1.36237], [-0.997757, 1.164398], [-0.909636, 1.266348]]}}
  - {circle: {x: -1.954569, y: -0.853478, radius: 0.186517}}
  - {box: {x: -3.397976, y: -1.91861, width: 0.316959, height: 0.217892, yaw: 0.74779}}
  - {circle: {x: 0.162781, y: -0.762818, radius: 0.192474}, motion: {type: linear, velocity: [-0.330973, -0.008974], region: {x_min: -1.362783, y_min: -2.039705, x_max: 0.923685, y_max: 0.910511}}}
  - {circle: {x: -1.817122, y: -0.303205, radius: 0.207882}, motion: {type: linear, velocity: [-0.143784, -0.185179], region: {x_min: -2.582524, y_min: -1.382043, x_max: -1.04962, y_max: 1.41282}}}
  - {circle: {x: -2.174256, y: 0.496178, radius: 0.248692}, motion: {type: linear, velocity: [0.369937, 0.277122], region: {x_min: -2.624147, y_min: -0.525135, x_max: -1.562391, y_max: 1.81058}}}
  - {circle: {x: 0.948294, y: -0.893907, radius: 0.114497}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.368319, turn_rate_min: -0.89822, turn_rate_max: 0.89822, change_interval: 1, region: {x_min: 0.166925, y_min: -1.683344, x_max: 2.332359, y_max: -0.598336}}}
  - {box: {x: -1.331752, y: 0.758944, width: 0.688308, height: 0.08, yaw: -2.169077}, motion: {type: rotate, yaw_rate: -0.946972}}
  - {box: {x: 1.211787, y: 0.506093, width: 0.90803, height: 0.08, yaw: -2.094591}, motion: {type: rotate, yaw_rate: 0.378759}}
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
