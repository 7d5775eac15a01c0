#!/usr/bin/env python3
"""Counts, per group of an experiment's trials (DIR/trials/VARIANT/ALGO/ENV/seed-S), the
episodes that returned at least --min-return, the first such episode, and the episode
lengths: what a sparse task's 20-episode average of 0 hides. Prints a Markdown table.

usage: episode_counts.py DIR [--min-return R] [--after N] [--per-seed]
  --min-return R  what counts (default: any positive return)
  --after N       only the episodes after the Nth: how often a run still misses once it learned
  --per-seed      a row for each trial rather than each group of seeds
"""

import argparse
import csv
from pathlib import Path

from trial_files import trial_files


def counts(episode_return, min_return):
    return episode_return > 0 if min_return is None else episode_return >= min_return


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory", type=Path)
    parser.add_argument("--min-return", type=float, default=None)
    parser.add_argument("--after", type=int, default=0)
    parser.add_argument("--per-seed", action="store_true")
    args = parser.parse_args()

    groups = {}
    for variant, algo, env, seed, episodes_file in trial_files(args.directory, "episodes.csv"):
        with episodes_file.open() as f:
            rows = [r for r in csv.DictReader(f) if int(r["episode"]) > args.after]
        if not rows:
            raise SystemExit(f"{episodes_file}: no episodes after episode {args.after}")
        counted = [r for r in rows if counts(float(r["return"]), args.min_return)]
        group = (variant, algo, f"{env} {seed}" if args.per_seed else env)
        groups.setdefault(group, []).append({
            "seed": seed,
            "reached": [int(r["episode"]) for r in counted],
            "lengths": [int(r["length"]) for r in rows],
            "reached_lengths": [int(r["length"]) for r in counted]})
    if not groups:
        raise SystemExit(f"{args.directory}: no finished trials under trials/")

    threshold = "> 0" if args.min_return is None else f">= {args.min_return:g}"
    after = f" after episode {args.after}" if args.after else ""
    print(f"| variant | algo | env | episodes returning {threshold}{after} | first (seed: episode)"
          " | mean length | longest | their mean length |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (variant, algo, env), trials in groups.items():
        episodes = sum(len(t["lengths"]) for t in trials)
        reached = sum(len(t["reached"]) for t in trials)
        first = ", ".join(f"{t['seed']}: {t['reached'][0]}" for t in trials if t["reached"]) or "-"
        lengths = [n for t in trials for n in t["lengths"]]
        reached_lengths = [n for t in trials for n in t["reached_lengths"]]
        their_length = (f"{sum(reached_lengths) / len(reached_lengths):.0f}"
                        if reached_lengths else "-")
        print(f"| {variant} | {algo} | {env} | {reached} of {episodes} | {first} "
              f"| {sum(lengths) / len(lengths):.0f} | {max(lengths)} | {their_length} |")


if __name__ == "__main__":
    main()
