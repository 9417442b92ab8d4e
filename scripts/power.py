#!/usr/bin/env python3
"""Runs per arm for a two-sided Mann–Whitney U test to detect a difference of best-of-run fitness.

    scripts/power.py [DIR ...] [--arms A,B] [--means MA,MB] [--sds SA,SB] [--alpha 0.05]
                     [--power 0.8] [--n-min 5] [--n-max 60] [--replicates 10000] [--seed 1]
                     [--upper X]

DIR: experiment folders (DIR/<arm>/run-NN/summary.json, as `snakebot experiment` writes them);
the best_fitness of their finished runs is the pilot, used for its spread only. Without DIR only
the given (default: the paper's Table 2) spread is analysed.

For each spread scenario (the paper's sds; the pilot's pooled sd; the pilot's per-arm sds; the
pilot's own shape), it estimates by Monte Carlo the power of the test the report runs (exact p
without ties up to 50 runs per arm, else the tie-corrected normal approximation with continuity
correction, as report/stats.cpp) for n = n-min .. n-max runs per arm, prints the table, the
smallest n with power >= the target, and Noether's (1987) closed-form n as a cross-check.
Paired arms (experiment.shared_stage1) are tested with Wilcoxon signed-rank, for which this
Mann–Whitney power is a conservative stand-in when runs i of the two arms are positively
correlated (they share stage 1).
Python 3 standard library only. Exit 2 on bad input.
"""

import argparse
import bisect
import enum
import json
import math
import os
import random
import statistics
import sys

# The paper's Table 2 (38 runs per approach): average and standard deviation of best-of-run fitness.
PAPER_TABLE2 = {"canonical": (43.0, 23.5), "seeding": (69.3, 27.2), "gt": (91.2, 19.4)}

# Fitness = 120 × max(0, progress) / way is never negative. There is no upper bound: a run stops
# after the generation whose best passes 120, and that best can overshoot it (the laptop pilot has
# 125.0, 133.7, 145.5 and 195.7), so by default the model is truncated at 0 only (--upper adds one).
FITNESS_LOWER = 0.0

# The report's exact Mann–Whitney limit (report/stats.hpp kMannWhitneyExactLimit).
EXACT_LIMIT = 50


class InputError(Exception):
    """Bad input: the message says what, where and how to fix it; the script exits 2."""


class PValueMethod(enum.Enum):
    EXACT = "exact"  # exact null distribution of U (no ties, both samples <= EXACT_LIMIT)
    NORMAL = "normal"  # normal approximation, tie-corrected variance, continuity correction 0.5


class Shape(enum.Enum):
    """The distribution best-of-run fitness is drawn from, given an arm's mean and sd.

    The truncated normal is the main assumption: the paper's Table 2 has medians within 2.3 of
    the means for seeding and GT (67 / 69.3, 91 / 91.2), a symmetric shape, and fitness is never
    below 0, so the normal is cut there, with its mu and sigma solved so that the cut distribution
    keeps the arm's mean and sd. The pilot's own shape is right-skewed (most laptop runs 25–50, a
    few 125–196: a scale at which most runs never find a gait); it is a sensitivity case, since a
    rank test gains power on such tails and the mid-scale shape is not known yet."""
    # A normal truncated to [0, upper] whose mean and sd (after truncation) are the target's.
    TRUNCATED_NORMAL = "truncated normal"
    # The pilot's pooled standardised residuals, resampled with a Gaussian jitter (a smoothed
    # bootstrap: real fitness values do not tie, plain resampling would tie them), then scaled
    # and shifted to the target mean and sd.
    PILOT_EMPIRICAL = "pilot shape (smoothed bootstrap)"


_NORMAL = statistics.NormalDist()


def normal_upper_tail(z):
    """Q(z) = P(Z > z) for a standard normal Z."""
    return 0.5 * math.erfc(z / math.sqrt(2.0))


# ---------------------------------------------------------------------------------------------
# Mann–Whitney U, as report/stats.cpp computes it.

_U_TABLES = {}


def u_distribution(m, n):
    """Exact counts of the C(m+n, m) arrangements of m x's and n y's by U = 0 .. m·n (ints).

    They are the coefficients of the Gaussian binomial [m+n choose m]_q, built as the product over
    i = 1..m of (1 − q^(n+i)) / (1 − q^i); every partial product is a polynomial, so the division
    is exact (integer arithmetic throughout)."""
    poly = [1]
    for i in range(1, m + 1):
        grown = poly + [0] * (n + i)
        for k in range(len(grown) - 1, n + i - 1, -1):  # × (1 − q^(n+i))
            grown[k] -= grown[k - n - i]
        for k in range(i, len(grown)):  # ÷ (1 − q^i)
            grown[k] += grown[k - i]
        poly = grown[: i * n + 1]
    return poly


def _exact_p_table(m, n):
    """Two-sided exact p for every U = 0 .. m·n: twice the smaller tail, capped at 1."""
    key = (m, n)
    if key not in _U_TABLES:
        counts = u_distribution(m, n)
        total = sum(counts)
        lower, running = [], 0
        for c in counts:
            running += c
            lower.append(running)
        table = []
        for u in range(len(counts)):
            upper = total - (lower[u - 1] if u > 0 else 0)
            table.append(min(1.0, 2 * min(lower[u], upper) / total))
        _U_TABLES[key] = table
    return _U_TABLES[key]


def mann_whitney(x, y):
    """Two-sided Mann–Whitney U test of x against y: (u_x, p, method, ties).

    u_x counts the pairs (a, b) with a > b, ties 1/2. Exact p without ties when both samples have
    at most EXACT_LIMIT values, else the normal approximation with variance
    m·n/12 · ((N + 1) − Σ(t³ − t) / (N (N − 1))) and continuity correction 0.5."""
    m, n = len(x), len(y)
    if m == 0 or n == 0:
        raise ValueError("mann_whitney: both samples need at least one value")
    pooled = sorted([(v, 0) for v in x] + [(v, 1) for v in y])
    total = m + n
    rank_sum_x = 0.0
    tie_term = 0.0
    i = 0
    while i < total:
        j = i
        while j < total and pooled[j][0] == pooled[i][0]:
            j += 1
        mid_rank = 0.5 * (i + 1 + j)
        rank_sum_x += mid_rank * sum(1 for k in range(i, j) if pooled[k][1] == 0)
        t = j - i
        tie_term += t * t * t - t
        i = j
    u_x = rank_sum_x - 0.5 * m * (m + 1)
    ties = tie_term > 0
    if not ties and m <= EXACT_LIMIT and n <= EXACT_LIMIT:
        return u_x, _exact_p_table(m, n)[int(round(u_x))], PValueMethod.EXACT, ties
    variance = m * n / 12.0 * ((total + 1) - tie_term / (total * (total - 1.0)))
    if variance <= 0.0:
        return u_x, 1.0, PValueMethod.NORMAL, ties  # every value equal: nothing to tell apart
    z = max(0.0, abs(u_x - 0.5 * m * n) - 0.5) / math.sqrt(variance)
    return u_x, min(1.0, 2.0 * normal_upper_tail(z)), PValueMethod.NORMAL, ties


# ---------------------------------------------------------------------------------------------
# Sampling models.


def truncated_moments(mu, sigma, lower, upper):
    """Mean, sd and kept mass of N(mu, sigma²) truncated to [lower, upper] (upper may be inf)."""
    alpha = (lower - mu) / sigma
    beta = (upper - mu) / sigma
    mass = _NORMAL.cdf(beta) - _NORMAL.cdf(alpha) if math.isfinite(beta) else normal_upper_tail(alpha)
    pdf_a = _NORMAL.pdf(alpha)
    pdf_b = _NORMAL.pdf(beta) if math.isfinite(beta) else 0.0
    b_pdf_b = beta * pdf_b if math.isfinite(beta) else 0.0
    if mass <= 0.0:
        return float("nan"), float("nan"), 0.0
    shift = (pdf_a - pdf_b) / mass
    variance = sigma * sigma * (1.0 + (alpha * pdf_a - b_pdf_b) / mass - shift * shift)
    return mu + sigma * shift, math.sqrt(max(variance, 0.0)), mass


def solve_truncated_normal(mean, sd, lower, upper):
    """(mu, sigma, kept mass) of the normal whose truncation to [lower, upper] has this mean and sd.

    Fixed-point iteration: move mu by the mean's error and scale sigma by the sd's ratio."""
    if not lower < mean < upper:
        raise InputError(f"mean {mean:g} is not inside the fitness range [{lower:g}, {upper:g}]")
    mu, sigma = mean, sd
    for _ in range(10000):
        got_mean, got_sd, mass = truncated_moments(mu, sigma, lower, upper)
        if mass < 1e-3 or not math.isfinite(got_mean) or got_sd <= 0.0:
            break
        if abs(got_mean - mean) < 1e-9 * sd and abs(got_sd - sd) < 1e-9 * sd:
            return mu, sigma, mass
        mu += mean - got_mean
        sigma *= sd / got_sd
    raise InputError(
        f"no normal truncated to [{lower:g}, {upper:g}] has mean {mean:g} and sd {sd:g}: the sd is "
        "too large for a fitness in that range with that mean (bounded below by 0 alone, the sd "
        "must be well below the mean); give a smaller sd, or a larger mean or --upper")


class TruncatedNormal:
    def __init__(self, mean, sd, upper):
        self.mu, self.sigma, self.mass = solve_truncated_normal(mean, sd, FITNESS_LOWER, upper)
        self.upper = upper

    def draw(self, rng):
        while True:  # rejection: the kept mass is >= 1e-3 (solve_truncated_normal checks)
            v = rng.gauss(self.mu, self.sigma)
            if FITNESS_LOWER <= v <= self.upper:
                return v


class PilotShape:
    """mean + sd · e*, e* = (e_J + h·Z) / √(1 + h²): e_J a pooled standardised pilot residual (mean
    0, sd 1 over the set), Z standard normal, h Silverman's bandwidth; e* has mean 0 and sd 1.
    Values outside [0, upper] are redrawn (rare: the laptop residuals reach only −1.3 sd)."""

    def __init__(self, residuals, mean, sd, upper):
        self.residuals, self.mean, self.sd, self.upper = residuals, mean, sd, upper
        k = len(residuals)
        q = statistics.quantiles(residuals, n=4, method="inclusive")
        self.h = 0.9 * min(1.0, (q[2] - q[0]) / 1.34) * k ** -0.2
        self.scale = 1.0 / math.sqrt(1.0 + self.h * self.h)

    def draw(self, rng):
        for _ in range(100000):
            e = (self.residuals[rng.randrange(len(self.residuals))] + self.h * rng.gauss(0.0, 1.0))
            v = self.mean + self.sd * e * self.scale
            if FITNESS_LOWER <= v <= self.upper:
                return v
        raise InputError(f"the pilot's shape scaled to mean {self.mean:g}, sd {self.sd:g} lies "
                         "almost entirely outside the fitness range: give a smaller sd")


# ---------------------------------------------------------------------------------------------
# The pilot.


class Pilot:
    """Finished runs' best_fitness per (folder, arm), and the notes about what was left out."""

    def __init__(self):
        self.groups = []  # (folder, arm, [best_fitness ...]) in folder, arm order
        self.notes = []

    def arm_values(self, arm):
        return [(folder, values) for folder, a, values in self.groups if a == arm]


def read_pilot(folders):
    """Reads DIR/<arm>/run-*/summary.json of each folder. Unfinished runs are left out (noted);
    a finished run whose summary is unreadable or lacks a finite best_fitness is an error."""
    pilot = Pilot()
    for folder in folders:
        if not os.path.isdir(folder):
            raise InputError(f"{folder}: no such experiment folder (expected DIR/<arm>/run-NN/)")
        found_runs = 0
        finished_here = 0
        for arm in sorted(os.listdir(folder)):
            arm_dir = os.path.join(folder, arm)
            if not os.path.isdir(arm_dir):
                continue
            runs = sorted(r for r in os.listdir(arm_dir)
                          if r.startswith("run-") and os.path.isdir(os.path.join(arm_dir, r)))
            values = []
            for run in runs:
                found_runs += 1
                path = os.path.join(arm_dir, run, "summary.json")
                if not os.path.isfile(path):
                    pilot.notes.append(f"{os.path.join(arm_dir, run)}: no summary.json, left out")
                    continue
                try:
                    with open(path, encoding="utf-8") as f:
                        summary = json.load(f)
                except json.JSONDecodeError as e:
                    raise InputError(f"{path}:{e.lineno}: not valid JSON ({e.msg}); "
                                     "repair or remove the run folder") from None
                except (OSError, UnicodeDecodeError) as e:
                    raise InputError(f"{path}: cannot be read ({e})") from None
                status = summary.get("status") if isinstance(summary, dict) else None
                if status != "finished":
                    pilot.notes.append(f"{path}: status {status!r}, not finished: left out")
                    continue
                best = summary.get("best_fitness")
                if isinstance(best, bool) or not isinstance(best, (int, float)) \
                        or not math.isfinite(best) or best < 0:
                    raise InputError(f"{path}: key best_fitness is {best!r}, not a finite "
                                     "fitness >= 0; repair or remove the run folder")
                values.append(float(best))
            if values:
                pilot.groups.append((folder, arm, values))
                finished_here += len(values)
        if found_runs == 0:
            raise InputError(f"{folder}: no run folders (expected {folder}/<arm>/run-NN/summary.json)")
        if finished_here == 0:
            raise InputError(f"{folder}: none of its {found_runs} runs has finished "
                             "(summary.json status \"finished\"); nothing to measure the spread on")
    return pilot


def pooled_sd(groups):
    """Within-group pooled sd: √(Σ (n_g − 1) s_g² / Σ (n_g − 1)), and its degrees of freedom."""
    ss = sum(statistics.variance(v) * (len(v) - 1) for v in groups if len(v) >= 2)
    df = sum(len(v) - 1 for v in groups if len(v) >= 2)
    return (math.sqrt(ss / df) if df > 0 else float("nan")), df


def sd_confidence(sd, df, level=0.95):
    """Confidence interval of a normal sample's sd with df degrees of freedom: sd·√(df / χ²), χ²
    quantiles by Wilson–Hilferty, χ²_p ≈ df (1 − 2/(9 df) + z_p √(2/(9 df)))³."""
    def chi2(p):
        c = 2.0 / (9.0 * df)
        return df * (1.0 - c + _NORMAL.inv_cdf(p) * math.sqrt(c)) ** 3
    tail = (1.0 - level) / 2.0
    return sd * math.sqrt(df / chi2(1.0 - tail)), sd * math.sqrt(df / chi2(tail))


def pilot_residuals(pilot):
    """Every finished run's (x − group mean) / group sd, over groups of >= 2 runs with sd > 0,
    then centred and scaled to mean 0 and sd 1 (divisor k: the resampled set's own moments)."""
    res = []
    for _, _, v in pilot.groups:
        if len(v) >= 2 and statistics.stdev(v) > 0:
            m, s = statistics.mean(v), statistics.stdev(v)
            res.extend((x - m) / s for x in v)
    if len(res) < 3:
        raise InputError("the pilot has fewer than 3 runs in arms with >= 2 finished runs: "
                         "too few to take a shape from")
    m, s = statistics.mean(res), statistics.pstdev(res)
    return [(r - m) / s for r in res]


# ---------------------------------------------------------------------------------------------
# Power.


class Scenario:
    def __init__(self, key, label, model_a, model_b, shape, sd_a, sd_b):
        self.key, self.label, self.shape = key, label, shape
        self.model_a, self.model_b = model_a, model_b
        self.sd_a, self.sd_b = sd_a, sd_b


def prefix_tests(a, b, ns):
    """(u_a, p) of mann_whitney(a[:n], b[:n]) for each n of ns (ascending), in one pass.

    U grows as the n-th values join: a new a counts the b's below it, a new b the a's above it
    (ties ½), by bisection in the sorted prefixes. Once a value repeats, the prefixes have ties
    and the full test (tie-corrected) takes over; without ties the p is mann_whitney's."""
    sorted_a, sorted_b, seen = [], [], set()
    u, tied, out, wanted = 0.0, False, [], set(ns)
    for n in range(1, max(ns) + 1):
        x, y = a[n - 1], b[n - 1]
        tied = tied or x in seen or y in seen or x == y
        seen.add(x)
        seen.add(y)
        u += bisect.bisect_left(sorted_b, x) + 0.5 * (
            bisect.bisect_right(sorted_b, x) - bisect.bisect_left(sorted_b, x))
        bisect.insort(sorted_a, x)
        above = len(sorted_a) - bisect.bisect_right(sorted_a, y)
        u += above + 0.5 * (bisect.bisect_right(sorted_a, y) - bisect.bisect_left(sorted_a, y))
        bisect.insort(sorted_b, y)
        if n not in wanted:
            continue
        if tied:
            got_u, p, _, _ = mann_whitney(a[:n], b[:n])
            out.append((got_u, p))
        elif n <= EXACT_LIMIT:
            out.append((u, _exact_p_table(n, n)[int(round(u))]))
        else:
            sigma = math.sqrt(n * n * (2 * n + 1) / 12.0)
            z = max(0.0, abs(u - 0.5 * n * n) - 0.5) / sigma
            out.append((u, min(1.0, 2.0 * normal_upper_tail(z))))
    return out


def simulate(scenario, ns, replicates, seed, alpha):
    """Power of the test at each n of ns, by Monte Carlo, and the draws' P(A > B) estimate.

    Replicate r draws max(ns) runs per arm from a generator seeded by (seed, scenario, r) alone,
    so results do not depend on the order or count of replicates; the experiment of n runs uses
    the first n of them (common random numbers across n: a smooth curve in n, each point still
    with its own Monte Carlo error sqrt(p(1 − p)/R)). P(A > B) is U/n² at the largest n, averaged."""
    n_max = max(ns)
    rejections = [0] * len(ns)
    pairs_a_wins = 0.0
    for r in range(replicates):
        rng = random.Random(f"snakebot-power/{seed}/{scenario.key}/{r}")
        a, b = [], []
        for _ in range(n_max):  # in pairs, so the first n do not depend on n_max
            a.append(scenario.model_a.draw(rng))
            b.append(scenario.model_b.draw(rng))
        tests = prefix_tests(a, b, ns)
        for i, (_, p) in enumerate(tests):
            if p <= alpha:
                rejections[i] += 1
        pairs_a_wins += tests[-1][0]
    return [k / replicates for k in rejections], pairs_a_wins / (replicates * n_max * n_max)


def noether_n(p_a_greater, alpha, power):
    """Noether (1987): runs per arm (equal arms) = (z_{1−α/2} + z_{power})² / (6 (P(A>B) − ½)²)."""
    if p_a_greater == 0.5:
        return float("inf")
    z = _NORMAL.inv_cdf(1.0 - alpha / 2.0) + _NORMAL.inv_cdf(power)
    return z * z / (6.0 * (p_a_greater - 0.5) ** 2)


# ---------------------------------------------------------------------------------------------
# Command line.


def _pair(text, positive):
    parts = text.split(",")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"expected two numbers A,B (e.g. 91.2,69.3), got {text!r}")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not two numbers A,B") from None
    for v in values:
        if not math.isfinite(v) or (v <= 0 if positive else v < 0):
            raise argparse.ArgumentTypeError(
                f"{v:g} is out of range (each must be finite and {'> 0' if positive else '>= 0'})")
    return values


def _ranged(kind, low, high):
    def parse(text):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {'an integer' if kind is int else 'a number'}") from None
        if not (low <= v <= high) or (kind is float and not math.isfinite(v)):
            raise argparse.ArgumentTypeError(f"{text} is outside {low:g}..{high:g}")
        return v
    return parse


def _arms(text):
    parts = text.split(",")
    if len(parts) != 2 or not all(parts) or parts[0] == parts[1]:
        raise argparse.ArgumentTypeError(f"expected two different arm names A,B, got {text!r}")
    return tuple(parts)


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="scripts/power.py",
        description="Runs per arm for ~80%% power of a two-sided Mann–Whitney U test on best-of-run "
                    "fitness (Monte Carlo, with Noether's closed form as a cross-check).")
    ap.add_argument("pilot", nargs="*", metavar="DIR",
                    help="experiment folders (DIR/<arm>/run-NN/summary.json) whose finished runs give the spread")
    ap.add_argument("--arms", type=_arms, default=("gt", "seeding"),
                    help="the two arms compared, A,B (default gt,seeding)")
    ap.add_argument("--means", type=lambda t: _pair(t, False),
                    help="target means of A and B (default: the paper's Table 2 values of the arms)")
    ap.add_argument("--sds", type=lambda t: _pair(t, True),
                    help="sds of scenario (a) (default: the paper's Table 2 sds of the arms)")
    ap.add_argument("--alpha", type=_ranged(float, 1e-6, 0.5), default=0.05,
                    help="two-sided significance level (default 0.05)")
    ap.add_argument("--power", type=_ranged(float, 0.05, 0.999), default=0.8,
                    help="target power (default 0.8)")
    ap.add_argument("--n-min", type=_ranged(int, 2, 1000), default=5)
    ap.add_argument("--n-max", type=_ranged(int, 2, 1000), default=60)
    ap.add_argument("--replicates", type=_ranged(int, 10, 10**7), default=10000,
                    help="Monte Carlo replicates per n (default 10000)")
    ap.add_argument("--seed", type=_ranged(int, 0, 2**63 - 1), default=1)
    ap.add_argument("--upper", type=_ranged(float, 1.0, 1e6), default=math.inf,
                    help="also truncate fitness above this value (default: no upper bound)")
    args = ap.parse_args(argv)
    if args.n_max < args.n_min:
        ap.error(f"--n-max {args.n_max} is below --n-min {args.n_min}")
    a, b = args.arms
    if args.means is None:
        missing = [x for x in (a, b) if x not in PAPER_TABLE2]
        if missing:
            ap.error(f"--means is needed: the paper's Table 2 has no arm {missing[0]!r} "
                     f"(it has {', '.join(PAPER_TABLE2)})")
        args.means = (PAPER_TABLE2[a][0], PAPER_TABLE2[b][0])
        args.means_from_paper = True
    else:
        args.means_from_paper = False
    if args.sds is None:
        if a in PAPER_TABLE2 and b in PAPER_TABLE2:
            args.sds = (PAPER_TABLE2[a][1], PAPER_TABLE2[b][1])
            args.sds_from_paper = True
        elif not args.pilot:
            ap.error("--sds or a pilot DIR is needed: the paper's Table 2 has no sd for "
                     f"{a!r} or {b!r}")
    else:
        args.sds_from_paper = False
    for m in args.means:
        if m >= args.upper:
            ap.error(f"--means: {m:g} is not below --upper {args.upper:g}")
    return args


def build_scenarios(args, pilot):
    a, b = args.arms
    (ma, mb), upper = args.means, args.upper
    out = []

    def add(key, label, sd_a, sd_b, shape, residuals=None):
        try:
            if shape is Shape.TRUNCATED_NORMAL:
                model_a, model_b = TruncatedNormal(ma, sd_a, upper), TruncatedNormal(mb, sd_b, upper)
            else:
                model_a = PilotShape(residuals, ma, sd_a, upper)
                model_b = PilotShape(residuals, mb, sd_b, upper)
        except InputError as e:
            raise InputError(f"scenario {label}: {e}") from None
        out.append(Scenario(key, label, model_a, model_b, shape, sd_a, sd_b))

    if args.sds is not None:
        add("given", "paper sds" if args.sds_from_paper else "given sds", *args.sds,
            Shape.TRUNCATED_NORMAL)
    if pilot is not None:
        sd, _ = pooled_sd([v for _, _, v in pilot.groups])
        if not sd > 0:
            raise InputError("the pilot has no arm with >= 2 finished runs: no spread to measure")
        add("pilot-pooled", "pilot pooled sd", sd, sd, Shape.TRUNCATED_NORMAL)
        found = ', '.join(sorted({g[1] for g in pilot.groups}))
        per_arm = {}
        for arm in (a, b):
            s, df = pooled_sd([v for _, v in pilot.arm_values(arm)])
            if df > 0 and s > 0:
                per_arm[arm] = s
        if len(per_arm) == 2:
            add("pilot-per-arm", "pilot per-arm sds", per_arm[a], per_arm[b],
                Shape.TRUNCATED_NORMAL)
        elif per_arm:
            # One compared arm found and the other not: a misspelt name, most likely.
            missing = b if a in per_arm else a
            raise InputError(f"the pilot has no folder with >= 2 finished runs of arm {missing!r} "
                             f"(arms found: {found}); choose other --arms")
        else:
            # A pilot of other arms only (the calibration: canonical GP alone): its spread, pooled.
            pilot.notes.append(f"no per-arm scenario: the pilot has neither {a!r} nor {b!r} "
                               f"(arms found: {found}); its pooled spread stands for both")
        add("pilot-shape", "pilot pooled sd, pilot shape", sd, sd, Shape.PILOT_EMPIRICAL,
            pilot_residuals(pilot))
    return out


def _ceil_text(n):
    return str(math.ceil(n)) if math.isfinite(n) else "infinite (no difference)"


def main(argv):
    args = parse_args(argv)
    a, b = args.arms
    pilot = read_pilot(args.pilot) if args.pilot else None
    scenarios = build_scenarios(args, pilot)
    ns = list(range(args.n_min, args.n_max + 1))
    (ma, mb), R = args.means, args.replicates

    print(f"Power of a two-sided Mann–Whitney U test at alpha = {args.alpha:g} to detect "
          f"{a} {ma:g} vs {b} {mb:g} (difference {ma - mb:g}), n runs per arm.")
    source = "the paper's Table 2" if args.means_from_paper else "given (--means)"
    print(f"Means: {source}. "
          f"Fitness range: [0, {args.upper:g}].")
    if pilot is not None:
        print("\nPilot (best_fitness of finished runs; spread only):")
        print(f"  {'folder':<28} {'arm':<12} {'runs':>4} {'mean':>7} {'sd':>7}")
        for folder, arm, v in pilot.groups:
            sd = f"{statistics.stdev(v):7.1f}" if len(v) >= 2 else "      -"
            print(f"  {folder:<28} {arm:<12} {len(v):>4} {statistics.mean(v):7.1f} {sd}")
        sd, df = pooled_sd([v for _, _, v in pilot.groups])
        low, high = sd_confidence(sd, df)
        n_at = [_ceil_text(noether_n(_NORMAL.cdf((ma - mb) / (s * math.sqrt(2.0))), args.alpha, args.power))
                for s in (low, high)]
        print(f"  pooled within (folder, arm) sd: {sd:.1f} ({df} degrees of freedom), 95% confidence "
              f"interval {low:.1f} .. {high:.1f}: Noether's normal n from {n_at[0]} to {n_at[1]}")
        for note in pilot.notes:
            print(f"  note: {note}")
    print("\nScenarios (sds of the two arms after truncation; the shape each is drawn from):")
    for i, s in enumerate(scenarios):
        print(f"  ({chr(97 + i)}) {s.label:<30} sd {s.sd_a:5.1f} / {s.sd_b:5.1f}  {s.shape.value}")

    results = [simulate(s, ns, R, args.seed, args.alpha) for s in scenarios]
    se80 = math.sqrt(args.power * (1 - args.power) / R)
    print(f"\nMonte Carlo: {R} replicates per n (seed {args.seed}); the standard error of a power "
          f"p is sqrt(p(1 - p)/{R}): {se80:.4f} at p = {args.power:g}, at most {0.5 / math.sqrt(R):.4f}.")
    print(f"p-value: exact (no ties, n <= {EXACT_LIMIT}), else normal approximation with tie "
          "correction and continuity correction 0.5 (as snakebot report).\n")
    print("    n " + "".join(f"  ({chr(97 + i)})" for i in range(len(scenarios))))
    for j, n in enumerate(ns):
        print(f"  {n:3d} " + "".join(f" {res[0][j]:.3f}" for res in results))

    print(f"\nSmallest n per arm with power >= {args.power:g}, and Noether (1987), "
          "n = (z_{1-alpha/2} + z_power)^2 / (6 (P(A > B) - 1/2)^2):")
    for i, (s, (powers, p_model)) in enumerate(zip(scenarios, results)):
        hit = next((j for j, p in enumerate(powers) if p >= args.power), None)
        if hit is None:
            mc = f"not reached by n = {args.n_max} (power {powers[-1]:.3f} there)"
        else:
            se = math.sqrt(powers[hit] * (1 - powers[hit]) / R)
            mc = f"n = {ns[hit]} (power {powers[hit]:.3f} ± {se:.3f})"
            band = [next((ns[j] for j, p in enumerate(powers) if p >= args.power + k * se80), None)
                    for k in (-2, 2)]
            if None not in band:
                mc += (f"; first n with power >= {args.power - 2 * se80:.3f} / >= "
                       f"{args.power + 2 * se80:.3f} (target ± 2 standard errors): {band[0]} / {band[1]}")
        p_normal = _NORMAL.cdf((ma - mb) / math.hypot(s.sd_a, s.sd_b))
        n_model, n_normal = noether_n(p_model, args.alpha, args.power), noether_n(p_normal, args.alpha, args.power)
        print(f"  ({chr(97 + i)}) {s.label}: Monte Carlo {mc}")
        print(f"      Noether n = {_ceil_text(n_model)} with P(A > B) = {p_model:.3f} from the draws; "
              f"{_ceil_text(n_normal)} with the normal P(A > B) = Phi(diff / sqrt(sd_A^2 + sd_B^2)) = {p_normal:.3f}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except InputError as e:
        print(f"scripts/power.py: error: {e}", file=sys.stderr)
        sys.exit(2)
