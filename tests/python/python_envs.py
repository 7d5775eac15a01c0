"""Environments written in Python, with Gymnasium's API, for the module's tests (gymnasium
itself is not a dependency)."""

import numpy as np

import hdrl


class Box:
    def __init__(self, low, high):
        self.low = np.asarray(low, dtype=np.float32)
        self.high = np.asarray(high, dtype=np.float32)
        self.shape = self.low.shape


class Discrete:
    def __init__(self, n):
        self.n = n
        self.shape = ()


class Corridor:
    """Cells 0 to length - 1, starting at 0: action 1 steps right, 0 left; reaching the last cell
    ends the episode with reward 1, and max_steps steps truncate it."""

    def __init__(self, length=6, max_steps=30):
        self.length = length
        self.max_steps = max_steps
        self.observation_space = Box([0.0], [1.0])
        self.action_space = Discrete(2)
        self.position = 0
        self.steps = 0
        self.seeds = []

    def observation(self):
        return np.array([self.position / (self.length - 1)])  # float64, as many envs give

    def reset(self, seed=None, options=None):
        self.seeds.append(seed)
        self.position = 0
        self.steps = 0
        return self.observation(), {}

    def step(self, action):
        self.position = max(0, min(self.length - 1, self.position + (1 if action == 1 else -1)))
        self.steps += 1
        terminated = self.position == self.length - 1
        truncated = not terminated and self.steps >= self.max_steps
        return self.observation(), float(terminated), terminated, truncated, {}


class Forwarding:
    """An hdrl environment seen only through Gymnasium's API, as a Python object: its
    observations as lists of Python floats, its flags as numpy booleans."""

    def __init__(self, name):
        self.env = hdrl.make_env(name)
        self.observation_space = self.env.observation_space
        self.action_space = self.env.action_space

    def reset(self, seed=None):
        observation, info = self.env.reset(seed=seed)
        return observation.tolist(), info

    def step(self, action):
        observation, reward, terminated, truncated, info = self.env.step(action)
        return observation.tolist(), reward, np.bool_(terminated), np.bool_(truncated), info


class Altered(Corridor):
    """A corridor whose step returns alter(the corridor's own step result)."""

    def __init__(self, alter):
        super().__init__()
        self.alter = alter

    def step(self, action):
        return self.alter(super().step(action))


def outcomes(records):
    """What a run's records hold apart from wall times."""
    return [(r["episode"], r["return"], r["length"], r["total_steps"]) for r in records]
