#pragma once

// The policy that `hdrl eval` and `hdrl render` run, as their options choose it: a trained run's
// greedy policy (--checkpoint), an exported policy library, or a fixed policy by name.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hdrl/agent.hpp"
#include "hdrl/env.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace hdrl::cli {

struct PolicyOptions {
  std::string policy;  // heuristic or random
  std::string env;     // with a checkpoint, empty for the run's own
  std::vector<std::string> env_opts;
  std::string checkpoint;  // a training run's directory
  std::optional<int> member;
  std::string policy_library;
  std::uint64_t seed = 0;  // the random policy's
};

// The policy to run and the environment to run it on: a trained run's own unless --env names
// another of the same shapes.
struct PolicyOnEnv {
  std::string name;  // for summaries and progress lines
  std::unique_ptr<Agent> policy{};
  std::string env;
  EnvOptions env_options;
};

// The options that choose a policy in every verb that runs one: --policy, --env, --checkpoint
// (which excludes --policy), --member and --env-opt. Returns --policy and --checkpoint, for a
// verb's own exclusions.
struct PolicyFlags {
  CLI::Option* policy;
  CLI::Option* checkpoint;
};
PolicyFlags add_policy_options(CLI::App& cmd, PolicyOptions& choice);

// Throws hdrl::Error naming the problem: no environment for a fixed policy, a checkpoint that
// does not load, an environment of other shapes than the trained agent's.
PolicyOnEnv choose_policy(const PolicyOptions& options);

}  // namespace hdrl::cli
