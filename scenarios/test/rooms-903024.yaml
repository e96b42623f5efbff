name: rooms-903024
arena: {width: 8, height: 6}
start: {x: -1.609552, y: 1.475788, yaw: -0.983754}
goal: {x: 0.387176, y: -1.525542}
max_steps: 500
obstacles:
  - {box: {x: -0.371671, y: -2.738746, width: 0.1, height: 0.622509, yaw: 0}}
  - {box: {x: -0.371671, y: 0.657103, width: 0.1, height: 4.785794, yaw: 0}}
  - {circle: {x: -0.152428, y: -2.18036, radius: 0.161351}}
  - {polygon: {points: [[3.442496, -2.99409], [3.557553, -3.171899], [3.999017, -2.998269], [3.952352, -2.775083], [3.509568, -2.75062]]}}
  - {circle: {x: 3.522258, y: -1.374529, radius: 0.191866}}
  - {circle: {x: -3.869217, y: 0.943137, radius: 0.156828}}
  - {circle: {x: 0.851997, y: 1.822552, radius: 0.252433}}
  - {circle: {x: -2.594708, y: -1.982945, radius: 0.124578}}
  - {box: {x: -2.71088, y: 0.374618, width: 0.509176, height: 0.272583, yaw: -2.408547}}
  - {box: {x: -2.290811, y: -1.965121, width: 0.452596, height: 0.230625, yaw: -1.017509}}
  - {polygon: {points: [[-0.110331, -2.423721], [-0.51147, -2.516275], [-0.384907, -2.929443], [-0.216494, -2.951143], [0.022768, -2.656063]]}}
  - {box: {x: 1.270185, y: 0.198124, width: 0.578287, height: 0.254097, yaw: -1.659832}}
  - {box: {x: 1.174391, y: 0.679386, width: 0.562461, height: 0.514103, yaw: 0.68081}}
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
