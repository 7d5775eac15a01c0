#pragma once

// Pictures of a policy's episodes: every shown state as DIR/frame-00000.png, frame-00001.png, ...
// and all of them as one animation, DIR/episode.gif. The layer that sees both an environment
// and a policy, as the runner is.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hdrl/agent.hpp"
#include "hdrl/env.hpp"

namespace hdrl {

inline constexpr const char* kRenderGifName = "episode.gif";

struct RenderPlan {
  std::string env_name{};  // for messages
  std::uint64_t seed = 0;  // the first reset's; later episodes continue the generator
  long long episodes = 1;
  // Every `every`-th step is shown, and each episode's first and last state.
  long long every = 1;
  std::optional<long long> max_frames{};  // stop once this many are written; none: no limit
  int width = 600, height = 400;          // pixels
  // Replace an earlier render in the directory (its frame-*.png and episode.gif files).
  bool overwrite = false;
};

struct RenderedEpisodes {
  std::vector<std::filesystem::path> frames{};  // the PNG files, in order
  std::filesystem::path gif{};
  std::vector<double> returns{};  // one per episode begun
  bool cut_short = false;         // max_frames stopped the last episode before its end
  long long steps = 0;
};

// The name of frame `index` (0-based): frame-00000.png.
std::string frame_file_name(long long index);

// Runs the episodes, the policy acting on each observation (nothing is learnt), and writes the
// pictures into `out`, which it creates. Throws hdrl::Error, before writing anything, for an
// environment that cannot be pictured, a plan value out of range, or an `out` that is a file or
// holds anything else than (with overwrite) an earlier render's pictures; and for a failed write.
// The same plan, environment and policy give the same files, byte for byte.
RenderedEpisodes render_episodes(Env& env, Agent& policy, const RenderPlan& plan,
                                 const std::filesystem::path& out);

}  // namespace hdrl
