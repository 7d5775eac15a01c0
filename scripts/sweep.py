#!/usr/bin/env python3
"""Run `hdrl train` over algorithms x variants x seeds and tabulate the results.

Every (variant, algorithm, seed) that has no summary.json yet is trained, JOBS at a time; a
rerun skips finished runs, so an interrupted sweep resumes where it stopped. Then OUT/table.md
gets the 20-episode moving average at the last episode (mean, standard deviation and each
seed's value), the median wall time and steps/s, with --reach R the first episode at which
each seed's moving average reached R, and, with --plot, OUT/curves.png the learning
curves (mean and min-max over seeds).

A variant is NAME[@ALGO,ALGO...]:KEY=VALUE,KEY=VALUE...: config overrides (hdrl train --set)
for the named algorithms only (all when no @ is given). NAME: alone means the defaults.

Example (docs/REPRODUCTION.md):
  python3 scripts/sweep.py --env CartPole-long --episodes 400 --seeds 5 --algos qhd,tqhd,bqhd \\
      --variant hdrl: --variant paper@tqhd,bqhd:prior_scale=5 --out results/cartpole-long --plot \\
      --reach 1000
"""
import argparse
import csv
import datetime
import json
import platform
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

WINDOW = 20


def parse_variant(text):
    head, _, sets = text.partition(":")
    name, _, algos = head.partition("@")
    if not name:
        raise argparse.ArgumentTypeError(f"variant '{text}' has no name")
    return {"name": name, "algos": [a for a in algos.split(",") if a] or None,
            "sets": [s for s in sets.split(",") if s]}


def run_dir(out, variant, algo, seed):
    return out / "runs" / variant["name"] / algo / f"seed{seed}"


def train(a, variant, algo, seed):
    d = run_dir(a.out, variant, algo, seed)
    if (d / "summary.json").is_file():
        return f"{variant['name']}/{algo}/seed{seed}: finished before"
    cmd = [a.hdrl, "train", "--algo", algo, "--env", a.env, "--episodes", str(a.episodes),
           "--seed", str(seed), "--out", str(d), "--overwrite"]
    for s in variant["sets"]:
        cmd += ["--set", s]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{result.stdout}{result.stderr}")
    return result.stdout.splitlines()[0]


def moving_average(values):
    return [statistics.fmean(values[max(0, i - WINDOW + 1): i + 1]) for i in range(len(values))]


def summarize(a, variant, algo):
    finals, walls, rates, curves = [], [], [], []
    for seed in a.seed_list:
        d = run_dir(a.out, variant, algo, seed)
        summary = json.loads((d / "summary.json").read_text())
        finals.append(summary["mean_return_last20"])
        walls.append(summary["wall_seconds"])
        rates.append(summary["steps_per_second"])
        with (d / "episodes.csv").open() as f:
            curves.append(moving_average([float(r["return"]) for r in csv.DictReader(f)]))
    reached = [next((i + 1 for i, v in enumerate(c) if v >= a.reach), None) if a.reach else None
               for c in curves]
    return {"variant": variant["name"], "algo": algo, "finals": finals, "reached": reached,
            "mean": statistics.fmean(finals),
            "std": statistics.stdev(finals) if len(finals) > 1 else 0.0,
            "wall": statistics.median(walls), "rate": statistics.median(rates), "curves": curves}


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def write_table(a, rows):
    seeds = f"{a.seed_list[0]}-{a.seed_list[-1]}" if len(a.seed_list) > 1 else str(a.seed_list[0])
    lines = [
        f"{a.env}, {a.episodes} episodes, seeds {seeds}: 20-episode moving average at the last "
        f"episode (mean and standard deviation over seeds, then each seed's value).",
        "",
        "| variant | algo | mean | std | per seed | median wall s | median steps/s |"
        + (f" first episode at >= {a.reach:g}, per seed |" if a.reach else ""),
        "| --- | --- | --- | --- | --- | --- | --- |" + (" --- |" if a.reach else ""),
    ]
    for r in rows:
        per_seed = ", ".join(f"{v:.0f}" for v in r["finals"])
        lines.append(f"| {r['variant']} | {r['algo']} | {r['mean']:.0f} | {r['std']:.0f} | "
                     f"{per_seed} | {r['wall']:.0f} | {r['rate']:.0f} |"
                     + (" " + ", ".join("never" if e is None else str(e) for e in r["reached"]) + " |"
                        if a.reach else ""))
    lines += ["", f"{datetime.date.today().isoformat()}, {platform.machine()} {cpu_model()}, "
              f"`python3 {' '.join(sys.argv)}`"]
    text = "\n".join(lines) + "\n"
    (a.out / "table.md").write_text(text)
    return text


def plot(a, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = list(dict.fromkeys(r["variant"] for r in rows))
    fig, axes = plt.subplots(1, len(names), figsize=(6 * len(names), 4), dpi=110, sharey=True,
                             squeeze=False)
    for ax, name in zip(axes[0], names):
        for r in (r for r in rows if r["variant"] == name):
            n = min(len(c) for c in r["curves"])
            x = range(1, n + 1)
            ax.plot(x, [statistics.fmean(c[i] for c in r["curves"]) for i in range(n)],
                    label=r["algo"].upper())
            ax.fill_between(x, [min(c[i] for c in r["curves"]) for i in range(n)],
                            [max(c[i] for c in r["curves"]) for i in range(n)], alpha=0.2)
        ax.set_title(f"{a.env}: {name}")
        ax.set_xlabel("episode")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left")
    axes[0][0].set_ylabel(f"{WINDOW}-episode moving average\n(mean, min-max over seeds)")
    fig.tight_layout()
    fig.savefig(a.out / "curves.png")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    p.add_argument("--hdrl", default="build/native/bin/hdrl")
    p.add_argument("--env", required=True)
    p.add_argument("--algos", required=True, help="comma-separated, e.g. qhd,tqhd,bqhd")
    p.add_argument("--episodes", type=int, required=True)
    p.add_argument("--seeds", type=int, default=5, help="seeds 0..N-1 (with --first-seed)")
    p.add_argument("--first-seed", type=int, default=0)
    p.add_argument("--variant", type=parse_variant, action="append")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--plot", action="store_true")
    p.add_argument("--reach", type=float, default=None,
                   help="also tabulate the first episode whose moving average reaches this value")
    a = p.parse_args()
    if not Path(a.hdrl).is_file():
        sys.exit(f"{a.hdrl} does not exist: build it first (cmake --preset native && "
                 f"cmake --build --preset native --target hdrl)")
    a.seed_list = list(range(a.first_seed, a.first_seed + a.seeds))
    variants = a.variant or [parse_variant("defaults:")]
    algos = a.algos.split(",")
    work = [(v, algo) for v in variants for algo in algos if v["algos"] is None or algo in v["algos"]]
    a.out.mkdir(parents=True, exist_ok=True)
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = [pool.submit(train, a, v, algo, seed) for v, algo in work for seed in a.seed_list]
        for i, f in enumerate(futures, 1):
            print(f"[{i}/{len(futures)}] {f.result()}", flush=True)
    rows = [summarize(a, v, algo) for v, algo in work]
    print(write_table(a, rows))
    if a.plot:
        plot(a, rows)
        print(f"wrote {a.out / 'curves.png'}")


if __name__ == "__main__":
    main()
