#!/usr/bin/env python3
"""How a trained agent's greedy episodes on CartPole end: at the step cap, with the cart at the
track's edge (|x| >= 2.4), or with the pole fallen (|theta| >= 12 degrees). For each run
directory the saved agent is exported as C (`hdrl export`, the ensemble's majority vote),
compiled, and played on fresh episodes of the run's environment from hdrl's Python module.
Prints one line per run: the counts, and each early end's length and final cart position.

usage: cartpole_episode_ends.py RUN_DIR [RUN_DIR ...] [--build build/release] [--env CartPole-long]
                                [--episodes 8] [--first-seed 1000]
"""

import argparse
import ctypes
import math
import subprocess
import sys
import tempfile
from pathlib import Path

# Gymnasium's CartPole termination bounds.
X_LIMIT = 2.4
THETA_LIMIT = 12 * 2 * math.pi / 360


def compiled_policy(hdrl, run_dir, workdir):
    subprocess.run([str(hdrl), "export", "--checkpoint", str(run_dir), "--out", str(workdir)],
                   check=True, capture_output=True)
    library = workdir / "policy.so"
    subprocess.run(["cc", "-std=c99", "-O2", "-shared", "-fPIC", str(workdir / "hdrl_policy.c"),
                    "-lm", "-o", str(library)], check=True)
    policy = ctypes.CDLL(str(library))
    policy.hdrl_policy_act.argtypes = [ctypes.POINTER(ctypes.c_float)]
    return policy


def play(module, policy, env_name, seed):
    """One greedy episode: its length and final observation."""
    env = module.make_env(env_name)
    observation, _ = env.reset(seed=seed)
    length = 0
    while True:
        values = (ctypes.c_float * len(observation))(*observation)
        observation, _, terminated, truncated, _ = env.step(policy.hdrl_policy_act(values))
        length += 1
        if terminated or truncated:
            return length, list(observation)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--build", type=Path, default=Path("build/release"))
    parser.add_argument("--env", default="CartPole-long")
    parser.add_argument("--episodes", type=int, default=8)
    parser.add_argument("--first-seed", type=int, default=1000)
    args = parser.parse_args()
    sys.path.insert(0, str(args.build / "python"))
    import hdrl as module

    for run_dir in args.runs:
        with tempfile.TemporaryDirectory() as workdir:
            policy = compiled_policy(args.build / "bin" / "hdrl", run_dir, Path(workdir))
            ends = {"cap": 0, "cart at the edge": 0, "pole fallen": 0}
            early = []
            for seed in range(args.first_seed, args.first_seed + args.episodes):
                length, (x, _, theta, _) = play(module, policy, args.env, seed)
                if abs(x) >= X_LIMIT:
                    ends["cart at the edge"] += 1
                elif abs(theta) >= THETA_LIMIT:
                    ends["pole fallen"] += 1
                else:
                    ends["cap"] += 1
                    continue
                early.append(f"{length} steps, x = {x:.2f}")
        counts = ", ".join(f"{what}: {count}" for what, count in ends.items())
        print(f"{run_dir}: {counts}" + (f" ({'; '.join(early)})" if early else ""))


if __name__ == "__main__":
    main()
