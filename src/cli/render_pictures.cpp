#include "render_pictures.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/plugin.hpp"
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
  using RenderEpisodes =
      void (*)(Env&, Agent&, const RenderPlan&, const std::filesystem::path&, RenderedEpisodes&);
  const auto render_in_plugin =
      reinterpret_cast<RenderEpisodes>(load_plugin_entry({.what = "the renderer",
                                                          .file_name = HDRL_RENDER_PLUGIN_NAME,
                                                          .path_variable = "HDRL_RENDER_PLUGIN"},
                                                         "hdrl_render_episodes"));
  RenderedEpisodes rendered;
  render_in_plugin(*env, *chosen.policy, plan, args.out, rendered);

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
