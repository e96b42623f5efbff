name: rooms-903031
arena: {width: 8, height: 6}
start: {x: 2.572787, y: -2.338863, yaw: 2.883631}
goal: {x: -2.117065, y: -1.101493}
max_steps: 500
obstacles:
  - {box: {x: -3.289887, y: 0.33036, width: 1.520226, height: 0.1, yaw: 0}}
  - {box: {x: -1.636894, y: 0.33036, width: 0.589413, height: 0.1, yaw: 0}}
  - {box: {x: 1.284969, y: -2.55219, width: 0.1, height: 0.995619, yaw: 0}}
  - {box: {x: 1.284969, y: -0.559447, width: 0.1, height: 1.879614, yaw: 0}}
  - {box: {x: -1.392188, y: 1.054275, width: 0.1, height: 1.54783, yaw: 0}}
  - {box: {x: -1.392188, y: 2.814259, width: 0.1, height: 0.471482, yaw: 0}}
  - {box: {x: -1.392188, y: -2.286862, width: 0.1, height: 1.526275, yaw: 0}}
  - {box: {x: -1.392188, y: -0.129422, width: 0.1, height: 1.019564, yaw: 0}}
  - {box: {x: 1.879889, y: 0.33036, width: 1.28984, height: 0.1, yaw: 0}}
  - {box: {x: 3.623173, y: 0.33036, width: 0.853654, height: 0.1, yaw: 0}}
  - {box: {x: -0.053609, y: 0.33036, width: 2.777157, height: 0.1, yaw: 0}}
  - {box: {x: 1.284969, y: 1.66518, width: 0.1, height: 2.76964, yaw: 0}}
  - {circle: {x: 1.751158, y: -1.029989, radius: 0.128959}}
  - {circle: {x: -3.74475, y: -1.631611, radius: 0.196729}}
  - {circle: {x: -0.856278, y: 1.342489, radius: 0.235438}}
  - {box: {x: -1.517748, y: -2.189808, width: 0.462667, height: 0.3497, yaw: 0.947756}}
  - {circle: {x: -0.611157, y: -0.846543, radius: 0.216844}}
  - {circle: {x: -2.174792, y: 1.718453, radius: 0.130448}}
  - {box: {x: 1.783811, y: -2.363952, width: 0.337454, height: 0.294882, yaw: 0.002119}}
  - {box: {x: -0.078714, y: -0.763118, width: 0.425242, height: 0.252972, yaw: 0.434002}}
  - {box: {x: -3.88278, y: 2.5308, width: 0.532488, height: 0.217594, yaw: 2.227478}}
  - {polygon: {points: [[-2.705723, 3.130885], [-3.050309, 3.132746], [-2.963497, 2.779052]]}}
  - {box: {x: -0.628687, y: 1.630561, width: 0.2667, height: 0.226662, yaw: -2.518051}}
  - {circle: {x: 1.243428, y: -2.695333, radius: 0.113152}}
  - {box: {x: -2.67931, y: 0.911389, width: 0.424956, height: 0.241171, yaw: -0.777363}}
  - {circle: {x: -2.882157, y: -0.688095, radius: 0.200562}}
  - {box: {x: 1.239449, y: 1.662327, width: 0.212736, height: 0.10952, yaw: -1.617628}}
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
