#!/usr/bin/env python3
"""Learning curves of runs and experiments side by side: what `hdrl plot DIR... --out FILE.png`
draws.

A run is a directory with episodes.csv (as `hdrl train` writes it): one curve, its episodes'
returns faint behind their 20-episode moving average. An experiment is a directory with
trials/VARIANT/ALGO/ENV/seed-S/episodes.csv (as `hdrl experiment` writes it): one curve per
configuration, the mean over its seeds of the 20-episode average, with a band of one standard
deviation across them. One panel per environment, since their returns are on different scales.

usage: plot_runs.py --out FILE.png DIR [DIR ...]
"""

import argparse
import csv
import json
import statistics
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# hdrl's kAverageWindow (include/hdrl/run/moving_average.hpp): the paper's 20-episode average.
AVERAGE_WINDOW = 20


def fail(message):
    print(f"plot: {message}", file=sys.stderr)
    sys.exit(2)


def returns_of(episodes_csv):
    with episodes_csv.open() as f:
        try:
            return [float(row["return"]) for row in csv.DictReader(f)]
        except (KeyError, ValueError, TypeError):
            fail(f"{episodes_csv} is not an episodes.csv of hdrl (no numeric 'return' column)")


def moving_average(values):
    return [statistics.fmean(values[max(0, i - AVERAGE_WINDOW + 1): i + 1])
            for i in range(len(values))]


def run_curve(directory):
    """(env, label, [returns of its one run])"""
    summary_file = directory / "summary.json"
    summary = json.loads(summary_file.read_text()) if summary_file.is_file() else {}
    label = directory.name
    if "algo" in summary:
        label += f" ({summary['algo']}, seed {summary.get('seed', '?')})"
    return summary.get("env", "episodes"), label, [returns_of(directory / "episodes.csv")]


def experiment_curves(directory):
    """[(env, label, [returns of each seed])], one per configuration of the experiment."""
    groups = {}
    for episodes_csv in sorted((directory / "trials").glob("*/*/*/seed-*/episodes.csv")):
        variant, algo, env = episodes_csv.parts[-5:-2]
        groups.setdefault((env, variant, algo), []).append(returns_of(episodes_csv))
    if not groups:
        fail(f"{directory}/trials holds no trial with an episodes.csv")
    name = directory.name
    return [(env, f"{name}: {algo}" + ("" if variant == "default" else f" {variant}")
             + f" ({len(seeds)} seeds)", seeds)
            for (env, variant, algo), seeds in groups.items()]


def curves_of(directory):
    if (directory / "episodes.csv").is_file():
        return [run_curve(directory)]
    if (directory / "trials").is_dir():
        return experiment_curves(directory)
    fail(f"{directory} holds neither a run (episodes.csv) nor an experiment (trials/)")


def draw(ax, label, seeds):
    averages = [moving_average(returns) for returns in seeds if returns]
    if not averages:
        return
    if len(averages) == 1:
        (line,) = ax.plot(range(1, len(averages[0]) + 1), averages[0], label=label)
        ax.plot(range(1, len(seeds[0]) + 1), seeds[0], color=line.get_color(), alpha=0.2,
                linewidth=0.6)
        return
    # Runs that stopped early (a solve rule) leave the later episodes to the seeds still going.
    length = max(len(average) for average in averages)
    episodes, means, lows, highs = [], [], [], []
    for i in range(length):
        values = [average[i] for average in averages if i < len(average)]
        spread = statistics.pstdev(values)
        episodes.append(i + 1)
        means.append(statistics.fmean(values))
        lows.append(means[-1] - spread)
        highs.append(means[-1] + spread)
    (line,) = ax.plot(episodes, means, label=label)
    ax.fill_between(episodes, lows, highs, color=line.get_color(), alpha=0.2)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("directories", type=Path, nargs="+")
    args = parser.parse_args()

    panels = {}
    for directory in args.directories:
        for env, label, seeds in curves_of(directory):
            panels.setdefault(env, []).append((label, seeds))
    fig, axes = plt.subplots(1, len(panels), figsize=(6.5 * len(panels), 4.5), squeeze=False)
    for ax, (env, curves) in zip(axes[0], panels.items()):
        for label, seeds in curves:
            draw(ax, label, seeds)
        ax.set_title(env)
        ax.set_xlabel("episode")
        ax.set_ylabel(f"return ({AVERAGE_WINDOW}-episode average)")
        ax.legend(fontsize="small")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
