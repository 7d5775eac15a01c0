#include "hdrl/envs/registry.hpp"

#include <fmt/format.h>

#include <charconv>
#include <functional>
#include <string_view>

#include "factories.hpp"
#include "hdrl/envs/wrappers.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

// Builds the environment without its time limit; `name` is the registered name, for errors.
using Factory = std::function<std::unique_ptr<Env>(const std::string& name, const EnvOptions&)>;

// Wraps the time-limited environment, for a wrapper that must see truncation.
using OuterWrapper = std::function<std::unique_ptr<Env>(std::unique_ptr<Env> time_limited)>;

struct Registration {
  std::string name;
  int time_limit;
  std::string description;
  Factory make;
  OuterWrapper wrap_time_limited = nullptr;
};

// Acrobot-sparse's reward on reaching the goal (docs/method.md §7).
constexpr double kSparseGoalReward = 100.0;

// LunarLander with one reading of its reward; the reading is the registered name's, not an option.
Factory lunar_lander(LunarLanderConfig::Reward reward) {
  return [reward](const std::string& name, const EnvOptions& options) {
    return envs_detail::make_lunar_lander(name, options, reward);
  };
}

// One line per environment. A new environment adds its factory to factories.hpp and a line here.
const std::vector<Registration>& registrations() {
  static const std::vector<Registration> table{
      {"CartPole-v1", 500,
       "Gymnasium's CartPole-v1; options sutton_barto_reward, kinematics_integrator",
       envs_detail::make_cartpole},
      {"CartPole-long", 2000, "CartPole-v1 with the paper's longer episodes; CartPole-v1's options",
       envs_detail::make_cartpole},
      {"Acrobot-v1", 500, "Gymnasium's Acrobot-v1; option book_or_nips", envs_detail::make_acrobot},
      {"Acrobot-sparse", 250,
       "Acrobot-v1 paying 0 per step and +100 at the goal; option book_or_nips",
       [](const std::string& name, const EnvOptions& options) -> std::unique_ptr<Env> {
         return std::make_unique<SparseReward>(envs_detail::make_acrobot(name, options),
                                               kSparseGoalReward);
       }},
      {"MountainCar-v0", 200, "Gymnasium's MountainCar-v0; option goal_velocity",
       envs_detail::make_mountain_car},
      {"LunarLander-v3", 1000,
       "Gymnasium's LunarLander-v3 on Box2D 2.4; options gravity, enable_wind, wind_power, "
       "turbulence_power",
       lunar_lander(LunarLanderConfig::Reward::shaped)},
      {"LunarLander-sparse", 500,
       "LunarLander-v3 paying +100 on coming to rest and 0 otherwise; LunarLander-v3's options",
       lunar_lander(LunarLanderConfig::Reward::sparse)},
      {"LunarLander-sparse-crash", 500,
       "LunarLander-v3 paying only its terminal outcomes, +100 at rest and -100 on a crash or "
       "off screen; LunarLander-v3's options",
       lunar_lander(LunarLanderConfig::Reward::sparse_crash)},
      {"LunarLander-touchdown", 500,
       "LunarLander-v3 paying +100 when both legs touch the ground with the hull clear, which "
       "ends the episode, and 0 otherwise; LunarLander-v3's options",
       lunar_lander(LunarLanderConfig::Reward::touchdown)},
      {"LunarLander-delayed", 500,
       "LunarLander-v3 paying its whole return on the episode's last step, truncated or not; "
       "LunarLander-v3's options",
       lunar_lander(LunarLanderConfig::Reward::shaped),
       [](std::unique_ptr<Env> time_limited) -> std::unique_ptr<Env> {
         return std::make_unique<DelayedReward>(std::move(time_limited));
       }},
  };
  return table;
}

// A family of environments sized by the N of its name, "Chain-20", "DeepSea-10".
struct Family {
  std::string_view prefix;  // the name up to N, "Chain-"
  std::string_view n_is;    // what N counts, for errors
  int min_n;
  int max_n;
  std::string_view observation_size;  // as a formula in N, for the listing
  std::optional<int> (*time_limit)(int n);
  std::string_view description;
  std::unique_ptr<Env> (*make)(const std::string& name, int n, const EnvOptions& options);
};

// The upper bounds are far beyond any size the experiments study; they keep the time limit and
// the observation's size (N for the chain, N * N for the sea) at most about a million.
const std::vector<Family>& families() {
  static const std::vector<Family> table{
      // N + 8 steps: see chain.hpp for why.
      {"Chain-", "the number of states", 2, 1'000'000, "N",
       [](int n) -> std::optional<int> { return n + 8; },
       "N >= 2 states in a row (Chain-10, Chain-20, ...); observation of size N, N + 8 steps",
       envs_detail::make_chain},
      // It terminates after N steps by itself, so it needs no time limit.
      {"DeepSea-", "the grid's side", 1, 1'000, "N*N",
       [](int) -> std::optional<int> { return std::nullopt; },
       "bsuite's deep sea, an N x N grid with per-cell action mappings (DeepSea-10, ...); "
       "one-hot observation of size N * N, N steps",
       envs_detail::make_deep_sea},
  };
  return table;
}

// N of a name that starts with the family's prefix; nullopt unless the rest is a whole number.
std::optional<int> size_in(const Family& family, std::string_view name) {
  const std::string_view digits = name.substr(family.prefix.size());
  int n = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (digits.empty() || error != std::errc{} || end != digits.data() + digits.size()) {
    return std::nullopt;
  }
  return n;
}

int parse_size(const Family& family, const std::string& name) {
  const std::optional<int> size = size_in(family, name);
  if (!size) {
    throw Error(fmt::format("'{}' is not {}N with N a whole number, such as {}20", name,
                            family.prefix, family.prefix));
  }
  const int n = *size;
  if (n < family.min_n || n > family.max_n) {
    throw Error(fmt::format("{}: N, {}, is {} to {}, got {}", name, family.n_is, family.min_n,
                            family.max_n, n));
  }
  return n;
}

std::unique_ptr<Env> with_limits(std::unique_ptr<Env> env, const std::string& name,
                                 std::optional<int> time_limit) {
  auto ordered = std::make_unique<OrderEnforcing>(std::move(env), name);
  if (!time_limit) return ordered;
  return std::make_unique<TimeLimit>(std::move(ordered), *time_limit);
}

}  // namespace

std::unique_ptr<Env> make_env(const std::string& name, const EnvOptions& options) {
  for (const auto& registration : registrations()) {
    if (registration.name == name) {
      auto env = with_limits(registration.make(name, options), name, registration.time_limit);
      if (!registration.wrap_time_limited) return env;
      return registration.wrap_time_limited(std::move(env));
    }
  }
  for (const auto& family : families()) {
    if (name.starts_with(family.prefix)) {
      const int n = parse_size(family, name);
      return with_limits(family.make(name, n, options), name, family.time_limit(n));
    }
  }
  std::string known;
  for (const auto& info : registered_envs()) known += (known.empty() ? "" : ", ") + info.name;
  throw Error(fmt::format("unknown environment '{}' (known: {})", name, known));
}

std::string registered_name(std::string_view name) {
  for (const auto& family : families()) {
    if (name.starts_with(family.prefix) && size_in(family, name)) {
      return std::string(family.prefix) + "N";
    }
  }
  return std::string(name);
}

std::vector<EnvInfo> registered_envs() {
  std::vector<EnvInfo> infos;
  for (const auto& registration : registrations()) {
    const auto env = registration.make(registration.name, {});
    infos.push_back({registration.name, env->observation_space().size(), env->action_space().n,
                     registration.time_limit, registration.description});
  }
  // A family's sizes depend on N, so it is listed once with observation_size 0 and no fixed
  // time limit; its formula and description say how they follow from N.
  for (const auto& family : families()) {
    const auto example = family.make(std::string(family.prefix) + "N", family.min_n, {});
    infos.push_back({std::string(family.prefix) + "N", 0, example->action_space().n, std::nullopt,
                     std::string(family.description), std::string(family.observation_size)});
  }
  return infos;
}

}  // namespace hdrl
