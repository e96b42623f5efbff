name: rooms-903036
arena: {width: 8, height: 6}
start: {x: 2.718524, y: -2.154231, yaw: 1.429782}
goal: {x: 3.166813, y: 1.003705}
max_steps: 500
obstacles:
  - {box: {x: -0.45779, y: 0.798658, width: 0.1, height: 0.899331, yaw: 0}}
  - {box: {x: -0.45779, y: 2.47636, width: 0.1, height: 1.14728, yaw: 0}}
  - {box: {x: -0.45779, y: -1.694201, width: 0.1, height: 2.711597, yaw: 0}}
  - {box: {x: -0.45779, y: 0.341954, width: 0.1, height: 0.214077, yaw: 0}}
  - {box: {x: -3.538071, y: 0.398993, width: 1.023857, height: 0.1, yaw: 0}}
  - {box: {x: -1.292645, y: 0.398993, width: 1.76971, height: 0.1, yaw: 0}}
  - {box: {x: 1.026837, y: 0.398993, width: 3.069254, height: 0.1, yaw: 0}}
  - {box: {x: 3.667981, y: 0.398993, width: 0.764038, height: 0.1, yaw: 0}}
  - {box: {x: 0.991228, y: 0.200371, width: 0.270849, height: 0.144909, yaw: -3.033116}}
  - {box: {x: -1.955487, y: 2.140279, width: 0.331869, height: 0.270323, yaw: -2.60278}}
  - {circle: {x: -2.078957, y: -1.182942, radius: 0.115286}}
  - {polygon: {points: [[1.684259, -1.154172], [2.091103, -0.994953], [1.770423, -0.812458]]}}
  - {circle: {x: -0.260145, y: 0.584359, radius: 0.252449}}
  - {box: {x: -3.701558, y: -1.146855, width: 0.438535, height: 0.394176, yaw: -0.939913}}
  - {circle: {x: 1.8736, y: -2.890805, radius: 0.216516}}
  - {circle: {x: 1.732778, y: -2.187002, radius: 0.270831}}
  - {circle: {x: -0.91219, y: 1.437446, radius: 0.234884}}
  - {polygon: {points: [[-1.651893, 1.470405], [-1.581961, 1.699135], [-1.740858, 1.908195], [-1.978842, 1.902615], [-2.129275, 1.661388], [-1.96982, 1.407524]]}}
  - {box: {x: 1.821846, y: -1.171229, width: 0.32484, height: 0.250384, yaw: 1.721053}}
  - {box: {x: -0.047186, y: 1.081952, width: 0.544648, height: 0.261193, yaw: 1.459124}}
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
