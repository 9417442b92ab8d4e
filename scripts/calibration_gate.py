#!/usr/bin/env python3
"""Judges issue 21's calibration gate (docs/results.md "The gate") on canonical GP's run folders.

    scripts/calibration_gate.py EXPERIMENT [--arm canonical] [--runs 10] [--json]

EXPERIMENT: an experiment folder (EXPERIMENT/<arm>/run-NN/summary.json and stats.csv, as
`snakebot experiment` writes them). For each run: its status, best-of-run capped at 120, the
best so far at generation 40 (a run that ended earlier keeps its last best), the generation
whose best first reached the rough-terrain threshold and the first generation on rough terrain.
Then the gate's four statements over `--runs` runs, each with the bounds its value can still
take while runs are missing or unfinished (a missing run counted as 0 and as 120), and a verdict:
"pass", "fail" or "open" (the missing runs can still decide it). Standard library only. Exit 0
when the table is printed, 2 on bad input (a missing folder or a malformed file, named).
"""

import argparse
import csv
import json
import os
import statistics
import sys

CAP = 120.0
GENERATION = 40  # the paper's Figure 5a: "about 30 at generation 40"

# The gate as written before the runs (docs/results.md): (name, low, high) or a count limit.
MEAN_BAND = (28.0, 58.0)
MEDIAN_BAND = (22.0, 52.0)
ABOVE_100_MAX = 2
BSF40_BAND = (15.0, 45.0)


class BadInput(Exception):
    pass


def read_run(run_dir):
    summary_path = os.path.join(run_dir, "summary.json")
    stats_path = os.path.join(run_dir, "stats.csv")
    try:
        with open(summary_path, encoding="utf-8") as f:
            summary = json.load(f)
        with open(stats_path, encoding="utf-8", newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, ValueError) as e:
        raise BadInput(f"{run_dir}: {e}") from e
    best_so_far = 0.0
    at_40 = None
    rough_from = None
    for line, row in enumerate(rows, start=2):
        try:
            generation = int(row["generation"])
            best = float(row["best"])
            rough = row["rough"] == "1"
        except (KeyError, TypeError, ValueError) as e:
            raise BadInput(f"{stats_path}:{line}: {e!r} (expected generation, best, rough)") from e
        best_so_far = max(best_so_far, best)
        if generation == GENERATION:
            at_40 = best_so_far
        if rough and rough_from is None:
            rough_from = generation
    if "status" not in summary or "best_fitness" not in summary:
        raise BadInput(f"{summary_path}: no status or best_fitness")
    finished = summary["status"] == "finished"
    return {
        "status": summary["status"],
        "best": min(CAP, float(summary["best_fitness"])),
        "best_generation": summary.get("best_generation"),
        "evaluations": summary.get("evaluations"),
        # A run that ended before generation 40 (it reached 120) keeps its last best.
        "best_so_far_40": at_40 if at_40 is not None else (best_so_far if finished else None),
        "rough_from": rough_from,
    }


def bounds(known, missing, statistic):
    """The statistic's value with the missing runs at 0 and at the cap."""
    return statistic(known + [0.0] * missing), statistic(known + [CAP] * missing)


def band_verdict(lo_hi, band):
    lo, hi = lo_hi
    if band[0] <= lo and hi <= band[1]:
        return "pass"
    if hi < band[0] or lo > band[1]:
        return "fail"
    return "open"


def judge(runs, total):
    done = [r for r in runs if r["status"] == "finished"]
    missing = total - len(done)
    best = [r["best"] for r in done]
    bsf = [r["best_so_far_40"] for r in done]
    above = sum(1 for b in best if b > 100.0)
    mean_b = bounds(best, missing, statistics.mean)
    median_b = bounds(best, missing, statistics.median)
    bsf_b = bounds(bsf, missing, statistics.mean)
    if above > ABOVE_100_MAX:
        above_v = "fail"
    elif above + missing <= ABOVE_100_MAX:
        above_v = "pass"
    else:
        above_v = "open"
    statements = [
        ("mean capped best-of-run", mean_b, MEAN_BAND, band_verdict(mean_b, MEAN_BAND)),
        ("median capped best-of-run", median_b, MEDIAN_BAND, band_verdict(median_b, MEDIAN_BAND)),
        ("runs above 100", (above, above + missing), (0, ABOVE_100_MAX), above_v),
        ("mean best so far at generation 40", bsf_b, BSF40_BAND, band_verdict(bsf_b, BSF40_BAND)),
    ]
    verdicts = [s[3] for s in statements]
    verdict = "fail" if "fail" in verdicts else ("open" if "open" in verdicts else "pass")
    return statements, verdict, len(done)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("experiment")
    p.add_argument("--arm", default="canonical")
    p.add_argument("--runs", type=int, default=10)
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    if a.runs < 1:
        raise BadInput(f"--runs {a.runs}: give at least 1")
    arm_dir = os.path.join(a.experiment, a.arm)
    if not os.path.isdir(arm_dir):
        raise BadInput(f"{arm_dir}: not a folder (expected EXPERIMENT/{a.arm}/run-NN)")
    runs = []
    for n in range(a.runs):
        d = os.path.join(arm_dir, f"run-{n:02d}")
        runs.append(read_run(d) if os.path.isfile(os.path.join(d, "summary.json")) else
                    {"status": "missing"})
    statements, verdict, done = judge(runs, a.runs)
    if a.json:
        print(json.dumps({"runs": runs, "finished": done, "verdict": verdict, "statements": [
            {"statement": s[0], "bounds": list(s[1]), "band": list(s[2]), "verdict": s[3]}
            for s in statements]}))
        return 0
    print("run  status    best(capped)  best@40  rough from")
    for n, r in enumerate(runs):
        if r["status"] == "missing":
            print(f"{n:3d}  missing")
            continue
        at40 = "-" if r["best_so_far_40"] is None else f"{r['best_so_far_40']:.1f}"
        rough = "never" if r["rough_from"] is None else str(r["rough_from"])
        print(f"{n:3d}  {r['status']:9s} {r['best']:12.1f}  {at40:>7s}  {rough}")
    print(f"{done} of {a.runs} runs finished; bounds count the others as 0 and as {CAP:g}")
    for name, (lo, hi), band, v in statements:
        print(f"  {name}: {lo:.1f} .. {hi:.1f} (gate {band[0]:g}..{band[1]:g}): {v}")
    print(f"gate: {verdict}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BadInput as e:
        print(f"calibration_gate: error: {e}", file=sys.stderr)
        sys.exit(2)
