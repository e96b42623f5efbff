# Paper IV.F, Figs. 22-24: a laboratory room with furniture, and temporary obstacles that appear
# during the run (a person stepping in at 2 s, a box put down at 6 s and removed at 40 s).
# Start (-2.5, -1.8), goal (2.4, 1.8): about 6 m apart (the paper's real paths: 5.6 to 7.0 m).
name: lab
description: 6 x 5 m laboratory room with furniture and temporary obstacles (paper Fig. 22-23)
arena: {width: 6.0, height: 5.0}
start: {x: -2.5, y: -1.8, yaw: 0.0}
goal: {x: 2.4, y: 1.8}
obstacles:
  - box: {x: -1.3, y: 0.9, width: 1.4, height: 0.7, yaw: 0.0}    # table A
  - box: {x: 1.0, y: -1.0, width: 1.2, height: 0.7, yaw: 0.0}    # table B
  - box: {x: 0.5, y: 2.25, width: 1.6, height: 0.4, yaw: 0.0}    # cabinet, top wall
  - box: {x: -1.2, y: -2.3, width: 1.4, height: 0.3, yaw: 0.0}   # cabinet, bottom wall
  - circle: {x: 0.0, y: 0.2, radius: 0.2}                        # pillar
  - circle: {x: -1.3, y: 0.25, radius: 0.15}                     # chair
  - circle: {x: 1.0, y: -0.35, radius: 0.15}                     # chair
  - circle: {x: -1.0, y: -1.0, radius: 0.2, appear_at: 2.0}      # person steps in
  - box: {x: 1.7, y: 0.9, width: 0.5, height: 0.5, yaw: 0.0, appear_at: 6.0, vanish_at: 40.0}
