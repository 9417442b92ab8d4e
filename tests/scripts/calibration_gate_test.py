#!/usr/bin/env python3
"""Tests of scripts/calibration_gate.py (issue 21's gate on canonical GP's run folders). Run by
CTest: python3 tests/scripts/calibration_gate_test.py SOURCE_DIR. Synthetic run folders only."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE_DIR = os.path.abspath(
    sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(SOURCE_DIR, "scripts", "calibration_gate.py")
HEADER = "stage,generation,evaluations,simulations,best,mean,median,std,mean_tree_size,rough\n"


def write_run(root, n, bests, status="finished", rough_from=None):
    d = os.path.join(root, "canonical", f"run-{n:02d}")
    os.makedirs(d)
    with open(os.path.join(d, "stats.csv"), "w", encoding="utf-8") as f:
        f.write(HEADER)
        for g, b in enumerate(bests):
            rough = 1 if rough_from is not None and g >= rough_from else 0
            f.write(f"2,{g},{200 * (g + 1)},{200 * (g + 1)},{b},1,1,1,9,{rough}\n")
    with open(os.path.join(d, "summary.json"), "w", encoding="utf-8") as f:
        json.dump({"status": status, "best_fitness": max(bests), "best_generation": 0}, f)


def gate(root, *args):
    r = subprocess.run([sys.executable, SCRIPT, root, "--json", *args], capture_output=True,
                       text=True, timeout=60)
    return r.returncode, (json.loads(r.stdout) if r.returncode == 0 else r.stderr)


class Gate(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def test_the_papers_level_passes(self):
        # Ten runs climbing to 20..56 over 80 generations: best at generation 40 about 2/3 of it.
        for n in range(10):
            top = 20 + 4 * n
            write_run(self.root, n, [top * min(1.0, (g + 1) / 60) for g in range(80)])
        code, out = gate(self.root)
        self.assertEqual(code, 0)
        self.assertEqual(out["verdict"], "pass")
        self.assertEqual([s["verdict"] for s in out["statements"]], ["pass"] * 4)
        self.assertAlmostEqual(out["statements"][0]["bounds"][0], 38.0)

    def test_too_easy_fails_before_every_run_is_in(self):
        # Four runs at 120 by generation 5 fail statement 3 whatever the other six give.
        for n in range(4):
            write_run(self.root, n, [30, 50, 70, 90, 110, 120])
        code, out = gate(self.root)
        self.assertEqual(out["finished"], 4)
        self.assertEqual(out["statements"][2]["verdict"], "fail")
        self.assertEqual(out["verdict"], "fail")
        # A run that ended before generation 40 keeps its last best there.
        self.assertEqual(out["runs"][0]["best_so_far_40"], 120)

    def test_missing_runs_leave_it_open(self):
        write_run(self.root, 0, [10] * 41 + [40] * 39)
        code, out = gate(self.root)
        self.assertEqual(out["verdict"], "open")

    def test_unfinished_runs_do_not_count_and_rough_is_found(self):
        write_run(self.root, 0, [70] * 80, rough_from=6)
        write_run(self.root, 1, [50] * 10, status="running")
        code, out = gate(self.root, "--runs", "2")
        self.assertEqual(out["finished"], 1)
        self.assertEqual(out["runs"][0]["rough_from"], 6)
        self.assertIsNone(out["runs"][1]["best_so_far_40"])

    def test_bad_input_is_exit_2_naming_the_file(self):
        code, err = gate(os.path.join(self.root, "nothing"))
        self.assertEqual(code, 2)
        self.assertIn("not a folder", err)
        write_run(self.root, 0, [1, 2])
        with open(os.path.join(self.root, "canonical", "run-00", "stats.csv"), "a") as f:
            f.write("2,x,1,1,zz,1,1,1,1,0\n")
        code, err = gate(self.root)
        self.assertEqual(code, 2)
        self.assertIn("stats.csv:4", err)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
