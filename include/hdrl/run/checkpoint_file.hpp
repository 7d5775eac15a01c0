#pragma once

// A checkpoint on disk. Layout: the magic "HDRLCKPT", the format version (u32), the lengths of
// the header and of the body (u64 each), the CRC-32 of header and body together (u32), then the
// header, JSON text that says what the run is (any tool can read it), then the body, the binary
// state (serialization.hpp). Written atomically: to a temporary file, flushed to the disk,
// renamed over the old one, the directory flushed too, so that a kill at any moment leaves
// either the old checkpoint or the new one, whole.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "hdrl/serialization.hpp"

namespace hdrl {

struct CheckpointContents {
  nlohmann::json header;
  std::string body;
  std::uint32_t format_version = kFormatVersion;  // the body's layout
};

// Writes the checkpoint whose body write_body puts. The body goes to the file as it is put, so a
// large state (a full replay buffer) is never held in memory a second time. Throws hdrl::Error
// if the file cannot be written; `path` then holds what it held before.
void write_checkpoint_file(const std::filesystem::path& path, const nlohmann::json& header,
                           const std::function<void(ByteWriter&)>& write_body);
// The same for a body already serialised.
void write_checkpoint_file(const std::filesystem::path& path, const CheckpointContents& contents);

// Throws hdrl::Error naming the problem: no such file, not a checkpoint, another format version,
// cut short or too long, a checksum that does not match, a header that is not JSON.
CheckpointContents read_checkpoint_file(const std::filesystem::path& path);
// The same for a file's bytes; `source` names them in messages ("checkpoint 'PATH'").
CheckpointContents parse_checkpoint(std::string_view bytes, const std::string& source);

}  // namespace hdrl
