name: rooms-903013
arena: {width: 8, height: 6}
start: {x: -2.179351, y: -0.937628, yaw: 0.447343}
goal: {x: 2.913254, y: 1.505713}
max_steps: 670
obstacles:
  - {box: {x: 0.575193, y: 0.450941, width: 0.1, height: 0.65001, yaw: 0}}
  - {box: {x: 0.575193, y: 2.227082, width: 0.1, height: 1.645837, yaw: 0}}
  - {box: {x: 0.575193, y: -2.934623, width: 0.1, height: 0.230755, yaw: 0}}
  - {box: {x: 0.575193, y: -0.860202, width: 0.1, height: 2.172277, yaw: 0}}
  - {box: {x: 1.669898, y: 0.175936, width: 2.28941, height: 0.1, yaw: 0}}
  - {box: {x: 3.857787, y: 0.175936, width: 0.384426, height: 0.1, yaw: 0}}
  - {box: {x: -3.664859, y: 0.175936, width: 0.770283, height: 0.1, yaw: 0}}
  - {box: {x: -0.881256, y: 0.175936, width: 3.012898, height: 0.1, yaw: 0}}
  - {circle: {x: 1.927775, y: -1.125406, radius: 0.143533}}
  - {circle: {x: -3.306794, y: 0.148213, radius: 0.272344}}
  - {circle: {x: -3.926733, y: -1.836305, radius: 0.296223}}
  - {polygon: {points: [[-2.738392, 0.852984], [-2.700779, 0.996403], [-2.812492, 1.125498], [-2.954047, 1.112339], [-3.014836, 0.874404], [-2.899827, 0.795466]]}}
  - {box: {x: -3.450816, y: -2.777901, width: 0.47985, height: 0.440742, yaw: 1.521205}}
  - {box: {x: 1.59473, y: -2.260572, width: 0.585887, height: 0.392263, yaw: -1.019278}}
  - {box: {x: -2.951648, y: 1.111893, width: 0.314415, height: 0.240583, yaw: -2.80033}}
  - {box: {x: 0.480005, y: 1.001694, width: 0.38387, height: 0.2917, yaw: -2.057236}}
  - {circle: {x: 2.182432, y: -0.116943, radius: 0.208837}}
  - {box: {x: -1.697923, y: -2.908464, width: 0.410385, height: 0.169505, yaw: -3.060607}}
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
