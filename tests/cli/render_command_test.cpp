// hdrl render as a user runs it: the files it writes and the errors it gives.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

#include "../support/command.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/test_names.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::run_hdrl;

std::uint32_t big_endian_at(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

// A GIF's image descriptors, each a ',' after a block's end; counted by walking the blocks, as
// the bytes of image data may hold a ',' too.
int gif_frames(const std::string& bytes) {
  const auto byte = [&](std::size_t at) { return static_cast<unsigned char>(bytes[at]); };
  std::size_t at = 13;  // header and logical screen; hdrl's GIFs have no global colour table
  const auto skip_sub_blocks = [&] {
    while (at < bytes.size() && byte(at) != 0) at += byte(at) + 1;
    ++at;
  };
  int frames = 0;
  while (at < bytes.size() && byte(at) != ';') {
    if (byte(at) == '!') {  // an extension: its label, then sub-blocks
      at += 2;
      skip_sub_blocks();
    } else if (byte(at) == ',') {
      ++frames;
      const unsigned packed = byte(at + 9);
      at += 10;
      if (packed & 0x80) at += 3U << ((packed & 7) + 1);  // the local colour table
      ++at;                                               // LZW minimum code size
      skip_sub_blocks();
    } else {
      return -1;
    }
  }
  return frames;
}

class RenderCommand : public testing::ScratchDirectoryTest {
 protected:
  std::string png(int frame, const std::string& name = "pictures") const {
    return read(dir_ / name / ("frame-" + fmt_frame(frame) + ".png"));
  }
  static std::string fmt_frame(int frame) {
    std::string digits = std::to_string(frame);
    return std::string(5 - digits.size(), '0') + digits;
  }
  long long pngs_in(const std::string& name) const {
    long long count = 0;
    for (const auto& entry : fs::directory_iterator(dir_ / name)) {
      count += entry.path().extension() == ".png" ? 1 : 0;
    }
    return count;
  }
};

TEST_F(RenderCommand, WritesPngFramesAndOneGifOfALunarLanderEpisode) {
  const auto result = run_hdrl(
      "render --env LunarLander-v3 --policy heuristic --seed 0 --width 150 --height 100 --every 5 "
      "--out " +
      out("pictures"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("heuristic on LunarLander-v3 (seed 0): 1 episode"));
  EXPECT_THAT(result.output, HasSubstr("frame-00000.png to "));
  EXPECT_THAT(result.output, HasSubstr(out("pictures") + "/episode.gif"));

  const long long frames = pngs_in("pictures");
  ASSERT_GT(frames, 10);
  for (const int frame : {0, static_cast<int>(frames) - 1}) {
    const std::string bytes = png(frame);
    ASSERT_GT(bytes.size(), 500U) << frame;
    EXPECT_EQ(bytes.substr(0, 8), "\x89PNG\r\n\x1a\n");
    EXPECT_EQ(big_endian_at(bytes, 16), 150U);
    EXPECT_EQ(big_endian_at(bytes, 20), 100U);
  }
  EXPECT_NE(png(0), png(static_cast<int>(frames) - 1)) << "the lander has moved";

  const std::string gif = read(dir_ / "pictures" / "episode.gif");
  EXPECT_EQ(gif.substr(0, 6), "GIF89a");
  EXPECT_GT(gif.size(), 2'000U);
  EXPECT_EQ(gif_frames(gif), frames);
}

TEST_F(RenderCommand, WritesTheSameFilesForTheSameSeedBitForBit) {
  for (const std::string name : {"a", "b"}) {
    ASSERT_EQ(run_hdrl("render --env CartPole-v1 --policy random --seed 7 --width 90 --height 60 "
                       "--out " +
                       out(name))
                  .exit_code,
              0);
  }
  ASSERT_EQ(pngs_in("a"), pngs_in("b"));
  for (int frame = 0; frame < pngs_in("a"); ++frame) EXPECT_EQ(png(frame, "a"), png(frame, "b"));
  EXPECT_EQ(read(dir_ / "a" / "episode.gif"), read(dir_ / "b" / "episode.gif"));
}

TEST_F(RenderCommand, DrawsTheStartsOfTwoSeedsDifferently) {
  for (const std::string seed : {"1", "2"}) {
    ASSERT_EQ(run_hdrl("render --env Acrobot-v1 --policy random --max-frames 1 --width 90 "
                       "--height 90 --seed " +
                       seed + " --out " + out(seed))
                  .exit_code,
              0);
  }
  EXPECT_NE(png(0, "1"), png(0, "2"));
}

TEST_F(RenderCommand, DrawsATrainedAgentFromItsCheckpoint) {
  ASSERT_EQ(run_hdrl("train --algo bqhd --env CartPole-v1 --episodes 3 --seed 0 --set dim=200 "
                     "--out " +
                     out("run"))
                .exit_code,
            0);
  const auto result = run_hdrl("render --checkpoint " + out("run") +
                               " --width 90 --height 60 --max-frames 4 --out " + out("pictures"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("bqhd greedy (majority vote) on CartPole-v1"));
  EXPECT_EQ(pngs_in("pictures"), 4);
}

class RenderEveryDrawableEnvironment : public testing::ScratchDirectoryTest,
                                       public ::testing::WithParamInterface<std::string> {};

TEST_P(RenderEveryDrawableEnvironment, WritesFramesThatFollowTheState) {
  const auto result = run_hdrl("render --env " + GetParam() +
                               " --policy random --seed 0 --max-frames 6 --width 80 --height 60 "
                               "--out " +
                               out("pictures"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto frame = [&](int i) {
    return read(dir_ / "pictures" / ("frame-0000" + std::to_string(i) + ".png"));
  };
  EXPECT_EQ(frame(0).substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_GT(frame(0).size(), 200U);
  EXPECT_NE(frame(0), frame(5)) << "five random steps move every one of them";
  EXPECT_EQ(read(dir_ / "pictures" / "episode.gif").substr(0, 6), "GIF89a");
}

INSTANTIATE_TEST_SUITE_P(Registered, RenderEveryDrawableEnvironment,
                         ::testing::Values("CartPole-v1", "Acrobot-v1", "MountainCar-v0",
                                           "LunarLander-v3", "Chain-10", "DeepSea-8"),
                         testing::CamelCaseName{});

struct BadRender {
  std::string name;
  std::string arguments;  // --out is added
  std::string message;
};

void PrintTo(const BadRender& input, std::ostream* out) {
  *out << input.name << ": hdrl render " << input.arguments << " (expects \"" << input.message
       << "\")";
}

class RenderRefuses : public testing::ScratchDirectoryTest,
                      public ::testing::WithParamInterface<BadRender> {};

TEST_P(RenderRefuses, WithOneClearMessageAndWritesNothing) {
  const auto result = run_hdrl("render " + GetParam().arguments + " --out " + out("pictures"));
  EXPECT_GT(result.exit_code, 0) << "neither success nor a crash";
  EXPECT_THAT(result.output, HasSubstr(GetParam().message));
  EXPECT_THAT(result.output, ::testing::Not(HasSubstr("internal error")));
  EXPECT_FALSE(fs::exists(dir_ / "pictures"));
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, RenderRefuses,
    ::testing::Values(
        BadRender{"UnknownEnvironment", "--env Nowhere-v0 --policy random",
                  "unknown environment 'Nowhere-v0'"},
        BadRender{"HeuristicOffLunarLander", "--env CartPole-v1 --policy heuristic",
                  "CartPole-v1 has no heuristic"},
        BadRender{"UnknownPolicy", "--env CartPole-v1 --policy clever", "unknown policy 'clever'"},
        BadRender{"NoPolicy", "--env CartPole-v1",
                  "render needs --policy heuristic, --policy random or --checkpoint DIR"},
        BadRender{"PolicyWithoutEnvironment", "--policy random", "--env NAME is needed"},
        BadRender{"MissingCheckpoint", "--checkpoint no-such-run",
                  "holds no checkpoint (checkpoint.hdrl is missing)"},
        BadRender{"PolicyAndCheckpoint", "--policy random --checkpoint no-such-run",
                  "--policy excludes --checkpoint"},
        BadRender{"ZeroWidth", "--env CartPole-v1 --policy random --width 0",
                  "--width and --height are 1 to 8192 pixels, got 0x400"},
        BadRender{"ZeroEvery", "--env CartPole-v1 --policy random --every 0",
                  "--every must be positive, got 0"}),
    testing::NameMember{});

TEST_F(RenderCommand, RefusesAnOutDirectoryThatHoldsOtherFilesAndKeepsThem) {
  fs::create_directories(dir_ / "pictures");
  write_file("pictures/results.csv", "1,2,3\n");
  const auto result =
      run_hdrl("render --env CartPole-v1 --policy random --overwrite --out " + out("pictures"));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("is not empty (it holds results.csv)"));
  EXPECT_EQ(read(dir_ / "pictures" / "results.csv"), "1,2,3\n");
  EXPECT_EQ(pngs_in("pictures"), 0);
}

}  // namespace
}  // namespace hdrl
