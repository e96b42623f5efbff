name: traps-902017
arena: {width: 8, height: 5}
start: {x: -3.391393, y: 0.717945, yaw: -0.235591}
goal: {x: 3.173162, y: -0.85787}
max_steps: 601
obstacles:
  - {box: {x: 0.943614, y: 1.224062, width: 1.639345, height: 0.1, yaw: 1.608469}}
  - {box: {x: 0.39748, y: 0.383223, width: 0.1, height: 1.154831, yaw: 1.608469}}
  - {box: {x: 1.549163, y: -0.573886, width: 0.6692, height: 0.564944, yaw: 3.102542}}
  - {circle: {x: -1.222805, y: -1.067818, radius: 0.126837}}
  - {circle: {x: 2.576658, y: 1.349579, radius: 0.127184}}
  - {box: {x: 1.516442, y: 0.967029, width: 0.388063, height: 0.311576, yaw: 0.835837}}
  - {circle: {x: 1.956435, y: -2.294753, radius: 0.331225}}
  - {polygon: {points: [[-0.566701, -0.08784], [-1.210965, -0.24565], [-0.804212, -0.54142]]}}
  - {box: {x: -0.398584, y: 1.292391, width: 0.508432, height: 0.302602, yaw: -2.065616}}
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
