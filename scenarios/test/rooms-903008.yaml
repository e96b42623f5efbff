name: rooms-903008
arena: {width: 8, height: 6}
start: {x: -2.856204, y: -2.380509, yaw: 1.503899}
goal: {x: -2.594368, y: 1.52764}
max_steps: 949
obstacles:
  - {box: {x: 0.940942, y: 0.270399, width: 2.08788, height: 0.1, yaw: 0}}
  - {box: {x: 3.309077, y: 0.270399, width: 1.481846, height: 0.1, yaw: 0}}
  - {box: {x: -0.052998, y: 0.608074, width: 0.1, height: 0.77535, yaw: 0}}
  - {box: {x: -0.052998, y: 2.356941, width: 0.1, height: 1.386117, yaw: 0}}
  - {box: {x: -0.052998, y: -1.876347, width: 0.1, height: 2.347305, yaw: 0}}
  - {box: {x: -0.052998, y: 0.097506, width: 0.1, height: 0.445786, yaw: 0}}
  - {box: {x: -2.026499, y: 0.270399, width: 4.047002, height: 0.1, yaw: 0}}
  - {box: {x: -2.088353, y: -1.369222, width: 0.440095, height: 0.159666, yaw: 0.119604}}
  - {circle: {x: -1.292303, y: -1.692438, radius: 0.184748}}
  - {circle: {x: 0.022955, y: -0.072506, radius: 0.212318}}
  - {circle: {x: 0.750318, y: -0.25557, radius: 0.275091}}
  - {polygon: {points: [[3.230718, -1.300696], [2.90511, -1.294359], [2.984923, -1.626857]]}}
  - {circle: {x: 1.339115, y: -1.035028, radius: 0.263875}}
  - {circle: {x: -1.895432, y: 1.109953, radius: 0.221498}}
  - {circle: {x: 0.053671, y: 1.679659, radius: 0.24481}}
  - {circle: {x: -3.54532, y: -0.752884, radius: 0.198238}}
  - {circle: {x: 0.492369, y: -1.641634, radius: 0.139782}}
  - {circle: {x: -3.69564, y: 0.379666, radius: 0.117177}}
  - {box: {x: 0.059961, y: -1.435641, width: 0.571576, height: 0.395667, yaw: -0.317192}}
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
