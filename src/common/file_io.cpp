// Whole-file reads and the atomic writer (aclight/file_io.hpp, docs/architecture.md "Files").
#include "aclight/file_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace aclight {

Status write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes) {
  static std::atomic<unsigned> counter{0};
  std::string tmp =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    return Error{ErrorCode::kIo,
                 path + ": cannot create temporary file " + tmp + ": " + std::strerror(errno)};
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      return Error{ErrorCode::kIo, path + ": write failed at byte offset " + std::to_string(done) +
                                       ": " + std::strerror(e)};
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    return Error{ErrorCode::kIo, path + ": cannot finish writing: " + std::strerror(e)};
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    return Error{ErrorCode::kIo, path + ": cannot rename into place: " + std::strerror(e)};
  }
  return {};
}

Result<std::vector<std::uint8_t>> read_file(const std::string& path) {
  // A directory opens as a stream on Linux and "sizes" as a huge number: refuse it by name.
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::is_directory(st)) {
    return Error{ErrorCode::kIo, path + ": is a directory, not a file"};
  }
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    return Error{ErrorCode::kIo, path + ": not a regular file"};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{ErrorCode::kIo, path + ": cannot open: " + std::strerror(errno)};
  in.seekg(0, std::ios::end);
  std::streamoff n = in.tellg();
  if (n < 0) return Error{ErrorCode::kIo, path + ": cannot size the file"};
  in.seekg(0, std::ios::beg);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(n));
  if (n > 0 && !in.read(reinterpret_cast<char*>(out.data()), n)) {
    return Error{ErrorCode::kIo, path + ": read failed"};
  }
  return out;
}

}  // namespace aclight
