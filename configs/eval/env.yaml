# Environment settings of the generalist evaluation (docs/GENERALIZATION.md): the paper's
# termination (goal within 0.2 m, collision on contact or a reading below 0.13 m), sampled
# start/goal pairs at least 1 m apart whose goal is reachable for the robot's radius.
start_goal: sampled
min_separation: 1.0
require_reachable: true
