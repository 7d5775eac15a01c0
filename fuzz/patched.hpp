#pragma once

// Fuzz inputs as damage to a valid input: deep checks are reached only past the shallow ones
// (a checksum, a length), which random bytes rarely pass.

#include <cstddef>
#include <cstdint>
#include <string>

#include "hdrl/serialization.hpp"

namespace hdrl::fuzzing {

// The input as it is if its first byte is even; otherwise `valid`, cut to a length the next two
// bytes choose and then XOR-ed at the offsets and with the values of the following triples.
inline std::string raw_or_patched(const std::uint8_t* data, std::size_t size,
                                  const std::string& valid) {
  if (size == 0 || data[0] % 2 == 0) {
    return size == 0 ? std::string()
                     : std::string(reinterpret_cast<const char*>(data) + 1, size - 1);
  }
  std::string patched = valid;
  if (size >= 3) {
    const std::size_t cut = (static_cast<std::size_t>(data[1]) << 8 | data[2]) % (valid.size() + 1);
    if (data[1] & 0x80) patched.resize(cut);
  }
  for (std::size_t i = 3; i + 2 < size && !patched.empty(); i += 3) {
    const std::size_t offset =
        (static_cast<std::size_t>(data[i]) << 8 | data[i + 1]) % patched.size();
    patched[offset] = static_cast<char>(patched[offset] ^ data[i + 2]);
  }
  return patched;
}

}  // namespace hdrl::fuzzing
