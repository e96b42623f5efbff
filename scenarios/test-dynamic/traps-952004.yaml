name: traps-952004
arena: {width: 8, height: 5}
start: {x: -2.896803, y: -0.474553, yaw: 0.320488}
goal: {x: 3.072672, y: 1.506902}
max_steps: 562
obstacles:
  - {box: {x: -0.74312, y: -0.3563, width: 1.790506, height: 0.1, yaw: -0.707768}}
  - {box: {x: -1.245424, y: -0.943341, width: 1.790506, height: 0.1, yaw: -0.707768}}
  - {box: {x: -0.276055, y: -1.264367, width: 0.1, height: 0.87261, yaw: -0.707768}}
  - {circle: {x: -1.603493, y: 2.256814, radius: 0.253767}}
  - {circle: {x: -0.977245, y: -2.078831, radius: 0.137875}}
  - {polygon: {points: [[3.570299, -1.34077], [3.296852, -1.521686], [3.077108, -1.809964], [3.34931, -1.792408], [3.676561, -1.785678]]}}
  - {box: {x: -2.17139, y: 0.699418, width: 0.263768, height: 0.161796, yaw: -2.370248}}
  - {circle: {x: 0.07963, y: 1.328281, radius: 0.217146}}
  - {polygon: {points: [[3.455139, -0.180961], [3.600528, -0.223433], [3.723874, -0.129362], [3.714561, 0.034005], [3.572331, 0.113786], [3.405723, -0.014524]]}}
  - {polygon: {points: [[2.537959, -1.087877], [2.499161, -1.35542], [2.495495, -1.673376], [2.753092, -1.546868], [3.007866, -1.460353], [2.737089, -1.303893]]}}
  - {circle: {x: -0.006713, y: -0.662578, radius: 0.246409}}
  - {circle: {x: -1.163659, y: 0.149948, radius: 0.298603}}
  - {circle: {x: 1.995171, y: 0.859007, radius: 0.237267}, motion: {type: waypoints, points: [[1.377595, -0.175507]], speed: 0.438744, mode: loop, pause: 0.634148}}
  - {circle: {x: 0.797638, y: -1.316702, radius: 0.198667}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.38978, turn_rate_min: -1.354808, turn_rate_max: 1.354808, change_interval: 1, region: {x_min: 0.141419, y_min: -1.991734, x_max: 2.007101, y_max: -0.434508}}}
  - {circle: {x: 0.732866, y: -0.97351, radius: 0.141752}, motion: {type: waypoints, points: [[1.200458, -1.569297]], speed: 0.30845, mode: ping_pong, pause: 0.612552}}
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
