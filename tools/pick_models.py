#!/usr/bin/env python3
"""Picks one trained policy per scene from an experiment folder for models/<scene>.sacnav.

For each scene, among the runs of one algorithm (default EP-PER-SAC), it takes the run whose
final policy (RUN/policy.sacnav, evaluated by `sacnav experiment` in RUN/evaluation/eval.json)
reached the goal from the scene's fixed start, preferring the highest success rate on the sampled
start/goal pairs, then the fewest path steps. Where no final policy reached the goal and --sacnav
is given, each run's RUN/policy_best.sacnav (the policy of its best periodic evaluation) is
evaluated the same way (`sacnav eval`, fixed start + 50 sampled pairs, seed 1000, into
RUN/evaluation_best) and picked by the same rule. A scene with neither gets no file. Prints one
Markdown table row per scene for models/README.md.
Usage: pick_models.py EXPERIMENT_DIR MODELS_DIR [--algo ep-per-sac] [--sacnav PATH] [--dry-run]
"""
import argparse
import json
import shutil
import subprocess
import sys
from pathlib import Path


def summary_of(run, folder="evaluation"):
    path = run / folder / "eval.json"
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
    ap.add_argument("--sacnav", default="", help="sacnav program, to evaluate policy_best.sacnav")
    ap.add_argument("--dry-run", action="store_true")
    args = ap.parse_args()
    root = Path(args.experiment) / args.algo
    if not root.is_dir():
        sys.exit(f"pick_models.py: {root}: no such folder")
    for scene_dir in sorted(p for p in root.iterdir() if p.is_dir()):
        runs = sorted(scene_dir.glob("seed-*"))
        candidates = [(run, summary_of(run), "policy.sacnav") for run in runs]
        if not any(s and s["goal"] for _, s, _ in candidates) and args.sacnav:
            scenario = json.loads((runs[0] / "evaluation" / "eval.json").read_text())
            candidates = []
            for run in runs:
                if not (run / "policy_best.sacnav").exists():
                    continue
                subprocess.run([args.sacnav, "eval", "--policy", str(run / "policy_best.sacnav"),
                                "--scenario", scenario["scenario_source"], "--sampled", "50",
                                "--seed", "1000", "--out", str(run / "evaluation_best")],
                               check=True, stdout=subprocess.DEVNULL)
                candidates.append((run, summary_of(run, "evaluation_best"), "policy_best.sacnav"))
        best = None
        for run, s, policy in candidates:
            if s is None or not s["goal"]:
                continue
            key = (-s["sampled_success"], s["steps"])
            if best is None or key < best[0]:
                best = (key, run, s, policy)
        if best is None:
            print(f"| `{scene_dir.name}` | no {args.algo} run reached the goal from the fixed start |")
            continue
        _, run, s, policy = best
        meta = json.loads((run / "meta.json").read_text())
        target = Path(args.models) / f"{scene_dir.name}.sacnav"
        if not args.dry_run:
            shutil.copyfile(run / policy, target)
        print(f"| `{target.name}` | `{run}/{policy}` (commit {meta.get('commit', '?')}) | fixed start: goal in "
              f"**{s['steps']} steps**, {s['length']:.2f} m (reference {s['shortest']:.2f} m); "
              f"sampled pairs: {s['sampled_success']} of {s['sampled']} |")


if __name__ == "__main__":
    main()
