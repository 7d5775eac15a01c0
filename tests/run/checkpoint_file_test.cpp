// Checkpoint files: what is written reads back whole, and every way a file can be damaged gets
// one message that names it.

#include "hdrl/run/checkpoint_file.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/error_of.hpp"
#include "../support/scratch_directory.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::EndsWith;
using testing::error_of;
using ::testing::HasSubstr;

class CheckpointFile : public testing::ScratchDirectoryTest {
 protected:
  std::filesystem::path path() const { return dir_ / "checkpoint.hdrl"; }
  void write_good_file() const {
    write_checkpoint_file(path(), {.header = {{"run", {{"algo", "bqhd"}}}},
                                   .body = std::string("\x00\x01\x02 body", 8)});
  }
  std::string bytes() const { return read(path()); }
  void overwrite_with(const std::string& bytes) const {
    std::ofstream(path(), std::ios::binary | std::ios::trunc) << bytes;
  }
  std::string reading_error() const {
    return error_of([&] { read_checkpoint_file(path()); });
  }
};

TEST_F(CheckpointFile, ReadsBackItsHeaderAndBody) {
  write_good_file();
  const CheckpointContents contents = read_checkpoint_file(path());
  EXPECT_EQ(contents.header["run"]["algo"], "bqhd");
  EXPECT_EQ(contents.body, std::string("\x00\x01\x02 body", 8));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "checkpoint.hdrl.tmp"));
}

TEST_F(CheckpointFile, AStreamedBodyMakesTheSameFileAsOneInMemory) {
  const nlohmann::json header = {{"run", {{"algo", "bqhd"}}}};
  const std::string body(3 << 16, 'x');  // longer than the writer's buffer
  write_checkpoint_file(path(), {.header = header, .body = body});
  const std::string from_memory = bytes();
  write_checkpoint_file(path(), header, [&body](ByteWriter& out) {
    for (const char c : body) out.put(c);
  });
  EXPECT_EQ(bytes(), from_memory);
  EXPECT_EQ(read_checkpoint_file(path()).body, body);
}

TEST_F(CheckpointFile, LeavesTheOldFileAsItWasWhenTheBodyCannotBeWritten) {
  write_good_file();
  const std::string before = bytes();
  EXPECT_EQ(error_of([&] {
              write_checkpoint_file(path(), {{"n", 2}}, [](ByteWriter& out) {
                out.put(1);
                throw Error("the agent cannot be saved");
              });
            }),
            "the agent cannot be saved");
  EXPECT_EQ(bytes(), before);
}

TEST_F(CheckpointFile, ReplacesTheOldFileWhole) {
  write_good_file();
  write_checkpoint_file(path(), {.header = {{"n", 2}}, .body = "second"});
  EXPECT_EQ(read_checkpoint_file(path()).body, "second");
}

TEST_F(CheckpointFile, LeavesTheOldFileAsItWasWhenTheNewOneCannotBeWritten) {
  write_good_file();
  const std::string before = bytes();
  std::filesystem::create_directory(dir_ / "checkpoint.hdrl.tmp");  // the temporary cannot open
  EXPECT_THAT(error_of([&] { write_checkpoint_file(path(), {.header = {}, .body = "new"}); }),
              HasSubstr("open failed"));
  EXPECT_EQ(bytes(), before);
}

TEST_F(CheckpointFile, SaysAMissingFileCannotBeRead) {
  EXPECT_THAT(reading_error(), HasSubstr("cannot read checkpoint"));
}

TEST_F(CheckpointFile, SaysAFileIsNoCheckpointWithoutItsMagic) {
  overwrite_with("episode,return,length,total_steps,wall_seconds\n1,10,10,10,0.1\n");
  EXPECT_THAT(reading_error(), HasSubstr("is not an hdrl checkpoint"));
}

TEST_F(CheckpointFile, SaysATruncatedFileIsCutShortAtEveryLength) {
  write_good_file();
  const std::string whole = bytes();
  for (std::size_t length = 8; length < whole.size(); ++length) {
    overwrite_with(whole.substr(0, length));
    EXPECT_THAT(reading_error(), EndsWith("is cut short")) << "length " << length;
  }
}

TEST_F(CheckpointFile, SaysAFileWithBytesAfterItsEndIsTooLong) {
  write_good_file();
  overwrite_with(bytes() + "xx");
  EXPECT_THAT(reading_error(), HasSubstr("has 2 bytes after its end"));
}

TEST_F(CheckpointFile, FindsEveryFlippedBitOfTheHeaderAndBody) {
  write_good_file();
  const std::string whole = bytes();
  constexpr std::size_t kPrefix = 32;  // magic, version, two sizes, checksum
  for (std::size_t byte = kPrefix; byte < whole.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string flipped = whole;
      flipped[byte] = static_cast<char>(flipped[byte] ^ (1 << bit));
      overwrite_with(flipped);
      EXPECT_THAT(reading_error(), HasSubstr("is corrupt")) << "byte " << byte << " bit " << bit;
    }
  }
}

TEST_F(CheckpointFile, NamesAnotherFormatVersion) {
  write_good_file();
  std::string other = bytes();
  other[8] = 9;  // the version's low byte
  overwrite_with(other);
  EXPECT_THAT(reading_error(),
              HasSubstr(fmt::format("has format version 9; this build reads versions 1 to {}",
                                    kFormatVersion)));
}

}  // namespace
}  // namespace hdrl
