name: rooms-903012
arena: {width: 8, height: 6}
start: {x: 0.640014, y: 0.8968, yaw: 2.779902}
goal: {x: -2.842592, y: 2.214391}
max_steps: 500
obstacles:
  - {box: {x: 0.859413, y: -0.157301, width: 2.956284, height: 0.1, yaw: 0}}
  - {box: {x: 3.595503, y: -0.157301, width: 0.908994, height: 0.1, yaw: 0}}
  - {box: {x: -0.568729, y: -2.272688, width: 0.1, height: 1.554623, yaw: 0}}
  - {box: {x: -0.568729, y: -0.364754, width: 0.1, height: 0.514906, yaw: 0}}
  - {box: {x: -0.568729, y: 0.274127, width: 0.1, height: 0.962855, yaw: 0}}
  - {box: {x: -0.568729, y: 2.272784, width: 0.1, height: 1.554431, yaw: 0}}
  - {box: {x: -2.284364, y: -0.157301, width: 3.531271, height: 0.1, yaw: 0}}
  - {box: {x: 3.253331, y: -1.11213, width: 0.358008, height: 0.217679, yaw: 0.010402}}
  - {box: {x: -3.75807, y: -2.435534, width: 0.453907, height: 0.272929, yaw: 2.340851}}
  - {box: {x: -1.477206, y: -0.675472, width: 0.250796, height: 0.100716, yaw: 1.47208}}
  - {box: {x: -3.30179, y: -0.222444, width: 0.473907, height: 0.354386, yaw: 2.11198}}
  - {circle: {x: -2.087477, y: -2.628882, radius: 0.123213}}
  - {circle: {x: 3.840792, y: 2.662942, radius: 0.182878}}
  - {box: {x: -1.199642, y: 1.463948, width: 0.369314, height: 0.264809, yaw: -2.25305}}
  - {box: {x: 2.394918, y: -0.676259, width: 0.516607, height: 0.356628, yaw: 1.074085}}
  - {box: {x: 1.526241, y: -1.56923, width: 0.431906, height: 0.163893, yaw: 3.099504}}
  - {box: {x: 2.808587, y: 2.656731, width: 0.297205, height: 0.249741, yaw: -2.172264}}
  - {polygon: {points: [[0.311873, -1.137294], [0.571228, -1.174361], [0.414889, -0.980605]]}}
  - {box: {x: 0.840885, y: -1.801541, width: 0.412858, height: 0.204661, yaw: -0.139966}}
  - {box: {x: 3.648463, y: -2.2726, width: 0.574819, height: 0.559038, yaw: 0.658614}}
  - {circle: {x: -0.299602, y: -1.212215, radius: 0.254081}}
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
