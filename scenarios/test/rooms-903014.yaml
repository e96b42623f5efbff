name: rooms-903014
arena: {width: 8, height: 6}
start: {x: -3.393266, y: 1.37046, yaw: -0.542925}
goal: {x: 0.734514, y: -1.120296}
max_steps: 538
obstacles:
  - {box: {x: 0.034099, y: -2.843336, width: 0.1, height: 0.413328, yaw: 0}}
  - {box: {x: 0.034099, y: 0.545148, width: 0.1, height: 5.009703, yaw: 0}}
  - {box: {x: -1.818442, y: 2.068647, width: 0.402239, height: 0.13891, yaw: 0.05454}}
  - {box: {x: 1.249993, y: -0.026635, width: 0.205506, height: 0.069849, yaw: -2.425161}}
  - {circle: {x: -3.133984, y: -1.584897, radius: 0.191035}}
  - {polygon: {points: [[0.664335, 0.33267], [0.453013, 0.089199], [0.508515, -0.123852], [0.797869, -0.23628], [1.019481, -0.044261], [0.860014, 0.318993]]}}
  - {circle: {x: -2.373586, y: -2.214267, radius: 0.223136}}
  - {circle: {x: 0.69813, y: 0.073862, radius: 0.264616}}
  - {circle: {x: -2.778527, y: 1.718161, radius: 0.105852}}
  - {circle: {x: -0.812616, y: 1.589637, radius: 0.194493}}
  - {circle: {x: -3.662924, y: -0.840858, radius: 0.113993}}
  - {circle: {x: 1.454827, y: -2.617106, radius: 0.168984}}
  - {circle: {x: -3.195858, y: -0.770552, radius: 0.252079}}
  - {box: {x: 2.839122, y: 1.260347, width: 0.27393, height: 0.240085, yaw: -1.877953}}
  - {circle: {x: 3.125969, y: 1.694412, radius: 0.222028}}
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
