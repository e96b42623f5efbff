name: rooms-953001
arena: {width: 8, height: 6}
start: {x: -0.476647, y: -0.599454, yaw: 2.383856}
goal: {x: -2.559644, y: 1.371378}
max_steps: 505
obstacles:
  - {box: {x: -1.387929, y: -2.761125, width: 0.1, height: 0.577751, yaw: 0}}
  - {box: {x: -1.387929, y: 0.724157, width: 0.1, height: 4.651685, yaw: 0}}
  - {box: {x: 1.20648, y: -0.653389, width: 0.1, height: 4.793222, yaw: 0}}
  - {box: {x: 1.20648, y: 2.683708, width: 0.1, height: 0.732584, yaw: 0}}
  - {circle: {x: -0.553836, y: 0.32919, radius: 0.282881}}
  - {polygon: {points: [[1.212008, -2.702085], [0.794683, -2.560409], [0.692538, -2.953658], [1.169473, -2.989025]]}}
  - {circle: {x: 1.246054, y: -2.031121, radius: 0.139085}}
  - {circle: {x: 2.434863, y: -1.04181, radius: 0.192295}}
  - {circle: {x: 3.417786, y: -0.267346, radius: 0.125364}}
  - {polygon: {points: [[-3.661853, 0.093413], [-3.549155, 0.543645], [-3.919579, 0.627435]]}}
  - {polygon: {points: [[1.569796, -2.172922], [1.686239, -2.549604], [1.970536, -2.522058], [2.066484, -2.229777], [1.840646, -2.037073]]}}
  - {circle: {x: -0.147959, y: 2.149386, radius: 0.131244}}
  - {box: {x: -2.072324, y: -1.596847, width: 0.399563, height: 0.385256, yaw: 3.039901}}
  - {polygon: {points: [[-1.77393, -0.865956], [-1.907512, -1.310217], [-1.376182, -1.224206]]}}
  - {circle: {x: -1.170501, y: -0.207918, radius: 0.288822}}
  - {circle: {x: -1.41992, y: -1.378391, radius: 0.176784}, motion: {type: linear, velocity: [0.291894, -0.069954], region: {x_min: -2.334025, y_min: -2.284038, x_max: -1.031398, y_max: -0.527667}}}
  - {box: {x: -2.988392, y: -0.980945, width: 0.78277, height: 0.08, yaw: 1.173591}, motion: {type: rotate, yaw_rate: 0.637951}}
  - {circle: {x: 3.123728, y: 0.182619, radius: 0.154603}, motion: {type: linear, velocity: [0.152242, 0.042005], region: {x_min: 1.224115, y_min: -1.126312, x_max: 3.706294, y_max: 0.807233}}}
  - {box: {x: -2.382856, y: -0.477017, width: 0.615391, height: 0.08, yaw: -2.493701}, motion: {type: rotate, yaw_rate: 0.358703}}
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
