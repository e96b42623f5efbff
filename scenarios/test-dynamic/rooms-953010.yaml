name: rooms-953010
arena: {width: 8, height: 6}
start: {x: 3.222438, y: 2.168782, yaw: -2.801348}
goal: {x: -0.679605, y: 0.787411}
max_steps: 500
obstacles:
  - {box: {x: -0.958005, y: -0.430832, width: 1.108717, height: 0.1, yaw: 0}}
  - {box: {x: 0.615984, y: -0.430832, width: 0.798587, height: 0.1, yaw: 0}}
  - {box: {x: -1.462364, y: -2.429539, width: 0.1, height: 1.240923, yaw: 0}}
  - {box: {x: -1.462364, y: -0.75553, width: 0.1, height: 0.749396, yaw: 0}}
  - {box: {x: 0.965277, y: -2.191507, width: 0.1, height: 1.716985, yaw: 0}}
  - {box: {x: 0.965277, y: -0.504865, width: 0.1, height: 0.248066, yaw: 0}}
  - {box: {x: -1.462364, y: -0.352002, width: 0.1, height: 0.257659, yaw: 0}}
  - {box: {x: -1.462364, y: 1.798742, width: 0.1, height: 2.502515, yaw: 0}}
  - {box: {x: 0.965277, y: -0.072112, width: 0.1, height: 0.817439, yaw: 0}}
  - {box: {x: 0.965277, y: 2.035566, width: 0.1, height: 2.028867, yaw: 0}}
  - {box: {x: 2.482638, y: -0.430832, width: 3.134723, height: 0.1, yaw: 0}}
  - {box: {x: -3.398451, y: -0.430832, width: 1.303099, height: 0.1, yaw: 0}}
  - {box: {x: -1.710162, y: -0.430832, width: 0.595596, height: 0.1, yaw: 0}}
  - {circle: {x: -3.59424, y: -0.073354, radius: 0.262362}}
  - {box: {x: 0.009871, y: -2.103813, width: 0.567727, height: 0.455981, yaw: -0.052421}}
  - {box: {x: 3.041494, y: -1.739807, width: 0.292117, height: 0.24408, yaw: 2.696019}}
  - {circle: {x: -3.987713, y: 1.314568, radius: 0.219962}}
  - {circle: {x: -2.019011, y: -2.234596, radius: 0.240207}}
  - {circle: {x: -3.085893, y: -1.003553, radius: 0.130858}}
  - {circle: {x: 3.362197, y: -0.526696, radius: 0.11823}}
  - {box: {x: -1.63668, y: 2.331992, width: 0.590017, height: 0.193659, yaw: -1.432911}}
  - {circle: {x: 3.889111, y: 2.885408, radius: 0.134478}}
  - {box: {x: -3.290299, y: -0.680616, width: 0.510793, height: 0.378813, yaw: -1.789721}}
  - {circle: {x: -2.880727, y: -1.585813, radius: 0.295296}}
  - {circle: {x: -1.139353, y: -0.780509, radius: 0.214772}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.414555, turn_rate_min: -0.953423, turn_rate_max: 0.953423, change_interval: 1, region: {x_min: -3.739619, y_min: -2.406544, x_max: -0.846362, y_max: -0.558921}}}
  - {circle: {x: 1.855502, y: 1.593637, radius: 0.194365}, motion: {type: waypoints, points: [[2.269444, 1.3858]], speed: 0.387108, mode: ping_pong, pause: 0.776346}}
  - {box: {x: 1.515414, y: -1.46139, width: 0.791128, height: 0.08, yaw: 0.371968}, motion: {type: rotate, yaw_rate: -0.383344}}
  - {circle: {x: -1.144951, y: -0.768025, radius: 0.128623}, motion: {type: waypoints, points: [[-1.12962, -1.61813], [-0.451178, -0.952833]], speed: 0.186363, mode: ping_pong, pause: 0.625895}}
  - {box: {x: -1.448147, y: -1.05597, width: 0.642423, height: 0.08, yaw: 0.853754}, motion: {type: rotate, yaw_rate: 0.33485}}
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
