#pragma once

// The loop that connects an environment and an agent: it knows neither HDC nor DQN.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>

#include "hdrl/agent.hpp"
#include "hdrl/env.hpp"

namespace hdrl {

struct EpisodeRecord {
  long long episode = 0;  // 1-based
  double episode_return = 0.0;
  long long length = 0;
  long long total_steps = 0;  // environment steps since the run began, this episode included
  double wall_seconds = 0.0;  // since the run began
  // The environment's info.furthest_state on the episode's last step (furthest since the reset),
  // for an environment that reports one.
  std::optional<int> furthest_state{};
};

// The run ends at whichever limit is reached first; an episode cut off by the step limit is not
// recorded. At least one of episodes and steps must be set. stop_when, if set, ends the run after
// the first episode it accepts (a protocol such as "solved": 50 optimal episodes).
struct RunLimits {
  std::optional<long long> episodes{};
  std::optional<long long> steps{};
  std::function<bool(const EpisodeRecord&)> stop_when{};
};

struct RunTotals {
  long long episodes = 0;
  long long total_steps = 0;
  double wall_seconds = 0.0;

  bool operator==(const RunTotals&) const = default;
  double steps_per_second() const {
    return static_cast<double>(total_steps) / std::max(wall_seconds, 1e-9);
  }
};

using EpisodeCallback = std::function<void(const EpisodeRecord&)>;

// Called after every `every`-th environment step (the agent has observed it, and an episode
// that it ended has ended) with the run's totals so far: e.g. to evaluate the policy. 0: never.
struct StepHook {
  long long every = 0;
  std::function<void(const RunTotals&)> call{};
};

// A run that goes on between two episodes, for checkpoints and for stopping on a signal.
struct BetweenEpisodes {
  // A run that continues from a checkpoint: its totals then. The environment and the agent have
  // been restored to where they stood, so the run goes on with the environment's next reset().
  std::optional<RunTotals> resumed_from{};
  // Called after an episode's callback and hook when the run goes on, before the next reset:
  // false ends the run there.
  std::function<bool(const RunTotals&)> go_on{};
};

// The first reset uses the seed (as Gymnasium's reset(seed=seed)); later resets continue the
// environment's generator. Wall time includes the hook's, and a resumed run's time before.
RunTotals run_training(Env& env, Agent& agent, const RunLimits& limits, std::uint64_t seed,
                       const EpisodeCallback& on_episode, const StepHook& every_steps = {},
                       const BetweenEpisodes& between = {});

}  // namespace hdrl
