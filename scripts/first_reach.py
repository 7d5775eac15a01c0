#!/usr/bin/env python3
"""When each trial of an experiment (DIR/trials/VARIANT/ALGO/ENV/seed-S) first reached a
threshold: the first episode whose 20-episode average return (over 20 whole episodes, hdrl's
kAverageWindow) is at least the environment's threshold, and the environment steps taken by
then. Prints a Markdown table, one row per variant, algorithm and environment: each seed's
"episode (steps)" or "never", how many seeds reached it (within --within's steps, where
given; a seed that never did shows its best, within the budget), and the median episode and
steps of those that did. --plot draws the same with one row per environment, episodes on the
left and environment steps on the right: each seed as a dot, the median as a bar, a seed that
never reached it as a cross at the right-hand edge. --evaluations reads the trials' greedy
evaluations (evaluations.csv, `hdrl train --eval-every`) instead: the first evaluation whose
mean return is at least the threshold, and the training episodes and steps by then.

usage: first_reach.py DIR --threshold ENV=RETURN [--threshold ...] [--within ENV=STEPS ...]
                      [--evaluations] [--plot FILE.png]
"""

import argparse
import csv
import statistics
from pathlib import Path

from trial_files import trial_files

# hdrl's kAverageWindow (include/hdrl/run/moving_average.hpp): the paper's 20-episode average.
AVERAGE_WINDOW = 20


def pairs(texts, what):
    values = {}
    for text in texts:
        name, sep, value = text.partition("=")
        if not sep or not name:
            raise SystemExit(f"--{what} '{text}' is not ENV=VALUE")
        try:
            values[name] = float(value)
        except ValueError:
            raise SystemExit(f"--{what} '{text}': '{value}' is not a number")
    return values


def training_points(rows):
    """(episode, total steps, 20-episode average) at the end of every full window."""
    returns = [float(row["return"]) for row in rows]
    return [(int(rows[end - 1]["episode"]), int(rows[end - 1]["total_steps"]),
             sum(returns[end - AVERAGE_WINDOW:end]) / AVERAGE_WINDOW)
            for end in range(AVERAGE_WINDOW, len(returns) + 1)]


def evaluation_points(rows):
    """(training episodes, total steps, mean greedy return) of every evaluation."""
    return [(int(row["episodes"]), int(row["total_steps"]), float(row["mean_return"]))
            for row in rows]


def first_reach(points, threshold):
    """(episode, steps) of the first point at or above the threshold, or None."""
    return next(((episode, steps) for episode, steps, value in points if value >= threshold), None)


def cell(hit, best):
    if hit:
        return f"{hit[0]} ({hit[1]})"
    return "never" if best is None else f"never (best {best:.0f})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory", type=Path)
    parser.add_argument("--threshold", action="append", default=[], required=True)
    parser.add_argument("--within", action="append", default=[])
    parser.add_argument("--evaluations", action="store_true")
    parser.add_argument("--plot", type=Path)
    args = parser.parse_args()
    thresholds = pairs(args.threshold, "threshold")
    budgets = pairs(args.within, "within")

    name, points_of, episodes_column = (
        ("evaluations.csv", evaluation_points, "episodes") if args.evaluations
        else ("episodes.csv", training_points, "episode"))
    groups = {}
    for variant, algo, env, seed, results_file in trial_files(args.directory, name):
        if env not in thresholds:
            continue
        with results_file.open() as f:
            rows = list(csv.DictReader(f))
        points = points_of(rows)
        budget = budgets.get(env)
        within = [value for _, steps, value in points if budget is None or steps <= budget]
        run = ((int(rows[-1][episodes_column]), int(rows[-1]["total_steps"])) if rows
               else (0, 0))
        groups.setdefault((variant, algo, env), []).append(
            (int(seed.removeprefix("seed-")), first_reach(points, thresholds[env]), run,
             max(within, default=None)))
    if not groups:
        raise SystemExit(f"no {name} under {args.directory / 'trials'} of the "
                         f"environments {', '.join(thresholds)}")

    measure = "greedy evaluation's mean" if args.evaluations else "20-episode average"
    print(f"| variant | algorithm | environment | threshold ({measure}) | first reached, per "
          "seed: episode (steps) | seeds that reached it | median episode | median steps |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (variant, algo, env), trials in groups.items():
        trials.sort()
        budget = budgets.get(env)
        reached = [hit for _, hit, _, _ in trials
                   if hit and (budget is None or hit[1] <= budget)]
        per_seed = ", ".join(cell(hit, best) for _, hit, _, best in trials)
        count = f"{len(reached)} of {len(trials)}"
        if budget is not None:
            count += f" within {budget:g} steps"
        medians = " | ".join(f"{statistics.median(hit[index] for hit in reached):g}"
                             if reached else "-" for index in (0, 1))
        print(f"| {variant} | {algo} | {env} | {thresholds[env]:g} | {per_seed} | {count} "
              f"| {medians} |")
    if args.plot:
        plot(groups, thresholds, measure, args.plot)


def plot(groups, thresholds, measure, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    envs = list(dict.fromkeys(env for _, _, env in groups))
    rows_of = {env: [(f"{algo.upper()} {variant}", trials)
                     for (variant, algo, group_env), trials in groups.items() if group_env == env]
               for env in envs}
    fig, axes = plt.subplots(len(envs), 2, squeeze=False, figsize=(
        11, sum(0.45 * len(rows) + 1.6 for rows in rows_of.values())),
        gridspec_kw={"height_ratios": [len(rows) + 2 for rows in rows_of.values()]})
    for env, panels in zip(envs, axes):
        rows = rows_of[env]
        # (hit, run) index 0 counts episodes, 1 environment steps; steps span decades across
        # algorithms (a 2000-step episode against a 20-step one), so their axis is logarithmic.
        for index, (ax, unit) in enumerate(zip(panels, ("episodes", "environment steps"))):
            # The longest run: a seed that never reached the threshold ran at most that long.
            edge = max(run[index] for _, trials in rows for _, _, run, _ in trials)
            hits = [hit[index] for _, trials in rows for _, hit, _, _ in trials if hit]
            low = 0 if index == 0 else min(hits + [edge]) / 2
            for y, (name, trials) in enumerate(rows):
                reached = [hit[index] for _, hit, _, _ in trials if hit]
                if reached:
                    ax.barh(y, statistics.median(reached) - low, left=low, color="tab:blue",
                            alpha=0.3)
                    ax.plot(reached, [y] * len(reached), "o", color="tab:blue")
                never = sum(1 for _, hit, _, _ in trials if not hit)
                if never:
                    ax.plot([edge], [y], "x", color="tab:red", markersize=9)
                    ax.annotate(f"{never} never", (edge, y), textcoords="offset points",
                                xytext=(-8, 5), ha="right", color="tab:red")
            if index == 1:
                ax.set_xscale("log")
            ax.set_xlim(low, edge * 1.15)
            ax.set_yticks(range(len(rows)), [name for name, _ in rows] if index == 0 else [])
            ax.set_ylim(len(rows) - 0.5, -0.9)  # the first row on top, room above it
            ax.set_xlabel(f"{unit} to first reach it (x: never)")
            ax.set_title(f"{env}: {measure} >= {thresholds[env]:g}")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


if __name__ == "__main__":
    main()
