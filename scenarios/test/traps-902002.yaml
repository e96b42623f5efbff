name: traps-902002
arena: {width: 8, height: 5}
start: {x: -2.917261, y: 1.688327, yaw: -0.424676}
goal: {x: 3.215384, y: -1.084809}
max_steps: 617
obstacles:
  - {box: {x: -1.348241, y: 1.795101, width: 1.741845, height: 0.1, yaw: 2.311276}}
  - {box: {x: -1.156661, y: 0.79032, width: 0.1, height: 1.072906, yaw: 2.311276}}
  - {box: {x: -1.661091, y: 1.882744, width: 1.554239, height: 0.1, yaw: 2.937918}}
  - {box: {x: -1.035212, y: 1.071064, width: 0.1, height: 1.336613, yaw: 2.937918}}
  - {box: {x: 0.303353, y: 2.113397, width: 0.562897, height: 0.452149, yaw: -2.423051}}
  - {polygon: {points: [[-0.615405, 0.760556], [-0.600123, 0.89975], [-0.63595, 1.025416], [-0.720858, 0.906545], [-0.811624, 0.832163]]}}
  - {circle: {x: 3.220867, y: -0.267168, radius: 0.173952}}
  - {box: {x: 3.029903, y: 2.076086, width: 0.421664, height: 0.259217, yaw: 2.455326}}
  - {box: {x: 2.191755, y: -1.925926, width: 0.223606, height: 0.097172, yaw: 2.03327}}
  - {box: {x: -3.992343, y: 1.946019, width: 0.63083, height: 0.49033, yaw: -2.373978}}
  - {circle: {x: 3.838877, y: 1.909579, radius: 0.246415}}
  - {box: {x: 2.058885, y: -0.837399, width: 0.604387, height: 0.331498, yaw: -1.705217}}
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
