#!/usr/bin/python3
"""End-to-end test of a moving obstacle in the ROS 1 adapter (issue 15).

sacnav_sim runs tests/ros/crossing.yaml, where a person (a circle) walks back and forth across the
line from start to goal; sacnav_planner (a classical planner, DWA by default, or a policy with
--policy/--config/--param) drives to the goal.
The test watches odometry, the simulator's obstacle markers and its collision topic, and checks
that what happened is reported, whichever it was:
  - the goal was reached with no collision report, and the robot never overlapped the person
    (odometry against the person's marker poses, an independent check); or
  - a collision was reported on /sacnav_sim/collision and in the simulator's log as "collision
    with a moving obstacle", and the poses confirm the contact.
A silent overlap, a report without contact, a stuck person, or neither goal nor collision within
the time bound fails; with --require-goal a reported collision fails too. The outcome is written to OUT/e2e_moving.json.

Reuses the process machinery of tests/ros/e2e_test.py (own master on a free port, every process
stopped by PID, a hard deadline). Run with Debian's /usr/bin/python3.
"""
import argparse
import json
import math
import os
import signal
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import e2e_test as base  # noqa: E402  (Processes, wait_for, free_loopback_port, say, Failure)

ROBOT_RADIUS = 0.105


def run(args, port, procs, outcome):
    procs.start("rosmaster", ["rosmaster", "--core", "-p", str(port)])
    base.wait_for(lambda: base.port_open(port), 20.0, "rosmaster on port %d" % port)
    procs.start("rosout", ["/usr/lib/rosout/rosout"])

    import rospy
    import yaml
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Odometry
    from std_msgs.msg import Bool, String
    from visualization_msgs.msg import MarkerArray

    rospy.set_param("/use_sim_time", True)
    rospy.init_node("sacnav_e2e_moving", anonymous=False, disable_signals=True)
    with open(args.scenario) as f:
        scene = yaml.safe_load(f)
    movers = [i for i, entry in enumerate(scene["obstacles"]) if "motion" in entry]
    if len(movers) != 1:
        raise base.Failure("the scene must have exactly one moving obstacle, has %d" % len(movers))
    mover = movers[0]
    mover_radius = float(scene["obstacles"][mover]["circle"]["radius"])

    lock = threading.Lock()
    seen = {"status": None, "collisions": 0, "odom": [], "person": []}

    def on_status(msg):
        with lock:
            seen["status"] = base.parse_status(msg.data)

    def on_collision(msg):
        if msg.data:
            with lock:
                seen["collisions"] += 1

    def on_odom(msg):
        p = msg.pose.pose.position
        with lock:
            seen["odom"].append((msg.header.stamp.to_sec(), p.x, p.y))

    def on_obstacles(msg):
        for m in msg.markers:
            if m.id == mover:
                with lock:
                    seen["person"].append((m.header.stamp.to_sec(), m.pose.position.x,
                                           m.pose.position.y))

    rospy.Subscriber("/sacnav/status", String, on_status, queue_size=50)
    rospy.Subscriber("/sacnav_sim/collision", Bool, on_collision, queue_size=50)
    rospy.Subscriber("/odom", Odometry, on_odom, queue_size=200)
    rospy.Subscriber("/sacnav_sim/obstacles", MarkerArray, on_obstacles, queue_size=50)

    def status():
        with lock:
            return dict(seen["status"] or {})

    sim = procs.start("sim", [args.sim, "_scenario:=" + args.scenario,
                              "_time_scale:=%g" % args.time_scale, "_publish_clock:=true",
                              "_laser/beams:=360", "_laser/mounting_yaw_deg:=90.0",
                              "_laser/angle_min_deg:=-270.0", "_laser/angle_max_deg:=89.0"])
    if args.policy:
        # A learned policy with its committed config (as `rosparam load FILE /planner`) and any
        # --param overrides; else the classical planner.
        if args.config:
            with open(args.config) as f:
                for key, value in (yaml.safe_load(f) or {}).items():
                    rospy.set_param("/planner/%s" % key, value)
        for item in args.param:
            key, _, text = item.partition("=")
            rospy.set_param("/planner/%s" % key, yaml.safe_load(text))
        planner = procs.start("planner", [args.planner_node, "__name:=planner",
                                          "_policy:=" + args.policy])
    else:
        planner = procs.start("planner", [args.planner_node, "_planner:=" + args.planner])
    base.wait_for(lambda: status().get("state") == "no_goal", 30.0, "planner status 'no_goal'")
    goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
    goal = PoseStamped()
    goal.header.frame_id = "odom"
    goal.pose.orientation.w = 1.0
    gx, gy = float(scene["goal"]["x"]), float(scene["goal"]["y"])
    goal.pose.position.x, goal.pose.position.y = gx, gy
    base.wait_for(lambda: goal_pub.get_num_connections() > 0, 10.0, "planner subscribed to the goal")
    goal_pub.publish(goal)
    base.wait_for(lambda: status().get("state") == "driving", 10.0, "the planner to take the goal")
    t0 = rospy.get_time()

    # Until the goal, a collision report, or the time bound (simulated seconds).
    def finished():
        with lock:
            collided = seen["collisions"] > 0
        return status().get("state") == "goal_reached" or collided or sim.poll() is not None
    base.wait_for(finished, args.goal_time_limit / args.time_scale + 10.0,
                  "the goal or a collision report")
    time.sleep(1.0)  # let the last reports arrive
    elapsed = rospy.get_time() - t0
    for p, name in ((sim, "sim"), (planner, "planner")):
        if p.poll() is not None:
            raise base.Failure("%s exited early with %s" % (name, p.returncode))
    procs.stop(planner)
    procs.stop(sim)
    sim_log = procs.log_tail("sim", 400)

    # The independent check: the robot's odometry against the person's marker poses.
    state = status().get("state")
    with lock:
        odom, person, collisions = list(seen["odom"]), list(seen["person"]), seen["collisions"]
    if len(person) < 20 or len(odom) < 20:
        raise base.Failure("too few samples: %d odometry, %d person markers" % (len(odom), len(person)))
    # The person moved and came onto the straight line from start to goal (the robot's path).
    sx, sy = float(scene["start"]["x"]), float(scene["start"]["y"])

    def to_line(px, py):
        ex, ey = gx - sx, gy - sy
        f = max(0.0, min(1.0, ((px - sx) * ex + (py - sy) * ey) / (ex * ex + ey * ey)))
        return math.hypot(px - (sx + f * ex), py - (sy + f * ey))
    travel = math.hypot(max(p[1] for p in person) - min(p[1] for p in person),
                        max(p[2] for p in person) - min(p[2] for p in person))
    on_line = min(to_line(px, py) for _, px, py in person)
    if travel < 0.5 or on_line > mover_radius:
        raise base.Failure("the person did not cross the robot's path (moved %.2f m, came within "
                           "%.2f m of the start-goal line)" % (travel, on_line))
    gap = float("inf")
    j = 0
    for t, x, y in odom:
        while j + 1 < len(person) and abs(person[j + 1][0] - t) <= abs(person[j][0] - t):
            j += 1
        if abs(person[j][0] - t) > 0.15:
            continue
        gap = min(gap, math.hypot(x - person[j][1], y - person[j][2]) - mover_radius - ROBOT_RADIUS)
    last = odom[-1]
    outcome.update({"state": state, "collision_reports": collisions, "simulated_s": elapsed,
                    "min_gap_m": gap, "goal_distance_m": math.hypot(last[1] - gx, last[2] - gy),
                    "person_travel_m": travel, "person_to_line_m": on_line})
    logged = "collision with a moving obstacle" in sim_log
    # One marker period (0.1 s) of the person's 0.3 m/s: pairing odometry with markers is only
    # good to a few centimetres.
    slack = 0.04
    if collisions or logged:
        if not (collisions and logged):
            raise base.Failure("collision reported on the topic (%d) but the log says %s"
                               % (collisions, "so" if logged else "nothing"))
        if gap > slack:
            raise base.Failure("a collision was reported but the robot kept %.3f m from the person"
                               % gap)
        outcome["result"] = "collision_moving reported"
        if args.require_goal:
            raise base.Failure("collision with the moving obstacle after %.1f simulated s (reported "
                               "correctly; --require-goal)" % elapsed)
        base.say("e2e_moving: COLLISION with the moving obstacle after %.1f simulated s, reported "
                 "on /sacnav_sim/collision and in the log (closest gap %.3f m)" % (elapsed, gap))
        return
    if state != "goal_reached":
        raise base.Failure("neither the goal nor a collision in %.1f simulated s" % elapsed)
    if gap < -slack:
        raise base.Failure("silent collision: the robot overlapped the person by %.3f m" % -gap)
    if outcome["goal_distance_m"] > 0.25:
        raise base.Failure("goal_reached %.3f m from the goal" % outcome["goal_distance_m"])
    outcome["result"] = "goal reached without collision"
    base.say("e2e_moving: goal reached in %.1f simulated s without collision, closest gap to the "
             "moving person %.3f m" % (elapsed, gap))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sim", required=True, help="sacnav_sim executable")
    ap.add_argument("--planner-node", required=True, help="sacnav_planner executable")
    ap.add_argument("--scenario", default=os.path.join(HERE, "crossing.yaml"))
    ap.add_argument("--planner", default="dwa", help="classical planner (dwa or apf)")
    ap.add_argument("--policy", help="a trained policy file instead of the classical planner")
    ap.add_argument("--config", help="the policy's node config YAML (e.g. ros/config/generalist.yaml)")
    ap.add_argument("--param", action="append", default=[],
                    help="KEY=VALUE node parameter after the config, e.g. shield/mover_horizon=1.5")
    ap.add_argument("--require-goal", action="store_true",
                    help="a correctly reported collision fails the test too")
    ap.add_argument("--out", required=True, help="folder for logs and e2e_moving.json")
    ap.add_argument("--goal-time-limit", type=float, default=60.0, help="simulated seconds")
    ap.add_argument("--time-scale", type=float, default=2.0, help="simulated s per wall s")
    ap.add_argument("--deadline", type=float, default=120.0, help="wall seconds for everything")
    args = ap.parse_args()

    os.makedirs(args.out, exist_ok=True)
    port = base.free_loopback_port()
    env = dict(os.environ)
    env.update({
        "ROS_MASTER_URI": "http://127.0.0.1:%d" % port,
        "ROS_IP": "127.0.0.1",
        "ROS_HOSTNAME": "127.0.0.1",
        "ROS_HOME": os.path.join(args.out, "ros_home"),
        "ROS_LOG_DIR": os.path.join(args.out, "ros_log"),
        "PYTHONUNBUFFERED": "1",
    })
    os.environ.update(env)

    def on_alarm(signum, frame):
        raise base.Deadline("hard deadline of %.0f s reached" % args.deadline)

    signal.signal(signal.SIGALRM, on_alarm)
    signal.alarm(int(args.deadline))
    procs = base.Processes(env, args.out)
    outcome = {"scenario": args.scenario, "planner": args.policy or args.planner,
               "config": args.config, "params": args.param}
    result = 1
    try:
        run(args, port, procs, outcome)
        result = 0
    except (base.Failure, base.Deadline) as e:
        base.say("e2e_moving: FAILED: %s" % e)
        outcome["result"] = "failed: %s" % e
    finally:
        signal.alarm(0)
        try:
            import rospy
            if rospy.core.is_initialized():
                rospy.signal_shutdown("e2e done")
        except Exception:
            pass
        procs.stop_all()
        if result != 0:
            for name, _, _ in procs.started:
                base.say("---- %s.log (tail) ----\n%s" % (name, procs.log_tail(name)))
        if base.port_open(port):
            base.say("e2e_moving: FAILED: the master port %d is still open" % port)
            result = 1
    with open(os.path.join(args.out, "e2e_moving.json"), "w") as f:
        json.dump(outcome, f, indent=1)
    base.say("e2e_moving: %s" % ("PASSED" if result == 0 else "FAILED"))
    return result


if __name__ == "__main__":
    sys.exit(main())
