#!/usr/bin/python3
"""Loads every launch file in ros/launch with roslaunch's own XML loader (no master needed) and
checks that each private parameter it sets is one the node declares (`NODE --print-params`), so a
typo in a launch file or an example config fails here instead of silently doing nothing."""
import argparse
import os
import re
import subprocess
import sys

import roslaunch.config
import roslaunch.xmlloader

CASES = [
    ("sim.launch", ["scenario:=/tmp/scene.yaml"]),
    ("sim.launch", ["scenario:=/tmp/scene.yaml", "time_scale:=4.0", "beams:=720"]),
    ("planner.launch", ["policy:=/tmp/policy.sacnav"]),
    ("planner.launch", ["planner:=dwa", "config:=%(config)s/turtlebot3_burger.yaml"]),
    ("demo.launch", ["scenario:=/tmp/scene.yaml", "planner:=dwa", "record:=true", "rviz:=true"]),
    ("planner.launch", ["policy:=/tmp/policy.sacnav", "config:=%(config)s/generalist.yaml"]),
    ("demo.launch", ["scenario:=/tmp/scene.yaml", "policy:=/tmp/policy.sacnav",
                     "config:=%(config)s/generalist.yaml"]),
    ("demo.launch", ["scenario:=/tmp/scene.yaml", "policy:=/tmp/policy.sacnav",
                     "config:=%(config)s/generalist.yaml", "global_plan:=explored"]),
]


def declared(binary):
    table = subprocess.run([binary, "--print-params"], check=True, capture_output=True,
                           text=True).stdout
    return set(re.findall(r"^\| `~([^`]+)`", table, re.MULTILINE))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ros-dir", required=True)
    ap.add_argument("--planner-node", required=True)
    ap.add_argument("--sim", required=True)
    args = ap.parse_args()
    known = {"sacnav_planner": declared(args.planner_node), "sacnav_sim": declared(args.sim)}
    failures = 0
    for name, argv in CASES:
        argv = [a % {"config": os.path.join(args.ros_dir, "config")} for a in argv]
        config = roslaunch.config.ROSLaunchConfig()
        roslaunch.xmlloader.XmlLoader().load(os.path.join(args.ros_dir, "launch", name), config,
                                             argv=["roslaunch"] + argv, verbose=False)
        nodes = {n.name: n.type for n in config.nodes}
        for n in config.nodes:
            words = n.args.split()
            for flag, path in zip(words, words[1:]):
                if flag == "-d" and not os.path.exists(path):
                    print("%s: node %s reads missing file %s" % (name, n.name, path))
                    failures += 1
        for key, param in sorted(config.params.items()):
            parts = key.strip("/").split("/", 1)
            if len(parts) < 2 or parts[0] not in nodes:
                continue  # global parameter, e.g. /use_sim_time
            node_type = nodes[parts[0]]
            if node_type in known and parts[1] not in known[node_type]:
                print("%s %s: %s sets unknown parameter '%s'" % (name, argv, node_type, parts[1]))
                failures += 1
        print("%s %s: nodes %s, %d parameters" % (name, " ".join(argv), sorted(nodes.values()),
                                                   len(config.params)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
