name: rooms-953011
arena: {width: 8, height: 6}
start: {x: -2.640666, y: 1.386986, yaw: -0.094266}
goal: {x: 2.514502, y: 0.899582}
max_steps: 509
obstacles:
  - {box: {x: 0.577546, y: 0.871681, width: 0.1, height: 2.663406, yaw: 0}}
  - {box: {x: 0.577546, y: 2.927706, width: 0.1, height: 0.244589, yaw: 0}}
  - {box: {x: -2.768393, y: -0.410022, width: 2.563214, height: 0.1, yaw: 0}}
  - {box: {x: 0.002106, y: -0.410022, width: 1.250879, height: 0.1, yaw: 0}}
  - {box: {x: 1.714155, y: -0.410022, width: 2.373218, height: 0.1, yaw: 0}}
  - {box: {x: 3.88456, y: -0.410022, width: 0.33088, height: 0.1, yaw: 0}}
  - {box: {x: 0.577546, y: -1.705011, width: 0.1, height: 2.689978, yaw: 0}}
  - {circle: {x: 0.734812, y: -2.747899, radius: 0.297953}}
  - {circle: {x: -3.240064, y: 2.520802, radius: 0.236711}}
  - {box: {x: 3.651062, y: 0.436341, width: 0.372371, height: 0.161779, yaw: -0.094849}}
  - {polygon: {points: [[-1.941752, -0.035206], [-1.809307, -0.097785], [-1.636718, 0.068287], [-1.810699, 0.246804], [-1.981066, 0.081385]]}}
  - {circle: {x: -3.660975, y: 2.537846, radius: 0.100553}}
  - {circle: {x: 1.328594, y: -1.127812, radius: 0.264572}}
  - {circle: {x: 3.198882, y: -2.123657, radius: 0.143722}}
  - {circle: {x: -0.131457, y: -1.502325, radius: 0.11562}}
  - {box: {x: 1.659243, y: 2.677, width: 0.249364, height: 0.107717, yaw: 1.963351}}
  - {box: {x: 2.679304, y: 0.12783, width: 0.228005, height: 0.138989, yaw: 2.196146}}
  - {box: {x: 3.948229, y: -2.997681, width: 0.286322, height: 0.099287, yaw: 0.78549}}
  - {polygon: {points: [[0.16414, -2.243333], [0.078496, -2.077937], [-0.209638, -2.095632], [-0.238842, -2.373134], [0.039116, -2.450509]]}}
  - {polygon: {points: [[1.317725, 0.780202], [1.46606, 1.169932], [1.179867, 1.327983], [1.0079, 0.842952]]}}
  - {polygon: {points: [[-1.845938, -0.755835], [-2.160053, -1.05385], [-1.649751, -1.178765]]}}
  - {box: {x: 3.623068, y: 2.427166, width: 0.263915, height: 0.138369, yaw: -3.018331}}
  - {circle: {x: 3.327775, y: -1.808573, radius: 0.278677}}
  - {circle: {x: -2.426039, y: -0.814927, radius: 0.196167}, motion: {type: waypoints, points: [[-2.900727, -0.960674], [-2.824232, -1.100586], [-1.213007, -1.369039]], speed: 0.436714, mode: loop, pause: 0.675869}}
  - {circle: {x: 1.95143, y: -0.793611, radius: 0.104018}, motion: {type: linear, velocity: [0.089538, 0.165959], region: {x_min: 1.816362, y_min: -2.627135, x_max: 3.392297, y_max: -0.02098}}}
  - {circle: {x: 2.362881, y: -0.862538, radius: 0.215122}, motion: {type: linear, velocity: [0.321458, 0.064049], region: {x_min: 0.875641, y_min: -1.242362, x_max: 2.732393, y_max: 0.134464}}}
  - {circle: {x: 0.737274, y: -1.207626, radius: 0.223186}, motion: {type: linear, velocity: [-0.115601, -0.184932], region: {x_min: 0.124084, y_min: -1.703742, x_max: 1.766751, y_max: -0.50045}}}
  - {circle: {x: 0.298742, y: 1.888568, radius: 0.229484}, motion: {type: linear, velocity: [0.186214, -0.009163], region: {x_min: -2.058214, y_min: 0.647978, x_max: 0.777282, y_max: 2.534986}}}
  - {circle: {x: 1.089499, y: -1.12959, radius: 0.136196}, motion: {type: linear, velocity: [0.123818, 0.00963], region: {x_min: 0.466274, y_min: -2.778699, x_max: 1.496327, y_max: -0.654463}}}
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
