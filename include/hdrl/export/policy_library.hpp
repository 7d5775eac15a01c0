#pragma once

// An exported C policy (`hdrl export`) compiled into a shared library and loaded back as a
// fixed policy, so that what will run on a board can be measured on the environment first:
//   cc -std=c99 -O2 -shared -fPIC hdrl_policy.c -lm -o policy.so

#include <span>
#include <string>

#include "hdrl/agent.hpp"

namespace hdrl {

class PolicyLibrary final : public Agent {
 public:
  // Throws hdrl::Error for a file that cannot be loaded, that lacks the exported functions, or
  // whose observation size or action count differ from the environment's.
  PolicyLibrary(const std::string& path, int observation_size, int action_count);
  ~PolicyLibrary() override;
  PolicyLibrary(const PolicyLibrary&) = delete;
  PolicyLibrary& operator=(const PolicyLibrary&) = delete;

  void on_episode_start() override {}
  int act(std::span<const float> observation) override { return act_(observation.data()); }
  int greedy_act(std::span<const float> observation) override { return act(observation); }
  void observe(const Transition& /*transition*/) override {}
  void on_episode_end() override {}
  // A fixed policy has no state.
  void save(ByteWriter& /*out*/) const override {}
  void load(ByteReader& /*in*/) override {}

 private:
  void* library_;
  int (*act_)(const float*);
};

}  // namespace hdrl
