name: traps-902020
arena: {width: 8, height: 5}
start: {x: -3.259263, y: 1.259605, yaw: 0.014594}
goal: {x: 3.072259, y: 1.352014}
max_steps: 639
obstacles:
  - {box: {x: -0.244113, y: 1.934188, width: 1.782126, height: 0.1, yaw: 2.427435}}
  - {box: {x: 0.090015, y: 0.959227, width: 0.1, height: 1.035754, yaw: 2.427435}}
  - {box: {x: 0.805872, y: 0.94429, width: 2.157139, height: 0.1, yaw: -0.518414}}
  - {box: {x: 0.556024, y: 0.506312, width: 2.157139, height: 0.1, yaw: -0.518414}}
  - {box: {x: 1.66123, y: 0.166092, width: 0.1, height: 0.604231, yaw: -0.518414}}
  - {circle: {x: 1.276315, y: 1.882002, radius: 0.252278}}
  - {circle: {x: 0.304184, y: 1.727032, radius: 0.308521}}
  - {box: {x: -3.423729, y: -0.161194, width: 0.220253, height: 0.157002, yaw: 2.168988}}
  - {box: {x: 2.037938, y: 0.464323, width: 0.259768, height: 0.097612, yaw: 0.694719}}
  - {polygon: {points: [[2.212078, 1.366087], [1.960677, 1.480593], [1.791389, 1.674347], [1.779638, 1.447848], [1.543464, 1.307903], [1.788269, 1.25451], [1.931298, 1.018216], [2.015847, 1.219903]]}}
  - {circle: {x: -2.333728, y: 1.374188, radius: 0.133521}}
  - {circle: {x: -2.057406, y: -0.135999, radius: 0.233392}}
  - {circle: {x: -2.421029, y: 1.408808, radius: 0.137092}}
  - {box: {x: -3.072782, y: -0.573818, width: 0.403748, height: 0.271693, yaw: 2.871266}}
  - {box: {x: -0.268475, y: 1.823143, width: 0.526078, height: 0.249469, yaw: -1.621781}}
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
