import csv
import os
import subprocess

import numpy as np
import pytest

import hdrl
from python_envs import Altered, Corridor, Forwarding, outcomes

COLUMNS = ["episode", "return", "length", "total_steps", "wall_seconds"]


def cartpole_agent(seed=0, **overrides):
    return hdrl.Agent("bqhd", 4, 2, seed=seed,
                      **{**hdrl.task_defaults("CartPole-v1", "bqhd"), "dim": 256, **overrides})


def test_records_are_rows_of_episodes_csv_and_reach_the_callback():
    seen = []
    records = hdrl.train(cartpole_agent(), hdrl.make_env("CartPole-v1"), episodes=5,
                         callback=seen.append)
    assert seen == records
    assert [list(record) for record in records] == [COLUMNS] * 5
    assert [record["episode"] for record in records] == [1, 2, 3, 4, 5]
    assert np.cumsum([r["length"] for r in records]).tolist() == [r["total_steps"] for r in records]
    assert all(r["return"] == r["length"] for r in records)  # CartPole pays 1 per step
    assert all(a["wall_seconds"] <= b["wall_seconds"] for a, b in zip(records, records[1:]))


def test_the_same_agent_seed_and_env_give_the_same_run():
    def run():
        return outcomes(hdrl.train(cartpole_agent(seed=3), hdrl.make_env("CartPole-v1"), 10))

    first = run()
    assert run() == first
    assert outcomes(hdrl.train(cartpole_agent(seed=4), hdrl.make_env("CartPole-v1"), 10)) != first


def test_a_python_environment_trains_as_the_same_hdrl_environment():
    native = hdrl.train(cartpole_agent(), hdrl.make_env("CartPole-v1"), episodes=8)
    forwarded = hdrl.train(cartpole_agent(), Forwarding("CartPole-v1"), episodes=8)
    assert outcomes(forwarded) == outcomes(native)


def test_training_matches_hdrl_train_on_the_command_line(tmp_path):
    subprocess.run([os.environ["HDRL_COMMAND"], "train", "--algo", "bqhd", "--env", "CartPole-v1",
                    "--episodes", "6", "--seed", "2", "--set", "dim=256", "--out", str(tmp_path)],
                   check=True, stdout=subprocess.DEVNULL)
    with open(tmp_path / "episodes.csv", newline="") as file:
        rows = [(int(r["episode"]), float(r["return"]), int(r["length"]), int(r["total_steps"]))
                for r in csv.DictReader(file)]
    records = hdrl.train(cartpole_agent(seed=2), hdrl.make_env("CartPole-v1"), episodes=6)
    assert outcomes(records) == rows
    with pytest.raises(hdrl.Error, match="not an agent file"):
        hdrl.Agent.load(tmp_path / "checkpoint.hdrl")


def test_the_first_reset_takes_the_seed_and_later_ones_continue():
    env = Corridor()
    hdrl.train(hdrl.Agent("qhd", 1, 2, seed=9, dim=64), env, episodes=3)
    assert env.seeds[0] == 9 and len(env.seeds) >= 3 and set(env.seeds[1:]) == {None}
    env = Corridor()
    hdrl.train(hdrl.Agent("qhd", 1, 2, seed=9, dim=64), env, episodes=2, seed=4)
    assert env.seeds[0] == 4


def test_qhd_learns_a_corridor_written_in_python():
    agent = hdrl.Agent("qhd", 1, 2, seed=0, dim=512, epsilon_decay=300)
    records = hdrl.train(agent, Corridor(length=6, max_steps=30), episodes=60)
    assert sum(r["return"] for r in records[:10]) < 10
    assert [r["return"] for r in records[-10:]] == [1.0] * 10
    assert [agent.greedy_act([cell / 5]) for cell in range(5)] == [1] * 5  # always right


def test_episodes_of_a_chain_record_how_far_they_got():
    records = hdrl.train(hdrl.Agent("bqhd", 5, 2, dim=64), hdrl.make_env("Chain-5"), episodes=2)
    assert all(1 <= r["furthest_state"] <= 5 for r in records)


def test_an_exception_in_the_callback_stops_the_run():
    seen = []

    def stop_at_the_third(record):
        seen.append(record["episode"])
        if record["episode"] == 3:
            raise KeyError("enough")

    with pytest.raises(KeyError, match="enough"):
        hdrl.train(cartpole_agent(), hdrl.make_env("CartPole-v1"), episodes=10,
                   callback=stop_at_the_third)
    assert seen == [1, 2, 3]


@pytest.mark.parametrize(
    "alter, error, message",
    [
        (lambda result: result[:4], TypeError, r"step\(\) must return \(observation, reward"),
        (lambda result: ("far", *result[1:]), TypeError, "is not an array of numbers"),
        (lambda result: (np.zeros(2), *result[1:]), hdrl.Error, "replay buffer stores observations of size 1, got 1 and 2"),
        (lambda result: ([np.nan], *result[1:]), hdrl.Error, "next observation component 0 is nan"),
        (lambda result: (result[0], np.nan, *result[2:]), hdrl.Error,
         "episode 1, step 1: the environment's reward is nan"),
    ],
)
def test_a_python_environment_that_breaks_the_api_raises(alter, error, message):
    with pytest.raises(error, match=message):
        hdrl.train(hdrl.Agent("qhd", 1, 2, dim=64), Altered(alter), episodes=2)


def test_an_environment_of_other_shapes_or_no_episodes_are_refused():
    agent = cartpole_agent()
    with pytest.raises(hdrl.Error, match="observations of size 6 and 3 actions; the agent takes 4"):
        hdrl.train(agent, hdrl.make_env("Acrobot-v1"), episodes=1)
    with pytest.raises(hdrl.Error, match="episodes must be positive, got 0"):
        hdrl.train(agent, hdrl.make_env("CartPole-v1"), episodes=0)
    with pytest.raises(AttributeError):
        hdrl.train(agent, object(), episodes=1)
