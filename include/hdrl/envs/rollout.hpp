#pragma once

// Replays action sequences on a registered environment: the engine of `hdrl rollout`, and the
// way the tests compare the environments with Gymnasium's recorded trajectories.

#include <iosfwd>
#include <string>

#include "hdrl/env.hpp"

namespace hdrl {

// Reads JSON lines from `in`, each {"seed": s, "initial_state": [...] (optional),
// "steps": [{"action": a}, ...]}; other fields are ignored, so Gymnasium recordings are valid
// input, and blank lines are skipped. For each line it resets with the seed, overwrites the state
// when initial_state is given (an error on an environment that cannot restore one), applies the
// actions, and writes one line to `out`:
// {"initial_state":[...],"initial_obs":[...],"steps":[{"obs":[...],"state":[...],"reward":r,
// "terminated":b,"truncated":b},...]}. Numbers are written shortest round-trip (std::to_chars);
// obs values are the float32 widened to double, as Python prints float(np.float32(v)).
// Each output line is flushed as soon as it is complete. Throws hdrl::Error naming the line
// number and the problem at the first bad line; earlier lines stay written.
void run_rollout(const std::string& env_name, const EnvOptions& options, std::istream& in,
                 std::ostream& out);

}  // namespace hdrl
