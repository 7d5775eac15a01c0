#!/usr/bin/env python3
"""Reruns a few trials of a committed experiment and checks that every result but the times
is what docs/results holds, to the last bit: the check that a change of the code kept
behaviour. Each TRIAL is EXPERIMENT:VARIANT:ALGO:ENV:SEED (VARIANT "default" for an
experiment without variants). The trial runs through `hdrl experiment`, on a copy of the
experiment's file cut down to that variant, so it is the same trial as the committed one.

usage: check_results.py HDRL_BINARY TRIAL [TRIAL ...]
exit status: 0 if every trial matches, 1 otherwise.
"""

import json
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Metrics that measure the machine rather than the learning.
TIMES = {"wall_seconds", "us_per_step", "speedup", "seconds_per_episode"}


def experiment_file_with_one_variant(name, variant, directory):
    text = (ROOT / "experiments" / f"{name}.toml").read_text()
    spec = tomllib.loads(text)
    if "variants" not in spec:
        if variant != "default":
            sys.exit(f"{name} has no variants: name 'default'")
        (directory / f"{name}.toml").write_text(text)
        return
    kept = [dict(v) for v in spec["variants"] if v["name"] == variant]
    if not kept:
        sys.exit(f"{name} has no variant '{variant}'")
    # The baseline variant of a speed-up ratio is kept too, so that the ratio exists.
    baseline = spec.get("baseline")
    kept += [dict(v) for v in spec["variants"] if v["name"] == baseline and v["name"] != variant]
    # A variant's config file is relative to the experiment's file, which moves to `directory`.
    for v in kept:
        if "config" in v:
            v["config"] = str((ROOT / "experiments" / v["config"]).resolve())
    head = text.split("[[variants]]")[0]
    variants = "".join("\n[[variants]]\n" + "".join(f"{key} = {json.dumps(value)}\n"
                                                    for key, value in v.items())
                       for v in kept)
    quick = text[text.index("[quick]"):] if "[quick]" in text else ""
    (directory / f"{name}.toml").write_text(head.replace(quick, "") + variants + "\n" + quick)


def values_of_seed(group, seed):
    """One seed's value of every metric of an aggregate's group. A metric with fewer values than
    the group has seeds (solved_episode) holds them for the solved seeds alone."""
    index = group["seeds"].index(seed)
    solved = [s for s, flag in zip(group["seeds"], group["metrics"].get("solved", {}).get(
        "values", [])) if flag == 1.0]
    values = {}
    for metric, spread in group["metrics"].items():
        if len(spread["values"]) == len(group["seeds"]):
            values[metric] = spread["values"][index]
        elif seed in solved:
            values[metric] = spread["values"][solved.index(seed)]
    return values


def committed_values(name, variant, algo, env, seed):
    aggregate = json.loads((ROOT / "docs" / "results" / name / "aggregate.json").read_text())
    for group in aggregate["groups"]:
        if (group["variant"], group["algo"], group["env"]) == (variant, algo, env):
            return values_of_seed(group, seed)
    sys.exit(f"docs/results/{name} holds no group {variant} {algo} {env}")


def rerun_values(binary, name, variant, algo, env, seed):
    with tempfile.TemporaryDirectory() as scratch:
        scratch = Path(scratch)
        experiment_file_with_one_variant(name, variant, scratch)
        subprocess.run([binary, "experiment", name, "--experiments", str(scratch), "--seeds",
                        str(seed + 1), "--algos", algo, "--envs", env, "--jobs", "1", "--no-plot",
                        "--out", str(scratch / "out")], check=True, stdout=subprocess.DEVNULL)
        aggregate = json.loads((scratch / "out" / "aggregate.json").read_text())
    for group in aggregate["groups"]:
        if group["variant"] == variant:
            return values_of_seed(group, seed)
    sys.exit(f"the rerun of {name} produced no group {variant}")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    binary, trials = sys.argv[1], sys.argv[2:]
    mismatches = 0
    for trial in trials:
        name, variant, algo, env, seed = trial.split(":")
        committed = committed_values(name, variant, algo, env, int(seed))
        rerun = rerun_values(binary, name, variant, algo, env, int(seed))
        # A metric the committed aggregate predates (a newer build's addition) is no change.
        metrics = committed.keys() - TIMES
        differing = sorted(m for m in metrics if committed.get(m) != rerun.get(m))
        compared = len(metrics)
        if differing:
            mismatches += 1
            details = ", ".join(f"{m}: {committed[m]} committed, {rerun.get(m)} now"
                                for m in differing)
            print(f"DIFFERS {trial}: {details}")
        else:
            print(f"same    {trial}: {compared} results identical")
    print(f"{len(trials) - mismatches} of {len(trials)} trials identical")
    sys.exit(1 if mismatches else 0)


if __name__ == "__main__":
    main()
