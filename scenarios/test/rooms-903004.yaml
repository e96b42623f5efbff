name: rooms-903004
arena: {width: 8, height: 6}
start: {x: -3.226005, y: 2.175186, yaw: -0.54625}
goal: {x: 2.551691, y: -1.337405}
max_steps: 694
obstacles:
  - {box: {x: -1.730107, y: -2.125745, width: 0.1, height: 1.84851, yaw: 0}}
  - {box: {x: -1.730107, y: 1.288457, width: 0.1, height: 3.523086, yaw: 0}}
  - {box: {x: 1.195324, y: -2.858827, width: 0.1, height: 0.382346, yaw: 0}}
  - {box: {x: 1.195324, y: 0.628434, width: 0.1, height: 4.843132, yaw: 0}}
  - {circle: {x: -2.99412, y: -0.83685, radius: 0.196831}}
  - {box: {x: -2.558358, y: -0.638474, width: 0.327931, height: 0.236871, yaw: -2.472879}}
  - {circle: {x: -1.718532, y: 1.808926, radius: 0.147423}}
  - {box: {x: -3.481603, y: 0.589751, width: 0.568352, height: 0.302124, yaw: 2.20025}}
  - {box: {x: -2.51166, y: -0.725411, width: 0.516385, height: 0.297449, yaw: 3.121585}}
  - {box: {x: -1.484968, y: 0.652672, width: 0.213488, height: 0.137224, yaw: -2.200723}}
  - {circle: {x: 3.253578, y: -1.617341, radius: 0.218951}}
  - {box: {x: 1.739019, y: 1.603404, width: 0.416596, height: 0.354605, yaw: -0.222744}}
  - {box: {x: -0.977636, y: -1.919618, width: 0.257517, height: 0.102447, yaw: 2.495024}}
  - {box: {x: -3.690087, y: -1.468346, width: 0.512715, height: 0.394363, yaw: 0.583184}}
  - {box: {x: -1.852487, y: 2.488544, width: 0.533512, height: 0.505094, yaw: 2.205163}}
  - {circle: {x: 3.00581, y: -2.454328, radius: 0.247582}}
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
