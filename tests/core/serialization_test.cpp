// The binary form of checkpoints: what is written reads back, and a reader names the field that
// does not fit instead of reading past it.

#include "hdrl/serialization.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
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

TEST(ByteStream, AWriterWithASinkPassesOnTheBytesAnInMemoryOneHolds) {
  const auto write = [](ByteWriter& out) {
    out.put(std::uint64_t{42});
    out.put_array(std::span<const double>(std::vector<double>{0.5, -1.0}));
    out.put_record([](ByteWriter& record) { record.put_string("agent"); });
  };
  ByteWriter in_memory;
  write(in_memory);
  std::string passed_on;
  ByteWriter streamed([&passed_on](std::string_view bytes) { passed_on += bytes; });
  write(streamed);
  EXPECT_EQ(passed_on, in_memory.bytes());
  EXPECT_EQ(streamed.written(), in_memory.bytes().size());
  EXPECT_TRUE(streamed.bytes().empty());
}

TEST(ByteStream, ARecordReadsBackAsTheStringOfWhatItPut) {
  ByteWriter out;
  out.put_record([](ByteWriter& record) {
    record.put(-3);
    record.put_bool(false);
  });
  ByteWriter expected_record;
  expected_record.put(-3);
  expected_record.put_bool(false);
  ByteReader in(out.bytes(), "test");
  EXPECT_EQ(in.get_string("record"), expected_record.bytes());
  EXPECT_EQ(error_of([&] { in.expect_end(); }), "no error");
}

TEST(ByteStream, RefusesARecordThatPutsOtherBytesTheSecondTime) {
  int calls = 0;
  ByteWriter out;
  EXPECT_THAT(error_of([&] {
                out.put_record([&calls](ByteWriter& record) {
                  if (++calls == 2) record.put(1);
                });
              }),
              HasSubstr("a record put 0 bytes, then 4"));
}

TEST(ByteStream, ArraysOfComputedValuesReadBackValueByValue) {
  ByteWriter out;
  out.put_array_of<int>(3, [](std::size_t i) { return static_cast<int>(i * i); });
  ByteReader in(out.bytes(), "test");
  std::vector<int> values;
  in.get_array_of<int>(3, "squares",
                       [&values](std::size_t, int value) { values.push_back(value); });
  EXPECT_EQ(values, (std::vector<int>{0, 1, 4}));
  ByteReader same_as_array(out.bytes(), "test");
  std::array<int, 3> as_array{};
  same_as_array.get_array_into(std::span<int>(as_array), "squares");
  EXPECT_EQ(as_array, (std::array<int, 3>{0, 1, 4}));
}

TEST(ByteStream, NamesAComputedArrayOfTheWrongLength) {
  ByteWriter out;
  out.put_array_of<int>(2, [](std::size_t) { return 0; });
  ByteReader in(out.bytes(), "checkpoint 'x'");
  EXPECT_EQ(error_of([&] { in.get_array_of<int>(3, "replay actions", [](std::size_t, int) {}); }),
            "checkpoint 'x': replay actions holds 2 values where 3 are expected");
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
