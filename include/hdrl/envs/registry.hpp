#pragma once

// Environments by name, as Gymnasium's make(): "CartPole-v1", "Acrobot-sparse", "Chain-20",
// "DeepSea-10", ...

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hdrl/env.hpp"

namespace hdrl {

struct EnvInfo {
  std::string name;
  std::size_t observation_size = 0;
  int action_count = 0;
  std::optional<int> time_limit;  // steps before truncation; nullopt = none
  std::string description;
  std::string observation_size_in_n{};  // a family's, as a formula in N ("N*N"); else empty
};

// Throws hdrl::Error naming the problem for an unknown name or an unknown or bad option.
// The environment comes wrapped as Gymnasium's make() wraps it: step before the first reset is
// an error, and the time limit truncates. reset() without a seed continues the generator; a
// generator that was never seeded starts from seed 0 (Gymnasium would use OS entropy), so that
// every run is reproducible.
std::unique_ptr<Env> make_env(const std::string& name, const EnvOptions& options = {});

// Every registered name. A family such as Chain-N is listed once, as "Chain-N": its sizes depend
// on N, so its observation_size is 0 and its time_limit nullopt; observation_size_in_n and the
// description say how they follow from N.
std::vector<EnvInfo> registered_envs();

// The name that registered_envs() lists `name` under: a family member's family ("Chain-20" ->
// "Chain-N"), anything else itself. Checks no more than the form of a family member's name.
std::string registered_name(std::string_view name);

}  // namespace hdrl
