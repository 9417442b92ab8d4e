#!/usr/bin/env python3
"""Tests of scripts/seed_gain.py (what the corridor stage added to the seeds, split by how far it
ran). Run by CTest: python3 tests/scripts/seed_gain_test.py SOURCE_DIR. Synthetic report folders
only."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE_DIR = os.path.abspath(
    sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(SOURCE_DIR, "scripts", "seed_gain.py")
RUNS_HEADER = ("approach,run,status,included,best_fitness,success_generation,stage,generation,"
               "evaluations,simulations,wall_seconds,problem\n")


def write_report(root, runs, trials):
    """runs: (approach, run, status, stage, generation); trials: (approach, run, [fitness])."""
    with open(os.path.join(root, "runs.csv"), "w", encoding="utf-8") as f:
        f.write(RUNS_HEADER)
        for approach, run, status, stage, generation in runs:
            f.write(f"{approach},{run:02d},{status},1,120,,{stage},{generation},200,200,9,\n")
    with open(os.path.join(root, "robustness_trials.csv"), "w", encoding="utf-8") as f:
        f.write("approach,run,trial,arrangement,fitness\n")
        for approach, run, values in trials:
            for t, v in enumerate(values):
                f.write(f"{approach},{run:02d},{t},as evolved,{v}\n")


def seed_gain(root, *args):
    r = subprocess.run([sys.executable, SCRIPT, root, "--json", *args], capture_output=True,
                       text=True, timeout=60)
    return r.returncode, (json.loads(r.stdout) if r.returncode == 0 else r.stderr)


class SeedGain(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def three_pairs(self):
        # Run 0 of both arms ended in corridor generation 0; runs 1 and 2 bred on.
        runs = [("seeding", 0, "finished", 2, 0), ("seeding", 1, "finished", 2, 17),
                ("seeding", 2, "finished", 2, 39), ("gt", 0, "finished", 2, 0),
                ("gt", 1, "finished", 2, 0), ("gt", 2, "finished", 2, 25),
                ("stage1", 0, "finished", 1, 39), ("stage1", 1, "finished", 1, 24),
                ("stage1", 2, "finished", 1, 39)]
        trials = [("seeding", 0, [30, 34]), ("seeding", 1, [20, 30]), ("seeding", 2, [40, 50]),
                  ("gt", 0, [31, 31]), ("gt", 1, [10, 14]), ("gt", 2, [36, 44]),
                  ("stage1", 0, [30, 30]), ("stage1", 1, [10, 10]), ("stage1", 2, [20, 20])]
        write_report(self.root, runs, trials)

    def test_splits_the_runs_by_where_the_corridor_stage_ended(self):
        self.three_pairs()
        code, out = seed_gain(self.root)
        self.assertEqual(code, 0, out)
        s = out["arms"]["seeding"]
        self.assertEqual(s["all"]["runs"], 3)
        self.assertAlmostEqual(s["all"]["robust"], (32 + 25 + 45) / 3)
        self.assertAlmostEqual(s["all"]["seeds"], 20.0)
        self.assertEqual(s["ended_in_generation_0"]["runs"], 1)
        self.assertAlmostEqual(s["ended_in_generation_0"]["gain"], 2.0)
        self.assertEqual(s["bred"]["runs"], 2)
        self.assertAlmostEqual(s["bred"]["robust"], 35.0)
        self.assertAlmostEqual(s["bred"]["seeds"], 15.0)
        self.assertEqual(s["above_seed"], 3)
        g = out["arms"]["gt"]
        self.assertEqual(g["ended_in_generation_0"]["runs"], 2)
        self.assertAlmostEqual(g["ended_in_generation_0"]["robust"], (31 + 12) / 2)
        self.assertAlmostEqual(g["ended_in_generation_0"]["seeds"], 20.0)
        self.assertAlmostEqual(g["bred"]["gain"], 20.0)
        self.assertEqual(g["above_seed"], 3)

    def test_correlates_every_two_of_the_arms_and_the_seeds(self):
        self.three_pairs()
        code, out = seed_gain(self.root)
        self.assertEqual(code, 0, out)
        pairs = {(c["a"], c["b"]): c for c in out["correlations"]}
        self.assertEqual(set(pairs), {("seeding", "gt"), ("seeding", "stage1"), ("gt", "stage1")})
        # gt (31, 12, 40) against the seeds (30, 10, 20), computed by hand.
        x, y = [31, 12, 40], [30, 10, 20]
        mx, my = sum(x) / 3, sum(y) / 3
        r = sum((a - mx) * (b - my) for a, b in zip(x, y)) / (
            sum((a - mx) ** 2 for a in x) * sum((b - my) ** 2 for b in y)) ** 0.5
        self.assertAlmostEqual(pairs[("gt", "stage1")]["r"], r)
        self.assertEqual(pairs[("gt", "stage1")]["runs"], 3)

    def test_leaves_out_unfinished_runs(self):
        write_report(self.root,
                     [("gt", 0, "finished", 2, 3), ("gt", 1, "running", 2, 0),
                      ("stage1", 0, "finished", 1, 39), ("stage1", 1, "finished", 1, 39)],
                     [("gt", 0, [20]), ("gt", 1, [90]), ("stage1", 0, [10]), ("stage1", 1, [5])])
        code, out = seed_gain(self.root, "--arms", "gt")
        self.assertEqual(code, 0, out)
        self.assertEqual(out["arms"]["gt"]["all"]["runs"], 1)
        self.assertAlmostEqual(out["arms"]["gt"]["all"]["gain"], 10.0)
        self.assertIsNone(out["correlations"][0]["r"])  # one common run: no correlation

    def test_bad_input_is_named_and_exits_2(self):
        code, err = seed_gain(self.root)
        self.assertEqual(code, 2)
        self.assertIn("robustness_trials.csv", err)
        self.three_pairs()
        code, err = seed_gain(self.root, "--arms", "canonical")
        self.assertEqual(code, 2)
        self.assertIn("arm 'canonical' has no finished run", err)
        code, err = seed_gain(self.root, "--arms", "gt,gt")
        self.assertEqual(code, 2)
        self.assertIn("distinct arm names", err)
        code, err = seed_gain(self.root, "--seeds", "canonical")
        self.assertEqual(code, 2)
        self.assertIn("no 'canonical' trials for run 0", err)
        with open(os.path.join(self.root, "robustness_trials.csv"), "a", encoding="utf-8") as f:
            f.write("gt,02,2,as evolved,fast\n")
        code, err = seed_gain(self.root)
        self.assertEqual(code, 2)
        self.assertIn("robustness_trials.csv:20:", err)
        self.three_pairs()
        with open(os.path.join(self.root, "runs.csv"), "w", encoding="utf-8") as f:
            f.write("approach,run,status\ngt,00,finished\n")
        code, err = seed_gain(self.root)
        self.assertEqual(code, 2)
        self.assertIn("runs.csv:1: no column stage, generation", err)

    def test_prints_a_table(self):
        self.three_pairs()
        r = subprocess.run([sys.executable, SCRIPT, self.root], capture_output=True, text=True,
                           timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("gt         ended in generation 0      2    21.5   20.0    1.5", r.stdout)
        self.assertIn("seeding    runs above their seed: 3 of 3", r.stdout)
        self.assertIn("Pearson r of the robust values, seeding against gt (3 runs):", r.stdout)


if __name__ == "__main__":
    unittest.main()
