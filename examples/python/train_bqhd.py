"""Train BQHD on CartPole-v1 from Python and print the learning curve.

Run with the built module on the path, e.g. PYTHONPATH=build/release/python python3
examples/python/train_bqhd.py --episodes 100.
"""

import argparse

import hdrl

WINDOW = 20  # the moving average that `hdrl train` reports


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    env = hdrl.make_env("CartPole-v1")
    # The settings `hdrl train` uses on CartPole-v1, then any key of the config table.
    config = {**hdrl.task_defaults("CartPole-v1", "bqhd"), "dim": 1000}
    agent = hdrl.Agent("bqhd", env.observation_space.shape[0], env.action_space.n,
                       seed=args.seed, **config)

    returns = []

    def report(episode):
        returns.append(episode["return"])
        if episode["episode"] % 10 == 0:
            recent = returns[-WINDOW:]
            print(f"episode {episode['episode']}  return {episode['return']:.0f}  "
                  f"{WINDOW}-episode average {sum(recent) / len(recent):.1f}")

    hdrl.train(agent, env, episodes=args.episodes, callback=report)


if __name__ == "__main__":
    main()
