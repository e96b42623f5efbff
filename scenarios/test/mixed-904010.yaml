name: mixed-904010
arena: {width: 8, height: 5}
start: {x: -3.354347, y: -0.023675, yaw: -0.167329}
goal: {x: 2.922796, y: -1.083936}
max_steps: 564
obstacles:
  - {box: {x: -0.769927, y: -0.03314, width: 1.232145, height: 0.1, yaw: -1.344691}}
  - {box: {x: -0.443545, y: 0.674104, width: 0.1, height: 0.953253, yaw: -1.344691}}
  - {box: {x: -0.756953, y: -1.243108, width: 0.959075, height: 0.1, yaw: -0.504763}}
  - {box: {x: -1.142162, y: -1.940314, width: 0.959075, height: 0.1, yaw: -0.504763}}
  - {box: {x: -0.486059, y: -1.847795, width: 0.1, height: 0.896544, yaw: -0.504763}}
  - {polygon: {points: [[3.331129, 0.748926], [3.232797, 0.60034], [3.074275, 0.61656], [3.207513, 0.472972], [3.283839, 0.339281], [3.331394, 0.491008], [3.465818, 0.627152]]}}
  - {circle: {x: -2.713223, y: -0.913216, radius: 0.13103}}
  - {box: {x: -0.017816, y: 2.463318, width: 0.638511, height: 0.551191, yaw: -2.739776}}
  - {box: {x: -1.858298, y: 0.768276, width: 0.436151, height: 0.331708, yaw: 2.022173}}
  - {box: {x: -1.991594, y: -1.126472, width: 0.619199, height: 0.358386, yaw: -2.683256}}
  - {circle: {x: -1.292404, y: 0.292193, radius: 0.312919}}
  - {box: {x: -1.865371, y: -2.43667, width: 0.310788, height: 0.135776, yaw: 2.182532}}
  - {box: {x: -3.220307, y: -2.092159, width: 0.465796, height: 0.307414, yaw: 1.054516}}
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
