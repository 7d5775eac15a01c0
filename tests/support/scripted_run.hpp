#pragma once

// Test doubles for the training loop: an environment whose episodes follow a script and an agent
// that plays a script and remembers what the loop told it.

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "hdrl/agent.hpp"
#include "hdrl/env.hpp"

namespace hdrl::testing {

// Episodes of `length` steps that end terminated and truncated by turns (the first terminated).
// A step pays 1 + action and observes the number of steps taken in the episode. With
// reports_furthest_state, step t of episode e reports a furthest_state of 10 e + t.
class ScriptedEnv final : public Env {
 public:
  explicit ScriptedEnv(int length, bool reports_furthest_state = false)
      : length_(length), reports_furthest_state_(reports_furthest_state) {}
  Observation reset(std::optional<std::uint64_t> seed) override {
    seeds.push_back(seed);
    t_ = 0;
    return {0.0F};
  }
  StepResult step(int action) override {
    ++t_;
    const bool end = t_ == length_;
    const bool terminal_episode = seeds.size() % 2 == 1;
    StepResult result{
        {static_cast<float>(t_)}, 1.0 + action, end && terminal_episode, end && !terminal_episode};
    if (reports_furthest_state_) {
      result.info.furthest_state = 10 * static_cast<int>(seeds.size()) + t_;
    }
    return result;
  }
  const BoxSpace& observation_space() const override { return space_; }
  const DiscreteSpace& action_space() const override { return actions_; }
  std::vector<double> state() const override { return {static_cast<double>(t_)}; }
  Observation current_observation() const override { return {static_cast<float>(t_)}; }

  std::vector<std::optional<std::uint64_t>> seeds;  // of every reset, in order

 private:
  int length_;
  bool reports_furthest_state_;
  int t_ = 0;
  BoxSpace space_{{0.0F}, {100.0F}};
  DiscreteSpace actions_{2};
};

// Plays action_by_episode[e] throughout episode e (action 1 once the script runs out), so that
// with ScriptedEnv an episode of length L returns L * (1 + its action). Its greedy action is
// always 0 (an evaluation episode of length L returns L), counted apart from training's.
class ScriptedAgent final : public Agent {
 public:
  explicit ScriptedAgent(std::vector<int> action_by_episode = {})
      : action_by_episode_(std::move(action_by_episode)) {}

  void on_episode_start() override { ++starts; }
  int act(std::span<const float>) override {
    const auto episode = static_cast<std::size_t>(starts - 1);
    return episode < action_by_episode_.size() ? action_by_episode_[episode] : 1;
  }
  int greedy_act(std::span<const float>) override {
    ++greedy_acts;
    return 0;
  }
  void observe(const Transition& transition) override { transitions.push_back(transition); }
  void on_episode_end() override { ++ends; }
  // Its state is its episode count: the script resumes where it was.
  void save(ByteWriter& out) const override { out.put(starts); }
  void load(ByteReader& in) override { starts = in.get<int>("scripted agent episodes"); }

  int starts = 0;
  int ends = 0;
  int greedy_acts = 0;
  std::vector<Transition> transitions;  // their observations are not kept: spans of the loop's

 private:
  std::vector<int> action_by_episode_;
};

}  // namespace hdrl::testing
