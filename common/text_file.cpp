#include "common/text_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/errors.hpp"

namespace snakebot {

namespace {

// PATH.tmp.PID.N: distinct among live processes and calls, so concurrent writers of one file
// never share (and never rename away) each other's temporary file. A leftover of a dead process
// with a recycled pid is simply overwritten (O_TRUNC).
std::string temporary_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

// Writes and fsyncs a new file `tmp`; on failure removes it and throws naming `path`.
void write_synced(const std::string& tmp, const std::string& path, const std::string& text) {
  const auto failure = [&](const char* step) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    return RuntimeFailure(path + ": cannot write (" + step + " " + tmp + "): " + why);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw failure("open");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw failure("write");
    }
    done += static_cast<std::size_t>(n);
  }
  // fsync before the rename or link: after a crash the name never points at unwritten data.
  if (::fsync(fd) != 0) {
    ::close(fd);
    throw failure("fsync");
  }
  if (::close(fd) != 0) throw failure("close");
}

}  // namespace

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && !std::filesystem::exists(status))
    throw InputError(located(path, 0, "cannot open: no such file"));
  if (ec) throw InputError(located(path, 0, "cannot open: " + ec.message()));
  if (!std::filesystem::is_regular_file(status))
    throw InputError(located(path, 0, "not a regular file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(located(path, 0, std::string("cannot open: ") + std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(located(path, 0, "cannot read"));
  return std::move(text).str();
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = temporary_name(path);
  write_synced(tmp, path, text);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw RuntimeFailure(path + ": cannot write (rename " + tmp + "): " + why);
  }
}

PublishOutcome write_file_if_absent(const std::string& path, const std::string& text) {
  const std::string tmp = temporary_name(path);
  write_synced(tmp, path, text);
  // link(2) fails with EEXIST instead of replacing: the first complete file wins.
  const int linked = ::link(tmp.c_str(), path.c_str());
  const int link_errno = errno;
  ::unlink(tmp.c_str());
  if (linked == 0) return PublishOutcome::Written;
  if (link_errno == EEXIST) return PublishOutcome::AlreadyThere;
  throw RuntimeFailure(path + ": cannot write (link " + tmp + "): " + std::strerror(link_errno));
}

}  // namespace snakebot
