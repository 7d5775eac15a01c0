#include "hdrl/render/render_episodes.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/error_of.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/scripted_run.hpp"
#include "hdrl/agents/random_policy.hpp"
#include "hdrl/envs/registry.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using testing::error_of;
using ::testing::HasSubstr;

class RenderEpisodes : public testing::ScratchDirectoryTest {
 protected:
  // CartPole under a random policy, both seeded, as small pictures.
  RenderedEpisodes render(RenderPlan plan, const std::string& name = "pictures") const {
    const auto env = make_env("CartPole-v1");
    RandomPolicy policy(2, 1);
    plan.env_name = "CartPole-v1";
    plan.width = 60;
    plan.height = 40;
    return render_episodes(*env, policy, plan, dir_ / name);
  }
  std::vector<std::string> files_in(const std::string& name) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_ / name)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(RenderEpisodes, WritesOneFrameForTheStartAndOneForEveryStep) {
  const RenderedEpisodes rendered = render({.seed = 3});
  ASSERT_EQ(rendered.returns.size(), 1U);
  EXPECT_EQ(rendered.frames.size(), static_cast<std::size_t>(rendered.steps) + 1);
  EXPECT_EQ(rendered.frames.front(), dir_ / "pictures" / "frame-00000.png");
  EXPECT_DOUBLE_EQ(rendered.returns[0], static_cast<double>(rendered.steps))
      << "CartPole pays 1 a step";
  EXPECT_EQ(files_in("pictures").size(), rendered.frames.size() + 1) << "and episode.gif";
  EXPECT_TRUE(fs::exists(rendered.gif));
  EXPECT_FALSE(rendered.cut_short);
}

TEST_F(RenderEpisodes, ShowsEveryKthStepAndTheLastOne) {
  const long long steps = render({.seed = 3}, "all").steps;
  const RenderedEpisodes sparse = render({.seed = 3, .every = 4}, "sparse");
  EXPECT_EQ(sparse.steps, steps);
  const auto shown = static_cast<std::size_t>(1 + steps / 4 + (steps % 4 == 0 ? 0 : 1));
  EXPECT_EQ(sparse.frames.size(), shown);
}

TEST_F(RenderEpisodes, StopsAtMaxFramesAndSaysTheEpisodeWasCutShort) {
  const RenderedEpisodes rendered = render({.seed = 3, .max_frames = 5});
  EXPECT_EQ(rendered.frames.size(), 5U);
  EXPECT_EQ(rendered.steps, 4);
  EXPECT_TRUE(rendered.cut_short);
}

TEST_F(RenderEpisodes, NumbersTheFramesOfLaterEpisodesOnFromTheFirst) {
  const RenderedEpisodes one = render({.seed = 3}, "one");
  const RenderedEpisodes two = render({.seed = 3, .episodes = 2}, "two");
  ASSERT_EQ(two.returns.size(), 2U);
  EXPECT_EQ(two.returns[0], one.returns[0]);
  EXPECT_EQ(two.frames.size(), static_cast<std::size_t>(two.steps) + 2);
  EXPECT_EQ(two.frames.back().filename(), frame_file_name(two.steps + 1));
}

TEST_F(RenderEpisodes, WritesTheSameBytesForTheSameSeedAndOthersForAnother) {
  render({.seed = 3}, "a");
  render({.seed = 3}, "b");
  render({.seed = 4}, "c");
  ASSERT_EQ(files_in("a"), files_in("b"));
  for (const std::string& name : files_in("a")) {
    EXPECT_EQ(read(dir_ / "a" / name), read(dir_ / "b" / name)) << name;
  }
  EXPECT_NE(read(dir_ / "a" / "frame-00000.png"), read(dir_ / "c" / "frame-00000.png"));
}

TEST_F(RenderEpisodes, RefusesAnEnvironmentWithoutAPictureBeforeWritingAnything) {
  testing::ScriptedEnv env(3);
  RandomPolicy policy(2, 0);
  EXPECT_THAT(error_of([&] { render_episodes(env, policy, {.env_name = "Scripted"}, dir_ / "p"); }),
              HasSubstr("Scripted cannot be pictured"));
  EXPECT_FALSE(fs::exists(dir_ / "p"));
}

TEST_F(RenderEpisodes, RefusesPlanValuesOutOfRange) {
  EXPECT_THAT(error_of([&] { render({.episodes = 0}); }), HasSubstr("--episodes must be positive"));
  EXPECT_THAT(error_of([&] { render({.every = 0}); }), HasSubstr("--every must be positive"));
  EXPECT_THAT(error_of([&] { render({.max_frames = 0}); }),
              HasSubstr("--max-frames must be positive"));
  EXPECT_FALSE(fs::exists(dir_ / "pictures"));
}

TEST_F(RenderEpisodes, LeavesADirectoryWithOtherFilesAlone) {
  fs::create_directories(dir_ / "pictures");
  write_file("pictures/notes.txt", "mine");
  for (const bool overwrite : {false, true}) {
    EXPECT_THAT(error_of([&] { render({.overwrite = overwrite}); }),
                HasSubstr("is not empty (it holds notes.txt)"));
  }
  EXPECT_EQ(files_in("pictures"), std::vector<std::string>{"notes.txt"});
  EXPECT_EQ(read(dir_ / "pictures" / "notes.txt"), "mine");
}

TEST_F(RenderEpisodes, ReplacesAnEarlierRenderOnlyWhenToldTo) {
  const RenderedEpisodes longer = render({.seed = 3});
  EXPECT_THAT(error_of([&] { render({.seed = 3}); }), HasSubstr("or --overwrite to replace"));
  const RenderedEpisodes shorter = render({.seed = 3, .max_frames = 2, .overwrite = true});
  ASSERT_GT(longer.frames.size(), 2U);
  EXPECT_EQ(files_in("pictures"),
            (std::vector<std::string>{"episode.gif", "frame-00000.png", "frame-00001.png"}))
      << "no frame of the longer render is left behind";
  EXPECT_EQ(shorter.frames.size(), 2U);
}

TEST_F(RenderEpisodes, RefusesAnOutThatIsAFile) {
  write_file("pictures", "not a directory");
  EXPECT_THAT(error_of([&] { render({}); }), HasSubstr("is a file, not a directory"));
  EXPECT_EQ(read(dir_ / "pictures"), "not a directory");
}

}  // namespace
}  // namespace hdrl
