name: rooms-903025
arena: {width: 8, height: 6}
start: {x: -3.128498, y: 0.248167, yaw: -0.065538}
goal: {x: 1.498357, y: -0.055504}
max_steps: 500
obstacles:
  - {box: {x: 0.388326, y: -1.767019, width: 0.1, height: 2.565963, yaw: 0}}
  - {box: {x: 0.388326, y: 1.712978, width: 0.1, height: 2.674043, yaw: 0}}
  - {polygon: {points: [[0.492276, -0.328794], [0.14397, -0.340006], [0.43676, -0.641615]]}}
  - {circle: {x: -0.560368, y: 2.750247, radius: 0.238519}}
  - {box: {x: -2.267888, y: 0.751334, width: 0.558043, height: 0.441477, yaw: -1.295124}}
  - {circle: {x: 3.39125, y: 0.672312, radius: 0.162907}}
  - {circle: {x: 0.910928, y: -1.809635, radius: 0.129957}}
  - {box: {x: 0.118996, y: 1.2121, width: 0.570344, height: 0.174155, yaw: -2.478994}}
  - {box: {x: 1.737525, y: -2.57402, width: 0.449046, height: 0.314517, yaw: -3.137934}}
  - {box: {x: -1.707698, y: -2.53181, width: 0.585216, height: 0.424306, yaw: -0.485737}}
  - {circle: {x: 0.697789, y: 1.177723, radius: 0.118156}}
  - {box: {x: -0.22592, y: -1.102969, width: 0.293909, height: 0.229284, yaw: 2.860302}}
  - {circle: {x: -0.805025, y: 1.519389, radius: 0.102327}}
  - {box: {x: -3.994796, y: 1.715503, width: 0.44812, height: 0.142984, yaw: 0.227863}}
  - {polygon: {points: [[0.078519, -1.694676], [-0.232709, -1.857849], [-0.178467, -2.096301], [0.126482, -2.14323], [0.240845, -1.86327]]}}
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
