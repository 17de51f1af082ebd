#include "clutterplan/core/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <limits>
#include <string>
#include <system_error>

namespace clutterplan {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path) {
  throw std::system_error(errno, std::generic_category(), what + " '" + path.string() + "'");
}

std::filesystem::path temporaryBeside(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.parent_path() /
         fmt::format(".{}.tmp.{}.{}", path.filename().string(), ::getpid(), counter.fetch_add(1));
}

// Writes all of `content` to fd; false (errno set) on failure.
bool writeAll(int fd, std::string_view content) {
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    written += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  auto target = path.parent_path().empty() ? std::filesystem::path(".") / path : path;
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      // A device or a pipe is a stream, not a file to replace.
      const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd < 0) fail("cannot open", target);
      if (!writeAll(fd, content)) {
        const int saved = errno;
        ::close(fd);
        errno = saved;
        fail("cannot write", target);
      }
      if (::close(fd) != 0) fail("cannot write", target);
      return;
    }
    if (!S_ISREG(st.st_mode)) {
      errno = EINVAL;
      fail("refusing to replace what is not a regular file, a device or a pipe:", target);
    }
    std::error_code ec;
    auto resolved = std::filesystem::canonical(target, ec);  // through symbolic links
    if (!ec) target = resolved;
  }
  const auto temporary = temporaryBeside(target);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create", temporary);
  if (!writeAll(fd, content)) {
    const int saved = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    errno = saved;
    fail("cannot write", temporary);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int saved = errno;
    ::unlink(temporary.c_str());
    errno = saved;
    fail("cannot flush", temporary);
  }
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temporary.c_str());
    errno = saved;
    fail("cannot rename into", target);
  }
}

int removeStaleTemporaries(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::directory_iterator it(dir, ec);
  if (ec) return 0;
  int removed = 0;
  for (const auto& entry : it) {
    // ".NAME.tmp.PID.N", as temporaryBeside makes them.
    const std::string name = entry.path().filename().string();
    const auto tmp = name.rfind(".tmp.");
    if (name.empty() || name[0] != '.' || tmp == std::string::npos || tmp == 0) continue;
    const std::string rest = name.substr(tmp + 5);
    const auto dot = rest.find('.');
    if (dot == std::string::npos || dot == 0) continue;
    const std::string pidText = rest.substr(0, dot);
    const std::string counter = rest.substr(dot + 1);
    auto digits = [](const std::string& t) {
      return !t.empty() && t.size() <= 10 &&
             std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    if (!digits(pidText) || !digits(counter)) continue;
    const long pid = std::stol(pidText);
    // kill(pid, 0) fails with ESRCH only where no such process exists (EPERM: it does).
    const bool alive = pid > 0 && pid <= std::numeric_limits<pid_t>::max() &&
                       (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH);
    if (alive) continue;
    if (entry.is_regular_file(ec) && std::filesystem::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace clutterplan
