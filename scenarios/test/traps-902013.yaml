name: traps-902013
arena: {width: 8, height: 5}
start: {x: -3.272474, y: 0.267572, yaw: 0.052352}
goal: {x: 3.131307, y: 0.603129}
max_steps: 574
obstacles:
  - {box: {x: 0.835946, y: -0.183893, width: 1.467059, height: 0.1, yaw: -0.693697}}
  - {box: {x: 0.094149, y: -1.075936, width: 1.467059, height: 0.1, yaw: -0.693697}}
  - {box: {x: 1.067493, y: -1.13089, width: 0.1, height: 1.260174, yaw: -0.693697}}
  - {box: {x: 0.967251, y: -0.044197, width: 1.731349, height: 0.1, yaw: -0.292277}}
  - {box: {x: 0.809271, y: -0.569231, width: 1.731349, height: 0.1, yaw: -0.292277}}
  - {box: {x: 1.765102, y: -0.57055, width: 0.1, height: 0.648286, yaw: -0.292277}}
  - {box: {x: -0.329198, y: -0.559344, width: 1.02474, height: 0.1, yaw: -0.950788}}
  - {box: {x: -1.001661, y: -1.039429, width: 1.02474, height: 0.1, yaw: -0.950788}}
  - {box: {x: -0.338669, y: -1.257085, width: 0.1, height: 0.926249, yaw: -0.950788}}
  - {circle: {x: 0.020286, y: 2.475641, radius: 0.243482}}
  - {polygon: {points: [[-3.226619, -0.705341], [-3.040365, -0.384566], [-3.465721, -0.304523]]}}
  - {box: {x: -0.337326, y: 0.528547, width: 0.313966, height: 0.310755, yaw: 0.23942}}
  - {circle: {x: 2.041373, y: -0.437155, radius: 0.293735}}
  - {circle: {x: -3.940949, y: -1.688243, radius: 0.325301}}
  - {box: {x: 0.172409, y: 0.545385, width: 0.572415, height: 0.347209, yaw: 1.083622}}
  - {circle: {x: 2.612473, y: 1.154671, radius: 0.253732}}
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
