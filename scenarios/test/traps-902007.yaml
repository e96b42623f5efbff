name: traps-902007
arena: {width: 8, height: 5}
start: {x: -3.022713, y: 1.754588, yaw: -0.388605}
goal: {x: 3.377755, y: -0.865925}
max_steps: 642
obstacles:
  - {box: {x: 1.376959, y: 0.638626, width: 1.944155, height: 0.1, yaw: -0.208838}}
  - {box: {x: 1.254901, y: 0.062681, width: 1.944155, height: 0.1, yaw: -0.208838}}
  - {box: {x: 2.3158, y: 0.138754, width: 0.1, height: 0.688737, yaw: -0.208838}}
  - {box: {x: 0.938427, y: 1.637138, width: 1.676709, height: 0.1, yaw: 1.911977}}
  - {box: {x: 0.424848, y: 0.565152, width: 0.1, height: 1.685325, yaw: 1.911977}}
  - {circle: {x: -1.895555, y: 1.309518, radius: 0.271916}}
  - {circle: {x: -2.096448, y: -0.130095, radius: 0.161939}}
  - {circle: {x: -1.694619, y: -0.632986, radius: 0.161303}}
  - {circle: {x: -2.169751, y: 0.964887, radius: 0.269376}}
  - {circle: {x: 0.875639, y: 1.782364, radius: 0.230675}}
  - {box: {x: -0.342229, y: 0.27789, width: 0.571406, height: 0.228149, yaw: -2.672758}}
  - {polygon: {points: [[-1.736232, -0.073257], [-1.896254, 0.069379], [-1.839218, 0.265908], [-2.01278, 0.147686], [-2.204757, 0.15636], [-2.085375, 0.030984], [-2.094509, -0.189046], [-1.941163, -0.086973]]}}
  - {circle: {x: 0.230616, y: 1.936767, radius: 0.24094}}
  - {box: {x: -0.076121, y: 0.118234, width: 0.682828, height: 0.224588, yaw: 0.282288}}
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
