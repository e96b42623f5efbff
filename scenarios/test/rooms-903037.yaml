name: rooms-903037
arena: {width: 8, height: 6}
start: {x: -1.464984, y: -0.688229, yaw: 0.004029}
goal: {x: 3.045834, y: -0.670056}
max_steps: 500
obstacles:
  - {box: {x: 1.164696, y: 0.287744, width: 2.533789, height: 0.1, yaw: 0}}
  - {box: {x: 3.651185, y: 0.287744, width: 0.79763, height: 0.1, yaw: 0}}
  - {box: {x: -0.052198, y: 0.648563, width: 0.1, height: 0.821639, yaw: 0}}
  - {box: {x: -0.052198, y: 2.392105, width: 0.1, height: 1.31579, yaw: 0}}
  - {box: {x: -0.052198, y: -2.664533, width: 0.1, height: 0.770934, yaw: 0}}
  - {box: {x: -0.052198, y: -0.585317, width: 0.1, height: 1.846122, yaw: 0}}
  - {box: {x: -2.026099, y: 0.287744, width: 4.047802, height: 0.1, yaw: 0}}
  - {circle: {x: 0.845624, y: 0.400856, radius: 0.102467}}
  - {circle: {x: 0.732867, y: -1.02073, radius: 0.168357}}
  - {box: {x: -1.904804, y: -2.069573, width: 0.354144, height: 0.267671, yaw: -2.611964}}
  - {box: {x: -2.683224, y: 1.874768, width: 0.275845, height: 0.21914, yaw: -1.330289}}
  - {circle: {x: -0.297417, y: 1.1662, radius: 0.250674}}
  - {circle: {x: -2.619948, y: 0.17238, radius: 0.137543}}
  - {box: {x: 3.986828, y: 1.249568, width: 0.471045, height: 0.356091, yaw: 1.217185}}
  - {circle: {x: 3.942583, y: -1.225616, radius: 0.139494}}
  - {box: {x: -0.480766, y: 1.861846, width: 0.571043, height: 0.38849, yaw: -1.491614}}
  - {box: {x: 3.448089, y: 2.267053, width: 0.452311, height: 0.366971, yaw: 1.949103}}
  - {box: {x: 1.587753, y: -0.301673, width: 0.234843, height: 0.195155, yaw: -1.672007}}
  - {circle: {x: 0.880283, y: 1.242507, radius: 0.226317}}
  - {box: {x: -3.456009, y: 1.299347, width: 0.541913, height: 0.292751, yaw: -0.872574}}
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
