#!/usr/bin/python3
"""sacnav report: figures, tables and a Markdown summary from an experiment's result files only.

Usage: tools/report.py runs/<experiment> -o DIR [--window 10] [--threshold 0.8]

Reads runs/<experiment>/<algo>/<scene>/seed-<n>/{episodes.csv, meta.json, evaluation/eval.json,
scenario.yaml} and runs/<experiment>/baselines/<planner>/<scene>/eval.json. Writes PNG and SVG
figures, tables.md and summary.md into DIR. Run it with Debian's python3 (python3-matplotlib).
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

# The paper's three algorithms, in its figures' order, and their colours; other algorithms in a
# results tree (td3, per-td3, ...) follow in name order with colours of their own.
PAPER_ALGOS = ("ep-per-sac", "per-sac", "sac")
COLOUR = {"ep-per-sac": "tab:green", "per-sac": "tab:orange", "sac": "tab:blue",
          "apf": "tab:purple", "dwa": "tab:brown"}
OTHER_COLOURS = ("tab:red", "tab:pink", "tab:olive", "tab:cyan", "tab:gray", "black")
# The registry of the paper's scenes (one name per line, '#' comments): their order in the report.
SCENE_LIST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenarios", "paper", "SCENES")
# The paper's path steps (Section IV, Fig. 21) per scene and algorithm.
PAPER_STEPS = {"obstacle_free": (90, 94, 95), "discrete": (102, 115, 123), "one_shape": (138, 142, 146),
               "u_shape": (131, 140, 143), "mixed_1": (194, 217, 244), "mixed_2": (199, 238, 286)}
PAPER_STEPS = {scene: dict(zip(PAPER_ALGOS, steps)) for scene, steps in PAPER_STEPS.items()}
BOOTSTRAP = 4000


def label(name):
    """Display name of an algorithm or planner: ep-per-sac -> EP-PER-SAC, dwa -> DWA."""
    return name.upper()


def colour(name, order):
    if name in COLOUR:
        return COLOUR[name]
    others = [n for n in order if n not in COLOUR]
    return OTHER_COLOURS[others.index(name) % len(OTHER_COLOURS)] if name in others else "black"


def scene_order(path=SCENE_LIST):
    """The paper's scene names from the registry file, in order."""
    with open(path) as f:
        names = [line.split("#", 1)[0].strip() for line in f]
    return [n for n in names if n]


def algorithm_order(names):
    """The paper's algorithms first (in its order), then the others by name."""
    return sorted(set(names), key=lambda a: (PAPER_ALGOS.index(a) if a in PAPER_ALGOS else len(PAPER_ALGOS), a))


def fail(message):
    print("sacnav report: error: " + message, file=sys.stderr)
    sys.exit(2)


def t_quantile(n):
    """Two-sided 95% Student t quantile for n - 1 degrees of freedom (table, then normal)."""
    table = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
             9: 2.262, 10: 2.228, 15: 2.131, 20: 2.086, 30: 2.042}
    dof = n - 1
    if dof <= 0:
        return float("nan")
    for key in sorted(table):
        if dof <= key:
            return table[key]
    return 1.96


def mean_ci(values):
    values = [v for v in values if v is not None and not math.isnan(v)]
    n = len(values)
    if n == 0:
        return (float("nan"), float("nan"), float("nan"), 0)
    m = float(np.mean(values))
    if n == 1:
        return (m, float("nan"), float("nan"), 1)
    half = t_quantile(n) * float(np.std(values, ddof=1)) / math.sqrt(n)
    return (m, m - half, m + half, n)


def fmt(ci, digits=1, clip=None):
    m, lo, hi, n = ci
    if clip is not None and n > 1:
        lo, hi = max(clip[0], lo), min(clip[1], hi)
    if n == 0:
        return "–"
    if n == 1 or math.isnan(lo):
        return f"{m:.{digits}f} (n=1)"
    return f"{m:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def read_episodes(path):
    rows = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            rows.append(row)
    if not rows:
        return None
    for key in ("episode", "return", "success", "wall_time_s"):
        if key not in rows[0]:
            fail(f"{path}: missing column '{key}'")
    return {
        "return": np.array([float(r["return"]) for r in rows]),
        "success": np.array([float(r["success"]) for r in rows]),
        "steps": np.array([float(r["steps"]) for r in rows]),
        "wall": np.array([float(r["wall_time_s"]) for r in rows]),
    }


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        fail(f"{path}: not valid JSON ({e})")


def discover(root):
    runs = {}  # (algo, scene) -> list of run dicts
    for algo in sorted(os.listdir(root)):
        # Not algorithms: the runner's logs, requests, claims and Slurm scripts, the baselines.
        if algo in ("logs", "requests", "claims", "slurm", "baselines", "report") or not os.path.isdir(os.path.join(root, algo)):
            continue
        for scene in sorted(os.listdir(os.path.join(root, algo))):
            scene_dir = os.path.join(root, algo, scene)
            if not os.path.isdir(scene_dir):
                continue
            for seed_dir in sorted(os.listdir(scene_dir)):
                d = os.path.join(scene_dir, seed_dir)
                if not seed_dir.startswith("seed-") or not os.path.exists(os.path.join(d, "episodes.csv")):
                    continue
                run = {"dir": d, "seed": int(seed_dir[5:]), "algo": algo, "scene": scene,
                       "episodes": read_episodes(os.path.join(d, "episodes.csv")),
                       "finished": os.path.exists(os.path.join(d, "eval.json"))}
                ev = os.path.join(d, "evaluation", "eval.json")
                run["eval"] = load_json(ev) if os.path.exists(ev) else None
                sc = os.path.join(d, "scenario.yaml")
                run["scenario_file"] = sc if os.path.exists(sc) else None
                if run["episodes"] is not None:
                    runs.setdefault((algo, scene), []).append(run)
    baselines = {}
    broot = os.path.join(root, "baselines")
    if os.path.isdir(broot):
        for planner in sorted(os.listdir(broot)):
            for scene in sorted(os.listdir(os.path.join(broot, planner))):
                p = os.path.join(broot, planner, scene, "eval.json")
                if os.path.exists(p):
                    baselines[(planner, scene)] = load_json(p)
    return runs, baselines


def smooth(x, window):
    if len(x) == 0:
        return x
    c = np.cumsum(np.insert(x, 0, 0.0))
    out = np.empty(len(x))
    for i in range(len(x)):
        lo = max(0, i - window + 1)
        out[i] = (c[i + 1] - c[lo]) / (i + 1 - lo)
    return out


def episodes_to_threshold(success, window, threshold):
    """First episode (1-based) at which the success rate over the last `window` episodes reaches
    the threshold; None if never."""
    for i in range(window - 1, len(success)):
        if success[i - window + 1:i + 1].mean() >= threshold:
            return i + 1
    return None


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def draw_scene(ax, scenario_file):
    with open(scenario_file) as f:
        s = yaml.safe_load(f)
    hw, hh = s["arena"]["width"] / 2, s["arena"]["height"] / 2
    ax.add_patch(patches.Rectangle((-hw, -hh), 2 * hw, 2 * hh, fill=False, lw=2, ec="black"))
    for item in s.get("obstacles") or []:
        kind, body = next(iter(item.items()))
        temporary = body.get("appear_at", 0) > 0 or "vanish_at" in body
        style = dict(fc="#e0c9a6" if temporary else "0.45", ec="tab:orange" if temporary else "0.3")
        if kind == "circle":
            ax.add_patch(patches.Circle((body["x"], body["y"]), body["radius"], **style))
        elif kind == "box":
            w, h, yaw = body["width"], body["height"], body.get("yaw", 0.0)
            c, sn = math.cos(yaw), math.sin(yaw)
            corners = [(body["x"] + c * dx - sn * dy, body["y"] + sn * dx + c * dy)
                       for dx, dy in ((-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2))]
            ax.add_patch(patches.Polygon(corners, closed=True, **style))
        elif kind == "polygon":
            ax.add_patch(patches.Polygon(body["points"], closed=True, **style))
    ax.plot(s["start"]["x"], s["start"]["y"], "o", color="tab:green", ms=9, label="start")
    ax.plot(s["goal"]["x"], s["goal"]["y"], "s", color="tab:blue", ms=9, label="goal")
    ax.set_xlim(-hw - 0.1, hw + 0.1)
    ax.set_ylim(-hh - 0.1, hh + 0.1)
    ax.set_aspect("equal")
    ax.grid(alpha=0.2)


def fixed_episode(ev):
    for e in ev.get("episodes", []):
        if e.get("set") == "fixed":
            return e
    return None


def bootstrap_diff(a, b, rng):
    """95% percentile-bootstrap CI of mean(a) - mean(b), resampling seeds of each group."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if len(a) < 2 or len(b) < 2:
        return (float(np.mean(a) - np.mean(b)) if len(a) and len(b) else float("nan"), float("nan"), float("nan"))
    da = rng.choice(a, (BOOTSTRAP, len(a))).mean(axis=1)
    db = rng.choice(b, (BOOTSTRAP, len(b))).mean(axis=1)
    d = da - db
    return (float(a.mean() - b.mean()), float(np.percentile(d, 2.5)), float(np.percentile(d, 97.5)))


def prob_improvement(a, b, higher_is_better=True):
    """P(X_a better than X_b) over all seed pairs, ties count one half."""
    if len(a) == 0 or len(b) == 0:
        return float("nan")
    wins = 0.0
    for x in a:
        for y in b:
            wins += 1.0 if (x > y if higher_is_better else x < y) else (0.5 if x == y else 0.0)
    return wins / (len(a) * len(b))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("root")
    parser.add_argument("-o", "--out", required=True)
    parser.add_argument("--window", type=int, default=10, help="episodes for smoothing and success rate")
    parser.add_argument("--threshold", type=float, default=0.8, help="success rate that counts as converged")
    parser.add_argument("--final", type=int, default=10, help="last episodes averaged for the final return")
    args = parser.parse_args()
    if not os.path.isdir(args.root):
        fail(f"{args.root}: not a folder")
    if args.window < 1 or not 0 < args.threshold <= 1:
        fail("--window must be >= 1 and --threshold in (0, 1]")
    os.makedirs(args.out, exist_ok=True)
    runs, baselines = discover(args.root)
    if not runs:
        fail(f"{args.root}: no training runs found (expected <algo>/<scene>/seed-<n>/episodes.csv)")
    rng = np.random.default_rng(12345)
    scenes = [s for s in scene_order() if any(k[1] == s for k in runs)]
    scenes += sorted({k[1] for k in runs} - set(scenes))
    algos = algorithm_order(k[0] for k in runs)
    planners = sorted({k[0] for k in baselines})

    # 1. Average return per episode, mean and 95% band across seeds (paper Fig. 8, 11).
    for scene in scenes:
        fig, ax = plt.subplots(figsize=(7, 4))
        for algo in algos:
            group = runs.get((algo, scene), [])
            if not group:
                continue
            length = min(len(r["episodes"]["return"]) for r in group)
            curves = np.array([smooth(r["episodes"]["return"][:length], args.window) for r in group])
            x = np.arange(1, length + 1)
            m = curves.mean(axis=0)
            ax.plot(x, m, color=colour(algo, algos), label=f"{label(algo)} (n={len(group)})")
            if len(group) > 1:
                half = t_quantile(len(group)) * curves.std(axis=0, ddof=1) / math.sqrt(len(group))
                ax.fill_between(x, m - half, m + half, color=colour(algo, algos), alpha=0.2)
        ax.set_xlabel("training episode")
        ax.set_ylabel(f"return ({args.window}-episode moving average)")
        ax.set_title(f"{scene}: average return per episode, mean and 95% CI across seeds")
        ax.legend()
        ax.grid(alpha=0.3)
        save(fig, args.out, f"curves_{scene}")

    # 2. Paths on each scene's map (paper Fig. 9, 12, 15, 16, 18, 20).
    for scene in scenes:
        scenario_file = next((r["scenario_file"] for a in algos for r in runs.get((a, scene), []) if r["scenario_file"]), None)
        if scenario_file is None:
            continue
        fig, ax = plt.subplots(figsize=(6, 6))
        draw_scene(ax, scenario_file)
        for algo in algos:
            first = True
            for r in runs.get((algo, scene), []):
                e = fixed_episode(r["eval"]) if r["eval"] else None
                if e and "trajectory" in e:
                    ax.plot(e["trajectory"]["x"], e["trajectory"]["y"], color=colour(algo, algos), lw=1.2, alpha=0.8,
                            label=label(algo) if first else None)
                    first = False
        for planner in planners:
            ev = baselines.get((planner, scene))
            e = fixed_episode(ev) if ev else None
            if e and "trajectory" in e:
                ax.plot(e["trajectory"]["x"], e["trajectory"]["y"], "--", color=colour(planner, algos), lw=1.5,
                        label=f"{label(planner)} ({e['metrics']['outcome']})")
        ax.set_title(f"{scene}: paths from the fixed start (one line per seed)")
        ax.legend(loc="best", fontsize=8)
        save(fig, args.out, f"paths_{scene}")

    # 3. Metrics per algorithm and scene.
    def fixed_metric(run, key):
        e = fixed_episode(run["eval"]) if run["eval"] else None
        if not e or e["metrics"]["outcome"] != "goal":
            return None
        return e["metrics"][key]

    table = {}
    for scene in scenes:
        for algo in algos:
            group = runs.get((algo, scene), [])
            if not group:
                continue
            final = [float(r["episodes"]["return"][-args.final:].mean()) for r in group]
            conv = [episodes_to_threshold(r["episodes"]["success"], args.window, args.threshold) for r in group]
            conv_wall = [float(r["episodes"]["wall"][c - 1]) if c else None for r, c in zip(group, conv)]
            row = {"n": len(group), "final_return": final, "episodes_to_threshold": conv,
                   "wall_to_threshold": conv_wall}
            for key in ("steps", "path_length", "duration", "mean_abs_delta_omega", "min_clearance",
                        "path_length_ratio", "barn_score"):
                row["fixed_" + key] = [fixed_metric(r, key) for r in group]
            row["fixed_success"] = [1.0 if fixed_metric(r, "steps") is not None else 0.0 for r in group if r["eval"]]
            row["sampled_success"] = [r["eval"]["summary"]["sampled"]["success"]["rate"] for r in group
                                      if r["eval"] and r["eval"]["summary"]["sampled"]["episodes"] > 0]
            row["sampled_barn"] = [r["eval"]["summary"]["sampled"]["barn_score"]["mean"] for r in group
                                   if r["eval"] and r["eval"]["summary"]["sampled"]["episodes"] > 0]
            table[(algo, scene)] = row

    # 4. Path-steps bar chart across scenes with the paper's numbers (Fig. 21).
    fig, ax = plt.subplots(figsize=(10, 4.5))
    width = 0.8 / max(1, 2 * len(algos))
    for i, algo in enumerate(algos):
        means, errs, xs = [], [], []
        for j, scene in enumerate(scenes):
            row = table.get((algo, scene))
            ci = mean_ci([v for v in (row["fixed_steps"] if row else []) if v is not None])
            xs.append(j + (2 * i) * width)
            means.append(ci[0] if ci[3] else 0)
            errs.append(0 if ci[3] < 2 else ci[0] - ci[1])
        ax.bar(xs, means, width, yerr=errs, color=colour(algo, algos), label=f"{label(algo)} (sacnav)")
        if algo not in PAPER_ALGOS:
            continue
        paper = [PAPER_STEPS.get(s, {}).get(algo, 0) for s in scenes]
        ax.bar([x + width for x in xs], paper, width, color=colour(algo, algos), alpha=0.35, hatch="//",
               label=f"{label(algo)} (paper)")
    ax.set_xticks([j + (len(algos) - 0.5) * width for j in range(len(scenes))])
    ax.set_xticklabels(scenes)
    ax.set_ylabel("path steps from the fixed start (successful runs)")
    ax.set_title("Path steps per scene: sacnav (mean, 95% CI across seeds) beside the paper's")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(axis="y", alpha=0.3)
    save(fig, args.out, "path_steps")

    # 5. Tables and the statistical comparison.
    lines = ["# Tables", "", f"Source: `{args.root}`. Intervals: 95% Student-t across seeds "
             "(n = seeds); path metrics over the runs whose policy reached the goal from the fixed start. "
             f"Converged: success rate over the last {args.window} training episodes >= {args.threshold}.", ""]
    for scene in scenes:
        lines += [f"## {scene}", "",
                  "| algorithm | runs | final return | episodes to threshold | wall s to threshold | "
                  "fixed-start success | path steps | paper steps | path length m | time s | path/shortest | "
                  "mean abs dω | min clearance m | sampled success | sampled BARN |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for algo in algos:
            row = table.get((algo, scene))
            if not row:
                continue
            conv = [c for c in row["episodes_to_threshold"] if c is not None]
            conv_text = fmt(mean_ci(conv), 0) + (f", {len(conv)}/{row['n']} reached" if len(conv) < row["n"] else "")
            paper = PAPER_STEPS.get(scene)
            lines.append("| " + " | ".join([
                label(algo), str(row["n"]), fmt(mean_ci(row["final_return"])), conv_text,
                fmt(mean_ci([w for w in row["wall_to_threshold"] if w is not None])),
                f"{int(sum(row['fixed_success']))}/{len(row['fixed_success'])}",
                fmt(mean_ci([v for v in row["fixed_steps"] if v is not None])),
                str(paper[algo]) if paper and algo in paper else "–",
                fmt(mean_ci([v for v in row["fixed_path_length"] if v is not None]), 2),
                fmt(mean_ci([v for v in row["fixed_duration"] if v is not None])),
                fmt(mean_ci([v for v in row["fixed_path_length_ratio"] if v is not None]), 2),
                fmt(mean_ci([v for v in row["fixed_mean_abs_delta_omega"] if v is not None]), 3),
                fmt(mean_ci([v for v in row["fixed_min_clearance"] if v is not None]), 3),
                fmt(mean_ci(row["sampled_success"]), 2, clip=(0.0, 1.0)),
                fmt(mean_ci(row["sampled_barn"]), 2, clip=(0.0, 0.5))]) + " |")
        for planner in planners:
            ev = baselines.get((planner, scene))
            if not ev:
                continue
            e = fixed_episode(ev)
            m = e["metrics"] if e else None
            ok = m and m["outcome"] == "goal"
            sampled = ev["summary"]["sampled"]
            lines.append("| " + " | ".join([
                label(planner) + " (classical)", "1", "–", "–", "–",
                m["outcome"] if m else "–", f"{m['steps']}" if ok else "–", "–",
                f"{m['path_length']:.2f}" if ok else "–", f"{m['duration']:.1f}" if ok else "–",
                f"{m['path_length_ratio']:.2f}" if ok else "–", f"{m['mean_abs_delta_omega']:.3f}" if ok else "–",
                f"{m['min_clearance']:.3f}" if m else "–",
                f"{sampled['success']['rate']:.2f}" if sampled["episodes"] else "–",
                f"{sampled['barn_score']['mean']:.2f}" if sampled["episodes"] else "–"]) + " |")
        lines.append("")

    lines += ["# Statistical comparison", "",
              "Difference of means (A − B) with a 95% percentile-bootstrap interval over seeds "
              f"({BOOTSTRAP} resamples, fixed generator seed), and the probability of improvement "
              "P(A better than B) over all pairs of seeds (ties count 1/2).", "",
              "| scene | A | B | metric | A − B [95% CI] | P(A better) |", "| --- | --- | --- | --- | --- | --- |"]
    pairs = [(a, b) for i, a in enumerate(algos) for b in algos[i + 1:]]
    for scene in scenes:
        for a, b in pairs:
            ra, rb = table.get((a, scene)), table.get((b, scene))
            if not ra or not rb:
                continue
            for metric, key, higher in (("final return", "final_return", True),
                                        ("path steps", "fixed_steps", False)):
                xa = [v for v in ra[key] if v is not None]
                xb = [v for v in rb[key] if v is not None]
                if not xa or not xb:
                    continue
                d, lo, hi = bootstrap_diff(xa, xb, rng)
                ci = f"{d:.1f} [{lo:.1f}, {hi:.1f}]" if not math.isnan(lo) else f"{d:.1f} (too few seeds)"
                lines.append(f"| {scene} | {label(a)} | {label(b)} | {metric} | {ci} | "
                             f"{prob_improvement(xa, xb, higher):.2f} |")
    with open(os.path.join(args.out, "tables.md"), "w") as f:
        f.write("\n".join(lines) + "\n")

    summary = ["# Report", "", f"Experiment folder: `{args.root}`", "",
               f"Training runs: {sum(len(v) for v in runs.values())} "
               f"({sum(1 for v in runs.values() for r in v if r['finished'])} finished) over "
               f"{len(scenes)} scenes and {len(algos)} algorithms; baselines: {', '.join(planners) or 'none'}.", "",
               "Figures: " + ", ".join(f"`curves_{s}.png`" for s in scenes) + ", "
               + ", ".join(f"`paths_{s}.png`" for s in scenes) + ", `path_steps.png` (each also as SVG).",
               "", "Tables and the statistical comparison: `tables.md`.", ""]
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write("\n".join(summary) + "\n" + "\n".join(lines) + "\n")
    print(f"sacnav report: wrote {args.out}/summary.md, tables.md and {3 * len(scenes) if scenes else 0} figures")


if __name__ == "__main__":
    main()
