#!/usr/bin/python3
"""Figures and tables of docs/GENERALIZATION.md, from result files only.

  tools/generalization.py curves RUN --worlds DIR [--sacnav BIN] [--every K]
      Evaluates every policy snapshot RUN/policies/step-N.sacnav (train with keep_policies: true)
      on the held-out validation worlds DIR (fixed pair of each world), writes RUN/curves.csv
      (total_steps, wall_time_s, success, collision, timeout, spl) and RUN/curves.png
      (held-out success against wall-clock time). Snapshots already in curves.csv are skipped.

  tools/generalization.py table NAME=EVAL_JSON [NAME=EVAL_JSON ...]
      Prints a markdown table: per family (and overall) success, collision, timeout and SPL of
      each planner, with 95 % intervals, from multi-world eval.json files (sacnav eval over a
      folder). Families missing in a file are shown as '-'.

  tools/generalization.py seeds SEED=EVAL_JSON [SEED=EVAL_JSON ...]
      Seeds as the unit: per family (and overall) the success, collision, timeout and SPL of
      every seed's policy on the same episodes, and their mean over seeds with a 95 % Student-t
      interval (tools/report.py's mean_ci, clipped to [0, 1]), from multi-world eval.json files.

  tools/generalization.py compare NAME:SEED=EVAL_JSON [NAME:SEED=EVAL_JSON ...]
      Groups (algorithms, variants) side by side, seeds as the unit: per family (and overall) and
      metric, each group's mean over its seeds with the 95 % Student-t interval and the per-seed
      values, all on the same episodes (one eval.json per group and seed).
"""
import argparse
import csv
import json
import os
import importlib.util
import subprocess
import sys

_spec = importlib.util.spec_from_file_location(
    "report", os.path.join(os.path.dirname(os.path.abspath(__file__)), "report.py"))
report = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(report)


def summary_row(summary):
    a = summary["all"]
    return {
        "episodes": a["episodes"],
        "success": a["success"],
        "collision": a["collision"],
        "timeout": a["timeout"],
        "spl": a["spl"],
        # Episodes no path reaches keeping the collision reading (eval.json since 2026-12-25).
        "not_drivable": a.get("not_drivable"),
    }


def wall_time_at(run, steps):
    """Wall-clock seconds of the run when it had done `steps` environment steps."""
    best = None
    with open(os.path.join(run, "episodes.csv")) as f:
        for row in csv.DictReader(f):
            if int(row["total_steps"]) <= steps:
                best = float(row["wall_time_s"])
            else:
                break
    return best if best is not None else 0.0


def curves(args):
    run = args.run
    folder = os.path.join(run, "policies")
    snapshots = sorted(p for p in os.listdir(folder) if p.endswith(".sacnav"))
    snapshots = snapshots[:: args.every] + ([snapshots[-1]] if snapshots[-1:] else [])
    out_csv = os.path.join(run, "curves.csv")
    done = {}
    if os.path.exists(out_csv):
        with open(out_csv) as f:
            for row in csv.DictReader(f):
                done[int(row["total_steps"])] = row
    for name in dict.fromkeys(snapshots):
        steps = int(name[len("step-"):-len(".sacnav")])
        if steps in done:
            continue
        out = os.path.join(run, "curves", name[:-len(".sacnav")])
        cmd = [args.sacnav, "eval", "--policy", os.path.join(folder, name), "--scenario",
               args.worlds, "--episodes", "1", "--sampled", "0", "--seed", "1000",
               "--no-trajectories", "--out", out]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "eval.json")) as f:
            s = summary_row(json.load(f)["aggregate"]["summary"])
        done[steps] = {
            "total_steps": steps,
            "wall_time_s": wall_time_at(run, steps),
            "success": s["success"]["rate"],
            "collision": s["collision"]["rate"],
            "timeout": s["timeout"]["rate"],
            "spl": s["spl"]["mean"],
        }
        print(f"{name}: success {done[steps]['success']:.2f}", file=sys.stderr)
    rows = [done[k] for k in sorted(done)]
    tmp = out_csv + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["total_steps", "wall_time_s", "success", "collision",
                                          "timeout", "spl"])
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, out_csv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    t = [float(r["wall_time_s"]) / 60 for r in rows]
    ax.plot(t, [float(r["success"]) for r in rows], label="success")
    ax.plot(t, [float(r["collision"]) for r in rows], label="collision")
    ax.plot(t, [float(r["spl"]) for r in rows], label="SPL")
    ax.set_xlabel("wall-clock time of training (min)")
    ax.set_ylabel("held-out validation worlds")
    ax.set_ylim(0, 1)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(run, "curves.png"), dpi=120)


def cell(p, key="rate"):
    return f"{p[key]:.2f} [{p['ci_low']:.2f}, {p['ci_high']:.2f}]"


def table(args):
    results = []
    for item in args.results:
        name, path = item.split("=", 1)
        results.append((name, load_groups(path)))
    families = []
    for _, groups in results:
        for fam in groups:
            if fam not in families and fam != "all":
                families.append(fam)
    families.append("all")
    print("| family | planner | episodes | success | collision | timeout | SPL | not drivable |")
    print("|---|---|---|---|---|---|---|---|")
    for fam in families:
        for name, groups in results:
            g = groups.get(fam)
            if g is None:
                print(f"| {fam} | {name} | - | - | - | - | - | - |")
                continue
            print(f"| {fam} | {name} | {g['episodes']} | {cell(g['success'])} | "
                  f"{cell(g['collision'])} | {cell(g['timeout'])} | "
                  f"{g['spl']['mean']:.3f} [{g['spl']['ci_low']:.3f}, {g['spl']['ci_high']:.3f}] | "
                  f"{'-' if g['not_drivable'] is None else g['not_drivable']} |")


def load_groups(path):
    with open(path) as f:
        j = json.load(f)
    groups = {g["name"]: summary_row(g["summary"]) for g in j["families"]}
    groups["all"] = summary_row(j["aggregate"]["summary"])
    return groups


def seed_rows(results):
    """[(family, metric, per-seed values, (mean, low, high, n))] over the seeds' eval.json."""
    families = []
    for _, groups in results:
        for fam in groups:
            if fam not in families and fam != "all":
                families.append(fam)
    families.append("all")
    rows = []
    for fam in families:
        for metric in ("success", "collision", "timeout", "spl"):
            values = []
            for _, groups in results:
                g = groups.get(fam)
                if g is None:
                    values.append(None)
                else:
                    values.append(g[metric]["mean"] if metric == "spl" else g[metric]["rate"])
            rows.append((fam, metric, values, report.mean_ci(values)))
    return rows


def seeds(args):
    results = []
    for item in args.results:
        name, path = item.split("=", 1)
        results.append((name, load_groups(path)))
    names = [name for name, _ in results]
    print("| family | metric | " + " | ".join(f"seed {n}" for n in names) +
          " | mean over seeds [95 % t-interval] |")
    print("|---|---|" + "---|" * len(names) + "---|")
    for fam, metric, values, (m, lo, hi, n) in seed_rows(results):
        lo, hi = max(lo, 0.0), min(hi, 1.0)  # rates and SPL live in [0, 1]
        cells = " | ".join("-" if v is None else f"{v:.3f}" for v in values)
        interval = f"{m:.3f} [{lo:.3f}, {hi:.3f}] (n = {n})" if n > 1 else f"{m:.3f} (n = {n})"
        print(f"| {fam} | {metric} | {cells} | {interval} |")


def compare(args):
    groups = {}  # name -> [(seed, groups of its eval.json)], in the order given
    for item in args.results:
        label, path = item.split("=", 1)
        name, seed = label.rsplit(":", 1) if ":" in label else (label, "1")
        groups.setdefault(name, []).append((seed, load_groups(path)))
    names = list(groups)
    per_group = {name: seed_rows(groups[name]) for name in names}
    print("| family | metric | " + " | ".join(
        f"{n} ({len(groups[n])} seeds)" for n in names) + " |")
    print("|---|---|" + "---|" * len(names))
    keys = [(fam, metric) for fam, metric, _, _ in per_group[names[0]]]
    for name in names[1:]:
        for fam, metric, _, _ in per_group[name]:
            if (fam, metric) not in keys:
                keys.insert(len(keys) - 4, (fam, metric))  # before the "all" rows
    for fam, metric in keys:
        cells = []
        for name in names:
            row = next((r for r in per_group[name] if r[0] == fam and r[1] == metric), None)
            if row is None:
                cells.append("-")
                continue
            _, _, values, (m, lo, hi, n) = row
            seeds_text = "/".join("-" if v is None else f"{v:.3f}" for v in values)
            if n > 1:
                cells.append(f"{m:.3f} [{max(lo, 0.0):.3f}, {min(hi, 1.0):.3f}] ({seeds_text})")
            else:
                cells.append(f"{m:.3f} ({seeds_text})")
        print(f"| {fam} | {metric} | " + " | ".join(cells) + " |")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("curves")
    c.add_argument("run")
    c.add_argument("--worlds", required=True)
    c.add_argument("--sacnav", default="build/release/apps/sacnav")
    c.add_argument("--every", type=int, default=1)
    t = sub.add_parser("table")
    t.add_argument("results", nargs="+")
    d = sub.add_parser("seeds")
    d.add_argument("results", nargs="+")
    m = sub.add_parser("compare")
    m.add_argument("results", nargs="+")
    args = parser.parse_args()
    if args.command == "curves":
        curves(args)
    elif args.command == "seeds":
        seeds(args)
    elif args.command == "compare":
        compare(args)
    else:
        table(args)


if __name__ == "__main__":
    main()
