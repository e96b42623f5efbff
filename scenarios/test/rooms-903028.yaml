name: rooms-903028
arena: {width: 8, height: 6}
start: {x: -2.836535, y: -0.731123, yaw: -0.206109}
goal: {x: 2.164908, y: -1.776815}
max_steps: 500
obstacles:
  - {box: {x: -0.018457, y: -2.56253, width: 0.1, height: 0.974941, yaw: 0}}
  - {box: {x: -0.018457, y: -0.54462, width: 0.1, height: 1.281682, yaw: 0}}
  - {box: {x: -0.018457, y: 0.461922, width: 0.1, height: 0.931403, yaw: 0}}
  - {box: {x: -0.018457, y: 2.267764, width: 0.1, height: 1.564473, yaw: 0}}
  - {box: {x: 0.329832, y: 0.046221, width: 0.796578, height: 0.1, yaw: 0}}
  - {box: {x: 2.809375, y: 0.046221, width: 2.481249, height: 0.1, yaw: 0}}
  - {box: {x: -2.009228, y: 0.046221, width: 4.081543, height: 0.1, yaw: 0}}
  - {circle: {x: -2.420295, y: 2.109792, radius: 0.175821}}
  - {box: {x: -3.94244, y: 1.048859, width: 0.540055, height: 0.531325, yaw: -1.244767}}
  - {circle: {x: -0.689184, y: -0.495289, radius: 0.173957}}
  - {box: {x: 0.179191, y: 1.730043, width: 0.214085, height: 0.080595, yaw: 1.190448}}
  - {circle: {x: -3.838184, y: 1.899856, radius: 0.191223}}
  - {box: {x: 0.661156, y: -1.463323, width: 0.509851, height: 0.422245, yaw: -1.461379}}
  - {polygon: {points: [[3.849941, 0.188017], [3.771917, 0.273053], [3.565291, 0.260414], [3.494661, 0.153943], [3.666343, -0.079885], [3.773553, -0.054493]]}}
  - {circle: {x: 3.619658, y: 0.799477, radius: 0.131056}}
  - {box: {x: 0.826101, y: 1.423572, width: 0.593696, height: 0.273562, yaw: 3.089426}}
  - {polygon: {points: [[0.612598, -1.10639], [0.535968, -1.417786], [0.84146, -1.331885]]}}
  - {circle: {x: 2.428864, y: -0.369612, radius: 0.193256}}
  - {box: {x: 2.849821, y: -0.078563, width: 0.324106, height: 0.101085, yaw: 1.761285}}
  - {circle: {x: 2.559107, y: -2.294829, radius: 0.113975}}
  - {box: {x: -1.772338, y: -0.649461, width: 0.459704, height: 0.365136, yaw: -1.179416}}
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
