family: traps
max_tries: 200
free_radius: 0.5
time_factor: 3
min_steps: 500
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
cellular:
  cell_size: 0.14999999999999999
  columns: 60
  rows: 30
  fill_min: 0.14999999999999999
  fill_max: 0.29999999999999999
  smooth_min: 2
  smooth_max: 4
  margin: 1.25
  shape: circle
clutter:
  width: 8
  height: 5
  density: 0.10000000000000001
  size_min: 0.10000000000000001
  size_max: 0.34999999999999998
  circle_weight: 0.40000000000000002
  box_weight: 0.29999999999999999
  convex_weight: 0.14999999999999999
  concave_weight: 0.14999999999999999
traps:
  width: 8
  height: 5
  count_min: 1
  count_max: 3
  size_min: 0.80000000000000004
  size_max: 1.8
  wall_thickness: 0.10000000000000001
  opening_min: 0.5
  opening_max: 1.2
  clutter_density: 0.029999999999999999
rooms:
  width: 8
  height: 6
  columns_min: 2
  columns_max: 3
  rows_min: 1
  rows_max: 2
  wall_thickness: 0.10000000000000001
  door_min: 0.55000000000000004
  door_max: 0.90000000000000002
  extra_door_probability: 0.29999999999999999
  clutter_density: 0.029999999999999999
