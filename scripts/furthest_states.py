#!/usr/bin/env python3
"""How deep each trial of a Chain or DeepSea experiment explored (DIR/trials/VARIANT/ALGO/ENV/
seed-S/episodes.csv and its furthest_state column): the furthest state any episode reached,
the first episode that reached it, how many episodes reached it, and how many of the last
episodes got no further than a shallow state. Unfinished trials count the episodes they have.
Prints a Markdown table, a row per trial.

usage: furthest_states.py DIR [--last N] [--shallow S]
  --last N     the late episodes counted (default 1000)
  --shallow S  what counts as shallow: a furthest state of at most S (default 2)
"""

import argparse
import csv
from pathlib import Path

from trial_files import trial_files


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory", type=Path)
    parser.add_argument("--last", type=int, default=1000)
    parser.add_argument("--shallow", type=int, default=2)
    args = parser.parse_args()

    trials = list(trial_files(args.directory, "episodes.csv"))
    if not trials:
        raise SystemExit(f"{args.directory}: no trials under trials/")
    print(f"| variant | algo | env | seed | episodes | furthest state | first reached at episode "
          f"| episodes that reached it | of the last {args.last}, at most state {args.shallow} |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for variant, algo, env, seed, episodes_file in trials:
        with episodes_file.open() as f:
            rows = list(csv.DictReader(f))
        if not rows or "furthest_state" not in rows[0]:
            raise SystemExit(f"{episodes_file}: no furthest_state column (not a Chain or DeepSea "
                             "run) or no episodes")
        states = [int(r["furthest_state"]) for r in rows]
        furthest = max(states)
        late = states[-args.last:]
        shallow = sum(state <= args.shallow for state in late)
        print(f"| {variant} | {algo} | {env} | {seed.removeprefix('seed-')} | {len(states)} "
              f"| {furthest} | {states.index(furthest) + 1} | {states.count(furthest)} "
              f"| {shallow} of {len(late)} |")


if __name__ == "__main__":
    main()
