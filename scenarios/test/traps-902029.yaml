name: traps-902029
arena: {width: 8, height: 5}
start: {x: -3.407384, y: 0.737748, yaw: -0.177668}
goal: {x: 3.284461, y: -0.46385}
max_steps: 623
obstacles:
  - {box: {x: 0.129789, y: -0.295287, width: 1.712557, height: 0.1, yaw: -0.551978}}
  - {box: {x: -0.49007, y: -1.301831, width: 1.712557, height: 0.1, yaw: -0.551978}}
  - {box: {x: 0.591546, y: -1.273786, width: 0.1, height: 1.282098, yaw: -0.551978}}
  - {box: {x: 0.25841, y: -0.009517, width: 2.440397, height: 0.1, yaw: -0.231625}}
  - {box: {x: 0.152694, y: -0.457736, width: 2.440397, height: 0.1, yaw: -0.231625}}
  - {box: {x: 1.44183, y: -0.525212, width: 0.1, height: 0.560518, yaw: -0.231625}}
  - {box: {x: 0.786634, y: 0.215716, width: 1.24078, height: 0.1, yaw: 1.964445}}
  - {box: {x: 0.424954, y: -0.60627, width: 0.1, height: 1.298597, yaw: 1.964445}}
  - {box: {x: -2.217564, y: -1.90141, width: 0.602101, height: 0.390793, yaw: 1.166151}}
  - {box: {x: -2.051797, y: 0.526682, width: 0.433573, height: 0.211538, yaw: -2.895483}}
  - {circle: {x: 0.723651, y: -0.877323, radius: 0.153367}}
  - {polygon: {points: [[3.70248, 2.14277], [3.746348, 1.734676], [4.100485, 1.884435], [3.892815, 2.199517]]}}
  - {circle: {x: 3.37776, y: 1.90833, radius: 0.306318}}
  - {circle: {x: 3.628296, y: 0.233123, radius: 0.163788}}
  - {circle: {x: -1.248676, y: 1.042894, radius: 0.2748}}
  - {circle: {x: 3.473932, y: 1.73037, radius: 0.297967}}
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
