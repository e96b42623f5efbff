name: traps-902024
arena: {width: 8, height: 5}
start: {x: -3.431705, y: 1.797441, yaw: -0.387404}
goal: {x: 3.269109, y: -0.936652}
max_steps: 669
obstacles:
  - {box: {x: 0.858016, y: 0.472753, width: 2.03088, height: 0.1, yaw: 0.006938}}
  - {box: {x: 0.861878, y: -0.083911, width: 2.03088, height: 0.1, yaw: 0.006938}}
  - {box: {x: 1.925361, y: 0.201813, width: 0.1, height: 0.656678, yaw: 0.006938}}
  - {box: {x: 0.938724, y: -0.419551, width: 1.13112, height: 0.1, yaw: -1.574263}}
  - {box: {x: -0.204758, y: -0.415587, width: 1.13112, height: 0.1, yaw: -1.574263}}
  - {box: {x: 0.364849, y: -1.033125, width: 0.1, height: 1.243489, yaw: -1.574263}}
  - {box: {x: 3.647699, y: -2.102263, width: 0.228741, height: 0.091468, yaw: 2.876012}}
  - {polygon: {points: [[3.64397, 1.9946], [3.68638, 2.178732], [3.446349, 2.277976], [3.359486, 2.053164]]}}
  - {circle: {x: 0.987104, y: -1.379058, radius: 0.132886}}
  - {circle: {x: -2.537914, y: 1.240918, radius: 0.138533}}
  - {circle: {x: 3.07177, y: -2.412137, radius: 0.338135}}
  - {circle: {x: 0.122762, y: 1.532525, radius: 0.297627}}
  - {circle: {x: -2.011766, y: 0.896937, radius: 0.19274}}
  - {box: {x: 3.693588, y: 0.136473, width: 0.213544, height: 0.113334, yaw: 1.623332}}
  - {box: {x: 2.057887, y: -1.710369, width: 0.25872, height: 0.099915, yaw: 1.033396}}
  - {box: {x: 0.638625, y: -1.681158, width: 0.627694, height: 0.39881, yaw: 2.963868}}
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
