name: traps-952002
arena: {width: 8, height: 5}
start: {x: -2.860512, y: 0.754668, yaw: -0.388987}
goal: {x: 3.406978, y: -1.814199}
max_steps: 598
obstacles:
  - {box: {x: 0.272568, y: -1.21998, width: 1.341239, height: 0.1, yaw: 2.947042}}
  - {box: {x: 0.779243, y: -2.117445, width: 0.1, height: 1.565159, yaw: 2.947042}}
  - {box: {x: -0.667841, y: -1.012365, width: 1.416984, height: 0.1, yaw: -1.010729}}
  - {box: {x: -1.090018, y: -1.277087, width: 1.416984, height: 0.1, yaw: -1.010729}}
  - {box: {x: -0.475986, y: -1.787335, width: 0.1, height: 0.598308, yaw: -1.010729}}
  - {box: {x: -0.65768, y: 0.986236, width: 1.614142, height: 0.1, yaw: -0.370193}}
  - {box: {x: -1.000937, y: 0.101746, width: 1.614142, height: 0.1, yaw: -0.370193}}
  - {box: {x: -0.030297, y: 0.233907, width: 0.1, height: 1.04876, yaw: -0.370193}}
  - {circle: {x: 0.989086, y: -2.471435, radius: 0.16588}}
  - {box: {x: 2.691202, y: -0.784804, width: 0.591736, height: 0.236453, yaw: 2.303918}}
  - {circle: {x: -2.612608, y: 0.029136, radius: 0.106989}}
  - {polygon: {points: [[-1.582911, -1.282052], [-1.455003, -1.353608], [-1.332269, -1.373342], [-1.410282, -1.254073], [-1.522246, -1.182155]]}}
  - {polygon: {points: [[-3.846143, 1.040957], [-3.663142, 1.12001], [-3.65505, 1.354116], [-4.026943, 1.260537]]}}
  - {polygon: {points: [[2.043748, 1.268088], [2.102999, 1.469311], [1.794753, 1.689677], [1.591946, 1.384623], [1.810299, 1.178956]]}}
  - {box: {x: -0.32957, y: -1.680822, width: 0.479788, height: 0.417563, yaw: -0.146702}}
  - {box: {x: -0.668641, y: 1.658553, width: 0.296832, height: 0.285369, yaw: -2.838672}}
  - {circle: {x: 1.171285, y: -1.797185, radius: 0.199646}}
  - {box: {x: -0.261817, y: 0.94998, width: 0.620814, height: 0.61296, yaw: -1.271278}}
  - {circle: {x: -1.350233, y: 1.819697, radius: 0.175064}, motion: {type: waypoints, points: [[-1.262048, 1.50762], [-0.270993, 0.923238]], speed: 0.332693, mode: ping_pong, pause: 0.954184}}
  - {circle: {x: 1.646357, y: 0.083739, radius: 0.163965}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.250764, turn_rate_min: -0.866491, turn_rate_max: 0.866491, change_interval: 1, region: {x_min: -0.640628, y_min: -0.383724, x_max: 1.828146, y_max: 1.361739}}}
  - {circle: {x: -1.812596, y: 1.400969, radius: 0.110575}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.192808, turn_rate_min: -1.096005, turn_rate_max: 1.096005, change_interval: 1, region: {x_min: -2.377017, y_min: 0.961637, x_max: 0.114715, y_max: 2.434285}}}
  - {circle: {x: -3.542869, y: -0.783496, radius: 0.13289}, motion: {type: linear, velocity: [0.220253, -0.285473], region: {x_min: -3.903426, y_min: -0.983211, x_max: -1.3747, y_max: 0.076327}}}
  - {circle: {x: -0.895628, y: 0.136682, radius: 0.15643}, motion: {type: waypoints, points: [[-0.560471, -0.096914], [-1.032264, -0.08102], [-0.802685, 0.703749]], speed: 0.115166, mode: ping_pong, pause: 0.120012}}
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
