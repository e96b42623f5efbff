name: rooms-903021
arena: {width: 8, height: 6}
start: {x: 3.089328, y: -0.12307, yaw: 2.925622}
goal: {x: 0.273593, y: 0.494681}
max_steps: 500
obstacles:
  - {box: {x: 1.022984, y: -2.42778, width: 0.1, height: 1.244439, yaw: 0}}
  - {box: {x: 1.022984, y: 1.059323, width: 0.1, height: 3.981355, yaw: 0}}
  - {box: {x: -1.19009, y: -1.271401, width: 0.1, height: 3.557199, yaw: 0}}
  - {box: {x: -1.19009, y: 2.178278, width: 0.1, height: 1.743443, yaw: 0}}
  - {box: {x: -1.552824, y: -2.501526, width: 0.207096, height: 0.145054, yaw: -0.983615}}
  - {circle: {x: 1.294046, y: 0.983203, radius: 0.2906}}
  - {circle: {x: 1.58835, y: -2.372923, radius: 0.23837}}
  - {circle: {x: -3.995076, y: 2.781858, radius: 0.245559}}
  - {circle: {x: 1.356388, y: -1.852543, radius: 0.282715}}
  - {box: {x: -0.864511, y: -0.92592, width: 0.270523, height: 0.194283, yaw: -1.977432}}
  - {polygon: {points: [[2.973875, -1.837125], [2.707701, -1.689267], [2.582035, -1.891053], [2.681513, -2.046064], [2.954025, -1.967057]]}}
  - {box: {x: -0.845528, y: 1.590155, width: 0.23864, height: 0.211749, yaw: -1.760914}}
  - {circle: {x: -1.442368, y: 2.125523, radius: 0.259771}}
  - {polygon: {points: [[1.159091, 0.133318], [1.110104, 0.232676], [0.975491, 0.260162], [0.929017, 0.016059], [1.055507, -0.010572]]}}
  - {circle: {x: 2.447972, y: 0.865632, radius: 0.217175}}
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
