// hdrl render: pictures of a policy's episodes, as PNG frames and one animated GIF.

#include <memory>
#include <string>

#include "commands.hpp"
#include "hdrl/error.hpp"
#include "render_pictures.hpp"

namespace hdrl::cli {

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand(
      "render",
      "Draw a fixed policy's, or a trained agent's greedy, episodes: DIR/frame-00000.png, ... and "
      "DIR/episode.gif");
  add_policy_options(*cmd, args->choice);
  cmd->add_option("--out", args->out, "Directory for the frames and the GIF (new or empty)")
      ->required();
  cmd->add_option("--seed", args->choice.seed,
                  "Seed of the first episode's reset and of the random policy")
      ->capture_default_str();
  cmd->add_option("--episodes", args->episodes, "Number of episodes, one after another")
      ->capture_default_str();
  cmd->add_option("--every", args->every,
                  "Draw every K-th step (and each episode's first and last state)")
      ->capture_default_str();
  cmd->add_option("--max-frames", args->max_frames, "Stop after N frames");
  cmd->add_option("--width", args->width, "Picture width in pixels")->capture_default_str();
  cmd->add_option("--height", args->height, "Picture height in pixels")->capture_default_str();
  cmd->add_flag("--overwrite", args->overwrite,
                "Replace an earlier render's frames and GIF in --out (nothing else)");
  cmd->callback([args] {
    if (args->choice.policy.empty() && args->choice.checkpoint.empty()) {
      throw Error("render needs --policy heuristic, --policy random or --checkpoint DIR");
    }
    render_pictures(*args);
  });
}

}  // namespace hdrl::cli
