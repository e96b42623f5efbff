name: rooms-903011
arena: {width: 8, height: 6}
start: {x: 0.594371, y: -1.586564, yaw: -3.04363}
goal: {x: -2.704518, y: -1.910771}
max_steps: 500
obstacles:
  - {box: {x: -1.157161, y: -2.638735, width: 0.1, height: 0.82253, yaw: 0}}
  - {box: {x: -1.157161, y: 0.72174, width: 0.1, height: 4.65652, yaw: 0}}
  - {box: {x: 1.20946, y: -1.463702, width: 0.1, height: 3.172596, yaw: 0}}
  - {box: {x: 1.20946, y: 1.868301, width: 0.1, height: 2.363399, yaw: 0}}
  - {box: {x: -2.648839, y: 2.734395, width: 0.370743, height: 0.137768, yaw: -0.810119}}
  - {box: {x: 1.612207, y: -1.663741, width: 0.524502, height: 0.208031, yaw: -2.063042}}
  - {circle: {x: -3.382107, y: -1.848825, radius: 0.153707}}
  - {box: {x: 0.754053, y: 0.282741, width: 0.203647, height: 0.193294, yaw: 0.462237}}
  - {circle: {x: -0.296396, y: -1.603798, radius: 0.140157}}
  - {box: {x: 1.441469, y: 1.929836, width: 0.346936, height: 0.210535, yaw: 0.103105}}
  - {box: {x: 2.434649, y: 1.806091, width: 0.378825, height: 0.313293, yaw: 1.835996}}
  - {polygon: {points: [[2.837167, -2.522815], [2.885434, -2.78572], [3.237074, -2.73448]]}}
  - {circle: {x: -1.173873, y: 1.83856, radius: 0.124545}}
  - {circle: {x: 2.687945, y: 1.042767, radius: 0.171831}}
  - {box: {x: 2.316302, y: -1.779273, width: 0.551973, height: 0.239398, yaw: -3.005623}}
  - {box: {x: 0.512793, y: 1.272624, width: 0.461567, height: 0.369716, yaw: -2.497517}}
  - {box: {x: -1.062445, y: 0.375914, width: 0.237385, height: 0.185607, yaw: -2.808053}}
  - {circle: {x: 1.232856, y: 2.771109, radius: 0.281997}}
  - {polygon: {points: [[3.082102, -1.432846], [2.88875, -1.400505], [2.837714, -1.486093], [2.983986, -1.640679], [3.099829, -1.542369]]}}
  - {circle: {x: -3.723087, y: 1.272358, radius: 0.242721}}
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
