// The render plugin's entry point. The plugin holds hdrl_render and with it cairo, which maps a
// dozen libraries (X11's among them) and about 2 MB of resident pages: `hdrl` loads it only for
// `hdrl render`, so that training runs stay small.

#include "hdrl/render/render_episodes.hpp"

extern "C" void hdrl_render_episodes(hdrl::Env& env, hdrl::Agent& policy,
                                     const hdrl::RenderPlan& plan, const std::filesystem::path& out,
                                     hdrl::RenderedEpisodes& rendered) {
  rendered = hdrl::render_episodes(env, policy, plan, out);
}
