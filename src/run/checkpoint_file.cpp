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

std::uint32_t crc32_update(std::uint32_t crc, std::string_view bytes) {
  // zlib takes lengths as uInt: feed a large piece in parts.
  for (std::size_t offset = 0; offset < bytes.size(); offset += 1U << 30) {
    const std::size_t length = std::min<std::size_t>(bytes.size() - offset, 1U << 30);
    crc = static_cast<std::uint32_t>(crc32(
        crc, reinterpret_cast<const Bytef*>(bytes.data() + offset), static_cast<uInt>(length)));
  }
  return crc;
}

std::uint32_t crc32_of(std::string_view header, std::string_view body) {
  return crc32_update(crc32_update(0, header), body);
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

// The file's header and body as they are put: buffered, and checksummed on the way, so that the
// prefix, which comes first but depends on all of them, can be written last.
class ChecksummedWrites {
 public:
  ChecksummedWrites(int fd, const fs::path& path) : fd_(fd), path_(path) {
    buffer_.reserve(kBufferSize);
  }

  void write(std::string_view bytes) {
    crc_ = crc32_update(crc_, bytes);
    if (buffer_.size() + bytes.size() > kBufferSize) flush();
    if (bytes.size() >= kBufferSize) {
      write_all(fd_, bytes, path_);
    } else {
      buffer_.append(bytes);
    }
  }
  void flush() {
    write_all(fd_, buffer_, path_);
    buffer_.clear();
  }
  std::uint32_t crc() const { return crc_; }

 private:
  static constexpr std::size_t kBufferSize = 1 << 16;
  int fd_;
  const fs::path& path_;
  std::string buffer_;
  std::uint32_t crc_ = 0;
};

}  // namespace

void write_checkpoint_file(const fs::path& path, const nlohmann::json& header,
                           const std::function<void(ByteWriter&)>& write_body) {
  const std::string header_text = header.dump();
  fs::path temporary = path;
  temporary += ".tmp";
  {
    FileDescriptor file(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (file.get() < 0) fail_writing(temporary, "open");
    write_all(file.get(), std::string(kPrefixSize, '\0'), temporary);
    ChecksummedWrites contents(file.get(), temporary);
    contents.write(header_text);
    ByteWriter body([&contents](std::string_view bytes) { contents.write(bytes); });
    write_body(body);
    contents.flush();

    ByteWriter prefix;
    for (const char c : kMagic) prefix.put(c);
    prefix.put(kFormatVersion);
    prefix.put<std::uint64_t>(header_text.size());
    prefix.put<std::uint64_t>(body.written());
    prefix.put(contents.crc());
    if (::pwrite(file.get(), prefix.bytes().data(), kPrefixSize, 0) !=
        static_cast<ssize_t>(kPrefixSize)) {
      fail_writing(temporary, "write");
    }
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

void write_checkpoint_file(const fs::path& path, const CheckpointContents& contents) {
  write_checkpoint_file(path, contents.header,
                        [&contents](ByteWriter& body) { body.put_bytes(contents.body); });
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
  if (version < 1 || version > kFormatVersion) {
    fail(fmt::format("has format version {}; this build reads versions 1 to {}", version,
                     kFormatVersion));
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
                              .body = std::string(body),
                              .format_version = version};
  if (!contents.header.is_object()) fail("has a header that is not a JSON object");
  return contents;
}

}  // namespace hdrl
