name: rooms-903032
arena: {width: 8, height: 6}
start: {x: -2.564849, y: -0.78853, yaw: 0.712313}
goal: {x: 0.097065, y: 1.510187}
max_steps: 500
obstacles:
  - {box: {x: -1.274901, y: -2.624886, width: 0.1, height: 0.850228, yaw: 0}}
  - {box: {x: -1.274901, y: 0.723158, width: 0.1, height: 4.653685, yaw: 0}}
  - {box: {x: 1.564056, y: -1.272423, width: 0.1, height: 3.555155, yaw: 0}}
  - {box: {x: 1.564056, y: 2.052668, width: 0.1, height: 1.994665, yaw: 0}}
  - {box: {x: 2.169869, y: 1.878406, width: 0.471619, height: 0.261423, yaw: 1.882522}}
  - {circle: {x: 2.659405, y: 1.22318, radius: 0.191492}}
  - {box: {x: -1.169333, y: 0.797197, width: 0.522517, height: 0.345325, yaw: -0.136343}}
  - {box: {x: 0.816503, y: -0.017279, width: 0.578093, height: 0.280622, yaw: -0.616935}}
  - {box: {x: -2.467576, y: -1.668528, width: 0.340487, height: 0.217413, yaw: 0.227896}}
  - {polygon: {points: [[-3.227894, -0.876411], [-3.427628, -0.392029], [-3.528571, -0.754861]]}}
  - {box: {x: -3.760222, y: 0.048891, width: 0.219679, height: 0.195296, yaw: 2.885164}}
  - {box: {x: -1.666462, y: -1.624894, width: 0.304308, height: 0.145384, yaw: -1.511212}}
  - {circle: {x: -2.181531, y: 1.185821, radius: 0.216569}}
  - {polygon: {points: [[2.76052, 2.326526], [2.54598, 2.252133], [2.50101, 2.086341], [2.632885, 1.919331], [2.926072, 2.134442]]}}
  - {box: {x: -0.685244, y: -0.207886, width: 0.329778, height: 0.205749, yaw: -1.930504}}
  - {box: {x: -3.054998, y: 0.716156, width: 0.591072, height: 0.18075, yaw: -0.573808}}
  - {box: {x: 3.983596, y: 1.386448, width: 0.5767, height: 0.374287, yaw: 2.934553}}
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
