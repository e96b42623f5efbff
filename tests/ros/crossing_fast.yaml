# End-to-end scene for the shield's mover check (tests/ros/e2e_moving_test.py --require-goal): a
# person walks back and forth across the straight line from start to goal at 0.5 m/s, faster than
# the robot, without pausing. generalist-dynamic behind ros/config/generalist.yaml collides with it
# (2 of 2 runs, 2026-12-24); with shield/mover_horizon 1.5 it reached the goal (2 of 2).
name: crossing_fast
description: 5 x 3 m room; a circle (a person) crosses the start-goal line at 0.5 m/s, no pause
arena: {width: 5.0, height: 3.0}
start: {x: -2.0, y: 0.0, yaw: 0.0}
goal: {x: 2.0, y: 0.0}
obstacles:
  - circle: {x: 0.0, y: -1.2, radius: 0.2}
    motion: {type: waypoints, points: [[0.0, 1.2]], speed: 0.5, mode: ping_pong, pause: 0.0}
  - box: {x: -0.9, y: 1.2, width: 0.6, height: 0.4, yaw: 0.0}
