name: rooms-903022
arena: {width: 8, height: 6}
start: {x: 2.978247, y: -1.468256, yaw: 2.946732}
goal: {x: 0.019141, y: -0.884232}
max_steps: 500
obstacles:
  - {box: {x: -1.677316, y: -1.945227, width: 0.1, height: 2.209547, yaw: 0}}
  - {box: {x: -1.677316, y: 0.158134, width: 0.1, height: 0.477808, yaw: 0}}
  - {box: {x: -1.416718, y: 0.347038, width: 0.621196, height: 0.1, yaw: 0}}
  - {box: {x: 0.475494, y: 0.347038, width: 1.789913, height: 0.1, yaw: 0}}
  - {box: {x: 1.32045, y: 0.752311, width: 0.1, height: 0.910545, yaw: 0}}
  - {box: {x: 1.32045, y: 2.504526, width: 0.1, height: 1.090947, yaw: 0}}
  - {box: {x: 1.32045, y: -1.866033, width: 0.1, height: 2.367935, yaw: 0}}
  - {box: {x: 1.32045, y: 0.294642, width: 0.1, height: 0.204793, yaw: 0}}
  - {box: {x: 2.660225, y: 0.347038, width: 2.77955, height: 0.1, yaw: 0}}
  - {box: {x: -1.677316, y: 0.85134, width: 0.1, height: 1.108604, yaw: 0}}
  - {box: {x: -1.677316, y: 2.624587, width: 0.1, height: 0.850826, yaw: 0}}
  - {box: {x: -2.838658, y: 0.347038, width: 2.422684, height: 0.1, yaw: 0}}
  - {box: {x: 2.918551, y: 2.867317, width: 0.427685, height: 0.178448, yaw: 0.459055}}
  - {circle: {x: -3.792843, y: -1.684313, radius: 0.276541}}
  - {polygon: {points: [[2.930914, 2.650327], [2.858491, 2.745589], [2.54103, 2.726365], [2.488244, 2.470298], [2.700564, 2.319204], [2.853179, 2.366238]]}}
  - {box: {x: 1.316006, y: 2.111371, width: 0.381716, height: 0.224978, yaw: 1.734081}}
  - {box: {x: -3.777891, y: 0.15491, width: 0.356059, height: 0.190838, yaw: -1.188637}}
  - {circle: {x: -1.68437, y: 1.23493, radius: 0.249378}}
  - {polygon: {points: [[-2.517538, -2.295506], [-2.685222, -2.211221], [-2.582199, -2.390792]]}}
  - {circle: {x: 1.627219, y: 0.220344, radius: 0.23642}}
  - {box: {x: 1.997206, y: 2.942463, width: 0.423308, height: 0.342034, yaw: -1.415242}}
  - {circle: {x: 1.087048, y: 2.479472, radius: 0.19874}}
  - {circle: {x: 1.370676, y: -2.030754, radius: 0.299889}}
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
