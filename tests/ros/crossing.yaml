# End-to-end scene for moving obstacles (tests/ros/e2e_moving_test.py): a person walks back and
# forth across the straight line from start to goal, at the middle of the room.
name: crossing
description: 5 x 3 m room; a circle (a person) crosses the start-goal line at 0.3 m/s
arena: {width: 5.0, height: 3.0}
start: {x: -2.0, y: 0.0, yaw: 0.0}
goal: {x: 2.0, y: 0.0}
obstacles:
  - circle: {x: 0.0, y: -1.2, radius: 0.2}
    motion: {type: waypoints, points: [[0.0, 1.2]], speed: 0.3, mode: ping_pong, pause: 0.5}
  - box: {x: -0.9, y: 1.2, width: 0.6, height: 0.4, yaw: 0.0}
