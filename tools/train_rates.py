#!/usr/bin/env python3
"""Training-loop throughput of `sacnav train` (docs/BENCHMARKS.md, "Training loop").

Runs one short training per SPEC ("UPDATE_EVERY:ENVS:STEPS") with the given config, polls the
process's CPU time (utime + stime of all threads, /proc/PID/stat) at every new episodes.csv row,
and reports env steps (transitions) and gradient updates per CPU second and per wall second
between the first episode that ends at or after warmup + 1000 steps and the last episode (the
final evaluation is not counted). CPU-time rates are what a loaded machine disturbs least.

  tools/train_rates.py --sacnav build/release/apps/sacnav --config configs/generalist.yaml \\
      --warmup 2000 --out /tmp/rates 2:1:8000 2:4:8000 2:16:8000
"""
import argparse
import csv
import os
import subprocess
import time


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def measure(args, update_every, envs, steps):
    out = os.path.join(args.out, f"u{update_every}-n{envs}")
    subprocess.run(["rm", "-rf", out], check=True)
    cmd = [args.sacnav, "train", "--config", args.config, "--steps", str(steps),
           "--warmup", str(args.warmup), "--update-every", str(update_every),
           "--envs", str(envs), "--eval-every", "0", "--out", out, "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    cpu_at_row = {}  # rows written -> CPU seconds when they were first seen
    seen = 0
    while proc.poll() is None:
        try:
            with open(os.path.join(out, "episodes.csv")) as f:
                rows = sum(1 for _ in f) - 1
            cpu = cpu_seconds(proc.pid)
        except (FileNotFoundError, ProcessLookupError, IndexError):
            time.sleep(0.05)
            continue
        if rows > seen:
            cpu_at_row[rows] = cpu
            seen = rows
        time.sleep(0.05)
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)}: exit {proc.returncode}")
    rows = list(csv.DictReader(open(os.path.join(out, "episodes.csv"))))
    idx = [i for i, r in enumerate(rows)
           if int(r["total_steps"]) >= args.warmup + 1000 and (i + 1) in cpu_at_row]
    if len(idx) < 2:
        raise SystemExit(f"{out}: too few episodes after warm-up; raise STEPS")
    a, b = rows[idx[0]], rows[idx[-1]]
    steps_done = int(b["total_steps"]) - int(a["total_steps"])
    updates = int(b["total_updates"]) - int(a["total_updates"])
    cpu = cpu_at_row[idx[-1] + 1] - cpu_at_row[idx[0] + 1]
    wall = float(b["wall_time_s"]) - float(a["wall_time_s"])
    print(f"update_every {update_every:4d} envs {envs:3d}: {steps_done} env steps, {updates} "
          f"updates, {cpu:.1f} CPU s, {wall:.1f} s: {steps_done / cpu:.0f} env steps/CPU s, "
          f"{updates / cpu:.0f} updates/CPU s; wall {steps_done / wall:.0f} env steps/s, "
          f"{updates / wall:.0f} updates/s", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sacnav", required=True)
    parser.add_argument("--config", required=True)
    parser.add_argument("--warmup", type=int, default=2000)
    parser.add_argument("--out", required=True, help="folder for the run folders")
    parser.add_argument("specs", nargs="+", help="UPDATE_EVERY:ENVS:STEPS")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for spec in args.specs:
        update_every, envs, steps = (int(x) for x in spec.split(":"))
        measure(args, update_every, envs, steps)


if __name__ == "__main__":
    main()
