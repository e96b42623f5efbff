name: rooms-903001
arena: {width: 8, height: 6}
start: {x: -1.584545, y: 1.026315, yaw: -0.546684}
goal: {x: 2.8226, y: -1.655662}
max_steps: 500
obstacles:
  - {box: {x: 0.045077, y: -2.084769, width: 0.1, height: 1.930461, yaw: 0}}
  - {box: {x: 0.045077, y: 1.317943, width: 0.1, height: 3.464114, yaw: 0}}
  - {circle: {x: -0.435808, y: -2.177901, radius: 0.241726}}
  - {polygon: {points: [[0.392352, 2.492747], [0.645657, 2.589903], [0.587398, 3.012372], [0.167517, 2.887993]]}}
  - {circle: {x: 0.277917, y: 1.855192, radius: 0.265022}}
  - {circle: {x: -2.990915, y: 2.835741, radius: 0.230259}}
  - {circle: {x: 1.122368, y: -1.617089, radius: 0.256739}}
  - {polygon: {points: [[-0.330362, -0.317067], [-0.387889, -0.515489], [-0.227748, -0.61164], [-0.105791, -0.540155], [-0.133004, -0.330135]]}}
  - {circle: {x: -2.077704, y: -0.802891, radius: 0.174343}}
  - {polygon: {points: [[3.397429, 2.537609], [3.743339, 2.655761], [3.456466, 2.881467], [3.337127, 2.742493]]}}
  - {circle: {x: -3.508703, y: 1.910429, radius: 0.106968}}
  - {box: {x: 0.229884, y: 2.814734, width: 0.519013, height: 0.507807, yaw: -2.992784}}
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
