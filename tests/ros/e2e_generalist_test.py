#!/usr/bin/python3
"""End-to-end test of the generalist policy on the ROS nodes (issue 11, item 8).

sacnav_sim runs a generated held-out world (a scenarios/test file: never drawn in training) with
the default 360-beam laser, at 2x real time with /clock; sacnav_planner drives with
models/generalist.sacnav and the lidar parameters of ros/config/generalist.yaml (loaded onto the
master as `rosparam load` would). The test checks:
  1. with the default lidar parameters, or the policy's beam count over the default angles, the
     planner refuses the generalist policy: exit code 2 and a message naming the parameter;
  2. the goal, sent in the map frame, is reached (status goal_reached, robot within 0.25 m) within
     the time bound, with no collision report from the simulator;
  3. again from the world's start, with the world's global plan (the exact shortest path keeping
     0.1 m of clearance, as `sacnav eval --global-plan shortest` uses; written by ros_global_plan)
     published on the planner's plan topic (nav_msgs/Path in map): the goal is reached, no
     collision report; then a goal at the start, on the goal topic, replaces the plan (the robot
     drives toward it);
  4. (--modes explored) from the world's start with `global_plan: explored`, the goal on the goal
     topic: the node plans on its own map of the scans; the goal is reached, no collision report,
     and the node published at least one explored plan;
and draws the runs from their bags (tools/bag_path_plot.py). --modes picks the runs (default
goal,plan; plan needs --plan-tool). A missing policy file fails.
Outcome: OUT/e2e_generalist.json. Reuses the process machinery of tests/ros/e2e_test.py.
Run with Debian's /usr/bin/python3.
"""
import argparse
import json
import math
import os
import signal
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import e2e_test as base  # noqa: E402  (Processes, wait_for, free_loopback_port, say, Failure)

ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def run(args, port, procs, outcome):
    import yaml
    for path, what in ((args.policy, "policy"), (args.scenario, "scenario"),
                       (args.config, "planner config")):
        if not os.path.isfile(path):
            raise base.Failure("%s file %s is missing" % (what, path))
    with open(args.config) as f:
        config = yaml.safe_load(f)
    with open(args.scenario) as f:
        scene = yaml.safe_load(f)
    gx, gy = float(scene["goal"]["x"]), float(scene["goal"]["y"])

    procs.start("rosmaster", ["rosmaster", "--core", "-p", str(port)])
    base.wait_for(lambda: base.port_open(port), 20.0, "rosmaster on port %d" % port)
    procs.start("rosout", ["/usr/lib/rosout/rosout"])

    # 1. The default lidar layout (10 beams over the front 180 deg) is not the policy's, nor are
    #    its 108 beams over the default angles.
    for name, extra, expected in (
            ("planner_default_lidar", [], "lidar/beams = 10"),
            ("planner_beams_only", ["_lidar/beams:=108"], "lidar/angle_min_deg = -90")):
        p = procs.start(name, [args.planner_node, "__name:=" + name, "_policy:=" + args.policy]
                        + extra)
        try:
            p.wait(timeout=20.0)
        except subprocess.TimeoutExpired:
            raise base.Failure("%s: the planner took the generalist policy" % name)
        log = procs.log_tail(name, 50)
        if p.returncode != 2 or expected not in log:
            raise base.Failure("%s: exit code %s (expected 2, '%s'), log: %s"
                               % (name, p.returncode, expected, log))
    base.say("e2e_generalist: mismatched lidar parameters refused (exit code 2, parameter named)")

    import rospy
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Odometry, Path
    from std_msgs.msg import Bool, String

    rospy.set_param("/use_sim_time", True)
    rospy.init_node("sacnav_e2e_generalist", anonymous=False, disable_signals=True)

    lock = threading.Lock()
    seen = {"status": None, "collisions": 0, "odom": None}

    def on_status(msg):
        with lock:
            seen["status"] = base.parse_status(msg.data)

    def on_collision(msg):
        if msg.data:
            with lock:
                seen["collisions"] += 1

    def on_odom(msg):
        with lock:
            seen["odom"] = (msg.pose.pose.position.x, msg.pose.pose.position.y)

    def status():
        with lock:
            return dict(seen["status"] or {})

    rospy.Subscriber("/sacnav/status", String, on_status, queue_size=50)
    rospy.Subscriber("/sacnav_sim/collision", Bool, on_collision, queue_size=50)
    rospy.Subscriber("/odom", Odometry, on_odom, queue_size=10)
    goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
    plan_pub = rospy.Publisher("/plan", Path, queue_size=1, latch=True)

    import rosgraph
    master = rosgraph.Master("/sacnav_e2e_generalist")

    def subscribed(topic, prefix):
        _, subscribers, _ = master.getSystemState()
        return any(t == topic and any(n.startswith(prefix) for n in nodes)
                   for t, nodes in subscribers)

    plan_msg = None
    if args.plan_tool:
        made = subprocess.run([args.plan_tool, args.scenario, "--frame", "map"], timeout=60,
                              capture_output=True, text=True)
        if made.returncode != 0:
            raise base.Failure("ros_global_plan failed: %s" % made.stderr)
        with open(os.path.join(args.out, "plan.yaml"), "w") as f:
            f.write(made.stdout)
        data = yaml.safe_load(made.stdout)
        plan_msg = Path()
        plan_msg.header.frame_id = data["header"]["frame_id"]
        for entry in data["poses"]:
            pose = PoseStamped()
            pose.header.frame_id = entry["header"]["frame_id"]
            pose.pose.position.x = entry["pose"]["position"]["x"]
            pose.pose.position.y = entry["pose"]["position"]["y"]
            pose.pose.orientation.w = 1.0
            plan_msg.poses.append(pose)
        end = plan_msg.poses[-1].pose.position
        if math.hypot(end.x - gx, end.y - gy) > 1e-6:
            raise base.Failure("the plan ends at (%.3f, %.3f), not at the goal" % (end.x, end.y))
        base.say("e2e_generalist: global plan of %d poses (%s)"
                 % (len(plan_msg.poses), made.stdout.splitlines()[0].lstrip("# ")))

    explored_plans = []
    rospy.Subscriber("/sacnav/explored_plan", Path,
                     lambda msg: explored_plans.append(len(msg.poses)), queue_size=50)

    def drive(label, with_plan, params=()):
        """One run from the world's start: simulator, planner (with `params`, _name:=value), bag;
        the goal (or the plan) in map. Returns the run's figures; raises Failure when the goal is
        not reached in time."""
        with lock:
            seen["status"], seen["collisions"], seen["odom"] = None, 0, None
        del explored_plans[:]
        node = "planner_" + label
        # The committed config, as `rosparam load FILE /NODE` (what planner.launch config:= does).
        for key, value in config.items():
            rospy.set_param("/%s/%s" % (node, key), value)
        bag = os.path.join(args.out, "e2e_generalist_%s.bag" % label)
        if os.path.exists(bag):
            os.remove(bag)
        sim = procs.start("sim_" + label, [args.sim, "__name:=sim_" + label,
                                           "_scenario:=" + args.scenario,
                                           "_time_scale:=%g" % args.time_scale,
                                           "_publish_clock:=true"])
        planner = procs.start(node, [args.planner_node, "__name:=" + node,
                                     "_policy:=" + args.policy] + list(params))
        recorder = procs.start("rosbag_" + label,
                               ["/usr/lib/rosbag/record", "__name:=record_" + label, "-O", bag,
                                "/odom", "/cmd_vel", "/sacnav/status", "/sacnav/path", "/plan",
                                "/sacnav/explored_plan",
                                "/sacnav_sim/collision", "/tf", "/tf_static", "/clock"])
        base.wait_for(lambda: status().get("state") == "no_goal" or planner.poll() is not None,
                      30.0, "planner status 'no_goal'")
        if planner.poll() is not None:
            raise base.Failure("%s exited with %s: %s" % (node, planner.returncode,
                                                          procs.log_tail(node)))
        base.wait_for(lambda: subscribed("/odom", "/record_" + label), 20.0,
                      "rosbag to subscribe to /odom")
        topic_pub = plan_pub if with_plan else goal_pub
        base.wait_for(lambda: topic_pub.get_num_connections() > 0, 10.0,
                      "the planner to subscribe to %s" % topic_pub.resolved_name)
        if with_plan:
            plan_msg.header.stamp = rospy.Time(0)
            plan_pub.publish(plan_msg)  # the plan's end becomes the goal
        else:
            goal = PoseStamped()
            goal.header.frame_id = "map"  # transformed into odom through TF
            goal.pose.position.x, goal.pose.position.y = gx, gy
            goal.pose.orientation.w = 1.0
            goal_pub.publish(goal)
        base.wait_for(lambda: status().get("state") == "driving", 10.0, "the policy to drive")
        t0 = rospy.get_time()
        limit_wall = args.goal_time_limit / args.time_scale + 15.0
        base.wait_for(lambda: status().get("state") in ("goal_reached", "invalid_command")
                      or sim.poll() is not None or planner.poll() is not None
                      or rospy.get_time() - t0 > args.goal_time_limit,
                      limit_wall, "the goal (%s)" % label)
        elapsed = rospy.get_time() - t0
        with lock:
            odom, collisions = seen["odom"], seen["collisions"]
        distance = math.hypot(odom[0] - gx, odom[1] - gy)
        state = status().get("state")
        procs.stop(recorder)  # the bag holds the drive to the goal only
        if with_plan and state == "goal_reached":
            # A goal on the goal topic then replaces the plan: the robot drives toward it (with
            # the old plan kept, its sub-goal would stay at the old goal, where the robot is).
            back = PoseStamped()
            back.header.frame_id = "map"
            back.pose.position.x = float(scene["start"]["x"])
            back.pose.position.y = float(scene["start"]["y"])
            back.pose.orientation.w = 1.0
            goal_pub.publish(back)
            base.wait_for(lambda: status().get("state") == "driving", 10.0, "the new goal")
            d0, t1 = float(status()["goal_distance"]), rospy.get_time()
            # It turns around among the obstacles first: 0.5 m closer within 15 simulated s.
            base.wait_for(lambda: float(status().get("goal_distance", d0)) < d0 - 0.5
                          or rospy.get_time() - t1 > 15.0, 15.0 / args.time_scale + 10.0,
                          "progress toward the new goal")
            d1 = float(status()["goal_distance"])
            if d1 > d0 - 0.5:
                raise base.Failure("a new goal after the plan: goal distance %.2f -> %.2f m in "
                                   "15 simulated s" % (d0, d1))
            base.say("e2e_generalist: a new goal drops the plan (goal distance %.2f -> %.2f m)"
                     % (d0, d1))
        procs.stop(planner)  # its log is complete once it has exited
        procs.stop(sim)
        if with_plan and state == "goal_reached" and \
                "the new goal drops the plan" not in procs.log_tail(node, 400):
            raise base.Failure("a new goal after the plan: the planner did not drop the plan")
        result = {"state": state, "time_s": round(elapsed, 2), "goal_distance_m": round(distance, 3),
                  "collision_reports": collisions, "bag": bag,
                  "explored_plans": len(explored_plans)}
        # The path from the bag.
        png = os.path.join(args.out, "e2e_generalist_%s.png" % label)
        draw = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tools", "bag_path_plot.py"),
                               bag, "--scenario", args.scenario, "-o", png], env=procs.env,
                              timeout=60, capture_output=True, text=True)
        result["bag_summary"] = draw.stdout.strip()
        outcome[label] = result
        base.say("e2e_generalist: %s: %s in %.1f simulated s, %.3f m from the goal, %d collision "
                 "reports; %s" % (label, state, elapsed, distance, collisions, draw.stdout.strip()))
        if state != "goal_reached" or elapsed > args.goal_time_limit:
            raise base.Failure("%s: goal not reached within %.0f simulated s (state %s)"
                               % (label, args.goal_time_limit, state))
        if collisions:
            raise base.Failure("%s: the simulator reported %d collisions" % (label, collisions))
        if distance > 0.25:
            raise base.Failure("%s: robot %.3f m from the goal" % (label, distance))
        if draw.returncode != 0 or not os.path.exists(png):
            raise base.Failure("drawing the path from %s failed: %s" % (bag, draw.stderr[-2000:]))
        return result

    for mode in args.modes.split(","):
        if mode == "goal":
            drive("goal", with_plan=False)
        elif mode == "plan":
            if plan_msg is None:
                raise base.Failure("--modes plan needs --plan-tool")
            drive("plan", with_plan=True)
        elif mode == "explored":
            result = drive("explored", with_plan=False, params=["_global_plan:=explored"])
            if result["explored_plans"] < 1:
                raise base.Failure("explored: the planner published no explored plan")
            base.say("e2e_generalist: explored: %d explored plans published"
                     % result["explored_plans"])
        else:
            raise base.Failure("unknown mode %r in --modes (goal, plan, explored)" % mode)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sim", required=True, help="sacnav_sim executable")
    ap.add_argument("--planner-node", required=True, help="sacnav_planner executable")
    ap.add_argument("--policy", default=os.path.join(ROOT, "models", "generalist.sacnav"))
    ap.add_argument("--config", default=os.path.join(ROOT, "ros", "config", "generalist.yaml"),
                    help="planner parameters (the lidar block the policy needs)")
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "test",
                                                       "clutter-901030.yaml"))
    ap.add_argument("--plan-tool", default="", help="ros_global_plan executable (for the plan run)")
    ap.add_argument("--modes", default="goal,plan",
                    help="runs, comma-separated: goal, plan (needs --plan-tool), explored")
    ap.add_argument("--out", required=True, help="folder for logs, bags, pictures")
    ap.add_argument("--goal-time-limit", type=float, default=40.0, help="simulated seconds")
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
    outcome = {"policy": args.policy, "scenario": args.scenario, "config": args.config,
               "time_scale": args.time_scale, "date_utc": time.strftime("%Y-%m-%d %H:%M",
                                                                        time.gmtime())}
    result = 1
    started = time.monotonic()
    try:
        run(args, port, procs, outcome)
        result = 0
    except (base.Failure, base.Deadline) as e:
        base.say("e2e_generalist: FAILED: %s" % e)
        outcome["failure"] = str(e)
    finally:
        signal.alarm(0)
        try:
            import rospy
            if rospy.core.is_initialized():
                rospy.signal_shutdown("e2e_generalist done")
        except Exception:
            pass
        try:
            procs.stop_all()
        except base.Failure as e:
            base.say("e2e_generalist: FAILED: %s" % e)
            result = 1
        if result != 0:
            for name, _, _ in procs.started:
                base.say("---- %s.log (tail) ----\n%s" % (name, procs.log_tail(name)))
        if base.port_open(port):
            base.say("e2e_generalist: FAILED: the master port %d is still open" % port)
            result = 1
    outcome["passed"] = result == 0
    outcome["wall_s"] = round(time.monotonic() - started, 1)
    with open(os.path.join(args.out, "e2e_generalist.json"), "w") as f:
        json.dump(outcome, f, indent=2)
    base.say("e2e_generalist: %s (%.0f wall s)" % ("PASSED" if result == 0 else "FAILED",
                                                    outcome["wall_s"]))
    with open(os.path.join(args.out, "e2e_generalist.log"), "w") as f:
        f.write("\n".join(base.LOG) + "\n")
    return result


if __name__ == "__main__":
    sys.exit(main())
