#!/usr/bin/env python3
"""Animates one episode of a sacnav eval.json: the robot, its scan, the obstacles (moving ones
where the trajectory recorded them) and the path so far. Writes an animated GIF (matplotlib's
Pillow writer, Debian python3-matplotlib + python3-pil) or, for an .mp4 name, an MP4 through
ffmpeg where it is installed.

Called by `sacnav eval --animate`; also usable on its own:
    python3 tools/animate.py runs/eval/dwa-test-dynamic/eval.json --world cellular-950000 \
        --episode 0 -o episode.gif
The scene is read from the scenario file eval.json names (override with --scenario). The scan is
recomputed from the recorded poses with the scene's sensor (exact rays against circles, box and
polygon edges and the walls), as the simulator computes it without noise.
Exit codes: 0 written, 2 bad input, 3 matplotlib/Pillow missing.
"""
import argparse
import json
import math
import os
import sys


def fail(message, code=2):
    print("animate: " + message, file=sys.stderr)
    sys.exit(code)


def load_episode(eval_path, world, episode):
    with open(eval_path) as f:
        doc = json.load(f)
    if "worlds" in doc:
        worlds = doc["worlds"]
        if world is None:
            chosen = worlds[0] if worlds else None
        else:
            chosen = next((w for w in worlds if w["name"] == world), None)
        if chosen is None:
            fail("%s: no world %r (worlds: %s)" % (eval_path, world,
                                                   ", ".join(w["name"] for w in worlds[:10])))
        source, episodes, sensor = chosen["source"], chosen["episodes"], doc.get("sensor", {})
        name = chosen["name"]
    else:
        source, episodes, sensor, name = doc["scenario_source"], doc["episodes"], {}, doc["scenario"]
    if not 0 <= episode < len(episodes):
        fail("%s: episode %d out of range (%d episodes)" % (eval_path, episode, len(episodes)))
    e = episodes[episode]
    if "trajectory" not in e:
        fail("%s: episode %d has no trajectory (evaluate without --no-trajectories)"
             % (eval_path, episode))
    return name, source, e, sensor


def shapes_of(scene):
    """Obstacles as ("circle", r, x, y) / ("box", w, h, x, y, yaw) / ("polygon", points), with
    appear/vanish times and whether they move (moving ones in file order = geometry.movers)."""
    shapes = []
    for entry in scene.get("obstacles") or []:
        kind = next(k for k in entry if k != "motion")
        body = entry[kind]
        item = {"kind": kind, "moving": "motion" in entry,
                "appear": float(body.get("appear_at", 0.0)),
                "vanish": float(body.get("vanish_at", float("inf")))}
        if kind == "circle":
            item.update(r=float(body["radius"]), pose=(float(body["x"]), float(body["y"]), 0.0))
        elif kind == "box":
            item.update(w=float(body["width"]), h=float(body["height"]),
                        pose=(float(body["x"]), float(body["y"]), float(body.get("yaw", 0.0))))
        else:
            item.update(points=[(float(p[0]), float(p[1])) for p in body["points"]])
        shapes.append(item)
    return shapes


def box_corners(w, h, pose):
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return [(x + c * px - s * py, y + s * px + c * py)
            for px, py in ((-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2))]


def cast(np, origin, dirs, circles, segments, half_w, half_h, range_max):
    """Exact ray distances from origin along unit dirs (n x 2) to circles (m x 3: x, y, r),
    segments (k x 4) and the arena walls, capped at range_max."""
    ox, oy = origin
    dx, dy = dirs[:, 0], dirs[:, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.full(len(dirs), range_max)
        for lim, d, o in ((half_w, dx, ox), (-half_w, dx, ox), (half_h, dy, oy), (-half_h, dy, oy)):
            tw = (lim - o) / d
            t = np.where((tw > 0) & np.isfinite(tw), np.minimum(t, tw), t)
        if len(circles):
            mx, my = ox - circles[:, 0], oy - circles[:, 1]
            c = mx * mx + my * my - circles[:, 2] ** 2
            if np.any(c <= 0):
                return np.zeros(len(dirs))
            b = np.outer(dx, mx) + np.outer(dy, my)
            disc = b * b - c
            hit = np.where((b < 0) & (disc >= 0), -b - np.sqrt(np.maximum(disc, 0)), np.inf)
            t = np.minimum(t, hit.min(axis=1))
        if len(segments):
            ax, ay = segments[:, 0], segments[:, 1]
            ex, ey = segments[:, 2] - ax, segments[:, 3] - ay
            wx, wy = ax - ox, ay - oy
            den = np.outer(dx, ey) - np.outer(dy, ex)
            ts = (wx * ey - wy * ex) / den
            us = (np.outer(dy, wx) - np.outer(dx, wy)) / den
            hit = np.where((den != 0) & (ts >= 0) & (us >= 0) & (us <= 1), ts, np.inf)
            t = np.minimum(t, hit.min(axis=1))
    return np.clip(t, 0, range_max)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("eval_json")
    ap.add_argument("-o", "--out", required=True, help="animation.gif (or .mp4)")
    ap.add_argument("--world", default=None, help="world name (many-world eval.json; default first)")
    ap.add_argument("--episode", type=int, default=0, help="episode index in the world")
    ap.add_argument("--scenario", default=None, help="scenario file (default: eval.json's)")
    ap.add_argument("--max-frames", type=int, default=200, help="frames at most (steps skipped)")
    ap.add_argument("--fps", type=float, default=10.0)
    args = ap.parse_args()

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib import animation, patches
        import numpy as np
        import PIL  # noqa: F401  (the GIF writer)
    except ImportError as e:
        fail("needs matplotlib, numpy and Pillow (Debian: python3-matplotlib python3-pil): %s" % e, 3)
    try:
        import yaml
    except ImportError as e:
        fail("needs PyYAML (Debian: python3-yaml): %s" % e, 3)

    if not os.path.exists(args.eval_json):
        fail("%s: no such file" % args.eval_json)
    name, source, episode, sensor = load_episode(args.eval_json, args.world, args.episode)
    scene_path = args.scenario or source
    if not os.path.exists(scene_path):
        fail("%s: scenario file not found (pass --scenario)" % scene_path)
    with open(scene_path) as f:
        scene = yaml.safe_load(f)
    shapes = shapes_of(scene)
    movers = [s for s in shapes if s["moving"]]
    traj = episode["trajectory"]
    t, xs, ys, yaws = traj["t"], traj["x"], traj["y"], traj["yaw"]
    rows = traj.get("obstacle_poses", [])
    if movers and len(rows) != len(t):
        fail("%s: the trajectory records %d obstacle rows for %d poses (moving obstacles: %d)"
             % (args.eval_json, len(rows), len(t), len(movers)))
    width, height = float(scene["arena"]["width"]), float(scene["arena"]["height"])
    lidar = dict(scene.get("lidar") or {})
    lidar.update({k: v for k, v in sensor.items() if k in ("beams", "angle_min_deg",
                                                          "angle_max_deg", "range_max")})
    beams = int(lidar.get("beams", 10))
    lo, hi = float(lidar.get("angle_min_deg", -90.0)), float(lidar.get("angle_max_deg", 90.0))
    range_max = float(lidar.get("range_max", 3.5))
    angles = np.radians([lo] if beams == 1 else np.linspace(lo, hi, beams))
    radius = float((scene.get("robot") or {}).get("radius", 0.105))
    goal = (float(scene["goal"]["x"]), float(scene["goal"]["y"]))
    if "goal" in episode:
        goal = (episode["goal"]["x"], episode["goal"]["y"])

    # Geometry at step k: static shapes fixed, moving ones at the recorded poses.
    def geometry(k):
        circles, segments, drawn = [], [], []
        mover = 0
        for s in shapes:
            pose = s.get("pose")
            if s["moving"]:
                pose = tuple(rows[k][mover])
                mover += 1
            if not (s["appear"] <= t[k] < s["vanish"]):
                continue
            if s["kind"] == "circle":
                circles.append((pose[0], pose[1], s["r"]))
                drawn.append(("circle", (pose[0], pose[1]), s["r"], s["moving"]))
                continue
            pts = box_corners(s["w"], s["h"], pose) if s["kind"] == "box" else s["points"]
            for a, b in zip(pts, pts[1:] + pts[:1]):
                segments.append((a[0], a[1], b[0], b[1]))
            drawn.append(("polygon", pts, None, s["moving"]))
        return np.array(circles).reshape(-1, 3), np.array(segments).reshape(-1, 4), drawn

    frames = list(range(0, len(t), max(1, math.ceil(len(t) / args.max_frames))))
    if frames[-1] != len(t) - 1:
        frames.append(len(t) - 1)
    scale = 6.0 / max(width, height)
    fig, ax = plt.subplots(figsize=(max(3.0, width * scale) + 0.4, max(3.0, height * scale) + 0.6))
    outcome = episode["metrics"]["outcome"]
    if episode["metrics"].get("collision_moving"):
        outcome += " (moving obstacle)"

    def draw(k):
        ax.clear()
        ax.set_xlim(-width / 2, width / 2)
        ax.set_ylim(-height / 2, height / 2)
        ax.set_aspect("equal")
        ax.add_patch(patches.Rectangle((-width / 2, -height / 2), width, height, fill=False, lw=2))
        circles, segments, drawn = geometry(k)
        for kind, where, r, moving in drawn:
            colour = "tab:blue" if moving else "0.45"
            if kind == "circle":
                ax.add_patch(patches.Circle(where, r, color=colour, alpha=0.85))
            else:
                ax.add_patch(patches.Polygon(where, closed=True, color=colour, alpha=0.85))
        ax.plot(xs[: k + 1], ys[: k + 1], color="tab:green", lw=1.5)
        ax.plot(*goal, marker="*", color="tab:red", markersize=14)
        dirs = np.stack([np.cos(yaws[k] + angles), np.sin(yaws[k] + angles)], axis=1)
        ranges = cast(np, (xs[k], ys[k]), dirs, circles, segments, width / 2, height / 2, range_max)
        for (dx, dy), r in zip(dirs, ranges):
            ax.plot([xs[k], xs[k] + r * dx], [ys[k], ys[k] + r * dy], color="tab:orange", lw=0.7,
                    alpha=0.8)
        ax.add_patch(patches.Circle((xs[k], ys[k]), radius, color="tab:green"))
        ax.plot([xs[k], xs[k] + 1.5 * radius * math.cos(yaws[k])],
                [ys[k], ys[k] + 1.5 * radius * math.sin(yaws[k])], color="k", lw=1.5)
        last = k == len(t) - 1
        ax.set_title("%s  episode %d  t = %.1f s%s" % (name, args.episode, t[k],
                                                       ("  " + outcome) if last else ""),
                     fontsize=9)

    anim = animation.FuncAnimation(fig, draw, frames=frames, interval=1000.0 / args.fps)
    out_dir = os.path.dirname(os.path.abspath(args.out))
    os.makedirs(out_dir, exist_ok=True)
    if args.out.endswith(".mp4"):
        if not animation.writers.is_available("ffmpeg"):
            fail("MP4 needs ffmpeg (Debian: ffmpeg); write a .gif instead")
        anim.save(args.out, writer=animation.FFMpegWriter(fps=args.fps))
    else:
        anim.save(args.out, writer=animation.PillowWriter(fps=args.fps))
    print("wrote %s (%d frames of %d steps, %s)" % (args.out, len(frames), len(t) - 1, outcome))


if __name__ == "__main__":
    main()
