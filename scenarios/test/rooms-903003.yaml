name: rooms-903003
arena: {width: 8, height: 6}
start: {x: -1.026209, y: 1.278011, yaw: -1.956573}
goal: {x: -1.98049, y: -1.071705}
max_steps: 500
obstacles:
  - {box: {x: -0.386643, y: -2.668796, width: 0.1, height: 0.762409, yaw: 0}}
  - {box: {x: -0.386643, y: -0.626193, width: 0.1, height: 1.912211, yaw: 0}}
  - {box: {x: -3.005447, y: 0.279912, width: 2.089107, height: 0.1, yaw: 0}}
  - {box: {x: -0.839477, y: 0.279912, width: 1.005668, height: 0.1, yaw: 0}}
  - {box: {x: -0.386643, y: 0.651974, width: 0.1, height: 0.844124, yaw: 0}}
  - {box: {x: -0.386643, y: 2.357232, width: 0.1, height: 1.385536, yaw: 0}}
  - {box: {x: 1.806678, y: 0.279912, width: 4.486643, height: 0.1, yaw: 0}}
  - {circle: {x: -3.930213, y: -2.410175, radius: 0.293912}}
  - {circle: {x: -2.243057, y: -1.935068, radius: 0.193044}}
  - {circle: {x: 2.339952, y: 1.137569, radius: 0.102358}}
  - {polygon: {points: [[-3.14822, -2.749568], [-2.998026, -2.675797], [-2.977507, -2.453231], [-3.136875, -2.349535], [-3.332722, -2.459802], [-3.321626, -2.65813]]}}
  - {circle: {x: 0.508449, y: 0.41633, radius: 0.286389}}
  - {circle: {x: 1.17258, y: -2.364448, radius: 0.198964}}
  - {circle: {x: 0.643282, y: 0.982188, radius: 0.152844}}
  - {circle: {x: -3.394497, y: 0.360046, radius: 0.123999}}
  - {box: {x: -0.070282, y: 2.51209, width: 0.422175, height: 0.191762, yaw: -0.434522}}
  - {box: {x: -0.055513, y: -0.751043, width: 0.3408, height: 0.299749, yaw: 0.82189}}
  - {box: {x: 0.210193, y: 0.744118, width: 0.578656, height: 0.537265, yaw: -0.610531}}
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
