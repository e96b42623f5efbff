#!/usr/bin/env python3
"""Summarises the replay ablation (bench/replay/ablation.sh) as a Markdown table.

For each variant and scene, over the seeds found: episodes until the success rate over the last
10 training episodes first reaches 0.8, the first successful episode, the mean return of the last
10 training episodes, the final deterministic evaluation (success, steps) and, for the
experience pool, the capacity at the end. Reads only the run folders.
Usage: ablation_summary.py RUNS_DIR
"""
import csv
import json
import math
import statistics
import sys
from pathlib import Path

VARIANTS = ["sac", "per-sac", "ep-per-sac", "ep-critic", "ep-fixed", "per-ua", "ep-critic-ua"]
LABELS = {
    "sac": "SAC (uniform)",
    "per-sac": "PER-SAC (critic TD)",
    "ep-per-sac": "EP-PER-SAC (composite + exploration pool)",
    "ep-critic": "EP-PER-SAC, critic-only priority",
    "ep-fixed": "EP-PER-SAC, fixed pool",
    "per-ua": "PER-SAC, uniform actor batch",
    "ep-critic-ua": "EP-PER-SAC, critic-only priority, uniform actor batch",
}


def episodes_to_threshold(success, window=10, threshold=0.8):
    for k in range(window, len(success) + 1):
        if sum(success[k - window:k]) / window >= threshold:
            return k
    return None


def fmt(values, digits=0):
    known = [v for v in values if v is not None]
    if not known:
        return "never"
    mean = statistics.mean(known)
    spread = statistics.stdev(known) if len(known) > 1 else 0.0
    text = f"{mean:.{digits}f} ± {spread:.{digits}f}"
    if len(known) < len(values):
        text += f" ({len(values) - len(known)} never)"
    return text


def main(root):
    root = Path(root)
    print("| scene | variant | seeds | successful training episodes | episodes to 80 % success"
          " (10-ep window) | first success | return, last 10 episodes | final eval: success |"
          " final eval: steps | pool capacity at end |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for scene in ["obstacle_free", "u_shape"]:
        for variant in VARIANTS:
            runs = sorted((root / variant / scene).glob("seed-*"))
            runs = [r for r in runs if (r / "eval.json").exists()]
            if not runs:
                continue
            to_threshold, first, final, eval_success, eval_steps, capacity = [], [], [], [], [], []
            successes, episodes = [], 0
            for run in runs:
                with open(run / "episodes.csv") as f:
                    rows = list(csv.DictReader(f))
                success = [int(r["success"]) for r in rows]
                successes.append(sum(success))
                episodes = len(success)
                to_threshold.append(episodes_to_threshold(success))
                first.append(next((i + 1 for i, s in enumerate(success) if s), None))
                final.append(statistics.mean(float(r["return"]) for r in rows[-10:]))
                capacity.append(float(rows[-1]["capacity"]))
                ev = json.loads((run / "eval.json").read_text())
                eval_success.append(ev["success_rate"])
                eval_steps.append(ev["mean_steps"] if ev["success_rate"] > 0 else None)
            print(f"| {scene} | {LABELS[variant]} | {len(runs)} |"
                  f" {fmt(successes)} of {episodes} ({', '.join(str(n) for n in successes)}) |"
                  f" {fmt(to_threshold)} | {fmt(first)} |"
                  f" {fmt(final)} | {sum(eval_success):.0f}/{len(runs)} | {fmt(eval_steps)} |"
                  f" {fmt(capacity)} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "runs/ablation")
