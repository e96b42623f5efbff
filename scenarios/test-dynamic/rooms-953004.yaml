name: rooms-953004
arena: {width: 8, height: 6}
start: {x: 3.178357, y: 0.529095, yaw: -2.879207}
goal: {x: -2.681533, y: -1.044742}
max_steps: 686
obstacles:
  - {box: {x: -1.664095, y: -2.833132, width: 0.1, height: 0.433737, yaw: 0}}
  - {box: {x: -1.664095, y: -0.926066, width: 0.1, height: 1.783492, yaw: 0}}
  - {box: {x: 1.700906, y: 0.049929, width: 0.1, height: 0.368497, yaw: 0}}
  - {box: {x: 1.700906, y: 2.066755, width: 0.1, height: 1.966491, yaw: 0}}
  - {box: {x: 2.275166, y: -0.08432, width: 1.24852, height: 0.1, yaw: 0}}
  - {box: {x: 3.911565, y: -0.08432, width: 0.276871, height: 0.1, yaw: 0}}
  - {box: {x: -0.498446, y: -0.08432, width: 2.431297, height: 0.1, yaw: 0}}
  - {box: {x: 1.674616, y: -0.08432, width: 0.15258, height: 0.1, yaw: 0}}
  - {box: {x: -3.720837, y: -0.08432, width: 0.658326, height: 0.1, yaw: 0}}
  - {box: {x: -2.064705, y: -0.08432, width: 0.90122, height: 0.1, yaw: 0}}
  - {box: {x: 1.700906, y: -2.698729, width: 0.1, height: 0.702541, yaw: 0}}
  - {box: {x: 1.700906, y: -0.81787, width: 0.1, height: 1.5671, yaw: 0}}
  - {box: {x: -1.664095, y: 1.45784, width: 0.1, height: 3.18432, yaw: 0}}
  - {box: {x: 0.949769, y: 2.644156, width: 0.239991, height: 0.192352, yaw: 0.60876}}
  - {box: {x: 3.963495, y: -1.412255, width: 0.37367, height: 0.355008, yaw: -0.734604}}
  - {circle: {x: -3.553793, y: -2.961583, radius: 0.123774}}
  - {polygon: {points: [[-1.771176, 2.654161], [-1.491302, 2.631603], [-1.679716, 3.022664]]}}
  - {box: {x: 1.268386, y: 0.635432, width: 0.590807, height: 0.543135, yaw: 1.2993}}
  - {polygon: {points: [[-0.538041, 1.926389], [-0.726017, 2.078251], [-1.039362, 1.832334], [-0.768891, 1.56024], [-0.61407, 1.617713]]}}
  - {circle: {x: 0.189099, y: -0.360786, radius: 0.219504}}
  - {box: {x: 2.852156, y: -2.54098, width: 0.206061, height: 0.099259, yaw: 0.02826}}
  - {circle: {x: 1.473499, y: -2.470561, radius: 0.244702}}
  - {polygon: {points: [[-0.331324, 2.53511], [-0.499051, 2.568253], [-0.497243, 2.316431]]}}
  - {circle: {x: -1.36503, y: -1.941879, radius: 0.287066}}
  - {box: {x: 3.42223, y: -1.503416, width: 0.3972, height: 0.36345, yaw: 2.623869}}
  - {circle: {x: -0.34515, y: 0.771786, radius: 0.125561}, motion: {type: linear, velocity: [0.355629, -0.094538], region: {x_min: -2.407306, y_min: 0.204342, x_max: -0.173281, y_max: 1.394998}}}
  - {circle: {x: 0.63191, y: 0.794906, radius: 0.143274}, motion: {type: linear, velocity: [0.154135, -0.191316], region: {x_min: -0.072575, y_min: 0.06417, x_max: 1.674312, y_max: 2.025653}}}
  - {circle: {x: 1.29215, y: 0.529062, radius: 0.206064}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.295181, turn_rate_min: -0.385337, turn_rate_max: 0.385337, change_interval: 1, region: {x_min: -0.008425, y_min: -0.874992, x_max: 2.124051, y_max: 1.317389}}}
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
