name: traps-952011
arena: {width: 8, height: 5}
start: {x: -3.322461, y: -0.540234, yaw: 0.025885}
goal: {x: 3.393951, y: -0.366339}
max_steps: 598
obstacles:
  - {box: {x: 0.901274, y: -0.072541, width: 2.019599, height: 0.1, yaw: -0.016524}}
  - {box: {x: 0.893263, y: -0.557319, width: 2.019599, height: 0.1, yaw: -0.016524}}
  - {box: {x: 1.956923, y: -0.332441, width: 0.1, height: 0.584844, yaw: -0.016524}}
  - {circle: {x: 0.400085, y: 1.936623, radius: 0.26459}}
  - {box: {x: 2.798856, y: 1.18769, width: 0.319222, height: 0.152045, yaw: 2.58627}}
  - {circle: {x: -0.57312, y: 1.246267, radius: 0.229988}}
  - {circle: {x: 0.821941, y: 0.916121, radius: 0.338244}}
  - {polygon: {points: [[2.561536, 0.992815], [2.99738, 0.867559], [3.010775, 1.334571]]}}
  - {box: {x: -2.96371, y: 0.049554, width: 0.215171, height: 0.072989, yaw: 1.1274}}
  - {polygon: {points: [[-1.585404, 0.695123], [-2.005333, 0.173369], [-1.505775, 0.217771]]}}
  - {polygon: {points: [[3.400065, 1.073298], [3.539065, 1.246714], [3.694737, 1.377125], [3.504624, 1.385305], [3.320694, 1.47662], [3.357406, 1.23949]]}}
  - {polygon: {points: [[-2.669884, 1.024434], [-2.691036, 1.387152], [-2.880489, 1.138047]]}}
  - {box: {x: -2.600384, y: -2.023467, width: 0.639507, height: 0.365913, yaw: -0.124079}}
  - {circle: {x: 1.280914, y: -0.413206, radius: 0.20612}, motion: {type: linear, velocity: [0.192517, -0.041318], region: {x_min: 0.109475, y_min: -0.943257, x_max: 1.538563, y_max: 1.015668}}}
  - {circle: {x: -0.67135, y: -1.181165, radius: 0.156558}, motion: {type: waypoints, points: [[-0.582708, -1.51088], [-1.236563, -1.109183], [-0.507453, -1.097456]], speed: 0.455625, mode: ping_pong, pause: 0.44233}}
  - {box: {x: -0.448943, y: -1.670759, width: 0.677939, height: 0.08, yaw: 1.124993}, motion: {type: rotate, yaw_rate: -0.966924}}
  - {circle: {x: 2.9601, y: 0.898605, radius: 0.114131}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.167048, turn_rate_min: -0.975065, turn_rate_max: 0.975065, change_interval: 1, region: {x_min: 2.763647, y_min: 0.163185, x_max: 3.857574, y_max: 2.099997}}}
  - {circle: {x: -1.611284, y: 0.852577, radius: 0.22702}, motion: {type: linear, velocity: [-0.361539, -0.323001], region: {x_min: -3.633717, y_min: 0.134318, x_max: -1.349021, y_max: 1.960654}}}
  - {circle: {x: 0.044095, y: -0.920548, radius: 0.127705}, motion: {type: waypoints, points: [[1.3063, 0.123257], [-0.065763, -1.227721]], speed: 0.476972, mode: loop, pause: 0.815131}}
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
