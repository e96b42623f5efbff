name: traps-902008
arena: {width: 8, height: 5}
start: {x: -3.406584, y: -0.038734, yaw: 0.087439}
goal: {x: 3.362976, y: 0.554705}
max_steps: 605
obstacles:
  - {box: {x: 0.204054, y: 1.600376, width: 1.592576, height: 0.1, yaw: -0.079568}}
  - {box: {x: 0.164656, y: 1.106276, width: 1.592576, height: 0.1, yaw: -0.079568}}
  - {box: {x: 1.027966, y: 1.286059, width: 0.1, height: 0.595668, yaw: -0.079568}}
  - {box: {x: -3.437255, y: 1.349982, width: 0.469627, height: 0.396018, yaw: -1.78222}}
  - {circle: {x: 1.45657, y: -1.380218, radius: 0.233887}}
  - {circle: {x: -1.204553, y: 1.01026, radius: 0.25504}}
  - {box: {x: 3.218249, y: -0.935577, width: 0.285845, height: 0.17309, yaw: -1.55446}}
  - {polygon: {points: [[-1.051957, 1.178117], [-1.125492, 1.292281], [-1.245614, 1.116319]]}}
  - {box: {x: -2.972395, y: 0.91644, width: 0.385953, height: 0.153905, yaw: -0.820497}}
  - {circle: {x: -3.597386, y: -2.467288, radius: 0.194842}}
  - {box: {x: 0.264491, y: 0.291424, width: 0.630616, height: 0.327101, yaw: -1.611343}}
  - {circle: {x: 0.318792, y: 0.976167, radius: 0.153116}}
  - {circle: {x: -3.418336, y: 1.549653, radius: 0.345771}}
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
