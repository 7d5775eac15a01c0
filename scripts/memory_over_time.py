#!/usr/bin/env python3
"""The resident memory of one `hdrl train` run over its steps, for the README's memory figure.

Starts `HDRL train --algo ALGO --env ENV --steps STEPS --seed 0` (the algorithm's defaults),
reads the process's VmRSS from /proc every --every seconds together with the run's steps so far
(the last row of its episodes.csv), and writes OUT.csv (seconds, total_steps, rss_mib) and
OUT.png. The replay buffer stores raw observations and fills within its capacity (100 000
transitions by default), so after that the curve should be flat.

It prints the range of the samples once the buffer is full and the run's peak: the kernel's
high-water mark (VmHWM) at the last sample, which also counts what happened between samples.

Usage: memory_over_time.py HDRL OUT [--algo bqhd] [--env CartPole-long] [--steps 1000000]
"""
import argparse
import csv
import os
import subprocess
import tempfile
import time


def status_mib(pid, field):
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith(field):
                    return int(line.split()[1]) / 1024.0
    except FileNotFoundError:  # it has just exited
        pass
    return None


def rss_mib(pid):
    return status_mib(pid, "VmRSS:")


def high_water_mib(pid):
    """VmHWM: the most the process has held since its exec (a fork's rusage would also count
    the pages of this Python, which the child held until it exec'd hdrl)."""
    return status_mib(pid, "VmHWM:")


def steps_so_far(episodes_csv):
    try:
        with open(episodes_csv, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 4096))
            rows = [row for row in f.read().decode().splitlines() if row and row[0].isdigit()]
    except FileNotFoundError:
        return 0
    return int(rows[-1].split(",")[3]) if rows else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("hdrl")
    parser.add_argument("out")
    parser.add_argument("--algo", default="bqhd")
    parser.add_argument("--env", default="CartPole-long")
    parser.add_argument("--steps", type=int, default=1_000_000)
    parser.add_argument("--every", type=float, default=2.0, help="seconds between samples")
    parser.add_argument("--full-after", type=int, default=100_000,
                        help="steps after which the replay buffer is full (its capacity)")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as run:
        process = subprocess.Popen(
            [args.hdrl, "train", "--algo", args.algo, "--env", args.env, "--steps", str(args.steps),
             "--seed", "0", "--out", run], stdout=subprocess.DEVNULL)
        start = time.monotonic()
        samples = []
        peak = 0.0
        while process.poll() is None:
            rss = rss_mib(process.pid)
            if rss is not None:
                samples.append((time.monotonic() - start, steps_so_far(f"{run}/episodes.csv"), rss))
            peak = max(peak, high_water_mib(process.pid) or 0.0)
            time.sleep(args.every)
        if process.returncode != 0:
            raise SystemExit(f"hdrl train exited with {process.returncode}")

    with open(f"{args.out}.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["seconds", "total_steps", "rss_mib"])
        writer.writerows((f"{s:.1f}", steps, f"{rss:.1f}") for s, steps, rss in samples)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(figsize=(6, 3.2))
    axes.plot([steps for _, steps, _ in samples], [rss for _, _, rss in samples])
    axes.set_xlabel("environment steps")
    axes.set_ylabel("resident memory (MiB)")
    axes.set_ylim(bottom=0)
    axes.set_title(f"{args.algo} on {args.env}, defaults, seed 0")
    figure.tight_layout()
    figure.savefig(f"{args.out}.png", dpi=120)
    after_fill = [rss for _, steps, rss in samples if steps >= args.full_after]
    if after_fill:
        print(f"after {args.full_after} steps: {min(after_fill):.1f} to {max(after_fill):.1f} MiB "
              f"over {len(after_fill)} samples")
    print(f"peak resident memory: {peak:.2f} MiB ({peak * 1024 * 1024 / 1e6:.2f} MB)")


if __name__ == "__main__":
    main()
