#!/usr/bin/env python3
"""Draws an experiment's plots from DIR/aggregate.json and DIR/curves.csv (hdrl experiment
writes both, then runs this), and the frontier from the trials' episodes.csv under DIR/trials/.
One PNG per name in the experiment's "plots" list, in the paper's style: the 20-episode moving
average, its mean over seeds as a line, one standard deviation either side shaded.

usage: plot_experiment.py DIR
"""

import csv
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DQN = {"ddqn", "tdqn", "bdqn"}


def label(group, experiment):
    """The algorithm's name, and the variant's when the experiment has more than one."""
    algo = group["algo"].upper()
    if group["variant"] == "default":
        return algo
    algos = {g["algo"] for g in experiment["groups"]}
    return group["variant"] if len(algos) == 1 else f"{algo} {group['variant']}"


def style(group):
    """DQN baselines dashed, HDC agents solid: the paper's two families at a glance."""
    return "--" if group["algo"] in DQN else "-"


def read_curves(directory):
    curves = defaultdict(lambda: defaultdict(list))
    with open(directory / "curves.csv", newline="") as f:
        for row in csv.DictReader(f):
            key = (row["variant"], row["algo"], row["env"])
            for column in ("episode", "mean", "sd", "wall_seconds_mean"):
                text = row[column]
                curves[key][column].append(float(text) if text else 0.0)
    return curves


def envs_of(experiment):
    return list(dict.fromkeys(g["env"] for g in experiment["groups"]))


def figure_per_env(experiment, height=4.0):
    envs = envs_of(experiment)
    fig, axes = plt.subplots(1, len(envs), figsize=(5.5 * len(envs), height), squeeze=False)
    return envs, fig, axes[0]


def plot_curves(experiment, curves, x_column, x_label, path):
    envs, fig, axes = figure_per_env(experiment)
    for env, ax in zip(envs, axes):
        for group in (g for g in experiment["groups"] if g["env"] == env):
            curve = curves[(group["variant"], group["algo"], env)]
            x = curve[x_column]
            mean, sd = curve["mean"], curve["sd"]
            (line,) = ax.plot(x, mean, style(group), label=label(group, experiment), lw=1.5)
            ax.fill_between(x, [m - s for m, s in zip(mean, sd)],
                            [m + s for m, s in zip(mean, sd)], color=line.get_color(), alpha=0.15)
        ax.set_title(env)
        ax.set_xlabel(x_label)
        ax.set_ylabel("return (20-episode moving average)")
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    save(fig, experiment, path)


def metric(group, name):
    return group["metrics"].get(name)


def error_bar(spread):
    """Half-widths of the 95% interval, or none for a single seed."""
    low, high = spread["ci95"]
    if low is None:
        return None
    return [[spread["mean"] - low], [high - spread["mean"]]]


def plot_final_return(experiment, path):
    envs, fig, axes = figure_per_env(experiment)
    for env, ax in zip(envs, axes):
        groups = [g for g in experiment["groups"] if g["env"] == env]
        for i, group in enumerate(groups):
            spread = metric(group, "final_return")
            ax.bar(i, spread["mean"], yerr=error_bar(spread), capsize=4,
                   hatch="//" if group["algo"] in DQN else None, alpha=0.8)
        ax.set_xticks(range(len(groups)), [label(g, experiment) for g in groups], rotation=30)
        ax.set_title(env)
        ax.set_ylabel("return at the last episode (mean, 95% interval)")
        ax.grid(alpha=0.3, axis="y")
    save(fig, experiment, path)


def plot_final_vs_value(experiment, path):
    envs, fig, axes = figure_per_env(experiment)
    for env, ax in zip(envs, axes):
        by_algo = defaultdict(list)
        for group in (g for g in experiment["groups"] if g["env"] == env):
            by_algo[group["algo"]].append(group)
        for algo, groups in by_algo.items():
            groups.sort(key=lambda g: g["value"])
            x = [g["value"] for g in groups]
            spreads = [metric(g, "final_return") for g in groups]
            mean = [s["mean"] for s in spreads]
            (line,) = ax.plot(x, mean, "o-", label=algo.upper())
            if spreads[0]["ci95"][0] is not None:
                ax.fill_between(x, [s["ci95"][0] for s in spreads], [s["ci95"][1] for s in spreads],
                                color=line.get_color(), alpha=0.15)
        if min(x) >= 0 and max(x) > 50 * max(min(v for v in x if v > 0), 1e-9):
            ax.set_xscale("symlog", linthresh=1)
        ax.set_title(env)
        ax.set_xlabel(experiment["variable"] or "value")
        ax.set_ylabel("return at the last episode (mean, 95% interval)")
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    save(fig, experiment, path)


def plot_step_time(experiment, path):
    groups = experiment["groups"]
    fig, ax = plt.subplots(figsize=(7, 0.5 * len(groups) + 1.5))
    medians = [metric(g, "us_per_step")["median"] for g in groups]
    ax.barh(range(len(groups)), medians, alpha=0.8)
    for i, group in enumerate(groups):
        speedup = metric(group, "speedup")
        if speedup:
            ax.text(medians[i], i, f"  {speedup['median']:.2f}x", va="center", fontsize=8)
    ax.set_yticks(range(len(groups)), [label(g, experiment) for g in groups])
    ax.invert_yaxis()
    ax.set_xlabel("training time per environment step, µs (median over seeds)")
    ax.grid(alpha=0.3, axis="x")
    save(fig, experiment, path)


def size_of(group):
    """N of a sized environment's name: 20 for Chain-20 or DeepSea-20."""
    return int(group["env"].rsplit("-", 1)[1])


def family_of(experiment):
    """The sized environments' common name: "DeepSea" for DeepSea-10, DeepSea-20, ..."""
    return envs_of(experiment)[0].rsplit("-", 1)[0]


def lines_over_size(experiment):
    """Each variant's and algorithm's groups in order of N, one line each, with its label."""
    lines = defaultdict(list)
    for group in experiment["groups"]:
        lines[(group["variant"], group["algo"])].append(group)
    for groups in lines.values():
        groups.sort(key=size_of)
    return [(label(groups[0], experiment), groups) for groups in lines.values()]


def tick_every_size(experiment, axes):
    sizes = sorted({size_of(g) for g in experiment["groups"]})
    for ax in axes:
        ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())  # a log axis would add some
        ax.set_xticks(sizes, [str(n) for n in sizes])


def fitted_exponent(points):
    """The slope of log(episodes) against log(N), least squares: b of episodes ~ a N^b."""
    if len({n for n, _ in points}) < 2:
        return None
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(e) for _, e in points]
    x_mean, y_mean = sum(xs) / len(xs), sum(ys) / len(ys)
    return (sum((x - x_mean) * (y - y_mean) for x, y in zip(xs, ys))
            / sum((x - x_mean) ** 2 for x in xs))


def plot_solved_vs_size(experiment, path, x_label, log_log=False):
    """Seeds solved, and the episode that solved them, against N. On log-log axes a polynomial
    cost is a straight line, whose fitted exponent the legend gives; an exponential one bends up."""
    fig, (solved_ax, episode_ax) = plt.subplots(1, 2, figsize=(11, 4))
    for name, groups in lines_over_size(experiment):
        sizes = [size_of(g) for g in groups]
        kind = "o" + style(groups[0])
        (line,) = solved_ax.plot(sizes, [100 * metric(g, "solved")["mean"] for g in groups], kind,
                                 label=name)
        points = [(size_of(g), metric(g, "solved_episode")["mean"]) for g in groups
                  if metric(g, "solved_episode")]
        if points:  # in the line's colour, which a line with nothing solved would shift
            exponent = fitted_exponent(points) if log_log else None
            episode_ax.plot(*zip(*points), kind, color=line.get_color(),
                            label=name if exponent is None else f"{name} (~N^{exponent:.1f})")
    if log_log:
        for ax in (solved_ax, episode_ax):
            ax.set_xscale("log")
        episode_ax.set_yscale("log")
    solve = experiment["solve"]
    solved_ax.set_ylabel("seeds solved (%)")
    episode_ax.set_ylabel(f"solved at episode ({solve['count']} returns >= {solve['return']:g})")
    tick_every_size(experiment, (solved_ax, episode_ax))
    finish(fig, (solved_ax, episode_ax), x_label, experiment, path)


def plot_chain_cost(experiment, path):
    fig, (reward_ax, time_ax) = plt.subplots(1, 2, figsize=(11, 4))
    for name, groups in lines_over_size(experiment):
        lengths = [size_of(g) for g in groups]
        kind = "o" + style(groups[0])
        reward_ax.plot(lengths, [metric(g, "cumulative_return")["mean"] for g in groups], kind,
                       label=name)
        time_ax.plot(lengths, [1e3 * metric(g, "seconds_per_episode")["mean"] for g in groups],
                     kind, label=name)
    reward_ax.set_ylabel("cumulative reward until the run ended")
    time_ax.set_ylabel("time per episode, ms")
    time_ax.set_yscale("log")
    tick_every_size(experiment, (reward_ax, time_ax))
    finish(fig, (reward_ax, time_ax), "chain length N", experiment, path)


# The state that ends the task, by family and N: Chain's states run from 1 to N, DeepSea's
# columns from 0 to N - 1.
GOAL_STATE = {"Chain": lambda n: n, "DeepSea": lambda n: n - 1}
FRONTIER_PANELS = 3


def frontier_of(episodes_file):
    """The furthest state reached so far after each episode of one trial, or None without the
    file (a group merged from an earlier aggregate) or its furthest_state column."""
    if not episodes_file.is_file():
        return None
    with episodes_file.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "furthest_state" not in rows[0]:
        return None
    frontier = []
    for row in rows:
        state = int(row["furthest_state"])
        frontier.append(max(state, frontier[-1]) if frontier else state)
    return frontier


def panel_sizes(experiment):
    """The smallest, a middle and the largest N, or every N when there are few."""
    sizes = sorted({size_of(g) for g in experiment["groups"]})
    if len(sizes) <= FRONTIER_PANELS:
        return sizes
    return [sizes[0], sizes[len(sizes) // 2], sizes[-1]]


def plot_frontier(experiment, directory, path):
    """The furthest state reached so far against the episode: each seed thin, their mean thick.
    A run that ended (solved) keeps its frontier in the mean. Deep exploration is a frontier that
    reaches the goal's line within few episodes. Groups without trials here are named below."""
    sizes = panel_sizes(experiment)
    fig, axes = plt.subplots(1, len(sizes), figsize=(5.5 * len(sizes), 4), squeeze=False)
    family = family_of(experiment)
    without_trials = set()
    for n, ax in zip(sizes, axes[0]):
        longest = 1
        for group in (g for g in experiment["groups"] if size_of(g) == n):
            trial = directory / "trials" / group["variant"] / group["algo"] / group["env"]
            frontiers = [f for f in (frontier_of(trial / f"seed-{s}" / "episodes.csv")
                                     for s in group["seeds"]) if f]
            if not frontiers:
                without_trials.add(label(group, experiment))
                continue
            episodes = max(len(f) for f in frontiers)
            longest = max(longest, episodes)
            kind = style(group)
            (line,) = ax.plot([], [], kind, lw=2, label=label(group, experiment))
            for frontier in frontiers:
                ax.plot(range(1, len(frontier) + 1), frontier, kind, lw=0.6, alpha=0.35,
                        color=line.get_color())
            carried = [f + [f[-1]] * (episodes - len(f)) for f in frontiers]
            line.set_data(range(1, episodes + 1),
                          [sum(c[e] for c in carried) / len(carried) for e in range(episodes)])
        ax.axhline(GOAL_STATE[family](n), color="grey", ls=":", lw=1, label="goal")
        if longest >= 100:
            ax.set_xscale("log")
        else:
            ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
        ax.set_xlim(1, longest)
        ax.set_title(f"{family}-{n}")
        ax.set_ylabel("furthest state reached so far")
    if without_trials:
        # A group merged from an earlier aggregate has no episodes here: say so on the figure,
        # so that a missing line is never read as a result.
        fig.supxlabel("not drawn, their trials are not in this directory: "
                      + ", ".join(sorted(without_trials)), fontsize=8)
    finish(fig, axes[0], "episode", experiment, path)


def finish(fig, axes, x_label, experiment, path):
    for ax in axes:
        ax.set_xlabel(x_label)
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    save(fig, experiment, path)


def save(fig, experiment, path):
    seeds = sorted({s for g in experiment["groups"] for s in g["seeds"]})
    fig.suptitle(f"{experiment['experiment']}{' (quick)' if experiment['quick'] else ''}: "
                 f"seeds {seeds[0]}-{seeds[-1]}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    directory = Path(sys.argv[1])
    experiment = json.loads((directory / "aggregate.json").read_text())
    curves = read_curves(directory) if {"return_vs_episode", "return_vs_time"} & set(
        experiment["plots"]) else None
    drawers = {
        "return_vs_episode": lambda p: plot_curves(experiment, curves, "episode", "episode", p),
        "return_vs_time": lambda p: plot_curves(experiment, curves, "wall_seconds_mean",
                                                "wall time, s (mean over seeds)", p),
        "final_return": lambda p: plot_final_return(experiment, p),
        "final_vs_value": lambda p: plot_final_vs_value(experiment, p),
        "step_time": lambda p: plot_step_time(experiment, p),
        "solved_vs_length": lambda p: plot_solved_vs_size(experiment, p, "chain length N"),
        "solve_vs_size": lambda p: plot_solved_vs_size(
            experiment, p, f"N of {family_of(experiment)}-N", log_log=True),
        "chain_cost": lambda p: plot_chain_cost(experiment, p),
        "frontier": lambda p: plot_frontier(experiment, directory, p),
    }
    for name in experiment["plots"]:
        drawers[name](directory / f"{name}.png")
        print(f"wrote {directory / name}.png")


if __name__ == "__main__":
    main()
