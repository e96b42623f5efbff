name: traps-902001
arena: {width: 8, height: 5}
start: {x: -3.007107, y: 0.825683, yaw: 0.112407}
goal: {x: 3.108379, y: 1.516015}
max_steps: 570
obstacles:
  - {box: {x: -0.79797, y: 0.841093, width: 1.612396, height: 0.1, yaw: -1.464609}}
  - {box: {x: -0.239544, y: 1.711379, width: 0.1, height: 1.295039, yaw: -1.464609}}
  - {box: {x: -0.94409, y: 0.65159, width: 1.286428, height: 0.1, yaw: 0.542899}}
  - {box: {x: -0.518355, y: -0.053996, width: 1.286428, height: 0.1, yaw: 0.542899}}
  - {box: {x: -0.137683, y: 0.656926, width: 0.1, height: 0.924077, yaw: 0.542899}}
  - {circle: {x: 0.677422, y: 0.237067, radius: 0.182104}}
  - {box: {x: 2.278812, y: -0.805892, width: 0.611177, height: 0.537685, yaw: 2.203522}}
  - {circle: {x: -0.777339, y: 1.508326, radius: 0.118194}}
  - {box: {x: 3.192189, y: -0.51215, width: 0.341182, height: 0.208919, yaw: -1.909557}}
  - {circle: {x: 2.09966, y: -0.468356, radius: 0.230488}}
  - {polygon: {points: [[1.183309, 1.963164], [1.219074, 1.743397], [1.145393, 1.585874], [1.35803, 1.585697], [1.583039, 1.560891], [1.514008, 1.750522], [1.562443, 1.966066], [1.382061, 1.841338]]}}
  - {box: {x: -0.759485, y: -1.340872, width: 0.570718, height: 0.180402, yaw: -0.654616}}
  - {circle: {x: -0.187909, y: 1.559629, radius: 0.339164}}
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
