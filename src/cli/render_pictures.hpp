#pragma once

// What `hdrl render` does once its options are read. A build without cairo and giflib has only
// the refusal (render_pictures_unavailable.cpp).

#include <optional>
#include <string>

#include "chosen_policy.hpp"

namespace hdrl::cli {

struct RenderArgs {
  PolicyOptions choice;
  std::string out;
  long long episodes = 1;
  long long every = 1;
  std::optional<long long> max_frames;
  int width = 600, height = 400;
  bool overwrite = false;
};

// Throws hdrl::Error naming the problem.
void render_pictures(const RenderArgs& args);

}  // namespace hdrl::cli
