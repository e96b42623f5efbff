name: mixed-904003
arena: {width: 8, height: 5}
start: {x: -3.160067, y: 1.91972, yaw: -0.122288}
goal: {x: 3.05856, y: 1.155445}
max_steps: 573
obstacles:
  - {box: {x: 0.912398, y: 2.237869, width: 2.332634, height: 0.1, yaw: -0.358285}}
  - {box: {x: 0.71811, y: 1.719, width: 2.332634, height: 0.1, yaw: -0.358285}}
  - {box: {x: 1.954334, y: 1.55191, width: 0.1, height: 0.654051, yaw: -0.358285}}
  - {box: {x: -0.968179, y: 2.011808, width: 1.429255, height: 0.1, yaw: -3.054192}}
  - {box: {x: -0.203133, y: 1.46767, width: 0.1, height: 1.217684, yaw: -3.054192}}
  - {box: {x: -1.287641, y: 2.696101, width: 1.71913, height: 0.1, yaw: 0.412097}}
  - {box: {x: -0.809853, y: 1.603082, width: 1.71913, height: 0.1, yaw: 0.412097}}
  - {box: {x: -0.215329, y: 2.513901, width: 0.1, height: 1.292884, yaw: 0.412097}}
  - {circle: {x: 3.404466, y: 1.895569, radius: 0.205699}}
  - {circle: {x: 1.495918, y: -0.352038, radius: 0.283641}}
  - {circle: {x: 1.717755, y: -2.271263, radius: 0.175873}}
  - {circle: {x: -0.239764, y: 0.064978, radius: 0.345796}}
  - {polygon: {points: [[1.775903, -0.399845], [1.664571, -0.243077], [1.621736, -0.0589], [1.518327, -0.23241], [1.338213, -0.23418], [1.454024, -0.369858], [1.619947, -0.518738]]}}
  - {box: {x: 0.268925, y: -0.002599, width: 0.566583, height: 0.350715, yaw: -0.171157}}
  - {box: {x: -0.524474, y: -1.540762, width: 0.484988, height: 0.408861, yaw: 0.842584}}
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
