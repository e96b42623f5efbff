#!/usr/bin/python3
"""tools/report.py on a small synthetic results tree with known answers: the statistics helpers,
then the whole report (means with Student-t intervals, episodes to the 80 % threshold, fixed-start
metrics, the comparison ("verdict") table, scene order from scenarios/paper/SCENES, and runs of an
algorithm outside the paper's three). Run by CTest with Debian's /usr/bin/python3."""
import importlib.util
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, "..", ".."))
SCRIPT = os.path.join(SOURCE, "tools", "report.py")

spec = importlib.util.spec_from_file_location("report", SCRIPT)
report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(report)


def write_run(root, algo, scene, seed, returns, successes, fixed_steps=None):
    d = os.path.join(root, algo, scene, f"seed-{seed}")
    os.makedirs(os.path.join(d, "evaluation"))
    with open(os.path.join(d, "episodes.csv"), "w") as f:
        f.write("episode,steps,return,outcome,success,wall_time_s\n")
        for i, (r, s) in enumerate(zip(returns, successes)):
            f.write(f"{i + 1},100,{r},{'goal' if s else 'timeout'},{s},{2.0 * (i + 1)}\n")
    metrics = {"outcome": "goal" if fixed_steps else "timeout", "steps": fixed_steps or 500,
               "path_length": 2.0, "duration": (fixed_steps or 500) / 10.0, "mean_abs_delta_omega": 0.01,
               "min_clearance": 0.5, "path_length_ratio": 1.1, "barn_score": 0.4}
    ev = {"episodes": [{"set": "fixed", "metrics": metrics}],
          "summary": {"sampled": {"episodes": 0}}}
    with open(os.path.join(d, "evaluation", "eval.json"), "w") as f:
        json.dump(ev, f)
    with open(os.path.join(d, "eval.json"), "w") as f:
        json.dump(ev, f)


class Helpers(unittest.TestCase):
    def test_mean_ci_uses_the_student_t_quantile(self):
        m, lo, hi, n = report.mean_ci([10.0, 20.0, 30.0])
        half = 4.303 * 10.0 / math.sqrt(3.0)  # t(0.975, 2 dof), sample std 10
        self.assertEqual(n, 3)
        self.assertAlmostEqual(m, 20.0)
        self.assertAlmostEqual(lo, 20.0 - half)
        self.assertAlmostEqual(hi, 20.0 + half)
        self.assertEqual(report.mean_ci([5.0])[:1], (5.0,))
        self.assertTrue(math.isnan(report.mean_ci([5.0])[1]))
        self.assertEqual(report.mean_ci([float("nan"), None])[3], 0)
        self.assertEqual(report.t_quantile(2), 12.706)
        self.assertEqual(report.t_quantile(1000), 1.96)

    def test_episodes_to_threshold_is_the_first_window_at_the_rate(self):
        import numpy as np
        # Successes from episode 5 on: the 10-episode window first holds 8 successes at episode 12.
        success = np.array([0] * 4 + [1] * 20, dtype=float)
        self.assertEqual(report.episodes_to_threshold(success, 10, 0.8), 12)
        self.assertEqual(report.episodes_to_threshold(success, 10, 1.0), 14)
        self.assertIsNone(report.episodes_to_threshold(np.zeros(30), 10, 0.8))
        self.assertIsNone(report.episodes_to_threshold(np.ones(5), 10, 0.8))  # shorter than the window

    def test_probability_of_improvement_counts_ties_half(self):
        self.assertEqual(report.prob_improvement([3, 4], [1, 2]), 1.0)
        self.assertEqual(report.prob_improvement([1], [1]), 0.5)
        self.assertEqual(report.prob_improvement([1, 3], [2]), 0.5)
        self.assertEqual(report.prob_improvement([100], [90], higher_is_better=False), 0.0)

    def test_bootstrap_of_constant_groups_is_exact(self):
        import numpy as np
        d, lo, hi = report.bootstrap_diff([5.0, 5.0, 5.0], [2.0, 2.0], np.random.default_rng(1))
        self.assertEqual((d, lo, hi), (3.0, 3.0, 3.0))
        d, lo, hi = report.bootstrap_diff([5.0], [2.0, 2.0], np.random.default_rng(1))
        self.assertEqual(d, 3.0)
        self.assertTrue(math.isnan(lo))

    def test_scene_order_is_the_registry(self):
        self.assertEqual(report.scene_order(),
                         ["obstacle_free", "discrete", "one_shape", "u_shape", "mixed_1", "mixed_2", "lab"])
        self.assertEqual(report.algorithm_order(["td3", "sac", "ep-per-sac", "per-td3"]),
                         ["ep-per-sac", "sac", "per-td3", "td3"])


class WholeReport(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="sacnav_report_test_")
        root = os.path.join(self.tmp, "exp")
        # SAC: final returns 10, 20, 30; converges at episodes 12 and 16, one seed never.
        for seed, (ret, start, steps) in enumerate([(10, 4, 100), (20, 8, 110), (30, None, None)], 1):
            success = [0] * 30 if start is None else [0] * start + [1] * (30 - start)
            write_run(root, "sac", "obstacle_free", seed, [ret] * 30, success, steps)
        # EP-PER-SAC: final returns 40, 50, 60, converged at episode 10 (from the start), paths of
        # 90, 94, 98 steps.
        for seed, (ret, steps) in enumerate([(40, 90), (50, 94), (60, 98)], 1):
            write_run(root, "ep-per-sac", "obstacle_free", seed, [ret] * 30, [1] * 30, steps)
        # TD3 on u_shape, one seed: an algorithm outside the paper's three is reported too.
        write_run(root, "td3", "u_shape", 1, [-5] * 30, [0] * 30)
        os.makedirs(os.path.join(root, "logs"))  # the runner's folders are not algorithms
        self.root = root
        self.out = os.path.join(self.tmp, "report")
        r = subprocess.run([sys.executable, SCRIPT, root, "-o", self.out], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(self.out, "tables.md")) as f:
            self.tables = f.read()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def row(self, scene, name):
        section = self.tables.split(f"## {scene}\n", 1)[1].split("\n## ", 1)[0]
        for line in section.splitlines():
            if line.startswith(f"| {name} |"):
                return [c.strip() for c in line.strip("|").split("|")]
        self.fail(f"no row {name} in {scene}:\n{self.tables}")

    def test_scenes_follow_the_registry_and_every_algorithm_is_reported(self):
        self.assertLess(self.tables.index("## obstacle_free"), self.tables.index("## u_shape"))
        self.assertEqual(self.row("u_shape", "TD3")[1], "1")
        self.assertNotIn("LOGS", self.tables)

    def test_means_intervals_and_episodes_to_threshold(self):
        half = 4.303 * 10.0 / math.sqrt(3.0)
        sac = self.row("obstacle_free", "SAC")
        self.assertEqual(sac[1], "3")
        self.assertEqual(sac[2], f"20.0 [{20 - half:.1f}, {20 + half:.1f}]")
        # Episodes 12 and 16 (window 10, 80 %): mean 14, t(1 dof) 12.706, sample std 2*sqrt(2).
        conv_half = 12.706 * 2.0 * math.sqrt(2.0) / math.sqrt(2.0)
        self.assertEqual(sac[3], f"14 [{14 - conv_half:.0f}, {14 + conv_half:.0f}], 2/3 reached")
        self.assertEqual(sac[4], f"{2.0 * 14:.1f} [{2.0 * (14 - conv_half):.1f}, {2.0 * (14 + conv_half):.1f}]")
        self.assertEqual(sac[5], "2/3")  # fixed-start success
        self.assertEqual(sac[6], f"105.0 [{105 - 12.706 * 5 * math.sqrt(2) / math.sqrt(2):.1f}, "
                                 f"{105 + 12.706 * 5 * math.sqrt(2) / math.sqrt(2):.1f}]")
        self.assertEqual(sac[7], "95")  # the paper's SAC steps on obstacle_free
        ep = self.row("obstacle_free", "EP-PER-SAC")
        self.assertEqual(ep[2], f"50.0 [{50 - half:.1f}, {50 + half:.1f}]")
        self.assertEqual(ep[3], "10 [10, 10]")  # every seed at the first full window
        self.assertEqual(ep[5], "3/3")
        self.assertEqual(ep[6], f"94.0 [{94 - 4.303 * 4 / math.sqrt(3):.1f}, {94 + 4.303 * 4 / math.sqrt(3):.1f}]")
        self.assertEqual(ep[7], "90")

    def test_comparison_table(self):
        lines = [l for l in self.tables.splitlines() if l.startswith("| obstacle_free | EP-PER-SAC | SAC |")]
        self.assertEqual(len(lines), 2, self.tables)
        final = [c.strip() for c in lines[0].strip("|").split("|")]
        self.assertEqual(final[3], "final return")
        d, interval = final[4].split(" ", 1)
        self.assertEqual(d, "30.0")
        lo, hi = (float(x) for x in interval.strip("[]").split(", "))
        self.assertTrue(10.0 <= lo <= 30.0 <= hi <= 50.0, final[4])  # resampled means stay in range
        self.assertEqual(final[5], "1.00")  # every EP-PER-SAC seed beats every SAC seed
        steps = [c.strip() for c in lines[1].strip("|").split("|")]
        self.assertEqual(steps[3], "path steps")
        self.assertTrue(steps[4].startswith("-11.0 "), steps[4])  # 94 - 105
        self.assertEqual(steps[5], "1.00")  # fewer steps is better: 90, 94, 98 all below 100, 110


if __name__ == "__main__":
    unittest.main()
