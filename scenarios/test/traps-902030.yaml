name: traps-902030
arena: {width: 8, height: 5}
start: {x: -3.343786, y: 0.645626, yaw: -0.113736}
goal: {x: 3.265893, y: -0.109393}
max_steps: 600
obstacles:
  - {box: {x: -1.433075, y: 1.161287, width: 1.736062, height: 0.1, yaw: 0.261374}}
  - {box: {x: -1.207648, y: 0.318549, width: 1.736062, height: 0.1, yaw: 0.261374}}
  - {box: {x: -0.43351, y: 0.977145, width: 0.1, height: 0.972367, yaw: 0.261374}}
  - {box: {x: -0.637606, y: 1.715157, width: 1.191739, height: 0.1, yaw: 2.687423}}
  - {box: {x: -0.278869, y: 1.09175, width: 0.1, height: 0.805652, yaw: 2.687423}}
  - {circle: {x: 1.755649, y: -1.28555, radius: 0.317715}}
  - {box: {x: 1.619774, y: -0.419987, width: 0.328145, height: 0.210752, yaw: 2.909895}}
  - {polygon: {points: [[-2.788845, -1.838024], [-2.409989, -2.121216], [-2.16558, -1.724469], [-2.474584, -1.491264]]}}
  - {circle: {x: -1.963496, y: -2.036079, radius: 0.101878}}
  - {circle: {x: 0.063632, y: -1.725735, radius: 0.121145}}
  - {circle: {x: -3.317709, y: -2.333951, radius: 0.12315}}
  - {circle: {x: 2.296164, y: -1.722321, radius: 0.110909}}
  - {circle: {x: 1.835353, y: 0.179249, radius: 0.204642}}
  - {box: {x: 1.815383, y: 1.289595, width: 0.236006, height: 0.221401, yaw: 0.380961}}
  - {box: {x: -0.037486, y: 2.169926, width: 0.412031, height: 0.180549, yaw: -0.996197}}
  - {box: {x: -1.828437, y: 2.123634, width: 0.652537, height: 0.606381, yaw: 1.411511}}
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
