name: traps-952006
arena: {width: 8, height: 5}
start: {x: -2.930282, y: -1.008508, yaw: 0.070272}
goal: {x: 3.281961, y: -0.571242}
max_steps: 579
obstacles:
  - {box: {x: 0.31798, y: -0.680232, width: 1.624829, height: 0.1, yaw: 0.228537}}
  - {box: {x: -0.657636, y: -0.071833, width: 0.1, height: 1.627217, yaw: 0.228537}}
  - {box: {x: 0.561287, y: -0.115201, width: 1.412383, height: 0.1, yaw: -0.571865}}
  - {box: {x: -0.118265, y: -1.171057, width: 1.412383, height: 0.1, yaw: -0.571865}}
  - {box: {x: 0.857387, y: -1.052381, width: 0.1, height: 1.355636, yaw: -0.571865}}
  - {box: {x: -0.15265, y: 0.889191, width: 0.914922, height: 0.1, yaw: 0.175777}}
  - {box: {x: 0.030369, y: -0.141263, width: 0.914922, height: 0.1, yaw: 0.175777}}
  - {box: {x: 0.4385, y: 0.462705, width: 0.1, height: 1.146581, yaw: 0.175777}}
  - {circle: {x: -0.293485, y: -0.658442, radius: 0.321317}}
  - {box: {x: 2.255212, y: 2.125315, width: 0.398806, height: 0.343692, yaw: -1.857552}}
  - {polygon: {points: [[-0.284335, 1.617906], [0.052429, 1.655538], [0.283034, 1.840119], [-0.056254, 1.985657], [-0.35366, 1.860079]]}}
  - {circle: {x: 3.244967, y: -2.445768, radius: 0.243547}}
  - {polygon: {points: [[1.127084, -1.469162], [1.236133, -1.637451], [1.209272, -1.84731], [1.398151, -1.726325], [1.559901, -1.548514], [1.35379, -1.539105]]}}
  - {box: {x: 3.138355, y: -2.409261, width: 0.367834, height: 0.34189, yaw: 0.953504}}
  - {circle: {x: 3.765471, y: 1.460534, radius: 0.125294}}
  - {polygon: {points: [[1.147932, 1.031919], [1.196332, 0.946087], [1.279237, 0.842478], [1.304868, 0.962446], [1.386183, 1.031082], [1.266271, 1.017886]]}}
  - {box: {x: -1.390677, y: -0.138294, width: 0.480475, height: 0.210629, yaw: 0.013237}}
  - {box: {x: -2.168239, y: 1.480924, width: 0.662782, height: 0.362011, yaw: 1.483572}}
  - {circle: {x: 1.215157, y: -0.084485, radius: 0.124663}, motion: {type: waypoints, points: [[1.082242, -0.82087], [0.930789, -0.339383]], speed: 0.310153, mode: ping_pong, pause: 0.455355}}
  - {circle: {x: -2.605823, y: 1.052966, radius: 0.232431}, motion: {type: linear, velocity: [-0.043696, 0.242348], region: {x_min: -3.29489, y_min: 0.569362, x_max: -1.982012, y_max: 2.29384}}}
  - {circle: {x: -0.66084, y: -1.173744, radius: 0.242356}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.357888, turn_rate_min: -1.432885, turn_rate_max: 1.432885, change_interval: 1, region: {x_min: -1.105071, y_min: -2.281695, x_max: 0.06311, y_max: -0.731682}}}
  - {circle: {x: -0.89213, y: -0.814139, radius: 0.137554}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.469254, turn_rate_min: -0.915075, turn_rate_max: 0.915075, change_interval: 1, region: {x_min: -1.41565, y_min: -2.028957, x_max: 0.112879, y_max: 0.193618}}}
  - {circle: {x: -0.094085, y: -1.347085, radius: 0.103723}, motion: {type: linear, velocity: [-0.023175, 0.23352], region: {x_min: -1.489841, y_min: -1.964568, x_max: 1.386464, y_max: 0.486634}}}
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
