#!/usr/bin/env python3
"""Success statistics of pilco learning runs.

Usage: run_statistics.py RUN_DIR...

Each RUN_DIR is a `pilco run` folder (trials.csv, scenario.yaml). A run is solved when one of
its policy trials (iteration > 0) is marked solved; its first solved trial is the first such
row. The interaction time up to it is the sum of the steps of every trial up to and including
it, times the scenario's sampling time. The wall time is read from RUN_DIR.wall (seconds, as
learning_runs.sh writes it) when present, else it is the sum of the stage seconds in
trials.csv.

Prints one line per run, then the success rate with its 95% Wilson score interval and, over
the solved runs, the median and quartiles (linear interpolation between order statistics, as
R's type 7) of the first solved trial, the interaction time and the wall time.
"""
import csv
import math
import os
import sys

import yaml

Z95 = 1.959963984540054


def wilson_interval(successes, n, z=Z95):
    """95% Wilson score interval of a binomial proportion."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    denominator = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denominator
    return (max(0.0, centre - half), min(1.0, centre + half))


def quantile(values, q):
    """Quantile q of the values, linear between order statistics (R type 7)."""
    ordered = sorted(values)
    if not ordered:
        return float("nan")
    position = (len(ordered) - 1) * q
    below = math.floor(position)
    above = math.ceil(position)
    return ordered[below] + (ordered[above] - ordered[below]) * (position - below)


def read_run(directory):
    with open(os.path.join(directory, "scenario.yaml")) as f:
        dt = float(yaml.safe_load(f)["plant"]["sampling_time"])
    with open(os.path.join(directory, "trials.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    if not rows:
        raise SystemExit(f"{directory}/trials.csv: no trials")
    steps = 0
    first = None
    interaction = None
    for row in rows:
        steps += int(row["steps"])
        if int(row["iteration"]) > 0 and row["solved"] == "1":
            first = int(row["trial"])
            interaction = steps * dt
            break
    wall_file = directory.rstrip("/") + ".wall"
    if os.path.exists(wall_file):
        with open(wall_file) as f:
            wall = float(f.read().strip())
    else:
        wall = sum(float(row[k] or 0) for row in rows
                   for k in ("train_seconds", "learn_seconds", "rollout_seconds"))
    return {"name": directory.rstrip("/"), "trials": len(rows),
            "first": first, "interaction": interaction, "wall": wall}


def summary_line(label, values, unit="", digits=1):
    q1, median, q3 = (round(quantile(values, q), digits) for q in (0.25, 0.5, 0.75))
    return f"{label:<20} median {median:g}{unit}, quartiles {q1:g}{unit} .. {q3:g}{unit}"


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    runs = [read_run(d) for d in argv[1:]]
    width = max(len(r["name"]) for r in runs)
    print(f"{'run':<{width}} {'trials':>6} {'first_solved':>13} {'interaction_s':>14} {'wall_s':>8}")
    for r in runs:
        first = "-" if r["first"] is None else str(r["first"])
        interaction = "-" if r["interaction"] is None else f"{r['interaction']:.1f}"
        print(f"{r['name']:<{width}} {r['trials']:>6} {first:>13} {interaction:>14} {r['wall']:>8.0f}")
    solved = [r for r in runs if r["first"] is not None]
    low, high = wilson_interval(len(solved), len(runs))
    print(f"solved: {len(solved)} of {len(runs)} ({100.0 * len(solved) / len(runs):.0f}%), "
          f"95% interval {100.0 * low:.0f}% .. {100.0 * high:.0f}%")
    if solved:
        print(summary_line("first solved trial", [r["first"] for r in solved]))
        print(summary_line("interaction time", [r["interaction"] for r in solved], " s"))
        print(summary_line("wall time", [r["wall"] for r in solved], " s", 0))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
