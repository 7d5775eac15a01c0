#!/usr/bin/env python3
"""Training throughput of hdrl against the Python/PyTorch anchor (pyref) on the same workload.

Both run CartPole-v1 with D = 2000, k = 10 (QHD: D = 6000, k = 1), B = 32 (or --batch), one
update per environment step, one thread, the anchor's settings (raw observations, prior_scale 5),
for --steps steps. B = 1 is the online setting of a small device, where the anchor's time is
mostly its per-call overhead. The programs run interleaved, in a rotating order, --reps times, so that the
drifts of a shared machine fall on all of them alike; medians and their ratios are printed as
a markdown table.

Some machines set OPENBLAS_CORETYPE (and OPENBLAS_L2_SIZE) to pin OpenBLAS to an older kernel
for safety; the anchor runs without both, so that it gets the machine's best kernel (printed),
unless --keep-openblas-env is given.

Usage: python3 scripts/bench_vs_pyref.py --pyref PATH/TO/pyref.py [--hdrl build/native/bin/hdrl]...
           [--algos bqhd,qhd] [--batch 32] [--steps 5000] [--reps 5] [--python /usr/bin/python3]
"""
import argparse
import datetime
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path
import tempfile

ANCHOR_SETTINGS = ["--set", "obs_scale=", "--set", "prior_scale=5"]


OPENBLAS_PINS = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")
CORENAME = ("import ctypes, glob; lib = ctypes.CDLL(sorted(glob.glob("
            "'/usr/lib/*/openblas*/libopenblas*.so*'))[0]); "
            "lib.openblas_get_corename.restype = ctypes.c_char_p; "
            "print(lib.openblas_get_corename().decode())")


def pyref_env(keep_openblas_env):
    env = dict(os.environ)
    if not keep_openblas_env:
        for name in OPENBLAS_PINS:
            env.pop(name, None)
    return env


def run_pyref(python, pyref, algo, batch, steps, seed, env):
    cmd = [python, pyref, "--algo", algo, "--batch", str(batch), "--steps", str(steps), "--seed",
           str(seed), "--threads", "1"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True, env=env).stdout
    return json.loads(out.strip().splitlines()[-1])["steps_per_second"]


def run_hdrl(hdrl, algo, batch, steps, seed, scratch):
    out_dir = Path(scratch) / f"{Path(hdrl).parent.parent.name}-{algo}-{seed}"
    cmd = [hdrl, "train", "--algo", algo, "--env", "CartPole-v1", "--steps", str(steps),
           "--seed", str(seed), "--out", str(out_dir), "--overwrite", "--set",
           f"batch_size={batch}"] + ANCHOR_SETTINGS
    subprocess.run(cmd, capture_output=True, text=True, check=True)
    return json.loads((out_dir / "summary.json").read_text())["steps_per_second"]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--pyref", required=True, help="the anchor's pyref.py")
    p.add_argument("--hdrl", action="append", help="hdrl binaries to compare (repeatable)")
    p.add_argument("--python", default="/usr/bin/python3")
    p.add_argument("--algos", default="bqhd,qhd")
    p.add_argument("--batch", type=int, default=32, help="minibatch size B of both programs")
    p.add_argument("--steps", type=int, default=5000)
    p.add_argument("--reps", type=int, default=5)
    p.add_argument("--keep-openblas-env", action="store_true",
                   help="run the anchor with the machine's OPENBLAS_* pins as they are")
    a = p.parse_args()
    env = pyref_env(a.keep_openblas_env)
    kernel = subprocess.run([a.python, "-c", CORENAME], capture_output=True, text=True,
                            env=env).stdout.strip() or "unknown"
    binaries = a.hdrl or ["build/native/bin/hdrl"]
    for b in binaries:
        if not os.path.isfile(b):
            sys.exit(f"{b} does not exist: build it first")
    programs = [("pyref", None)] + [(f"hdrl ({Path(b).parent.parent.name} build)", b) for b in binaries]
    results = {(name, algo): [] for name, _ in programs for algo in a.algos.split(",")}
    with tempfile.TemporaryDirectory() as scratch:
        for rep in range(a.reps):
            for algo in a.algos.split(","):
                order = programs[rep % len(programs):] + programs[:rep % len(programs)]
                for name, binary in order:
                    sps = (run_pyref(a.python, a.pyref, algo, a.batch, a.steps, rep, env)
                           if binary is None
                           else run_hdrl(binary, algo, a.batch, a.steps, rep, scratch))
                    results[(name, algo)].append(sps)
                    print(f"rep {rep} {algo} {name}: {sps:.0f} steps/s", file=sys.stderr, flush=True)
    print(f"\nTraining steps/s, CartPole-v1, B = {a.batch}, {a.steps} steps, {a.reps} interleaved repetitions "
          f"(seeds 0-{a.reps - 1}), one thread, {datetime.date.today().isoformat()}; the anchor's "
          f"OpenBLAS kernel: {kernel}.\n")
    print("| algo | program | median steps/s | min | max | median / pyref median |")
    print("| --- | --- | --- | --- | --- | --- |")
    for algo in a.algos.split(","):
        base = statistics.median(results[("pyref", algo)])
        for name, _ in programs:
            values = results[(name, algo)]
            med = statistics.median(values)
            print(f"| {algo} | {name} | {med:.0f} | {min(values):.0f} | {max(values):.0f} | "
                  f"{med / base:.2f} |")


if __name__ == "__main__":
    main()
