name: rooms-903023
arena: {width: 8, height: 6}
start: {x: -1.634842, y: 0.559268, yaw: 0.310306}
goal: {x: 1.790539, y: 1.657667}
max_steps: 500
obstacles:
  - {box: {x: -0.449921, y: -1.087058, width: 0.1, height: 3.925883, yaw: 0}}
  - {box: {x: -0.449921, y: 2.344569, width: 0.1, height: 1.410862, yaw: 0}}
  - {circle: {x: -2.600144, y: 2.511434, radius: 0.24531}}
  - {circle: {x: 3.708213, y: 1.012005, radius: 0.215852}}
  - {polygon: {points: [[-3.375177, -0.224741], [-3.537008, -0.139664], [-3.634662, -0.222467], [-3.577187, -0.39603], [-3.467089, -0.410523], [-3.373262, -0.322]]}}
  - {circle: {x: 1.266569, y: 2.300857, radius: 0.152251}}
  - {box: {x: -3.747032, y: -0.722334, width: 0.533441, height: 0.302849, yaw: 1.423574}}
  - {box: {x: 3.895893, y: 1.855083, width: 0.214939, height: 0.209402, yaw: 0.466738}}
  - {box: {x: -3.550985, y: -0.405645, width: 0.43374, height: 0.338072, yaw: 1.850627}}
  - {circle: {x: 3.309146, y: -2.006351, radius: 0.277356}}
  - {circle: {x: -0.981803, y: -1.347685, radius: 0.241849}}
  - {polygon: {points: [[-0.730336, -0.474067], [-0.994338, -0.149612], [-1.062128, -0.503107]]}}
  - {box: {x: -3.949806, y: 0.714394, width: 0.28859, height: 0.086977, yaw: -1.855217}}
  - {box: {x: -3.76589, y: 2.314111, width: 0.224023, height: 0.181808, yaw: -2.317113}}
  - {circle: {x: -3.72743, y: -2.173228, radius: 0.196417}}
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
