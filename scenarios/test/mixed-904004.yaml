name: mixed-904004
arena: {width: 8, height: 6}
start: {x: -3.003701, y: 0.937711, yaw: -0.040762}
goal: {x: 2.612386, y: 0.708661}
max_steps: 637
obstacles:
  - {box: {x: 1.176394, y: -2.436866, width: 0.1, height: 1.226268, yaw: 0}}
  - {box: {x: 1.176394, y: 1.031186, width: 0.1, height: 4.037628, yaw: 0}}
  - {box: {x: -0.985643, y: -1.233235, width: 0.1, height: 3.633529, yaw: 0}}
  - {box: {x: -0.985643, y: 2.14323, width: 0.1, height: 1.81354, yaw: 0}}
  - {circle: {x: -1.363298, y: -0.630967, radius: 0.234918}}
  - {circle: {x: 1.914271, y: 2.306671, radius: 0.234639}}
  - {box: {x: -0.106357, y: -1.241836, width: 0.404884, height: 0.36478, yaw: 2.259614}}
  - {box: {x: 3.784616, y: 0.073224, width: 0.421151, height: 0.383241, yaw: 0.843884}}
  - {circle: {x: -0.768951, y: -1.145518, radius: 0.121151}}
  - {circle: {x: -2.503986, y: 0.121786, radius: 0.282838}}
  - {box: {x: 0.635907, y: -0.37814, width: 0.420513, height: 0.293159, yaw: 0.778665}}
  - {box: {x: 3.783681, y: 0.140085, width: 0.383853, height: 0.367026, yaw: 1.150375}}
  - {circle: {x: 0.575652, y: 0.192754, radius: 0.216145}}
  - {polygon: {points: [[0.528201, 2.546064], [0.109743, 2.294698], [0.670876, 2.201166]]}}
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
