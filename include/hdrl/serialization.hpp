#pragma once

// The binary form of a checkpoint's state: numbers in the machine's byte order (little-endian on
// every target hdrl builds for, x86-64 and aarch64 alike), arrays with their length in front.
// A reader checks every length against what it expects and names the field that is wrong, so
// that a checkpoint of another shape is refused before anything is half-loaded.

#include <fmt/format.h>

#include <bit>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "hdrl/error.hpp"

namespace hdrl {

static_assert(std::endian::native == std::endian::little,
              "checkpoints are little-endian, as every supported target is");

// The layout's version, which a checkpoint file records. 1: every stored observation as its n
// values. 2: a replay buffer whose observations are all one-hot stores each as its one entry.
// 3: the replay buffer records where each episode starts (for targets over several steps).
// A reader reads every version up to its own.
inline constexpr std::uint32_t kFormatVersion = 3;

template <typename T>
concept Number = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

// Into memory by default; with a sink, each piece goes to the sink as it is put, so that state
// too large to hold twice (a full replay buffer) is never copied whole.
class ByteWriter {
 public:
  using Sink = std::function<void(std::string_view)>;

  ByteWriter() = default;
  explicit ByteWriter(Sink sink) : sink_(std::move(sink)) {}

  template <Number T>
  void put(T value) {
    append(&value, sizeof value);
  }
  void put_bool(bool value) { put<std::uint8_t>(value ? 1 : 0); }
  // The length, then the values.
  template <Number T>
  void put_array(std::span<const T> values) {
    put<std::uint64_t>(values.size());
    append(values.data(), values.size_bytes());
  }
  // The same layout, for values that are not stored as an array of T (bits, narrower types):
  // value_at(i) gives the i-th of `count` values.
  template <Number T, std::invocable<std::size_t> ValueAt>
  void put_array_of(std::size_t count, ValueAt value_at) {
    put<std::uint64_t>(count);
    for (std::size_t i = 0; i < count; ++i) put<T>(value_at(i));
  }
  void put_string(std::string_view text) {
    put_array(std::span<const char>(text.data(), text.size()));
  }
  // What `write` puts, as a string that ByteReader::get_string reads back. `write` runs twice,
  // once to count its bytes and once to put them, so the record is never held in memory.
  void put_record(const std::function<void(ByteWriter&)>& write) {
    ByteWriter counter([](std::string_view) {});
    write(counter);
    put<std::uint64_t>(counter.written());
    const std::uint64_t start = written_;
    write(*this);
    if (written_ - start != counter.written()) {
      throw Error(
          fmt::format("a record put {} bytes, then {}", counter.written(), written_ - start));
    }
  }
  // Bytes as they are, no length in front: for a body that was serialised before.
  void put_bytes(std::string_view bytes) { append(bytes.data(), bytes.size()); }

  std::uint64_t written() const { return written_; }
  // What an in-memory writer holds (empty for a writer with a sink).
  const std::string& bytes() const& { return bytes_; }
  std::string bytes() && { return std::move(bytes_); }

 private:
  void append(const void* data, std::size_t size) {
    if (size == 0) return;
    written_ += size;
    const std::string_view piece(static_cast<const char*>(data), size);
    if (sink_) {
      sink_(piece);
    } else {
      bytes_.append(piece);
    }
  }

  Sink sink_;
  std::string bytes_;
  std::uint64_t written_ = 0;
};

class ByteReader {
 public:
  // `source` names what is read in messages, e.g. the checkpoint's path; `format_version` is
  // the layout the bytes were written in.
  ByteReader(std::string_view bytes, std::string source,
             std::uint32_t format_version = kFormatVersion)
      : bytes_(bytes), source_(std::move(source)), format_version_(format_version) {}

  std::uint32_t format_version() const { return format_version_; }

  template <Number T>
  T get(std::string_view field) {
    T value;
    take(&value, sizeof value, field);
    return value;
  }
  bool get_bool(std::string_view field) {
    const auto value = get<std::uint8_t>(field);
    if (value > 1) fail(fmt::format("{} is {}, not a truth value", field, value));
    return value == 1;
  }
  // Exactly out.size() values, as put_array wrote them.
  template <Number T>
  void get_array_into(std::span<T> out, std::string_view field) {
    expect_length(out.size(), field);
    take(out.data(), out.size_bytes(), field);
  }
  // Exactly `count` values, as put_array_of wrote them, each handed to store(i, value).
  template <Number T, std::invocable<std::size_t, T> Store>
  void get_array_of(std::size_t count, std::string_view field, Store store) {
    expect_length(count, field);
    if (count > remaining() / sizeof(T)) fail(fmt::format("{} is cut short", field));
    for (std::size_t i = 0; i < count; ++i) store(i, get<T>(field));
  }
  template <Number T>
  std::vector<T> get_array(std::string_view field) {
    const auto length = get<std::uint64_t>(field);
    if (length > remaining() / sizeof(T)) fail(fmt::format("{} is cut short", field));
    std::vector<T> values(length);
    take(values.data(), length * sizeof(T), field);
    return values;
  }
  std::string get_string(std::string_view field) {
    const std::vector<char> chars = get_array<char>(field);
    return {chars.begin(), chars.end()};
  }
  // A field's value is `expected`: for sizes that the reading object already has.
  template <Number T>
  void expect(T expected, std::string_view field) {
    const T value = get<T>(field);
    if (value != expected)
      fail(fmt::format("{} is {} where {} is expected", field, value, expected));
  }
  // Throws hdrl::Error if bytes are left over: a reader that stops early has misread.
  void expect_end() const {
    if (remaining() != 0)
      fail(fmt::format("{} bytes are left over after the last field", remaining()));
  }

  std::size_t remaining() const { return bytes_.size() - position_; }
  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(fmt::format("{}: {}", source_, problem));
  }

 private:
  void expect_length(std::size_t expected, std::string_view field) {
    const auto length = get<std::uint64_t>(field);
    if (length != expected) {
      fail(fmt::format("{} holds {} values where {} are expected", field, length, expected));
    }
  }
  void take(void* out, std::size_t size, std::string_view field) {
    if (size > remaining()) fail(fmt::format("{} is cut short", field));
    if (size == 0) return;
    std::memcpy(out, bytes_.data() + position_, size);
    position_ += size;
  }

  std::string_view bytes_;
  std::size_t position_ = 0;
  std::string source_;
  std::uint32_t format_version_;
};

}  // namespace hdrl
