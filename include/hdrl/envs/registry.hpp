#pragma once

// Environments by name, as Gymnasium's make(): "CartPole-v1", "Acrobot-sparse", "Chain-20", ...

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hdrl/env.hpp"

namespace hdrl {

struct EnvInfo {
  std::string name;
  std::size_t observation_size = 0;
  int action_count = 0;
  std::optional<int> time_limit;  // steps before truncation; nullopt = none
  std::string description;
};

// Throws hdrl::Error naming the problem for an unknown name or an unknown or bad option.
std::unique_ptr<Env> make_env(const std::string& name, const EnvOptions& options = {});

// Every registered name (Chain-N listed once, as "Chain-N").
std::vector<EnvInfo> registered_envs();

}  // namespace hdrl
