#!/usr/bin/env python3
"""What the corridor stage added to the sensorless seeds, split by how far it ran.

    scripts/seed_gain.py REPORT [--arms seeding,gt] [--seeds stage1] [--json]

REPORT: a report folder of `snakebot report` on an experiment with a shared stage 1, with its
robustness re-runs (REPORT/runs.csv and REPORT/robustness_trials.csv). A run's robust value is
its mean over its unseen trials, as in the report; the seeds are the robustness rows of approach
`--seeds` (the first genome of stage-1 run r's pool). For each arm of `--arms`: its runs split
into those that ended in their first corridor generation (stage 2, generation 0: the corridor
stage never bred, so their best is a genome of generation 0) and the rest, each group with its
runs, its mean robust value, its seeds' mean robust value and the gain; the runs above their
seed; and Pearson's r of the robust values between every two of the arms and the seeds, run r
against run r. Standard library only. Exit 0 when the table is printed, 2 on bad input (a
missing file or a malformed row, named by file and line).
"""

import argparse
import csv
import json
import os
import statistics
import sys


class BadInput(Exception):
    pass


def read_csv(path, columns):
    try:
        with open(path, encoding="utf-8", newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise BadInput(f"{path}: {e.strerror} (a report folder of `snakebot report` with "
                       f"robustness re-runs has it)") from e
    if rows:
        missing = [c for c in columns if c not in rows[0]]
        if missing:
            raise BadInput(f"{path}:1: no column {', '.join(missing)} (expected "
                           f"{', '.join(columns)})")
    return rows


def robust_values(report):
    """{(approach, run): mean fitness over its unseen trials} from robustness_trials.csv."""
    path = os.path.join(report, "robustness_trials.csv")
    trials = {}
    for line, row in enumerate(read_csv(path, ["approach", "run", "fitness"]), start=2):
        try:
            key = (row["approach"], int(row["run"]))
            trials.setdefault(key, []).append(float(row["fitness"]))
        except (TypeError, ValueError) as e:
            raise BadInput(f"{path}:{line}: {e} (run is an integer, fitness a number)") from e
    return {k: statistics.mean(v) for k, v in trials.items()}


def corridor_ends(report):
    """{(approach, run): (stage, generation)} of the finished runs, from runs.csv."""
    path = os.path.join(report, "runs.csv")
    ends = {}
    for line, row in enumerate(read_csv(path, ["approach", "run", "status", "stage",
                                                "generation"]), start=2):
        if row["status"] != "finished":
            continue
        try:
            ends[(row["approach"], int(row["run"]))] = (int(row["stage"]), int(row["generation"]))
        except (TypeError, ValueError) as e:
            raise BadInput(f"{path}:{line}: {e} (run, stage and generation are integers)") from e
    return ends


def pearson(x, y):
    """Pearson's r, or None with fewer than two runs or a constant side."""
    try:
        return statistics.correlation(x, y)
    except statistics.StatisticsError:
        return None


def group(runs, robust, seeds_name):
    if not runs:
        return {"runs": 0, "robust": None, "seeds": None, "gain": None}
    arm = statistics.mean(robust[r] for r in runs)
    seed = statistics.mean(robust[(seeds_name, r[1])] for r in runs)
    return {"runs": len(runs), "robust": arm, "seeds": seed, "gain": arm - seed}


def analyse(report, arms, seeds_name):
    robust = robust_values(report)
    ends = corridor_ends(report)
    out = {"arms": {}, "correlations": []}
    paired = {}
    for arm in arms:
        runs = sorted(k for k in ends if k[0] == arm and k in robust)
        if not runs:
            raise BadInput(f"{report}: arm {arm!r} has no finished run with robustness trials "
                           f"(arms in runs.csv: {', '.join(sorted({k[0] for k in ends}))})")
        lacking = [r[1] for r in runs if (seeds_name, r[1]) not in robust]
        if lacking:
            raise BadInput(f"{report}/robustness_trials.csv: no {seeds_name!r} trials for run "
                           f"{lacking[0]} of arm {arm!r} (give --seeds, or a report of an "
                           f"experiment with a shared stage 1)")
        first = [r for r in runs if ends[r] == (2, 0)]
        later = [r for r in runs if ends[r] != (2, 0)]
        out["arms"][arm] = {
            "all": group(runs, robust, seeds_name),
            "ended_in_generation_0": group(first, robust, seeds_name),
            "bred": group(later, robust, seeds_name),
            "above_seed": sum(1 for r in runs if robust[r] > robust[(seeds_name, r[1])]),
        }
        paired[arm] = {r[1]: robust[r] for r in runs}
    paired[seeds_name] = {r: v for (a, r), v in robust.items() if a == seeds_name}
    names = list(arms) + [seeds_name]
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            common = sorted(set(paired[a]) & set(paired[b]))
            out["correlations"].append({
                "a": a, "b": b, "runs": len(common),
                "r": pearson([paired[a][n] for n in common], [paired[b][n] for n in common]),
            })
    return out


def fmt(v):
    return "-" if v is None else f"{v:.1f}"


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("report")
    p.add_argument("--arms", default="seeding,gt")
    p.add_argument("--seeds", default="stage1")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    arms = [s for s in a.arms.split(",") if s]
    if not arms or len(set(arms)) != len(arms) or a.seeds in arms:
        raise BadInput(f"--arms {a.arms!r}: give distinct arm names, comma-separated, other than "
                       f"--seeds {a.seeds!r}")
    out = analyse(a.report, arms, a.seeds)
    if a.json:
        print(json.dumps(out))
        return 0
    print("arm        runs                       n  robust  seeds   gain")
    for arm, s in out["arms"].items():
        for key, label in (("all", "all"), ("ended_in_generation_0", "ended in generation 0"),
                           ("bred", "bred past generation 0")):
            g = s[key]
            print(f"{arm:10s} {label:24s} {g['runs']:3d}  {fmt(g['robust']):>6s} "
                  f"{fmt(g['seeds']):>6s} {fmt(g['gain']):>6s}")
        print(f"{arm:10s} runs above their seed: {s['above_seed']} of {s['all']['runs']}")
    for c in out["correlations"]:
        r = "-" if c["r"] is None else f"{c['r']:.2f}"
        print(f"Pearson r of the robust values, {c['a']} against {c['b']} ({c['runs']} runs): {r}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BadInput as e:
        print(f"seed_gain: error: {e}", file=sys.stderr)
        sys.exit(2)
