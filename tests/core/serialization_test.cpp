// The binary form of checkpoints: what is written reads back, and a reader names the field that
// does not fit instead of reading past it.

#include "hdrl/serialization.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "../support/error_of.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {
namespace {

using testing::error_of;
using ::testing::HasSubstr;

TEST(ByteStream, ReadsBackNumbersArraysAndTextAsWritten) {
  ByteWriter out;
  out.put(-7);
  out.put(2.5e-300);
  out.put_bool(true);
  out.put_array(std::span<const float>(std::vector<float>{1.5F, -0.0F, 3e38F}));
  out.put_string("bqhd");
  ByteReader in(out.bytes(), "test");
  EXPECT_EQ(in.get<int>("int"), -7);
  EXPECT_EQ(in.get<double>("double"), 2.5e-300);
  EXPECT_TRUE(in.get_bool("flag"));
  std::array<float, 3> values{};
  in.get_array_into(std::span<float>(values), "floats");
  EXPECT_EQ(values, (std::array<float, 3>{1.5F, -0.0F, 3e38F}));
  EXPECT_EQ(in.get_string("name"), "bqhd");
  EXPECT_EQ(error_of([&] { in.expect_end(); }), "no error");
}

TEST(ByteStream, NamesAFieldThatIsCutShort) {
  ByteWriter out;
  out.put<std::int16_t>(1);
  ByteReader in(out.bytes(), "checkpoint 'x'");
  EXPECT_EQ(error_of([&] { in.get<std::int64_t>("replay size"); }),
            "checkpoint 'x': replay size is cut short");
}

TEST(ByteStream, RefusesAnArrayOfAnotherLengthThanExpected) {
  ByteWriter out;
  out.put_array(std::span<const float>(std::vector<float>(4, 1.0F)));
  ByteReader in(out.bytes(), "checkpoint 'x'");
  std::array<float, 3> values{};
  EXPECT_EQ(error_of([&] { in.get_array_into(std::span<float>(values), "model weights"); }),
            "checkpoint 'x': model weights holds 4 values where 3 are expected");
}

TEST(ByteStream, RefusesALengthBeyondTheBytesLeftWithoutAllocatingIt) {
  ByteWriter out;
  out.put<std::uint64_t>(std::uint64_t{1} << 60);  // a corrupt length
  ByteReader in(out.bytes(), "checkpoint 'x'");
  EXPECT_THAT(error_of([&] { in.get_array<double>("recent returns"); }), HasSubstr("cut short"));
}

TEST(ByteStream, RefusesATruthValueOtherThanZeroOrOne) {
  ByteWriter out;
  out.put<std::uint8_t>(2);
  ByteReader in(out.bytes(), "checkpoint 'x'");
  EXPECT_EQ(error_of([&] { in.get_bool("finished"); }),
            "checkpoint 'x': finished is 2, not a truth value");
}

TEST(ByteStream, SaysWhenBytesAreLeftOver) {
  ByteWriter out;
  out.put(1);
  ByteReader in(out.bytes(), "checkpoint 'x'");
  EXPECT_THAT(error_of([&] { in.expect_end(); }), HasSubstr("4 bytes are left over"));
}

TEST(Pcg64Checkpoint, ALoadedGeneratorContinuesTheSavedOnesSequence) {
  Pcg64 generator(12345);
  generator.next_u32();  // leaves half a 64-bit draw buffered
  ByteWriter out;
  generator.save(out);
  ByteReader in(out.bytes(), "test");
  Pcg64 loaded = Pcg64::load(in);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(loaded.next_u32(), generator.next_u32());
  EXPECT_EQ(loaded.uniform(), generator.uniform());
}

TEST(Pcg64Checkpoint, RefusesAnEvenIncrement) {
  ByteWriter out;
  for (int word = 0; word < 4; ++word) out.put<std::uint64_t>(2);
  out.put_bool(false);
  out.put<std::uint32_t>(0);
  ByteReader in(out.bytes(), "checkpoint 'x'");
  EXPECT_THAT(error_of([&] { Pcg64::load(in); }), HasSubstr("increment is even"));
}

}  // namespace
}  // namespace hdrl
