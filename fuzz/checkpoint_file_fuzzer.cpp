// The checkpoint file reader on any bytes, and on a whole file with bytes flipped or cut: it
// returns the contents or throws hdrl::Error, and nothing else.

#include <cstddef>
#include <cstdint>
#include <string>

#include "hdrl/error.hpp"
#include "hdrl/run/checkpoint_file.hpp"
#include "patched.hpp"

namespace {

// A whole file to damage, its checksum right: what the reader meets when a disk or a copy fails.
std::string whole_file() {
  hdrl::ByteWriter prefix;
  const std::string header = R"({"run": {"algo": "bqhd"}, "finished": false, "build": "SSE2"})";
  const std::string body = "a body of binary state";
  for (const char c : std::string("HDRLCKPT")) prefix.put(c);
  prefix.put(hdrl::kFormatVersion);
  prefix.put<std::uint64_t>(header.size());
  prefix.put<std::uint64_t>(body.size());
  prefix.put<std::uint32_t>(0);  // wrong on purpose: patches reach the checks before it too
  return prefix.bytes() + header + body;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = whole_file();
  try {
    hdrl::parse_checkpoint(hdrl::fuzzing::raw_or_patched(data, size, file), "fuzzed checkpoint");
  } catch (const hdrl::Error&) {
  }
  return 0;
}
