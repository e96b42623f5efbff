name: clutter-951015
arena: {width: 8, height: 5}
start: {x: -3.261636, y: 0.093312, yaw: 0.202942}
goal: {x: 2.92378, y: 1.366112}
max_steps: 558
obstacles:
  - {polygon: {points: [[1.815412, -1.479115], [1.9753, -1.660133], [2.075579, -1.87857], [2.13386, -1.648608], [2.283587, -1.440972], [2.033686, -1.485648]]}}
  - {polygon: {points: [[0.099625, -0.647337], [0.229858, -0.339989], [-0.011953, -0.328455]]}}
  - {polygon: {points: [[-3.472275, 2.042596], [-3.581677, 1.675488], [-3.317094, 1.617945]]}}
  - {circle: {x: 3.373475, y: -1.158683, radius: 0.157848}}
  - {polygon: {points: [[-0.522306, -1.344539], [-0.359483, -1.339278], [-0.227325, -1.427837], [-0.264252, -1.263509], [-0.141939, -1.147776], [-0.293195, -1.157189], [-0.423837, -1.047728], [-0.399899, -1.224345]]}}
  - {polygon: {points: [[-2.415793, -1.5585], [-2.546578, -1.525023], [-2.605664, -1.608406], [-2.496421, -1.724838], [-2.419718, -1.686277]]}}
  - {circle: {x: 2.192475, y: 2.180255, radius: 0.245701}}
  - {box: {x: -1.517838, y: 2.308852, width: 0.595097, height: 0.500493, yaw: -1.218949}}
  - {box: {x: -1.993672, y: 1.473947, width: 0.686375, height: 0.454194, yaw: -2.198894}}
  - {circle: {x: 3.20782, y: -1.22926, radius: 0.331078}}
  - {circle: {x: -0.046875, y: 0.064567, radius: 0.195671}}
  - {circle: {x: 0.007882, y: 1.771813, radius: 0.141468}}
  - {circle: {x: 1.077332, y: 1.44393, radius: 0.314236}}
  - {circle: {x: 2.610886, y: 0.647211, radius: 0.138666}}
  - {polygon: {points: [[-1.467706, -2.211083], [-1.423551, -1.676382], [-1.764053, -2.070728]]}}
  - {circle: {x: -0.593197, y: -0.503463, radius: 0.184436}}
  - {circle: {x: -0.057151, y: -2.169028, radius: 0.164153}}
  - {box: {x: -0.747416, y: -1.528122, width: 0.479738, height: 0.213804, yaw: -2.86594}}
  - {circle: {x: 0.508199, y: -0.121459, radius: 0.202211}}
  - {box: {x: 1.558355, y: -0.289779, width: 0.415075, height: 0.409252, yaw: -2.204748}}
  - {polygon: {points: [[2.577077, -1.31761], [2.928381, -1.638836], [3.037175, -1.175212]]}}
  - {circle: {x: 0.61328, y: -0.83578, radius: 0.216459}}
  - {circle: {x: -0.851985, y: 1.413764, radius: 0.280804}}
  - {box: {x: 1.554415, y: -2.488107, width: 0.608694, height: 0.20697, yaw: -3.060803}}
  - {circle: {x: -0.967428, y: -1.768516, radius: 0.286289}}
  - {circle: {x: -0.827998, y: 1.189567, radius: 0.329066}}
  - {polygon: {points: [[0.812873, -0.658047], [0.726598, -1.253582], [1.260547, -0.98573], [1.091079, -0.684817]]}}
  - {box: {x: 1.918929, y: -2.065536, width: 0.807976, height: 0.08, yaw: -3.047928}, motion: {type: rotate, yaw_rate: 0.884265}}
  - {circle: {x: -1.497241, y: -1.296301, radius: 0.155356}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.140374, turn_rate_min: -1.171166, turn_rate_max: 1.171166, change_interval: 1, region: {x_min: -1.786168, y_min: -2.049078, x_max: 0.442216, y_max: -0.543445}}}
  - {circle: {x: 1.342311, y: 1.313291, radius: 0.183958}, motion: {type: waypoints, points: [[0.886185, 1.812188], [0.293089, 0.820511], [0.77664, 0.804674]], speed: 0.101209, mode: ping_pong, pause: 0.821675}}
  - {circle: {x: -1.139417, y: -0.06822, radius: 0.24873}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.225746, turn_rate_min: -1.019922, turn_rate_max: 1.019922, change_interval: 1, region: {x_min: -2.114214, y_min: -1.20932, x_max: -0.367342, y_max: 0.913015}}}
  - {circle: {x: 0.234864, y: -0.588607, radius: 0.14166}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.254491, turn_rate_min: -0.908254, turn_rate_max: 0.908254, change_interval: 1, region: {x_min: -1.62855, y_min: -1.565641, x_max: 0.689514, y_max: 1.277118}}}
  - {circle: {x: -1.261416, y: -0.344052, radius: 0.111871}, motion: {type: random_walk, speed_min: 0.1, speed_max: 0.177595, turn_rate_min: -0.476575, turn_rate_max: 0.476575, change_interval: 1, region: {x_min: -1.914884, y_min: -0.922783, x_max: 0.167165, y_max: 1.194018}}}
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
