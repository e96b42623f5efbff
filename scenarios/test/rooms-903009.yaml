name: rooms-903009
arena: {width: 8, height: 6}
start: {x: 1.833836, y: 1.859373, yaw: -2.887565}
goal: {x: -0.567557, y: 1.235883}
max_steps: 613
obstacles:
  - {box: {x: -2.348521, y: 0.084989, width: 3.402958, height: 0.1, yaw: 0}}
  - {box: {x: 0.072278, y: 0.084989, width: 0.317862, height: 0.1, yaw: 0}}
  - {box: {x: 0.732787, y: 0.084989, width: 1.203157, height: 0.1, yaw: 0}}
  - {box: {x: 2.99196, y: 0.084989, width: 2.11608, height: 0.1, yaw: 0}}
  - {box: {x: 0.181209, y: -2.553142, width: 0.1, height: 0.993715, yaw: 0}}
  - {box: {x: 0.181209, y: -0.669154, width: 0.1, height: 1.608286, yaw: 0}}
  - {box: {x: 0.181209, y: 1.542494, width: 0.1, height: 3.015011, yaw: 0}}
  - {circle: {x: -0.108009, y: 0.301115, radius: 0.211851}}
  - {polygon: {points: [[3.312464, -1.057224], [3.184775, -1.163946], [3.343384, -1.395641], [3.514106, -1.241389], [3.455416, -1.095449]]}}
  - {circle: {x: 0.21517, y: -0.090838, radius: 0.211924}}
  - {circle: {x: -1.55119, y: 1.92487, radius: 0.244805}}
  - {circle: {x: -0.924647, y: 0.002153, radius: 0.264452}}
  - {box: {x: 0.648954, y: -2.517212, width: 0.229901, height: 0.181774, yaw: 2.624964}}
  - {box: {x: -3.491685, y: 1.48842, width: 0.532163, height: 0.236975, yaw: -2.10808}}
  - {circle: {x: -1.171664, y: 2.249849, radius: 0.17457}}
  - {box: {x: -1.338282, y: 0.652353, width: 0.305554, height: 0.217204, yaw: 2.10635}}
  - {circle: {x: -2.622689, y: 0.816855, radius: 0.235592}}
  - {box: {x: 1.801439, y: -2.565009, width: 0.567497, height: 0.536286, yaw: 0.474945}}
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
