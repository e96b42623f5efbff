name: mixed-904008
arena: {width: 8, height: 6}
start: {x: 0.109603, y: -1.600049, yaw: 1.046065}
goal: {x: 2.18539, y: 1.985932}
max_steps: 500
obstacles:
  - {box: {x: -3.932032, y: 0.367894, width: 0.235937, height: 0.1, yaw: 0}}
  - {box: {x: -2.114365, y: 0.367894, width: 2.143757, height: 0.1, yaw: 0}}
  - {box: {x: 1.099981, y: -2.646586, width: 0.1, height: 0.806827, yaw: 0}}
  - {box: {x: 1.099981, y: -0.496292, width: 0.1, height: 1.828372, yaw: 0}}
  - {box: {x: -0.825338, y: 0.367894, width: 0.634299, height: 0.1, yaw: 0}}
  - {box: {x: 0.767288, y: 0.367894, width: 0.765387, height: 0.1, yaw: 0}}
  - {box: {x: -1.092487, y: 0.439344, width: 0.1, height: 0.242901, yaw: 0}}
  - {box: {x: -1.092487, y: 2.177181, width: 0.1, height: 1.745639, yaw: 0}}
  - {box: {x: 1.832491, y: 0.367894, width: 1.56502, height: 0.1, yaw: 0}}
  - {box: {x: 3.690505, y: 0.367894, width: 0.718991, height: 0.1, yaw: 0}}
  - {box: {x: 1.099981, y: 1.683947, width: 0.1, height: 2.732106, yaw: 0}}
  - {box: {x: -1.092487, y: -1.316053, width: 0.1, height: 3.467894, yaw: 0}}
  - {box: {x: -2.562875, y: 0.204001, width: 0.515477, height: 0.245539, yaw: -0.069967}}
  - {box: {x: 3.938278, y: -2.365718, width: 0.577848, height: 0.275668, yaw: 0.667684}}
  - {circle: {x: 2.263458, y: 0.11622, radius: 0.210689}}
  - {circle: {x: -0.74721, y: -0.177211, radius: 0.222401}}
  - {circle: {x: -3.172358, y: 1.569198, radius: 0.207265}}
  - {box: {x: 3.891643, y: 2.039402, width: 0.237436, height: 0.230455, yaw: -2.608312}}
  - {box: {x: 1.151101, y: 0.744347, width: 0.361849, height: 0.273568, yaw: 1.424194}}
  - {circle: {x: 3.964078, y: -2.521322, radius: 0.277602}}
  - {box: {x: -3.931994, y: 1.759503, width: 0.240029, height: 0.200642, yaw: -0.175766}}
  - {box: {x: 1.992342, y: -1.23389, width: 0.210141, height: 0.190399, yaw: -2.875561}}
  - {circle: {x: -2.733379, y: -0.863508, radius: 0.159696}}
  - {circle: {x: -1.370029, y: -2.565292, radius: 0.247139}}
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
