#!/usr/bin/env python3
"""Plot a run's learning curve: DIR/episodes.csv -> DIR/learning_curve.png.

Each episode's return, and the 20-episode moving average the paper reports.
Usage: python3 scripts/plot_learning_curve.py DIR [DIR ...]
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# hdrl's kAverageWindow (include/hdrl/run/moving_average.hpp): the paper's 20-episode average.
AVERAGE_WINDOW = 20


def moving_average(values, window):
    out = []
    for i in range(len(values)):
        chunk = values[max(0, i - window + 1): i + 1]
        out.append(sum(chunk) / len(chunk))
    return out


def plot(run_dir: Path) -> Path:
    episodes_csv = run_dir / "episodes.csv"
    if not episodes_csv.is_file():
        sys.exit(f"plot_learning_curve: {episodes_csv} does not exist")
    with episodes_csv.open() as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_learning_curve: {episodes_csv} holds no episodes")
    episodes = [int(r["episode"]) for r in rows]
    returns = [float(r["return"]) for r in rows]
    title = run_dir.name
    summary = run_dir / "summary.json"
    if summary.is_file():
        s = json.loads(summary.read_text())
        title = f"{s['algo'].upper()} on {s['env']} (seed {s['seed']})"
    fig, ax = plt.subplots(figsize=(7, 4), dpi=120)
    ax.plot(episodes, returns, color="tab:blue", alpha=0.3, linewidth=0.8, label="return")
    ax.plot(episodes, moving_average(returns, AVERAGE_WINDOW), color="tab:blue", linewidth=2,
            label=f"{AVERAGE_WINDOW}-episode moving average")
    ax.set_xlabel("episode")
    ax.set_ylabel("return")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
    fig.tight_layout()
    out = run_dir / "learning_curve.png"
    fig.savefig(out)
    plt.close(fig)
    return out


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    for arg in argv[1:]:
        print(f"wrote {plot(Path(arg))}")


if __name__ == "__main__":
    main(sys.argv)
