name: mixed-954002
arena: {width: 8, height: 5}
start: {x: -3.178647, y: 1.495552, yaw: -0.049266}
goal: {x: 3.10614, y: 1.185677}
max_steps: 557
obstacles:
  - {box: {x: -0.042515, y: 0.811668, width: 1.23092, height: 0.1, yaw: -2.823461}}
  - {box: {x: 0.693483, y: 0.544377, width: 0.1, height: 0.968187, yaw: -2.823461}}
  - {box: {x: 0.640284, y: 0.394834, width: 1.271202, height: 0.1, yaw: -1.222558}}
  - {box: {x: 0.869245, y: 1.154143, width: 0.1, height: 0.948652, yaw: -1.222558}}
  - {box: {x: 3.03095, y: -2.119291, width: 0.633071, height: 0.296764, yaw: -3.092704}}
  - {box: {x: -1.117768, y: 2.351132, width: 0.293481, height: 0.253405, yaw: -0.586143}}
  - {polygon: {points: [[-0.251057, -1.981465], [-0.151785, -1.741875], [-0.427421, -1.79811]]}}
  - {circle: {x: 2.121374, y: -1.240441, radius: 0.211997}}
  - {circle: {x: -3.311457, y: 0.563701, radius: 0.29589}}
  - {circle: {x: 0.366685, y: -1.130161, radius: 0.312249}}
  - {polygon: {points: [[-2.91497, 2.071579], [-2.771799, 2.279165], [-2.903047, 2.489962], [-3.074447, 2.499065], [-3.20607, 2.381317], [-3.091699, 2.074412]]}}
  - {circle: {x: 1.551298, y: 1.955249, radius: 0.139525}}
  - {circle: {x: 1.049052, y: -1.468565, radius: 0.109371}, motion: {type: linear, velocity: [0.168199, -0.021147], region: {x_min: 0.47775, y_min: -1.681699, x_max: 2.107265, y_max: -0.094665}}}
  - {circle: {x: -0.552205, y: 0.544704, radius: 0.202829}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.463734, turn_rate_min: -1.471404, turn_rate_max: 1.471404, change_interval: 1, region: {x_min: -0.948741, y_min: -0.246043, x_max: 0.785266, y_max: 0.866536}}}
  - {circle: {x: -0.909531, y: 1.103749, radius: 0.238743}, motion: {type: waypoints, points: [[-1.547386, 0.611245]], speed: 0.192068, mode: ping_pong, pause: 0.098935}}
  - {circle: {x: -0.312676, y: -0.078101, radius: 0.169467}, motion: {type: waypoints, points: [[-0.157019, 0.203444]], speed: 0.331886, mode: loop, pause: 0.947456}}
  - {circle: {x: -1.410479, y: -0.513503, radius: 0.240848}, motion: {type: linear, velocity: [-0.133898, 0.446745], region: {x_min: -2.650145, y_min: -1.720855, x_max: 0.30668, y_max: 0.718205}}}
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
