name: rooms-953009
arena: {width: 8, height: 6}
start: {x: -1.62315, y: 2.382848, yaw: -0.487153}
goal: {x: 0.919836, y: 1.035734}
max_steps: 500
obstacles:
  - {box: {x: -0.133723, y: 0.855013, width: 0.1, height: 1.639927, yaw: 0}}
  - {box: {x: -0.133723, y: 2.670989, width: 0.1, height: 0.758021, yaw: 0}}
  - {box: {x: -0.133723, y: -2.59215, width: 0.1, height: 0.9157, yaw: 0}}
  - {box: {x: -0.133723, y: -0.690874, width: 0.1, height: 1.651848, yaw: 0}}
  - {box: {x: 0.515547, y: 0.08505, width: 1.398539, height: 0.1, yaw: 0}}
  - {box: {x: 3.035917, y: 0.08505, width: 2.028166, height: 0.1, yaw: 0}}
  - {box: {x: -2.066862, y: 0.08505, width: 3.966277, height: 0.1, yaw: 0}}
  - {circle: {x: -0.951683, y: -0.309631, radius: 0.13869}}
  - {box: {x: 3.853031, y: -2.566387, width: 0.547901, height: 0.289247, yaw: 2.397006}}
  - {box: {x: 0.117011, y: -0.348429, width: 0.251979, height: 0.161512, yaw: -1.789359}}
  - {circle: {x: 2.392571, y: -1.833264, radius: 0.119152}}
  - {circle: {x: 2.289002, y: -1.861439, radius: 0.284267}}
  - {circle: {x: 0.928853, y: -2.656137, radius: 0.155671}}
  - {box: {x: 0.48986, y: 2.578376, width: 0.316575, height: 0.152302, yaw: -0.448594}}
  - {box: {x: -3.869539, y: -2.523769, width: 0.265583, height: 0.16278, yaw: -1.555492}}
  - {polygon: {points: [[-3.75674, -1.981856], [-3.567283, -1.957583], [-3.674148, -1.823395]]}}
  - {circle: {x: -3.380257, y: 0.168374, radius: 0.153979}}
  - {box: {x: 3.027241, y: -1.387749, width: 0.581325, height: 0.546523, yaw: -0.878542}}
  - {box: {x: -0.561116, y: -2.882373, width: 0.218348, height: 0.142632, yaw: 1.294778}}
  - {polygon: {points: [[-1.059642, -1.239607], [-1.13588, -1.081046], [-1.245338, -1.111262], [-1.211248, -1.296771]]}}
  - {box: {x: 3.072482, y: 0.749549, width: 0.534225, height: 0.359556, yaw: -0.543501}}
  - {circle: {x: 2.86298, y: -0.439631, radius: 0.143452}}
  - {circle: {x: -1.290677, y: -0.199458, radius: 0.148473}, motion: {type: waypoints, points: [[-2.651183, 0.133289], [-1.282089, 0.095923], [-0.841774, -0.629563]], speed: 0.100074, mode: loop, pause: 0.645884}}
  - {circle: {x: -0.170415, y: -0.178496, radius: 0.225357}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.138053, turn_rate_min: -0.722847, turn_rate_max: 0.722847, change_interval: 1, region: {x_min: -1.64199, y_min: -2.052115, x_max: 0.605508, y_max: 0.377818}}}
  - {circle: {x: -0.141221, y: -0.62278, radius: 0.21512}, motion: {type: linear, velocity: [0.021451, 0.39054], region: {x_min: -1.656734, y_min: -1.275351, x_max: 1.003758, y_max: -0.190502}}}
  - {circle: {x: -1.383216, y: -0.167048, radius: 0.116496}, motion: {type: waypoints, points: [[-0.913983, -0.667397]], speed: 0.151998, mode: ping_pong, pause: 0.021981}}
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
