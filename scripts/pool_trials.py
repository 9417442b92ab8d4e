#!/usr/bin/env python3
"""Measures how many fresh trials (run.pool_trials, K) the stage-1 pool needs.

For each stage-1 run folder under ARM_DIR (run-*/hall_of_fame.xml), every stage-1 entry of the hall
of fame is re-run on 20 fresh plain trials with `snakebot eval` (trial seeds 1 000 000-1 000 019,
which no evolution uses). Trials 0-9 select, trials 10-19 judge: for each K the pool is the six
genomes with the highest mean over the first K selection trials (K = 0: the recorded fitness), and
its quality is the mean of their held-out means. The protocol and the rule that picks the default
are in docs/results.md, "The pool's re-evaluation trials".

  scripts/pool_trials.py results/calibration/stage1/stage1 [--snakebot build/app/snakebot]
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import xml.etree.ElementTree as ET

FIRST_SEED = 1_000_000
SELECT = 10
HELD_OUT = 10
POOL = 6
KS = [0, 1, 2, 3, 5, 10]


def stage1_indices(hof: pathlib.Path) -> list[int]:
    """File-order indices of the hall of fame's stage-1 entries (eval numbers genomes so)."""
    entries = [e for e in ET.parse(hof).getroot() if e.tag == "entry"]
    return [i for i, e in enumerate(entries) if e.get("stage") == "1"]


def rerun(snakebot: str, hof: pathlib.Path, index: int) -> tuple[float, list[float]]:
    """Recorded fitness and the fitness of the 20 fresh plain trials of entry `index`."""
    out = subprocess.run(
        [snakebot, "eval", str(hof), "--genome", str(index), "--scene", "plain", "--trials",
         str(SELECT + HELD_OUT), "--trial-seed", str(FIRST_SEED), "--json"],
        check=True, capture_output=True, text=True).stdout
    genome = json.loads(out)["genomes"][0]
    return genome["recorded_fitness"], [t["fitness"] for t in genome["trials"]]


def pool_quality(candidates: list[tuple[float, list[float]]], k: int) -> float:
    """Mean held-out fitness of the six chosen by the first k selection trials (0: recorded)."""
    def score(c):
        return c[0] if k == 0 else statistics.fmean(c[1][:k])
    chosen = sorted(candidates, key=score, reverse=True)[:POOL]
    return statistics.fmean(statistics.fmean(c[1][SELECT:]) for c in chosen)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("arm_dir", type=pathlib.Path, help="folder holding run-*/hall_of_fame.xml")
    ap.add_argument("--snakebot", default="build/app/snakebot", help="the snakebot binary")
    args = ap.parse_args()
    runs = sorted(args.arm_dir.glob("run-*/hall_of_fame.xml"))
    if not runs:
        print(f"error: no run-*/hall_of_fame.xml under {args.arm_dir}", file=sys.stderr)
        return 2
    table = {k: [] for k in KS}
    best_possible = []
    for hof in runs:
        candidates = [rerun(args.snakebot, hof, i) for i in stage1_indices(hof)]
        if len(candidates) < POOL:
            print(f"error: {hof} has {len(candidates)} stage-1 entries, fewer than {POOL}",
                  file=sys.stderr)
            return 2
        for k in KS:
            table[k].append(pool_quality(candidates, k))
        oracle = sorted(candidates, key=lambda c: statistics.fmean(c[1][SELECT:]), reverse=True)
        best_possible.append(statistics.fmean(statistics.fmean(c[1][SELECT:]) for c in oracle[:POOL]))
        print(f"{hof.parent.name}: {len(candidates)} candidates; " + ", ".join(
            f"K={k} {table[k][-1]:.1f}" for k in KS) + f"; best six held-out {best_possible[-1]:.1f}")
    reference = statistics.fmean(table[10])
    print("\n| K | pool quality, mean of runs (held-out fitness) | of K = 10's | trials per pool |")
    print("|---:|---:|---:|---:|")
    for k in KS:
        q = statistics.fmean(table[k])
        n = len(stage1_indices(runs[0])) * k
        print(f"| {k} | {q:.1f} | {100 * q / reference:.0f}% | {n} |")
    print(f"| best six (held-out, an oracle) | {statistics.fmean(best_possible):.1f} | "
          f"{100 * statistics.fmean(best_possible) / reference:.0f}% | |")
    chosen = next(k for k in KS if k > 0 and statistics.fmean(table[k]) >= 0.95 * reference)
    print(f"\nsmallest K within 5% of K = 10: {chosen}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
