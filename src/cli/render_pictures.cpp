#include "render_pictures.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/render/render_episodes.hpp"

namespace hdrl::cli {

void render_pictures(const RenderArgs& args) {
  PolicyOnEnv chosen = choose_policy(args.choice);
  const std::unique_ptr<Env> env = make_env(chosen.env, chosen.env_options);
  const RenderPlan plan{.env_name = chosen.env,
                        .seed = args.choice.seed,
                        .episodes = args.episodes,
                        .every = args.every,
                        .max_frames = args.max_frames,
                        .width = args.width,
                        .height = args.height,
                        .overwrite = args.overwrite};
  const RenderedEpisodes rendered = render_episodes(*env, *chosen.policy, plan, args.out);

  const std::size_t episodes = rendered.returns.size();
  const char* plural = episodes == 1 ? "" : "s";
  std::cout << fmt::format("{} on {} (seed {}): {} episode{}, {} steps, return{} {:.2f}{}\n",
                           chosen.name, chosen.env, args.choice.seed, episodes, plural,
                           rendered.steps, plural, fmt::join(rendered.returns, ", "),
                           rendered.cut_short ? " (the last cut short by --max-frames)" : "");
  std::cout << fmt::format("wrote {} frames, {} to {}, and {} ({} bytes)\n", rendered.frames.size(),
                           rendered.frames.front().string(), rendered.frames.back().string(),
                           rendered.gif.string(), std::filesystem::file_size(rendered.gif));
}

}  // namespace hdrl::cli
