name: mixed-904012
arena: {width: 8, height: 6}
start: {x: -2.320976, y: 0.770212, yaw: -0.057812}
goal: {x: 2.030346, y: 0.518373}
max_steps: 500
obstacles:
  - {box: {x: 0.413337, y: -1.81617, width: 0.1, height: 2.467661, yaw: 0}}
  - {box: {x: 0.413337, y: 1.643429, width: 0.1, height: 2.813143, yaw: 0}}
  - {box: {x: 1.14713, y: 0.032486, width: 0.560954, height: 0.326104, yaw: 2.479101}}
  - {box: {x: -3.72217, y: 1.533319, width: 0.542595, height: 0.451735, yaw: 0.948086}}
  - {box: {x: 3.906495, y: -0.741176, width: 0.592351, height: 0.51693, yaw: 1.052915}}
  - {circle: {x: 1.807444, y: 1.372253, radius: 0.126588}}
  - {circle: {x: -2.468123, y: -2.400141, radius: 0.136494}}
  - {box: {x: -2.758406, y: 1.667336, width: 0.536092, height: 0.286016, yaw: 1.784267}}
  - {circle: {x: -0.634953, y: -2.765059, radius: 0.183864}}
  - {circle: {x: -3.205547, y: -0.731342, radius: 0.276609}}
  - {polygon: {points: [[-2.721463, 2.477813], [-2.684757, 2.149326], [-2.393525, 2.351077]]}}
  - {box: {x: -3.512259, y: 0.59696, width: 0.433071, height: 0.173969, yaw: -3.026314}}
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
