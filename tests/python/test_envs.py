import numpy as np
import pytest

import hdrl


def test_spaces_are_the_registry_s():
    env = hdrl.make_env("Acrobot-v1")
    assert env.observation_space.shape == (6,)
    assert env.observation_space.low.dtype == np.float32
    assert env.observation_space.high[4] == pytest.approx(4 * np.pi)
    assert env.observation_space.low[4] == pytest.approx(-4 * np.pi)
    assert env.action_space.n == 3
    assert env.action_space.shape == ()


def test_reset_and_step_follow_gymnasium_s_api():
    env = hdrl.make_env("CartPole-v1")
    observation, info = env.reset(seed=0)
    assert observation.dtype == np.float32 and observation.shape == (4,)
    assert info == {}
    next_observation, reward, terminated, truncated, info = env.step(1)
    assert next_observation.shape == (4,)
    assert (reward, terminated, truncated, info) == (1.0, False, False, {})
    assert not np.array_equal(observation, next_observation)


def test_a_seeded_reset_repeats_and_an_unseeded_one_continues():
    env = hdrl.make_env("CartPole-v1")
    first, _ = env.reset(seed=3)
    continued, _ = env.reset()
    again, _ = env.reset(seed=3)
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first, continued)


def test_an_observation_is_writable_and_owned_by_itself():
    env = hdrl.make_env("CartPole-v1")
    observation, _ = env.reset(seed=0)
    kept = observation.copy()
    env.step(0)
    np.testing.assert_array_equal(observation, kept)
    observation[0] = 5.0  # the array owns its values: nothing of the environment changes


def test_options_are_the_command_line_s():
    def reward_at_the_end(env):
        env.reset(seed=0)
        while True:
            _, reward, terminated, truncated, _ = env.step(0)
            if terminated or truncated:
                return reward

    assert reward_at_the_end(hdrl.make_env("CartPole-v1")) == 1.0
    assert reward_at_the_end(hdrl.make_env("CartPole-v1", sutton_barto_reward=True)) == -1.0


def test_a_chain_reports_how_far_it_got():
    env = hdrl.make_env("Chain-5")
    env.reset(seed=0)
    assert "furthest_state" in env.step(0)[4]


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: hdrl.make_env("CartPole-v9"), "unknown environment 'CartPole-v9'"),
        (lambda: hdrl.make_env("CartPole-v1", gravity=1), "CartPole-v1 has no option 'gravity'"),
        (lambda: hdrl.make_env("CartPole-v1", sutton_barto_reward="maybe"), "sutton_barto_reward"),
    ],
)
def test_a_bad_name_or_option_raises_the_library_s_message(make, message):
    with pytest.raises(hdrl.Error, match=message):
        make()


def test_a_step_out_of_the_action_space_or_before_a_reset_raises():
    env = hdrl.make_env("CartPole-v1")
    with pytest.raises(hdrl.Error, match="reset"):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(hdrl.Error, match="action 2 is outside CartPole-v1's action space"):
        env.step(2)
    with pytest.raises(TypeError):
        env.step("left")


def test_hdrl_error_is_a_value_error():
    assert issubclass(hdrl.Error, ValueError)
