name: traps-902022
arena: {width: 8, height: 5}
start: {x: -3.448357, y: -1.691052, yaw: 0.403816}
goal: {x: 2.913087, y: 1.027183}
max_steps: 626
obstacles:
  - {box: {x: -1.367744, y: 0.060405, width: 2.488991, height: 0.1, yaw: 0.916207}}
  - {box: {x: -0.999824, y: -0.221963, width: 2.488991, height: 0.1, yaw: 0.916207}}
  - {box: {x: -0.395652, y: 0.946142, width: 0.1, height: 0.563784, yaw: 0.916207}}
  - {box: {x: 1.097877, y: 1.251908, width: 1.33779, height: 0.1, yaw: 0.642733}}
  - {box: {x: 0.279216, y: 1.229236, width: 0.1, height: 0.945092, yaw: 0.642733}}
  - {box: {x: -0.791471, y: -0.055126, width: 2.50047, height: 0.1, yaw: 0.830788}}
  - {box: {x: -0.367858, y: -0.441929, width: 2.50047, height: 0.1, yaw: 0.830788}}
  - {box: {x: 0.297076, y: 0.711648, width: 0.1, height: 0.673642, yaw: 0.830788}}
  - {circle: {x: -3.348735, y: 0.347237, radius: 0.138586}}
  - {circle: {x: 1.691075, y: 1.845256, radius: 0.133478}}
  - {circle: {x: 1.260785, y: 1.652482, radius: 0.113434}}
  - {box: {x: -2.100695, y: 1.968903, width: 0.341582, height: 0.265044, yaw: -2.575464}}
  - {circle: {x: 3.858178, y: 1.959882, radius: 0.25864}}
  - {circle: {x: 1.350984, y: 2.454537, radius: 0.309734}}
  - {box: {x: -2.649758, y: -1.148157, width: 0.688862, height: 0.323439, yaw: 1.002612}}
  - {polygon: {points: [[-2.985484, 2.167894], [-2.928813, 1.934148], [-2.50212, 1.915423], [-2.441991, 2.212605], [-2.637402, 2.386725]]}}
  - {polygon: {points: [[1.648282, 0.605538], [1.752339, 0.742258], [1.731184, 0.95048], [1.608238, 0.861313], [1.49448, 0.726118]]}}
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
