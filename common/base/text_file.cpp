#include "common/base/text_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/base/errors.hpp"

namespace snakebot {

namespace {

constexpr std::string_view kTemporaryMark = ".tmp.";

// PATH.tmp.PID.N: distinct among live processes and calls, so concurrent writers of one file
// never share (and never rename away) each other's temporary file. A leftover of a dead process
// with a recycled pid is simply overwritten (O_TRUNC).
std::string temporary_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + std::string(kTemporaryMark) + std::to_string(::getpid()) + "." +
         std::to_string(counter++);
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

std::optional<std::string> temporary_file_target(std::string_view name) {
  // NAME.tmp.PID.N, as temporary_name() makes them: the last two dot-separated parts numbers.
  const auto digits = [](std::string_view s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const auto last_dot = name.rfind('.');
  if (last_dot == std::string_view::npos || !digits(name.substr(last_dot + 1))) return std::nullopt;
  const std::string_view head = name.substr(0, last_dot);
  const auto pid_dot = head.rfind('.');
  if (pid_dot == std::string_view::npos || !digits(head.substr(pid_dot + 1))) return std::nullopt;
  const std::string_view marked = head.substr(0, pid_dot + 1);
  if (marked.size() <= kTemporaryMark.size() ||
      marked.substr(marked.size() - kTemporaryMark.size()) != kTemporaryMark)
    return std::nullopt;
  return std::string(marked.substr(0, marked.size() - kTemporaryMark.size()));
}

std::vector<std::string> remove_temporary_files(const std::string& dir) {
  std::vector<std::string> removed;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || !temporary_file_target(name)) continue;
    if (std::filesystem::remove(entry.path(), ec)) removed.push_back(name);
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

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
