#pragma once

// A policy as a filter, for `hdrl act`: observations in, actions out, one per line.

#include <cstddef>
#include <istream>
#include <ostream>

#include "hdrl/agent.hpp"

namespace hdrl {

// Reads observations, one JSON array of numbers per line, and writes the policy's action for
// each on a line of its own, flushed at once. Blank lines are skipped. Throws hdrl::Error
// ("line N: ...") at the first line that is malformed, not an array of numbers or of another
// size than observation_size; the actions written before it stay written.
void act_on_lines(Agent& policy, std::size_t observation_size, std::istream& in, std::ostream& out);

}  // namespace hdrl
