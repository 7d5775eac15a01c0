#include "hdrl/render/render_episodes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string_view>

#include "hdrl/error.hpp"
#include "hdrl/render/gif_writer.hpp"
#include "hdrl/render/png.hpp"
#include "hdrl/render/rasterise.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

// An episode's last frame stays a second, so that a looping animation shows how it ended.
constexpr int kEndPauseCentiseconds = 100;
// Browsers show frames of 0 or 1 centisecond for 10; 2 is the shortest they honour.
constexpr int kShortestDelay = 2;
constexpr int kLongestDelay = 65535;  // GIF's 16 bits

bool is_render_file(std::string_view name) {
  if (name == kRenderGifName) return true;
  constexpr std::string_view kPrefix = "frame-", kSuffix = ".png";
  if (!name.starts_with(kPrefix) || !name.ends_with(kSuffix)) return false;
  const std::string_view digits =
      name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
  return !digits.empty() &&
         std::ranges::all_of(digits, [](char c) { return c >= '0' && c <= '9'; });
}

void check_plan(const RenderPlan& plan) {
  if (plan.episodes < 1)
    throw Error(fmt::format("--episodes must be positive, got {}", plan.episodes));
  if (plan.every < 1) throw Error(fmt::format("--every must be positive, got {}", plan.every));
  if (plan.max_frames && *plan.max_frames < 1) {
    throw Error(fmt::format("--max-frames must be positive, got {}", *plan.max_frames));
  }
  for (const int side : {plan.width, plan.height}) {
    if (side < 1 || side > kMaxImageSide) {
      throw Error(fmt::format("--width and --height are 1 to {} pixels, got {}x{}", kMaxImageSide,
                              plan.width, plan.height));
    }
  }
}

// An empty directory to write into; earlier pictures removed only when asked, and nothing else
// ever touched.
void prepare_directory(const fs::path& out, bool overwrite) {
  if (!fs::exists(out)) {
    fs::create_directories(out);
    return;
  }
  if (!fs::is_directory(out)) {
    throw Error(fmt::format("--out {} is a file, not a directory", out.string()));
  }
  std::vector<fs::path> earlier;
  for (const fs::directory_entry& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (!overwrite || !entry.is_regular_file() || !is_render_file(name)) {
      throw Error(fmt::format(
          "--out {} is not empty (it holds {}); {}", out.string(), name,
          overwrite ? "--overwrite replaces only an earlier render's frame-*.png and episode.gif"
                    : "choose another directory, or --overwrite to replace an earlier render"));
    }
    earlier.push_back(entry.path());
  }
  for (const fs::path& file : earlier) fs::remove(file);
}

// A directory that cannot be read or made is the user's to mend, not an internal error.
void prepare_directory_or_say_why(const fs::path& out, bool overwrite) {
  try {
    prepare_directory(out, overwrite);
  } catch (const fs::filesystem_error& e) {
    throw Error(fmt::format("--out {}: {}", out.string(), e.code().message()));
  }
}

// Frames wait for the next one, which decides how long they are shown.
class FrameSink {
 public:
  FrameSink(const fs::path& out, const RenderPlan& plan, double frames_per_second)
      : out_(out),
        gif_(out / kRenderGifName, plan.width, plan.height),
        frames_per_second_(frames_per_second) {}

  void add(Image frame, long long step, std::vector<fs::path>& written) {
    if (pending_) {
      // From the shown steps' times, rounded once each, so that the delays never drift.
      const long long delay = centiseconds(step) - centiseconds(pending_step_);
      gif_.add_frame(*pending_,
                     static_cast<int>(std::clamp<long long>(delay, kShortestDelay, kLongestDelay)));
    }
    const fs::path path = out_ / frame_file_name(static_cast<long long>(written.size()));
    write_png(frame, path);
    written.push_back(path);
    pending_ = std::move(frame);
    pending_step_ = step;
  }

  // The episode's last frame, shown for the end's pause.
  void end_episode() {
    if (pending_) gif_.add_frame(*pending_, kEndPauseCentiseconds);
    pending_.reset();
  }

  void finish() {
    end_episode();
    gif_.finish();
  }

 private:
  long long centiseconds(long long step) const {
    return std::llround(100.0 * static_cast<double>(step) / frames_per_second_);
  }

  fs::path out_;
  GifWriter gif_;
  double frames_per_second_;
  std::optional<Image> pending_;
  long long pending_step_ = 0;
};

}  // namespace

std::string frame_file_name(long long index) { return fmt::format("frame-{:05d}.png", index); }

RenderedEpisodes render_episodes(Env& env, Agent& policy, const RenderPlan& plan,
                                 const fs::path& out) {
  const Drawable* drawable = env.drawable();
  if (!drawable) {
    throw Error(fmt::format("{} cannot be pictured: it has no scene to draw", plan.env_name));
  }
  check_plan(plan);
  prepare_directory_or_say_why(out, plan.overwrite);

  RenderedEpisodes rendered{.gif = out / kRenderGifName};
  FrameSink sink(out, plan, drawable->frames_per_second());
  const auto full = [&] {
    return plan.max_frames && static_cast<long long>(rendered.frames.size()) >= *plan.max_frames;
  };
  const auto show = [&](long long step) {
    sink.add(rasterise(drawable->scene(), plan.width, plan.height), step, rendered.frames);
  };
  for (long long episode = 0; episode < plan.episodes && !full(); ++episode) {
    policy.on_episode_start();
    Observation observation =
        env.reset(episode == 0 ? std::optional<std::uint64_t>(plan.seed) : std::nullopt);
    double episode_return = 0.0;
    show(0);
    bool ended = false;
    for (long long step = 1; !ended && !full(); ++step) {
      StepResult result = env.step(policy.act(observation));
      ++rendered.steps;
      episode_return += result.reward;
      observation = std::move(result.observation);
      ended = result.terminated || result.truncated;
      if (ended || step % plan.every == 0) show(step);
    }
    rendered.cut_short = !ended;
    policy.on_episode_end();
    sink.end_episode();
    rendered.returns.push_back(episode_return);
  }
  sink.finish();
  return rendered;
}

}  // namespace hdrl
