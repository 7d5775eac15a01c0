#!/usr/bin/env python3
"""Training steps/s of two or more builds side by side: the portable build against the native one.

Runs each build's training_step_bench (one CartPole-long step of an algorithm with its minibatch
update) for the given algorithms, the builds interleaved in a rotating order, --reps times, so
that the drifts of a shared machine fall on all of them alike. Prints each build's kernel path
(its hdrl --version, beside the benchmark in bin/), and a markdown table of CPU-time medians
and their ratio to the first build.

Usage: python3 scripts/bench_builds.py build/release/bin/training_step_bench
           build/native/bin/training_step_bench [--algos bqhd,qhd] [--reps 5] [--min-time 1]
"""
import argparse
import json
import statistics
import subprocess
from pathlib import Path


def steps_per_second(bench, algos, min_time):
    command = [str(bench), f"--benchmark_filter=BM_TrainingStep/({'|'.join(algos)})$",
               f"--benchmark_min_time={min_time}", "--benchmark_format=json"]
    report = json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout)
    return {run["name"].split("/")[-1]: run["items_per_second"] for run in report["benchmarks"]}


def version_of(hdrl):
    """hdrl --version, which names the kernel path, where the build has one that does."""
    if not hdrl.exists():
        return "no hdrl beside it"
    result = subprocess.run([str(hdrl), "--version"], capture_output=True, text=True)
    return result.stdout.strip() if result.returncode == 0 else "its hdrl has no --version"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("benches", nargs="+", type=Path, help="training_step_bench of each build")
    parser.add_argument("--algos", default="bqhd,qhd")
    parser.add_argument("--reps", type=int, default=5)
    parser.add_argument("--min-time", type=float, default=1.0, help="seconds per measurement")
    args = parser.parse_args()
    algos = args.algos.split(",")

    for bench in args.benches:
        print(f"{bench}: {version_of(bench.parent / 'hdrl')}")
    samples = {(bench, algo): [] for bench in args.benches for algo in algos}
    for rep in range(args.reps):
        order = args.benches[rep % len(args.benches):] + args.benches[:rep % len(args.benches)]
        for bench in order:
            for algo, rate in steps_per_second(bench, algos, args.min_time).items():
                samples[(bench, algo)].append(rate)

    print("\n| algo | build | median steps/s | ratio to the first |")
    print("| --- | --- | --- | --- |")
    for algo in algos:
        first = statistics.median(samples[(args.benches[0], algo)])
        for bench in args.benches:
            median = statistics.median(samples[(bench, algo)])
            print(f"| {algo} | {bench} | {median:.0f} | {median / first:.2f} |")


if __name__ == "__main__":
    main()
