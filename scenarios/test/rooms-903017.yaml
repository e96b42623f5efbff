name: rooms-903017
arena: {width: 8, height: 6}
start: {x: -1.043681, y: 2.093463, yaw: -0.737416}
goal: {x: 2.366926, y: -1.004603}
max_steps: 753
obstacles:
  - {box: {x: -0.159578, y: -2.209103, width: 0.1, height: 1.681794, yaw: 0}}
  - {box: {x: -0.159578, y: -0.320481, width: 0.1, height: 0.640086, yaw: 0}}
  - {box: {x: -3.817981, y: -0.050438, width: 0.464038, height: 0.1, yaw: 0}}
  - {box: {x: -1.514709, y: -0.050438, width: 2.810261, height: 0.1, yaw: 0}}
  - {box: {x: 1.448395, y: -0.050438, width: 3.315946, height: 0.1, yaw: 0}}
  - {box: {x: 3.863516, y: -0.050438, width: 0.372968, height: 0.1, yaw: 0}}
  - {box: {x: -0.159578, y: 1.474781, width: 0.1, height: 3.150438, yaw: 0}}
  - {box: {x: -1.809666, y: -2.092859, width: 0.275738, height: 0.103432, yaw: -0.638054}}
  - {box: {x: 3.79666, y: -1.455479, width: 0.44196, height: 0.280546, yaw: 0.789558}}
  - {circle: {x: 1.394165, y: 1.323697, radius: 0.203268}}
  - {box: {x: 1.958194, y: -2.056222, width: 0.495423, height: 0.268401, yaw: 2.053057}}
  - {circle: {x: -1.950019, y: -1.71718, radius: 0.194999}}
  - {circle: {x: -3.924817, y: 2.491093, radius: 0.282094}}
  - {circle: {x: -2.132765, y: -0.222117, radius: 0.150099}}
  - {circle: {x: -0.584538, y: -0.903848, radius: 0.142644}}
  - {box: {x: -1.796747, y: -0.918238, width: 0.310846, height: 0.103334, yaw: 2.696425}}
  - {box: {x: 1.127861, y: -0.523579, width: 0.511968, height: 0.415003, yaw: -1.776355}}
  - {circle: {x: -2.348828, y: 1.383358, radius: 0.164515}}
  - {circle: {x: -0.23597, y: -1.755146, radius: 0.128754}}
  - {box: {x: -0.975061, y: 0.893168, width: 0.468916, height: 0.41178, yaw: 2.871538}}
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
