name: rooms-903019
arena: {width: 8, height: 6}
start: {x: -2.247748, y: -1.504773, yaw: 0.416017}
goal: {x: 2.681583, y: 0.673026}
max_steps: 664
obstacles:
  - {box: {x: 1.105406, y: -2.661274, width: 0.1, height: 0.777453, yaw: 0}}
  - {box: {x: 1.105406, y: 0.714811, width: 0.1, height: 4.670378, yaw: 0}}
  - {box: {x: -1.082664, y: -1.653504, width: 0.1, height: 2.792991, yaw: 0}}
  - {box: {x: -1.082664, y: 1.694986, width: 0.1, height: 2.710027, yaw: 0}}
  - {circle: {x: 2.552174, y: -0.696797, radius: 0.223168}}
  - {circle: {x: -1.93886, y: 0.013229, radius: 0.180281}}
  - {box: {x: -3.143933, y: 1.732477, width: 0.38117, height: 0.207373, yaw: -0.254909}}
  - {polygon: {points: [[3.770186, -0.529225], [3.952372, -0.51374], [3.871546, -0.284406]]}}
  - {box: {x: -0.945224, y: 2.279857, width: 0.537244, height: 0.336033, yaw: -0.742869}}
  - {circle: {x: 0.075928, y: -1.755309, radius: 0.290928}}
  - {box: {x: -2.344203, y: -0.198461, width: 0.297696, height: 0.136136, yaw: -2.069242}}
  - {box: {x: -0.171174, y: -2.395101, width: 0.388852, height: 0.35734, yaw: 3.008523}}
  - {circle: {x: -3.296848, y: 2.213657, radius: 0.136852}}
  - {box: {x: 3.200817, y: -1.71158, width: 0.395998, height: 0.235222, yaw: 0.569266}}
  - {box: {x: -1.021023, y: -1.994996, width: 0.297635, height: 0.176421, yaw: 1.501044}}
  - {box: {x: 1.697234, y: -0.827682, width: 0.540035, height: 0.347804, yaw: -1.866937}}
  - {circle: {x: -1.03112, y: -1.941773, radius: 0.270041}}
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
