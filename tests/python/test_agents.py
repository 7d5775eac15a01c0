import numpy as np
import pytest

import hdrl

HDC_ALGORITHMS = ["qhd", "tqhd", "bqhd"]
OBSERVATION = np.array([0.01, -0.02, 0.03, 0.04], dtype=np.float32)


def test_the_config_is_the_preset_with_the_keywords_over_it():
    agent = hdrl.Agent("qhd", 4, 2, seed=5, dim=512, obs_scale=[2, 2, 20, 3], stacked=False,
                       resample="step", learning_rate="0.25")
    config = agent.config
    assert config["dim"] == 512
    assert config["obs_scale"] == [2.0, 2.0, 20.0, 3.0]
    assert config["stacked"] is False
    assert config["resample"] == "step"
    assert config["learning_rate"] == 0.25
    assert config["ensemble_size"] == 1  # qhd's preset, not the default of 10
    assert (agent.algo, agent.observation_size, agent.action_count, agent.seed) == ("qhd", 4, 2, 5)


def test_a_config_dict_makes_the_same_config_again():
    config = hdrl.Agent("tqhd", 4, 2, dim=300, obs_scale=[1, 0.5, 3, 0.1], gamma=0.9).config
    assert hdrl.Agent("tqhd", 4, 2, **config).config == config


def test_task_defaults_are_offered_not_applied():
    defaults = hdrl.task_defaults("CartPole-v1", "bqhd")
    assert defaults["obs_scale"] == "2,2,20,3"
    assert hdrl.Agent("bqhd", 4, 2).config["obs_scale"] == []
    assert hdrl.Agent("bqhd", 4, 2, **defaults).config["obs_scale"] == [2.0, 2.0, 20.0, 3.0]


@pytest.mark.parametrize(
    "settings, message",
    [
        ({"nokey": 1}, "unknown config key 'nokey'"),
        ({"dim": "many"}, "config key 'dim': 'many' is not an integer"),
        ({"dim": 2.5}, "config key 'dim': '2.5' is not an integer"),
        ({"gamma": 1.5}, r"config key 'gamma' = 1.5 is outside \[0, 1\]"),
        ({"resample": "never"}, "resample"),
    ],
)
def test_a_bad_config_raises_the_library_s_message(settings, message):
    with pytest.raises(hdrl.Error, match=message):
        hdrl.Agent("bqhd", 4, 2, **settings)


def test_a_value_of_no_config_type_raises_type_error():
    with pytest.raises(TypeError, match="'dim' takes a number"):
        hdrl.Agent("bqhd", 4, 2, dim={"a": 1})


def test_an_unknown_algorithm_or_bad_sizes_raise():
    with pytest.raises(hdrl.Error, match="unknown algorithm 'dqn'"):
        hdrl.Agent("dqn", 4, 2)
    with pytest.raises(hdrl.Error, match="observation 0"):
        hdrl.Agent("bqhd", 0, 2)
    with pytest.raises(hdrl.Error, match="agent needs actions"):
        hdrl.Agent("bqhd", 4, 0)


@pytest.mark.parametrize("algo", ["ddqn", "tdqn", "bdqn"])
def test_dqn_agents_need_the_torch_build(algo):
    if hdrl.has_dqn:
        agent = hdrl.Agent(algo, 4, 2, hidden_sizes=[8])
        assert agent.greedy_act(OBSERVATION) in (0, 1)
    else:
        with pytest.raises(hdrl.Error, match="HDRL_WITH_TORCH=OFF"):
            hdrl.Agent(algo, 4, 2)


@pytest.mark.parametrize(
    "observation, message",
    [
        (np.zeros(3, dtype=np.float32), "agent expects observations of size 4, got 3"),
        ([0.0, float("nan"), 0.0, 0.0], "observation component 1 is nan"),
        (np.zeros((2, 2)), r"not one of shape \(2, 2\)"),
        (1.0, r"not one of shape \(\)"),
    ],
)
def test_a_bad_observation_raises_the_library_s_message(observation, message):
    agent = hdrl.Agent("bqhd", 4, 2, dim=64)
    agent.begin_episode()
    for method in (agent.act, agent.greedy_act):
        with pytest.raises(hdrl.Error, match=message):
            method(observation)
    with pytest.raises(hdrl.Error, match=message):
        agent.observe(observation, 0, 1.0, OBSERVATION, False, False)
    with pytest.raises(hdrl.Error, match=message):
        agent.observe(OBSERVATION, 0, 1.0, observation, False, False)


def test_an_observation_of_no_number_raises_type_error():
    agent = hdrl.Agent("bqhd", 4, 2, dim=64)
    with pytest.raises(TypeError):
        agent.act("four")


def test_a_bad_action_or_reward_raises():
    agent = hdrl.Agent("bqhd", 4, 2, dim=64)
    agent.begin_episode()
    with pytest.raises(hdrl.Error, match="action 2 is out of range: the agent has actions 0 to 1"):
        agent.observe(OBSERVATION, 2, 1.0, OBSERVATION, False, False)
    with pytest.raises(hdrl.Error, match="reward is inf"):
        agent.observe(OBSERVATION, 0, float("inf"), OBSERVATION, False, False)


def test_any_float_array_is_taken_and_gives_the_same_action():
    agent = hdrl.Agent("bqhd", 4, 2, seed=1, dim=64)
    expected = agent.greedy_act(OBSERVATION)
    assert agent.greedy_act(OBSERVATION.astype(np.float64)) == expected
    assert agent.greedy_act(OBSERVATION.tolist()) == expected
    strided = np.repeat(OBSERVATION, 2)[::2]  # not contiguous: converted once
    assert agent.greedy_act(strided) == expected


def play(agent, env, episodes, seed):
    """Episodes driven from Python, step by step: the actions taken, greedy actions too."""
    actions = []
    observation, _ = env.reset(seed=seed)
    for _ in range(episodes):
        agent.begin_episode()
        done = False
        while not done:
            action = agent.act(observation)
            actions.append((action, agent.greedy_act(observation)))
            next_observation, reward, terminated, truncated, _ = env.step(action)
            agent.observe(observation, action, reward, next_observation, terminated, truncated)
            observation = next_observation
            done = terminated or truncated
        agent.end_episode()
        observation, _ = env.reset()
    return actions


@pytest.mark.parametrize("algo", HDC_ALGORITHMS)
def test_a_loaded_agent_acts_and_learns_as_the_saved_one_would_have(algo, tmp_path):
    settings = {**hdrl.task_defaults("CartPole-v1", algo), "dim": 256, "epsilon_decay": 200}
    saved = hdrl.Agent(algo, 4, 2, seed=7, **settings)
    play(saved, hdrl.make_env("CartPole-v1"), episodes=4, seed=7)
    saved.save(tmp_path / "agent.hdrl")
    loaded = hdrl.Agent.load(str(tmp_path / "agent.hdrl"))
    assert (loaded.algo, loaded.observation_size, loaded.action_count, loaded.seed) == (algo, 4, 2, 7)
    assert loaded.config == saved.config

    assert play(loaded, hdrl.make_env("CartPole-v1"), 4, seed=11) == play(
        saved, hdrl.make_env("CartPole-v1"), 4, seed=11)
    saved.save(tmp_path / "saved-after.hdrl")
    loaded.save(tmp_path / "loaded-after.hdrl")
    after = (tmp_path / "saved-after.hdrl").read_bytes()
    assert (tmp_path / "loaded-after.hdrl").read_bytes() == after
    # The state is what carries over: a new agent of the same config and seed ends elsewhere.
    fresh = hdrl.Agent(algo, 4, 2, seed=7, **settings)
    play(fresh, hdrl.make_env("CartPole-v1"), 4, seed=11)
    fresh.save(tmp_path / "fresh-after.hdrl")
    assert (tmp_path / "fresh-after.hdrl").read_bytes() != after


def test_a_file_that_is_not_an_agent_s_raises(tmp_path):
    with pytest.raises(hdrl.Error, match="cannot read"):
        hdrl.Agent.load(tmp_path / "missing.hdrl")
    (tmp_path / "text.hdrl").write_text("not a checkpoint")
    with pytest.raises(hdrl.Error, match="is not an hdrl checkpoint"):
        hdrl.Agent.load(tmp_path / "text.hdrl")
    hdrl.Agent("bqhd", 4, 2, dim=64).save(tmp_path / "agent.hdrl")
    corrupt = bytearray((tmp_path / "agent.hdrl").read_bytes())
    corrupt[-1] ^= 0xFF
    (tmp_path / "corrupt.hdrl").write_bytes(bytes(corrupt))
    with pytest.raises(hdrl.Error, match="checksum"):
        hdrl.Agent.load(tmp_path / "corrupt.hdrl")
