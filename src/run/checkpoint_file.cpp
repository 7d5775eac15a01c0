#include "hdrl/run/checkpoint_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>

#include "hdrl/error.hpp"
#include "hdrl/serialization.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "HDRLCKPT";
constexpr std::size_t kPrefixSize = kMagic.size() + 4 + 8 + 8 + 4;

std::uint32_t crc32_of(std::string_view header, std::string_view body) {
  uLong crc = crc32(0L, Z_NULL, 0);
  for (const std::string_view part : {header, body}) {
    // zlib takes lengths as uInt: feed a large body in pieces.
    for (std::size_t offset = 0; offset < part.size(); offset += 1U << 30) {
      const std::size_t length = std::min<std::size_t>(part.size() - offset, 1U << 30);
      crc = crc32(crc, reinterpret_cast<const Bytef*>(part.data() + offset),
                  static_cast<uInt>(length));
    }
  }
  return static_cast<std::uint32_t>(crc);
}

// A POSIX file descriptor, closed when it goes out of scope.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  // Closes now, so that a failing close (a late write error) is seen.
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }

 private:
  int fd_;
};

[[noreturn]] void fail_writing(const fs::path& path, const char* step) {
  throw Error(fmt::format("cannot write checkpoint '{}': {} failed ({})", path.string(), step,
                          std::strerror(errno)));
}

void write_all(int fd, std::string_view bytes, const fs::path& path) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      fail_writing(path, "write");
    }
    bytes.remove_prefix(static_cast<std::size_t>(written));
  }
}

}  // namespace

void write_checkpoint_file(const fs::path& path, const CheckpointContents& contents) {
  const std::string header = contents.header.dump();
  ByteWriter prefix;
  for (const char c : kMagic) prefix.put(c);
  prefix.put(kCheckpointFormatVersion);
  prefix.put<std::uint64_t>(header.size());
  prefix.put<std::uint64_t>(contents.body.size());
  prefix.put(crc32_of(header, contents.body));

  fs::path temporary = path;
  temporary += ".tmp";
  {
    FileDescriptor file(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (file.get() < 0) fail_writing(temporary, "open");
    write_all(file.get(), prefix.bytes(), temporary);
    write_all(file.get(), header, temporary);
    write_all(file.get(), contents.body, temporary);
    if (::fsync(file.get()) != 0) fail_writing(temporary, "fsync");
    if (!file.close()) fail_writing(temporary, "close");
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) fail_writing(path, "rename");
  const fs::path directory = path.has_parent_path() ? path.parent_path() : fs::path(".");
  FileDescriptor directory_fd(::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (directory_fd.get() < 0 || ::fsync(directory_fd.get()) != 0) {
    fail_writing(path, "flushing its directory");
  }
}

CheckpointContents read_checkpoint_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("cannot read checkpoint '{}'", path.string()));
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_checkpoint(bytes, fmt::format("checkpoint '{}'", path.string()));
}

CheckpointContents parse_checkpoint(std::string_view bytes, const std::string& source) {
  auto fail = [&source](const std::string& problem) -> void {
    throw Error(fmt::format("{}: {}", source, problem));
  };
  if (bytes.size() < kPrefixSize || bytes.substr(0, kMagic.size()) != kMagic) {
    fail(bytes.size() >= kMagic.size() && bytes.starts_with(kMagic)
             ? "is cut short"
             : "is not an hdrl checkpoint (no HDRLCKPT at its start)");
  }
  ByteReader prefix(bytes.substr(kMagic.size(), kPrefixSize - kMagic.size()), source);
  const auto version = prefix.get<std::uint32_t>("format version");
  if (version != kCheckpointFormatVersion) {
    fail(fmt::format("has format version {}; this build reads version {}", version,
                     kCheckpointFormatVersion));
  }
  const auto header_size = prefix.get<std::uint64_t>("header size");
  const auto body_size = prefix.get<std::uint64_t>("body size");
  const auto crc = prefix.get<std::uint32_t>("checksum");
  const std::size_t available = bytes.size() - kPrefixSize;
  if (header_size > available || body_size > available - header_size) fail("is cut short");
  if (header_size + body_size != available) {
    fail(fmt::format("has {} bytes after its end", available - header_size - body_size));
  }
  const std::string_view header = bytes.substr(kPrefixSize, header_size);
  const std::string_view body = bytes.substr(kPrefixSize + header_size);
  if (crc32_of(header, body) != crc) fail("is corrupt (its checksum does not match its contents)");
  CheckpointContents contents{.header = nlohmann::json::parse(header, nullptr, false),
                              .body = std::string(body)};
  if (!contents.header.is_object()) fail("has a header that is not a JSON object");
  return contents;
}

}  // namespace hdrl
