#!/usr/bin/env python3
"""Tests of scripts/power.py (the power analysis of the runs per arm). Run by CTest:
    python3 tests/scripts/power_test.py SOURCE_DIR
Fast (a few seconds): small replicate counts, the pilot is results/laptop/."""

import importlib.util
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import unittest

SOURCE_DIR = os.path.abspath(
    sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(SOURCE_DIR, "scripts", "power.py")
LAPTOP = os.path.join(SOURCE_DIR, "results", "laptop")

_spec = importlib.util.spec_from_file_location("power", SCRIPT)
power = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(power)


def run_script(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True, timeout=120)


class MannWhitney(unittest.TestCase):
    def test_textbook_example_exact(self):
        # Mann & Whitney's example (SciPy's documentation): U = 17, exact p = 1/9.
        u, p, method, ties = power.mann_whitney([19, 22, 16, 29, 24], [20, 11, 17, 12])
        self.assertEqual(u, 17.0)
        self.assertEqual(method, power.PValueMethod.EXACT)
        self.assertFalse(ties)
        self.assertAlmostEqual(p, 1.0 / 9.0, places=14)

    def test_separated_samples(self):
        self.assertAlmostEqual(power.mann_whitney([1, 2, 3], [4, 5, 6])[1], 2.0 / 20.0, places=14)
        self.assertAlmostEqual(power.mann_whitney([6, 7, 8, 9, 10], [1, 2, 3, 4, 5])[1], 2.0 / 252.0,
                               places=14)

    def test_ties_use_the_tie_corrected_normal_approximation(self):
        # The hand-worked case of tests/report/stats_test.cpp: U_x = 6.5, p = 0.13862587987892772.
        u, p, method, ties = power.mann_whitney([1, 2, 2, 3, 5], [2, 3, 4, 4, 6, 7])
        self.assertEqual(u, 6.5)
        self.assertEqual(method, power.PValueMethod.NORMAL)
        self.assertTrue(ties)
        self.assertAlmostEqual(p, 0.13862587987892772, places=12)

    def test_large_samples_use_the_normal_approximation(self):
        x = [2.0 * i for i in range(51)]
        y = [2.0 * i + 1.0 + (100.5 if i < 10 else 0.0) for i in range(51)]
        u, p, method, _ = power.mann_whitney(x, y)
        self.assertEqual(method, power.PValueMethod.NORMAL)
        z = (abs(u - 51 * 51 / 2) - 0.5) / math.sqrt(51 * 51 * 103 / 12)
        self.assertAlmostEqual(p, math.erfc(z / math.sqrt(2)), places=12)

    def test_u_distribution_against_enumeration(self):
        for m, n in [(1, 1), (2, 3), (4, 4), (3, 6)]:
            counts = power.u_distribution(m, n)
            self.assertEqual(sum(counts), math.comb(m + n, m))
            self.assertEqual(counts, counts[::-1])  # symmetric about m·n/2
            brute = [0] * (m * n + 1)
            for xs in _combinations(m + n, m):  # positions of the x's among the sorted values
                brute[sum(pos - i for i, pos in enumerate(xs))] += 1
            self.assertEqual(counts, brute, (m, n))

    def test_exact_test_never_exceeds_alpha_under_the_null(self):
        for n in (5, 12, 20, 50):
            counts = power.u_distribution(n, n)
            table = power._exact_p_table(n, n)
            size = sum(c for c, p in zip(counts, table) if p <= 0.05) / sum(counts)
            self.assertLessEqual(size, 0.05)
            self.assertGreater(size, 0.03 if n > 5 else 0.0)

    def test_matches_the_reports_p_values_on_the_laptop_pilot(self):
        # snakebot report (report/stats.cpp) wrote mann_whitney.csv from the same summaries.
        for folder in ("n1", "n3"):
            pilot = power.read_pilot([os.path.join(LAPTOP, folder)])
            arms = {arm: v for _, arm, v in pilot.groups}
            with open(os.path.join(LAPTOP, folder, "report", "mann_whitney.csv")) as f:
                header = f.readline().strip().split(",")
                rows = [dict(zip(header, line.strip().split(","))) for line in f if line.strip()]
            self.assertEqual(len(rows), 3)
            for row in rows:
                u, p, method, _ = power.mann_whitney(arms[row["approach_a"]], arms[row["approach_b"]])
                self.assertEqual(u, float(row["u_a"]))
                self.assertEqual(method.value, row["method"])
                self.assertAlmostEqual(p, float(row["p_two_sided"]), places=12)

    def test_prefix_tests_match_the_full_test(self):
        rng = random.Random(7)
        for ints in (False, True):
            for _ in range(20):
                if ints:  # ties: the full tie-corrected test takes over
                    a = [rng.randint(0, 30) for _ in range(55)]
                    b = [rng.randint(5, 35) for _ in range(55)]
                else:
                    a = [rng.gauss(0, 1) for _ in range(55)]
                    b = [rng.gauss(0.4, 1.3) for _ in range(55)]
                ns = [2, 5, 17, 50, 51, 55]
                for n, (u, p) in zip(ns, power.prefix_tests(a, b, ns)):
                    full_u, full_p, _, _ = power.mann_whitney(a[:n], b[:n])
                    self.assertEqual(u, full_u)
                    self.assertAlmostEqual(p, full_p, places=14)


def _combinations(total, k):
    if k == 0:
        yield ()
        return
    for first in range(total - k + 1):
        for rest in _combinations(total - first - 1, k - 1):
            yield (first,) + tuple(first + 1 + r for r in rest)


class Models(unittest.TestCase):
    def test_truncated_normal_has_the_target_moments(self):
        for mean, sd, upper in [(69.3, 46.9, math.inf), (91.2, 19.4, math.inf), (91.2, 19.4, 120.0)]:
            mu, sigma, _ = power.solve_truncated_normal(mean, sd, 0.0, upper)
            got_mean, got_sd, _ = power.truncated_moments(mu, sigma, 0.0, upper)
            self.assertAlmostEqual(got_mean, mean, places=6)
            self.assertAlmostEqual(got_sd, sd, places=6)
        model = power.TruncatedNormal(69.3, 46.9, math.inf)
        self.assertLess(model.mu, 69.3)  # the cut-off left tail moved the normal's centre down
        rng = random.Random(3)
        draws = [model.draw(rng) for _ in range(20000)]
        self.assertGreaterEqual(min(draws), 0.0)
        mean = sum(draws) / len(draws)
        sd = math.sqrt(sum((d - mean) ** 2 for d in draws) / (len(draws) - 1))
        self.assertAlmostEqual(mean, 69.3, delta=1.5)
        self.assertAlmostEqual(sd, 46.9, delta=1.5)

    def test_pilot_shape_has_the_target_moments(self):
        pilot = power.read_pilot([os.path.join(LAPTOP, "n1"), os.path.join(LAPTOP, "n3")])
        res = power.pilot_residuals(pilot)
        self.assertEqual(len(res), 42)
        model = power.PilotShape(res, 91.2, 38.6, math.inf)
        rng = random.Random(4)
        draws = [model.draw(rng) for _ in range(20000)]
        mean = sum(draws) / len(draws)
        sd = math.sqrt(sum((d - mean) ** 2 for d in draws) / (len(draws) - 1))
        self.assertAlmostEqual(mean, 91.2, delta=1.5)
        self.assertAlmostEqual(sd, 38.6, delta=1.5)
        median = sorted(draws)[len(draws) // 2]
        self.assertLess(median, mean - 5)  # the pilot's right skew is kept

    def test_pooled_sd_of_the_laptop_pilot(self):
        pilot = power.read_pilot([os.path.join(LAPTOP, "n1"), os.path.join(LAPTOP, "n3")])
        sd, df = power.pooled_sd([v for _, _, v in pilot.groups])
        self.assertEqual(df, 36)  # 3 arms × (9 + 3)
        self.assertAlmostEqual(sd, 38.6, delta=0.05)


class Power(unittest.TestCase):
    def scenario(self, sd_a, sd_b, mean_a=91.2, mean_b=69.3):
        return power.Scenario("test", "test", power.TruncatedNormal(mean_a, sd_a, math.inf),
                              power.TruncatedNormal(mean_b, sd_b, math.inf),
                              power.Shape.TRUNCATED_NORMAL, sd_a, sd_b)

    def test_power_rises_with_n_and_is_deterministic(self):
        ns = list(range(5, 41))
        powers, p_ab = power.simulate(self.scenario(19.4, 27.2), ns, 600, 1, 0.05)
        self.assertEqual((powers, p_ab), power.simulate(self.scenario(19.4, 27.2), ns, 600, 1, 0.05))
        for lo, hi in [(5, 10), (10, 20), (20, 30), (30, 40)]:
            self.assertLess(powers[ns.index(lo)], powers[ns.index(hi)])
        self.assertLess(powers[0], 0.35)
        self.assertGreater(powers[-1], 0.9)
        self.assertAlmostEqual(p_ab, 0.744, delta=0.01)  # Φ(21.9 / √(19.4² + 27.2²))
        # A larger spread needs more runs.
        wide, _ = power.simulate(self.scenario(38.6, 38.6), ns, 600, 1, 0.05)
        self.assertLess(wide[ns.index(30)], powers[ns.index(30)] - 0.2)

    def test_no_difference_rejects_at_about_alpha(self):
        powers, p_ab = power.simulate(self.scenario(25.0, 25.0, 80.0, 80.0), [20, 60], 3000, 5, 0.05)
        se = math.sqrt(0.05 * 0.95 / 3000)
        for p in powers:
            self.assertLess(abs(p - 0.05), 4 * se)
        self.assertAlmostEqual(p_ab, 0.5, delta=0.01)

    def test_noether_closed_form(self):
        # Normal arms: P(A > B) = Φ(21.9 / √(19.4² + 27.2²)) = 0.7439; (1.95996 + 0.84162)² /
        # (6 · 0.2439²) = 21.99.
        p = power._NORMAL.cdf(21.9 / math.hypot(19.4, 27.2))
        self.assertAlmostEqual(p, 0.7439, places=4)
        self.assertAlmostEqual(power.noether_n(p, 0.05, 0.8), 21.99, delta=0.02)
        self.assertEqual(power.noether_n(0.5, 0.05, 0.8), math.inf)

    def test_sd_confidence_interval(self):
        # χ² quantiles for 36 df: 21.336 and 54.437 → 38.6 · √(36/54.437) and 38.6 · √(36/21.336).
        low, high = power.sd_confidence(38.6, 36)
        self.assertAlmostEqual(low, 38.6 * math.sqrt(36 / 54.437), delta=0.05)
        self.assertAlmostEqual(high, 38.6 * math.sqrt(36 / 21.336), delta=0.05)


class CommandLine(unittest.TestCase):
    def test_paper_spread_gives_a_plausible_n(self):
        r = run_script("--replicates", "600", "--n-max", "40")
        self.assertEqual(r.returncode, 0, r.stderr)
        line = next(x for x in r.stdout.splitlines() if x.startswith("  (a) paper sds: Monte Carlo"))
        n = int(line.split("Monte Carlo n = ")[1].split()[0])
        self.assertTrue(17 <= n <= 27, line)  # Noether: 22
        self.assertIn("22 with the normal P(A > B)", r.stdout)
        self.assertIn("600 replicates per n", r.stdout)
        self.assertEqual(r.stdout, run_script("--replicates", "600", "--n-max", "40").stdout)

    def test_laptop_pilot(self):
        r = run_script(os.path.join(LAPTOP, "n1"), os.path.join(LAPTOP, "n3"), "--replicates", "200",
                       "--n-min", "20", "--n-max", "30")
        self.assertEqual(r.returncode, 0, r.stderr)
        for text in ("pooled within (folder, arm) sd: 38.6 (36 degrees of freedom)",
                     "(b) pilot pooled sd", "(c) pilot per-arm sds", "(d) pilot pooled sd, pilot shape"):
            self.assertIn(text, r.stdout)
        table = [x.split() for x in r.stdout.splitlines() if x[:5].strip().isdigit()]
        self.assertEqual([int(row[0]) for row in table], list(range(20, 31)))
        self.assertTrue(all(len(row) == 5 for row in table))

    def assert_bad(self, args, *needles):
        r = run_script(*args)
        self.assertEqual(r.returncode, 2, (args, r.stdout, r.stderr))
        for needle in needles:
            self.assertIn(needle, r.stderr)

    def test_bad_numbers_exit_2(self):
        self.assert_bad(["--means", "abc,1"], "argument --means", "not two numbers")
        self.assert_bad(["--means", "91.2"], "--means", "expected two numbers")
        self.assert_bad(["--sds=-1,20"], "--sds", "out of range")
        self.assert_bad(["--sds", "nan,20"], "--sds")
        self.assert_bad(["--alpha", "2"], "--alpha", "outside")
        self.assert_bad(["--replicates", "ten"], "--replicates", "not an integer")
        self.assert_bad(["--n-min", "30", "--n-max", "10"], "--n-max 10 is below --n-min 30")
        self.assert_bad(["--arms", "gt,gt-literal"], "--means is needed", "gt-literal")
        self.assert_bad(["--sds", "80,80"], "scenario given sds", "sd is too large")

    def test_bad_folders_exit_2(self):
        with tempfile.TemporaryDirectory() as tmp:
            missing = os.path.join(tmp, "missing")
            self.assert_bad([missing], missing, "no such experiment folder")
            empty = os.path.join(tmp, "empty")
            os.makedirs(os.path.join(empty, "gt"))
            self.assert_bad([empty], "no run folders")

            running = os.path.join(tmp, "running")
            for arm in ("gt", "seeding"):
                run = os.path.join(running, arm, "run-00")
                os.makedirs(run)
                with open(os.path.join(run, "summary.json"), "w") as f:
                    json.dump({"status": "stopped", "best_fitness": 50.0}, f)
            self.assert_bad([running], "none of its 2 runs has finished")

            broken = os.path.join(tmp, "broken")
            for arm, text in (("gt", '{"status": "finished",\n "best_fitness": }'),
                              ("seeding", '{"status": "finished", "best_fitness": 40}')):
                run = os.path.join(broken, arm, "run-00")
                os.makedirs(run)
                with open(os.path.join(run, "summary.json"), "w") as f:
                    f.write(text)
            self.assert_bad([broken], os.path.join(broken, "gt", "run-00", "summary.json") + ":2:",
                            "not valid JSON")

            nofit = os.path.join(tmp, "nofit")
            run = os.path.join(nofit, "gt", "run-00")
            os.makedirs(run)
            with open(os.path.join(run, "summary.json"), "w") as f:
                json.dump({"status": "finished"}, f)
            self.assert_bad([nofit], "key best_fitness is None")

            # One finished run per arm: no spread to measure.
            single = os.path.join(tmp, "single")
            for arm in ("gt", "seeding"):
                run = os.path.join(single, arm, "run-00")
                os.makedirs(run)
                with open(os.path.join(run, "summary.json"), "w") as f:
                    json.dump({"status": "finished", "best_fitness": 50.0}, f)
            self.assert_bad([single], "no arm with >= 2 finished runs")

    def test_pilot_without_the_compared_arm_exits_2(self):
        self.assert_bad([os.path.join(LAPTOP, "n1"), "--arms", "gt,literal", "--means", "90,70"],
                        "arm 'literal'", "arms found: canonical, gt, seeding")

    def test_a_pilot_of_other_arms_gives_its_pooled_spread(self):
        # The calibration's way: canonical runs alone give the spread for gt against seeding.
        r = run_script(os.path.join(LAPTOP, "n1"), "--arms", "literal,other", "--means", "90,70",
                       "--replicates", "200", "--n-min", "5", "--n-max", "6")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("no per-arm scenario: the pilot has neither 'literal' nor 'other'", r.stdout)
        self.assertIn("(a) pilot pooled sd ", r.stdout)
        self.assertNotIn("per-arm sds", r.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=1)
