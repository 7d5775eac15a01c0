#!/usr/bin/env python3
"""BQHD's training step against each of its sizes, one at a time, for the README's cost curves.

Runs roofline_bench on one shape per point, around W32 (D 2000, k 10, m 2, n 4, B 32): D from
1000 to 16000, k from 1 to 32, B from 1 to 256, the replay buffer from 1e3 to 1e6 transitions
(full before timing) and the observation's size n from 4 to 2500 (dense). Every point is one
process, so a point's step time and its bound (roofline_bench's) are measured together. Writes
OUT.csv (variable, value, step_us, bound_us, steps_per_second) and OUT.png (steps/s and the
bound's steps/s against each variable, log axes), and prints the slope of log(step time)
against log(value) for each variable: 1 is linear, 0 flat.

Usage: cost_curves.py ROOFLINE_BENCH OUT [--min-time 0.5]
"""
import argparse
import csv
import json
import math
import subprocess

W32 = {"D": 2000, "k": 10, "n": 4, "B": 32, "R": None}
SWEEPS = {
    "D": [1000, 2000, 4000, 8000, 16000],
    "k": [1, 2, 4, 8, 16, 32],
    "B": [1, 4, 16, 32, 64, 128, 256],
    "R": [1000, 10000, 100000, 1000000],
    "n": [4, 16, 100, 500, 2500],
}
LABELS = {"D": "dimensionality D", "k": "sub-models k", "B": "minibatch B",
          "R": "replay buffer, transitions", "n": "observation size n"}


def shape_argument(sizes):
    fields = ["bqhd", sizes["D"], sizes["k"], 2, sizes["n"], sizes["B"]]
    if sizes["R"] is not None:
        fields.append(sizes["R"])
    return "--shape=" + ",".join(str(f) for f in fields)


def measure(bench, sizes, min_time):
    out = subprocess.run([bench, shape_argument(sizes), f"--benchmark_min_time={min_time}",
                          "--benchmark_format=json"], check=True, capture_output=True,
                         text=True).stdout
    report = json.loads(out[out.index("{\n"):])  # the roofline's table comes first
    run = report["benchmarks"][0]
    return run["real_time"], run["bound_us"]


def slope(values, times):
    xs = [math.log(v) for v in values]
    ys = [math.log(t) for t in times]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(SWEEPS), figsize=(4 * len(SWEEPS), 3.6))
    for ax, variable in zip(axes, SWEEPS):
        points = [r for r in rows if r["variable"] == variable]
        values = [r["value"] for r in points]
        ax.loglog(values, [r["steps_per_second"] for r in points], "o-", label="measured")
        ax.loglog(values, [1e6 / r["bound_us"] for r in points], "--", label="bound")
        ax.set_xlabel(LABELS[variable])
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("BQHD training steps/s")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("bench", help="a build's bench/roofline_bench")
    p.add_argument("out", help="OUT.csv and OUT.png are written")
    p.add_argument("--min-time", type=float, default=0.5)
    a = p.parse_args()
    rows = []
    for variable, values in SWEEPS.items():
        for value in values:
            step_us, bound_us = measure(a.bench, dict(W32, **{variable: value}), a.min_time)
            rows.append({"variable": variable, "value": value, "step_us": round(step_us, 2),
                         "bound_us": round(bound_us, 2),
                         "steps_per_second": round(1e6 / step_us, 1)})
            print(f"{variable} = {value}: {step_us:.1f} us a step, bound {bound_us:.1f} us",
                  flush=True)
    with open(a.out + ".csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    plot(rows, a.out + ".png")
    for variable, values in SWEEPS.items():
        times = [r["step_us"] for r in rows if r["variable"] == variable]
        print(f"slope of log(step time) against log({variable}): {slope(values, times):.2f}")


if __name__ == "__main__":
    main()
