name: rooms-903034
arena: {width: 8, height: 6}
start: {x: 1.315112, y: -1.943966, yaw: 2.166791}
goal: {x: -0.834013, y: 1.224559}
max_steps: 569
obstacles:
  - {box: {x: -3.166809, y: -0.158609, width: 1.766381, height: 0.1, yaw: 0}}
  - {box: {x: -0.503102, y: -0.158609, width: 1.905811, height: 0.1, yaw: 0}}
  - {box: {x: 0.399804, y: -2.082583, width: 0.1, height: 1.934834, yaw: 0}}
  - {box: {x: 0.399804, y: -0.310323, width: 0.1, height: 0.403428, yaw: 0}}
  - {box: {x: 0.399804, y: 0.920965, width: 0.1, height: 2.259149, yaw: 0}}
  - {box: {x: 0.399804, y: 2.941502, width: 0.1, height: 0.216996, yaw: 0}}
  - {box: {x: 1.162678, y: -0.158609, width: 1.625748, height: 0.1, yaw: 0}}
  - {box: {x: 3.342676, y: -0.158609, width: 1.414647, height: 0.1, yaw: 0}}
  - {circle: {x: 0.673538, y: -0.961741, radius: 0.236131}}
  - {box: {x: -2.628634, y: -1.338335, width: 0.428939, height: 0.350711, yaw: 3.034417}}
  - {circle: {x: 3.589119, y: -2.416964, radius: 0.260593}}
  - {circle: {x: 2.625808, y: -1.87474, radius: 0.131282}}
  - {circle: {x: 1.552257, y: 0.587939, radius: 0.115404}}
  - {box: {x: 3.295261, y: -1.109421, width: 0.579003, height: 0.403669, yaw: -1.357768}}
  - {circle: {x: -3.327103, y: -1.870998, radius: 0.240566}}
  - {box: {x: 0.469805, y: -0.805423, width: 0.297201, height: 0.178065, yaw: -1.474549}}
  - {circle: {x: 2.663371, y: -0.857288, radius: 0.15098}}
  - {circle: {x: -1.705835, y: -1.716909, radius: 0.261363}}
  - {polygon: {points: [[-3.270123, 2.063163], [-3.415554, 2.052997], [-3.469592, 1.973264], [-3.453611, 1.868034], [-3.318513, 1.801807], [-3.197781, 1.914942]]}}
  - {box: {x: -0.377483, y: -1.279758, width: 0.308379, height: 0.103247, yaw: -1.252843}}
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
