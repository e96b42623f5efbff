#!/usr/bin/python3
"""tools/generalization.py seeds and compare on synthetic multi-world eval.json files with known answers:
per-seed values, the mean over seeds and its Student-t interval, a family missing in one file.
Run by CTest with Debian's /usr/bin/python3."""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.normpath(os.path.join(HERE, "..", "..", "tools", "generalization.py"))


def rate(k, n):
    return {"k": k, "n": n, "rate": k / n, "ci_low": 0.0, "ci_high": 1.0}


def summary(success, collision, n=10, spl=0.5):
    return {"all": {"episodes": n, "success": rate(success, n), "collision": rate(collision, n),
                    "timeout": rate(n - success - collision, n),
                    "spl": {"n": n, "mean": spl, "ci_low": 0.0, "ci_high": 1.0}}}


def eval_json(path, families, total):
    j = {"families": [{"name": k, "summary": summary(*v)} for k, v in families.items()],
         "aggregate": {"summary": summary(*total)}}
    with open(path, "w") as f:
        json.dump(j, f)


class Seeds(unittest.TestCase):
    def test_mean_and_t_interval_over_seeds(self):
        with tempfile.TemporaryDirectory() as d:
            files = []
            for seed, (s, c) in enumerate([(6, 1), (8, 1), (7, 2)], start=1):
                p = os.path.join(d, f"s{seed}.json")
                fams = {"cellular": (s, c)} if seed != 3 else {}
                eval_json(p, fams, (s, c, 10, 0.1 * seed))
                files.append(f"{seed}={p}")
            out = subprocess.run([sys.executable, SCRIPT, "seeds"] + files, check=True,
                                 capture_output=True, text=True).stdout
            rows = {tuple(c.strip() for c in line.split("|")[1:3]): line
                    for line in out.splitlines() if line.startswith("| ") and "---" not in line}
            # success 0.6, 0.8, 0.7: mean 0.7, sd 0.1, t(2) = 4.303 -> half 0.248
            line = rows[("all", "success")]
            self.assertIn("| 0.600 | 0.800 | 0.700 |", line)
            half = 4.303 * 0.1 / math.sqrt(3)
            self.assertIn(f"0.700 [{0.7 - half:.3f}, {0.7 + half:.3f}] (n = 3)", line)
            self.assertIn("| 0.100 | 0.200 | 0.300 |", rows[("all", "spl")])
            # cellular is missing in seed 3: shown as '-', the mean over the two others.
            line = rows[("cellular", "success")]
            self.assertIn("| 0.600 | 0.800 | - |", line)
            self.assertIn("(n = 2)", line)


class Compare(unittest.TestCase):
    def test_groups_side_by_side_with_their_own_seeds(self):
        with tempfile.TemporaryDirectory() as d:
            args = []
            # group A: success 6, 8, 7 of 10; group B: 2, 4 of 10 (two seeds), rooms only in B.
            for name, successes in (("A", [6, 8, 7]), ("B", [2, 4])):
                for seed, s in enumerate(successes, start=1):
                    p = os.path.join(d, f"{name}{seed}.json")
                    fams = {"cellular": (s, 1)}
                    if name == "B":
                        fams["rooms"] = (s + 1, 0)
                    eval_json(p, fams, (s, 1, 10, 0.05 * s))
                    args.append(f"{name}:{seed}={p}")
            out = subprocess.run([sys.executable, SCRIPT, "compare"] + args, check=True,
                                 capture_output=True, text=True).stdout
            lines = [line for line in out.splitlines() if line.startswith("| ")]
            self.assertIn("| family | metric | A (3 seeds) | B (2 seeds) |", lines[0])
            rows = {tuple(c.strip() for c in line.split("|")[1:3]): line for line in lines[2:]}
            half_a = 4.303 * 0.1 / math.sqrt(3)
            line = rows[("all", "success")]
            self.assertIn(f"0.700 [{0.7 - half_a:.3f}, {0.7 + half_a:.3f}] (0.600/0.800/0.700)",
                          line)
            # B: 0.2, 0.4 -> mean 0.3, sd 0.1414, t(1) = 12.706: the interval clipped to [0, 1]
            self.assertIn("0.300 [0.000, 1.000] (0.200/0.400)", line)
            # rooms only in B: '-' for A; the "all" rows stay last.
            self.assertIn("| rooms | success | - | 0.400 [", rows[("rooms", "success")])
            self.assertEqual(lines[-4].split("|")[1].strip(), "all")


if __name__ == "__main__":
    unittest.main()
