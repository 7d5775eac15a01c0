#pragma once

// Uniformly random actions: the baseline every learning curve is read against.

#include <cstdint>
#include <span>

#include "hdrl/agent.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {

class RandomPolicy final : public Agent {
 public:
  // Throws hdrl::Error for action_count < 1. The generator is a stream of its own derived from
  // the seed, so it never repeats the environment's draws for the same seed.
  RandomPolicy(int action_count, std::uint64_t seed);

  void on_episode_start() override {}
  int act(std::span<const float> observation) override;
  // Its policy is the random one: evaluating it draws from the same generator.
  int greedy_act(std::span<const float> observation) override { return act(observation); }
  void observe(const Transition& /*transition*/) override {}
  void on_episode_end() override {}
  void save(ByteWriter& out) const override { rng_.save(out); }
  void load(ByteReader& in) override { rng_ = Pcg64::load(in); }

 private:
  int action_count_;
  Pcg64 rng_;
};

}  // namespace hdrl
