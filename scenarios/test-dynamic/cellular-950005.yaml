name: cellular-950005
arena: {width: 11.5, height: 4.5}
start: {x: -5.125, y: -1.509197, yaw: 0.078806}
goal: {x: 5.125, y: -0.699756}
max_steps: 914
obstacles:
  - {circle: {x: 2.475, y: -2.175, radius: 0.075}}
  - {circle: {x: 2.625, y: -2.175, radius: 0.075}}
  - {circle: {x: -3.525, y: -2.025, radius: 0.075}}
  - {circle: {x: -3.375, y: -2.025, radius: 0.075}}
  - {circle: {x: -3.225, y: -2.025, radius: 0.075}}
  - {circle: {x: -0.975, y: -2.025, radius: 0.075}}
  - {circle: {x: 2.475, y: -2.025, radius: 0.075}}
  - {circle: {x: 2.625, y: -2.025, radius: 0.075}}
  - {circle: {x: -3.525, y: -1.875, radius: 0.075}}
  - {circle: {x: -3.375, y: -1.875, radius: 0.075}}
  - {circle: {x: -3.225, y: -1.875, radius: 0.075}}
  - {circle: {x: -1.125, y: -1.875, radius: 0.075}}
  - {circle: {x: -0.975, y: -1.875, radius: 0.075}}
  - {circle: {x: -4.425, y: -1.725, radius: 0.075}}
  - {circle: {x: -4.275, y: -1.725, radius: 0.075}}
  - {circle: {x: 3.075, y: -1.725, radius: 0.075}}
  - {circle: {x: 3.225, y: -1.725, radius: 0.075}}
  - {circle: {x: -4.275, y: -1.575, radius: 0.075}}
  - {circle: {x: 0.675, y: -1.575, radius: 0.075}}
  - {circle: {x: 0.825, y: -1.575, radius: 0.075}}
  - {circle: {x: 0.975, y: -1.575, radius: 0.075}}
  - {circle: {x: 3.075, y: -1.575, radius: 0.075}}
  - {circle: {x: 3.225, y: -1.575, radius: 0.075}}
  - {circle: {x: 0.525, y: -1.425, radius: 0.075}}
  - {circle: {x: 0.675, y: -1.425, radius: 0.075}}
  - {circle: {x: 0.825, y: -1.425, radius: 0.075}}
  - {circle: {x: 2.475, y: -1.425, radius: 0.075}}
  - {circle: {x: 2.625, y: -1.425, radius: 0.075}}
  - {circle: {x: -2.475, y: -1.275, radius: 0.075}}
  - {circle: {x: -1.425, y: -1.275, radius: 0.075}}
  - {circle: {x: 0.525, y: -1.275, radius: 0.075}}
  - {circle: {x: 0.675, y: -1.275, radius: 0.075}}
  - {circle: {x: 2.475, y: -1.275, radius: 0.075}}
  - {circle: {x: -2.475, y: -1.125, radius: 0.075}}
  - {circle: {x: -2.325, y: -1.125, radius: 0.075}}
  - {circle: {x: -1.575, y: -1.125, radius: 0.075}}
  - {circle: {x: -1.425, y: -1.125, radius: 0.075}}
  - {circle: {x: -1.275, y: -1.125, radius: 0.075}}
  - {circle: {x: -1.425, y: -0.975, radius: 0.075}}
  - {circle: {x: -1.275, y: -0.975, radius: 0.075}}
  - {circle: {x: 3.075, y: -0.975, radius: 0.075}}
  - {circle: {x: 3.225, y: -0.975, radius: 0.075}}
  - {circle: {x: 3.075, y: -0.825, radius: 0.075}}
  - {circle: {x: 3.225, y: -0.825, radius: 0.075}}
  - {circle: {x: 3.375, y: -0.825, radius: 0.075}}
  - {circle: {x: 0.225, y: -0.675, radius: 0.075}}
  - {circle: {x: 0.375, y: -0.675, radius: 0.075}}
  - {circle: {x: 0.525, y: -0.675, radius: 0.075}}
  - {circle: {x: 1.275, y: -0.675, radius: 0.075}}
  - {circle: {x: 3.075, y: -0.675, radius: 0.075}}
  - {circle: {x: 3.225, y: -0.675, radius: 0.075}}
  - {circle: {x: 3.375, y: -0.675, radius: 0.075}}
  - {circle: {x: -3.075, y: -0.525, radius: 0.075}}
  - {circle: {x: -2.925, y: -0.525, radius: 0.075}}
  - {circle: {x: -2.775, y: -0.525, radius: 0.075}}
  - {circle: {x: 0.225, y: -0.525, radius: 0.075}}
  - {circle: {x: 0.375, y: -0.525, radius: 0.075}}
  - {circle: {x: 0.525, y: -0.525, radius: 0.075}}
  - {circle: {x: 1.125, y: -0.525, radius: 0.075}}
  - {circle: {x: 1.275, y: -0.525, radius: 0.075}}
  - {circle: {x: 1.425, y: -0.525, radius: 0.075}}
  - {circle: {x: 3.225, y: -0.525, radius: 0.075}}
  - {circle: {x: -3.225, y: -0.375, radius: 0.075}}
  - {circle: {x: -3.075, y: -0.375, radius: 0.075}}
  - {circle: {x: -2.775, y: -0.375, radius: 0.075}}
  - {circle: {x: -2.625, y: -0.375, radius: 0.075}}
  - {circle: {x: 1.125, y: -0.375, radius: 0.075}}
  - {circle: {x: 1.275, y: -0.375, radius: 0.075}}
  - {circle: {x: 1.425, y: -0.375, radius: 0.075}}
  - {circle: {x: -3.375, y: -0.225, radius: 0.075}}
  - {circle: {x: -3.225, y: -0.225, radius: 0.075}}
  - {circle: {x: -2.775, y: -0.225, radius: 0.075}}
  - {circle: {x: -2.625, y: -0.225, radius: 0.075}}
  - {circle: {x: 1.125, y: -0.225, radius: 0.075}}
  - {circle: {x: 1.275, y: -0.225, radius: 0.075}}
  - {circle: {x: 2.925, y: -0.225, radius: 0.075}}
  - {circle: {x: -3.375, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.225, y: -0.075, radius: 0.075}}
  - {circle: {x: -3.075, y: -0.075, radius: 0.075}}
  - {circle: {x: -2.925, y: -0.075, radius: 0.075}}
  - {circle: {x: -2.775, y: -0.075, radius: 0.075}}
  - {circle: {x: 2.775, y: -0.075, radius: 0.075}}
  - {circle: {x: 2.925, y: -0.075, radius: 0.075}}
  - {circle: {x: 3.075, y: -0.075, radius: 0.075}}
  - {circle: {x: 2.925, y: 0.075, radius: 0.075}}
  - {circle: {x: 3.075, y: 0.075, radius: 0.075}}
  - {circle: {x: -3.375, y: 0.375, radius: 0.075}}
  - {circle: {x: -2.625, y: 0.375, radius: 0.075}}
  - {circle: {x: -3.525, y: 0.525, radius: 0.075}}
  - {circle: {x: -3.375, y: 0.525, radius: 0.075}}
  - {circle: {x: -2.625, y: 0.525, radius: 0.075}}
  - {circle: {x: -2.475, y: 0.525, radius: 0.075}}
  - {circle: {x: -1.575, y: 0.525, radius: 0.075}}
  - {circle: {x: 2.925, y: 0.525, radius: 0.075}}
  - {circle: {x: -2.625, y: 0.675, radius: 0.075}}
  - {circle: {x: -2.475, y: 0.675, radius: 0.075}}
  - {circle: {x: -1.725, y: 0.675, radius: 0.075}}
  - {circle: {x: -1.575, y: 0.675, radius: 0.075}}
  - {circle: {x: 0.225, y: 0.675, radius: 0.075}}
  - {circle: {x: 2.775, y: 0.675, radius: 0.075}}
  - {circle: {x: 2.925, y: 0.675, radius: 0.075}}
  - {circle: {x: 3.075, y: 0.675, radius: 0.075}}
  - {circle: {x: 0.225, y: 0.825, radius: 0.075}}
  - {circle: {x: 0.375, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.775, y: 0.825, radius: 0.075}}
  - {circle: {x: 2.925, y: 0.825, radius: 0.075}}
  - {circle: {x: 3.075, y: 0.825, radius: 0.075}}
  - {circle: {x: -0.525, y: 0.975, radius: 0.075}}
  - {circle: {x: -0.375, y: 0.975, radius: 0.075}}
  - {circle: {x: -0.225, y: 0.975, radius: 0.075}}
  - {circle: {x: 1.725, y: 0.975, radius: 0.075}}
  - {circle: {x: 2.925, y: 0.975, radius: 0.075}}
  - {circle: {x: 3.075, y: 0.975, radius: 0.075}}
  - {circle: {x: -0.525, y: 1.125, radius: 0.075}}
  - {circle: {x: -0.375, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.725, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.875, y: 1.125, radius: 0.075}}
  - {circle: {x: 1.725, y: 1.275, radius: 0.075}}
  - {circle: {x: 2.625, y: 1.425, radius: 0.075}}
  - {circle: {x: 0.825, y: 1.575, radius: 0.075}}
  - {circle: {x: 0.975, y: 1.575, radius: 0.075}}
  - {circle: {x: 1.125, y: 1.575, radius: 0.075}}
  - {circle: {x: 2.625, y: 1.575, radius: 0.075}}
  - {circle: {x: 2.775, y: 1.575, radius: 0.075}}
  - {circle: {x: -4.425, y: 1.725, radius: 0.075}}
  - {circle: {x: -4.275, y: 1.725, radius: 0.075}}
  - {circle: {x: -3.675, y: 1.725, radius: 0.075}}
  - {circle: {x: -3.525, y: 1.725, radius: 0.075}}
  - {circle: {x: -2.625, y: 1.725, radius: 0.075}}
  - {circle: {x: -2.475, y: 1.725, radius: 0.075}}
  - {circle: {x: 0.975, y: 1.725, radius: 0.075}}
  - {circle: {x: 1.125, y: 1.725, radius: 0.075}}
  - {circle: {x: -4.425, y: 1.875, radius: 0.075}}
  - {circle: {x: -4.275, y: 1.875, radius: 0.075}}
  - {circle: {x: -3.675, y: 1.875, radius: 0.075}}
  - {circle: {x: -3.525, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.625, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.475, y: 1.875, radius: 0.075}}
  - {circle: {x: -2.325, y: 1.875, radius: 0.075}}
  - {circle: {x: -4.275, y: 2.025, radius: 0.075}}
  - {circle: {x: -3.525, y: 2.025, radius: 0.075}}
  - {circle: {x: -2.475, y: 2.025, radius: 0.075}}
  - {circle: {x: 2.000619, y: -0.030721, radius: 0.118717}, motion: {type: linear, velocity: [-0.074002, -0.147773], region: {x_min: 1.235786, y_min: -1.062323, x_max: 2.925848, y_max: 0.530086}}}
  - {box: {x: 3.95493, y: 1.221217, width: 0.957563, height: 0.08, yaw: 1.606251}, motion: {type: rotate, yaw_rate: -0.87529}}
  - {circle: {x: -4.125269, y: -1.385187, radius: 0.206879}, motion: {type: linear, velocity: [-0.20608, -0.121705], region: {x_min: -4.621939, y_min: -2.181636, x_max: -3.074433, y_max: 0.624983}}}
  - {circle: {x: -4.155432, y: 0.93791, radius: 0.179288}, motion: {type: linear, velocity: [0.242883, 0.309356], region: {x_min: -4.494222, y_min: 0.535635, x_max: -2.096431, y_max: 1.634795}}}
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
