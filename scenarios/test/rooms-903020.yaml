name: rooms-903020
arena: {width: 8, height: 6}
start: {x: 0.540132, y: -0.715583, yaw: 1.092994}
goal: {x: 2.098295, y: 2.293498}
max_steps: 500
obstacles:
  - {box: {x: -1.268569, y: 0.546725, width: 0.1, height: 1.226213, yaw: 0}}
  - {box: {x: -1.268569, y: 2.457479, width: 0.1, height: 1.185041, yaw: 0}}
  - {box: {x: 1.232049, y: -2.394604, width: 0.1, height: 1.310791, yaw: 0}}
  - {box: {x: 1.232049, y: -0.454787, width: 0.1, height: 0.976812, yaw: 0}}
  - {box: {x: -0.896093, y: -0.016381, width: 0.844951, height: 0.1, yaw: 0}}
  - {box: {x: 0.82213, y: -0.016381, width: 0.919837, height: 0.1, yaw: 0}}
  - {box: {x: 1.93604, y: -0.016381, width: 1.507982, height: 0.1, yaw: 0}}
  - {box: {x: 3.672942, y: -0.016381, width: 0.754116, height: 0.1, yaw: 0}}
  - {box: {x: 1.232049, y: 1.49181, width: 0.1, height: 3.116381, yaw: 0}}
  - {box: {x: -3.611898, y: -0.016381, width: 0.876204, height: 0.1, yaw: 0}}
  - {box: {x: -1.822126, y: -0.016381, width: 1.207114, height: 0.1, yaw: 0}}
  - {box: {x: -1.268569, y: -2.860686, width: 0.1, height: 0.378628, yaw: 0}}
  - {box: {x: -1.268569, y: -0.947133, width: 0.1, height: 1.961504, yaw: 0}}
  - {box: {x: 2.700392, y: -1.944282, width: 0.202526, height: 0.183655, yaw: 1.834165}}
  - {box: {x: -3.011757, y: -1.832994, width: 0.375754, height: 0.304333, yaw: -0.771745}}
  - {circle: {x: 0.835896, y: 0.453409, radius: 0.233367}}
  - {polygon: {points: [[-3.207771, -2.086598], [-3.178211, -1.869276], [-3.444867, -1.793923], [-3.532015, -1.913008], [-3.500823, -2.068821]]}}
  - {box: {x: -3.06245, y: 1.495962, width: 0.450746, height: 0.193456, yaw: -0.649647}}
  - {circle: {x: 0.841714, y: 0.766195, radius: 0.237548}}
  - {circle: {x: 3.186, y: 1.226366, radius: 0.177266}}
  - {circle: {x: 0.304785, y: 0.877803, radius: 0.229458}}
  - {box: {x: 0.183657, y: 2.66469, width: 0.58858, height: 0.504475, yaw: -2.343069}}
  - {polygon: {points: [[-0.536236, 1.033467], [-0.730997, 0.84666], [-0.482358, 0.466385], [-0.170834, 0.806027]]}}
  - {box: {x: 3.819066, y: 2.183448, width: 0.342898, height: 0.108276, yaw: -0.101116}}
  - {circle: {x: -1.573663, y: -2.912869, radius: 0.164846}}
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
