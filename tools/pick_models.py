#!/usr/bin/env python3
"""Picks one trained policy per scene from an experiment folder for models/<scene>.sacnav.

For each scene, among the runs of one algorithm (default EP-PER-SAC), it takes the run whose
final policy (RUN/policy.sacnav, evaluated by `sacnav experiment` in RUN/evaluation/eval.json)
reached the goal from the scene's fixed start, preferring the highest success rate on the sampled
start/goal pairs, then the fewest path steps. A scene where no final policy reached the goal gets
no file. Reads only the result files; prints one Markdown table row per scene for models/README.md.
Usage: pick_models.py EXPERIMENT_DIR MODELS_DIR [--algo ep-per-sac] [--dry-run]
"""
import argparse
import json
import shutil
import sys
from pathlib import Path


def summary_of(run):
    path = run / "evaluation" / "eval.json"
    if not path.exists():
        return None
    data = json.loads(path.read_text())
    fixed = [e for e in data["episodes"] if e["set"] == "fixed"]
    sampled = [e for e in data["episodes"] if e["set"] == "sampled"]
    if not fixed:
        return None
    m = fixed[0]["metrics"]
    return {
        "goal": m["outcome"] == "goal",
        "steps": m["steps"],
        "length": m["path_length"],
        "shortest": m["reference_length"],
        "sampled_success": sum(e["metrics"]["outcome"] == "goal" for e in sampled),
        "sampled": len(sampled),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("experiment")
    ap.add_argument("models")
    ap.add_argument("--algo", default="ep-per-sac")
    ap.add_argument("--dry-run", action="store_true")
    args = ap.parse_args()
    root = Path(args.experiment) / args.algo
    if not root.is_dir():
        sys.exit(f"pick_models.py: {root}: no such folder")
    for scene_dir in sorted(p for p in root.iterdir() if p.is_dir()):
        best = None
        for run in sorted(scene_dir.glob("seed-*")):
            s = summary_of(run)
            if s is None or not s["goal"]:
                continue
            key = (-s["sampled_success"], s["steps"])
            if best is None or key < best[0]:
                best = (key, run, s)
        if best is None:
            print(f"| `{scene_dir.name}` | no {args.algo} run reached the goal from the fixed start |")
            continue
        _, run, s = best
        meta = json.loads((run / "meta.json").read_text())
        target = Path(args.models) / f"{scene_dir.name}.sacnav"
        if not args.dry_run:
            shutil.copyfile(run / "policy.sacnav", target)
        print(f"| `{target.name}` | `{run}` (commit {meta.get('commit', '?')}) | fixed start: goal in "
              f"**{s['steps']} steps**, {s['length']:.2f} m (reference {s['shortest']:.2f} m); "
              f"sampled pairs: {s['sampled_success']} of {s['sampled']} |")


if __name__ == "__main__":
    main()
