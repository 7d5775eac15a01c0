#pragma once

// The factories the registry's table points to. Each reads its environment's options (errors
// name `name`, the registered name the user asked for) and returns the environment without a
// time limit; the registry adds that.

#include <memory>
#include <string>

#include "hdrl/env.hpp"
#include "hdrl/envs/lunar_lander.hpp"

namespace hdrl::envs_detail {

std::unique_ptr<Env> make_cartpole(const std::string& name, const EnvOptions& options);
std::unique_ptr<Env> make_acrobot(const std::string& name, const EnvOptions& options);
std::unique_ptr<Env> make_mountain_car(const std::string& name, const EnvOptions& options);
// The reward scheme is the registered variant's, not an option.
std::unique_ptr<Env> make_lunar_lander(const std::string& name, const EnvOptions& options,
                                       LunarLanderConfig::Reward reward);
// n is the length parsed from "Chain-N"; Chain takes no options.
std::unique_ptr<Env> make_chain(const std::string& name, int n, const EnvOptions& options);
// n is the grid's side parsed from "DeepSea-N"; DeepSea takes no options.
std::unique_ptr<Env> make_deep_sea(const std::string& name, int n, const EnvOptions& options);

}  // namespace hdrl::envs_detail
