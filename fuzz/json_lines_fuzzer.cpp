// The JSON-lines readers on any text: `hdrl rollout`'s episodes and `hdrl act`'s observations.
// Each line is answered or refused with hdrl::Error, and nothing else.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "hdrl/agents/random_policy.hpp"
#include "hdrl/envs/rollout.hpp"
#include "hdrl/error.hpp"
#include "hdrl/run/act_on_lines.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const char* env : {"CartPole-v1", "Chain-10"}) {
    std::istringstream in(text);
    std::ostringstream out;
    try {
      hdrl::run_rollout(env, {}, in, out);
    } catch (const hdrl::Error&) {
    }
  }
  std::istringstream in(text);
  std::ostringstream out;
  hdrl::RandomPolicy policy(2, 0);
  try {
    hdrl::act_on_lines(policy, 4, in, out);
  } catch (const hdrl::Error&) {
  }
  return 0;
}
