#include "checks.hpp"

#include <fmt/format.h>

#include "hdrl/error.hpp"

namespace hdrl::envs_detail {

std::string describe_actions(const DiscreteSpace& space) {
  if (space.n > 3) return fmt::format("{{0, ..., {}}}", space.n - 1);
  std::string actions;
  for (int a = 0; a < space.n; ++a) actions += fmt::format("{}{}", a == 0 ? "" : ", ", a);
  return "{" + actions + "}";
}

void check_action(const DiscreteSpace& space, int action, std::string_view env_name) {
  if (action >= 0 && action < space.n) return;
  throw Error(fmt::format("action {} is outside {}'s action space {}", action, env_name,
                          describe_actions(space)));
}

void check_state_size(std::span<const double> state, std::size_t expected,
                      std::string_view env_name) {
  if (state.size() == expected) return;
  throw Error(fmt::format("{}'s state has {} values, got {}", env_name, expected, state.size()));
}

Pcg64& reset_generator(std::optional<Pcg64>& generator, std::optional<std::uint64_t> seed) {
  if (seed) {
    generator.emplace(*seed);
  } else if (!generator) {
    generator.emplace(0);
  }
  return *generator;
}

}  // namespace hdrl::envs_detail
