#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace testbed {

namespace {
[[noreturn]] void fail(const std::filesystem::path& path, std::string_view what, int err) {
  throw FileError("cannot write '" + path.string() + "': " + std::string(what) + ": " +
                  std::strerror(err));
}
}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path tmp =
      path.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create temporary file", errno);
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(path, "write failed", err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(path, "flush failed", err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(path, "rename failed", err);
  }
}

void check_output_file(const std::filesystem::path& path, const std::string& flag) {
  std::error_code ec;
  const std::filesystem::path folder =
      path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (!std::filesystem::is_directory(folder, ec))
    throw FileError(flag + " " + path.string() + ": the folder '" + folder.string() +
                    "' does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw FileError(flag + " " + path.string() + ": is a folder, not a file");
  if (::access(folder.c_str(), W_OK) != 0)
    throw FileError(flag + " " + path.string() + ": the folder '" + folder.string() +
                    "' is not writable");
}

std::string read_file(const std::filesystem::path& path, std::uint64_t max_bytes) {
  // Only regular files: a FIFO would block and /dev/zero would never end.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw FileError("cannot read '" + path.string() + "': no such file");
  if (!std::filesystem::is_regular_file(status))
    throw FileError("cannot read '" + path.string() + "': not a regular file");
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) throw FileError("cannot read '" + path.string() + "': " + ec.message());
  if (size > max_bytes)
    throw FileError("cannot read '" + path.string() + "': " + std::to_string(size) +
                    " bytes, more than the " + std::to_string(max_bytes) + " this reader accepts");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("cannot read '" + path.string() + "': " + std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uint64_t>(in.gcount()) != size)
    throw FileError("cannot read '" + path.string() + "': read failed");
  return text;
}

}  // namespace testbed
