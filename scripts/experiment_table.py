#!/usr/bin/env python3
"""Prints an experiment's aggregate (DIR/aggregate.json, from hdrl experiment) as a Markdown
table: the rows docs/REPRODUCTION.md quotes. With --by-length (the chain), one row per
algorithm and one column per chain length: seeds solved and the mean episode of solving, and
the mean wall seconds per run.

usage: experiment_table.py DIR [--by-length]
"""

import json
import sys
from pathlib import Path


def cell(metrics, name, digits=0, scale=1.0):
    spread = metrics.get(name)
    if not spread:
        return "-"
    text = f"{scale * spread['mean']:.{digits}f}"
    if spread["sd"] is not None:
        text += f" ± {scale * spread['sd']:.{digits}f}"
    return text


def solved_text(m):
    text = f"{round(m['solved']['mean'] * m['solved']['n'])} of {m['solved']['n']}"
    if "solved_episode" in m:
        text += f", at episode {m['solved_episode']['mean']:.0f}"
    return text


def print_by_length(experiment):
    groups = experiment["groups"]
    lengths = sorted({int(g["env"].split("-")[1]) for g in groups})
    # A tuning experiment has several variants of one algorithm: each gets its own row.
    several_variants = len({g["variant"] for g in groups}) > 1
    label = (lambda g: f"{g['variant']} {g['algo']}") if several_variants else (lambda g: g["algo"])
    rows = list(dict.fromkeys(label(g) for g in groups))
    cells = {(label(g), int(g["env"].split("-")[1])): g["metrics"] for g in groups}
    print("| algo | " + " | ".join(f"N = {n}" for n in lengths) + " |")
    print("| --- |" + " --- |" * len(lengths))
    for name in rows:
        row = []
        for n in lengths:
            m = cells.get((name, n))
            row.append(f"{solved_text(m)}; {m['wall_seconds']['mean']:.0f} s" if m else "-")
        print(f"| {name} | " + " | ".join(row) + " |")


def main():
    if len(sys.argv) not in (2, 3) or (len(sys.argv) == 3 and sys.argv[2] != "--by-length"):
        sys.exit(__doc__)
    experiment = json.loads((Path(sys.argv[1]) / "aggregate.json").read_text())
    if len(sys.argv) == 3:
        print_by_length(experiment)
        return
    print("| variant | algo | env | seeds | final return (mean ± sd) | 95% interval | per seed "
          "| wall s | µs/step (median) | speed-up | solved |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for group in experiment["groups"]:
        m = group["metrics"]
        final = m["final_return"]
        low, high = final["ci95"]
        interval = f"{low:.0f} to {high:.0f}" if low is not None else "-"
        per_seed = ", ".join(f"{v:.0f}" for v in final["values"])
        speedup = f"{m['speedup']['median']:.2f}x" if "speedup" in m else "-"
        solved = solved_text(m) if "solved" in m else "-"
        print(f"| {group['variant']} | {group['algo']} | {group['env']} | {group['trials']} "
              f"| {cell(m, 'final_return')} | {interval} | {per_seed} "
              f"| {m['wall_seconds']['mean']:.0f} | {m['us_per_step']['median']:.0f} "
              f"| {speedup} | {solved} |")


if __name__ == "__main__":
    main()
