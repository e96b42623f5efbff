name: rooms-903010
arena: {width: 8, height: 6}
start: {x: 0.284119, y: 1.75048, yaw: -2.573666}
goal: {x: -2.896073, y: -0.278635}
max_steps: 516
obstacles:
  - {box: {x: -1.03712, y: -2.683913, width: 0.1, height: 0.732174, yaw: 0}}
  - {box: {x: -1.03712, y: 0.814514, width: 0.1, height: 4.470972, yaw: 0}}
  - {box: {x: 1.322208, y: -1.934047, width: 0.1, height: 2.231906, yaw: 0}}
  - {box: {x: 1.322208, y: 1.565193, width: 0.1, height: 2.969614, yaw: 0}}
  - {polygon: {points: [[-1.7851, 0.321799], [-1.650285, 0.364975], [-1.781726, 0.584974]]}}
  - {box: {x: -2.817452, y: -1.131152, width: 0.243743, height: 0.075758, yaw: -0.371588}}
  - {circle: {x: 3.033125, y: 0.892694, radius: 0.158049}}
  - {box: {x: -2.286421, y: -2.098511, width: 0.30273, height: 0.19487, yaw: 2.247241}}
  - {polygon: {points: [[-2.548877, -1.509799], [-2.808628, -1.58177], [-2.861945, -1.934915], [-2.577507, -2.079525], [-2.37186, -1.955581], [-2.36693, -1.63644]]}}
  - {box: {x: 1.60908, y: -1.430662, width: 0.500076, height: 0.31746, yaw: 1.416075}}
  - {box: {x: 1.956937, y: 2.716275, width: 0.20622, height: 0.182495, yaw: 2.089574}}
  - {box: {x: 3.084135, y: 1.210883, width: 0.522389, height: 0.488798, yaw: 1.061372}}
  - {box: {x: -1.653257, y: 0.599142, width: 0.546993, height: 0.478356, yaw: -1.983899}}
  - {box: {x: -3.518762, y: 1.153524, width: 0.5832, height: 0.394233, yaw: 0.449066}}
  - {circle: {x: 1.17467, y: 0.861427, radius: 0.247687}}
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
