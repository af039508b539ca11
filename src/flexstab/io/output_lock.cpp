#include "flexstab/io/output_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

#include "flexstab/core/error.hpp"
#include "flexstab/io/atomic_file.hpp"

namespace flexstab::io {

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown-host";
  return buf;
}

namespace {
// Create the lock file exclusively with our host and pid; false when it already exists.
bool try_create(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw IoError(path, "cannot create the lock file: " + errno_text(errno));
  }
  const std::string text = host_name() + " " + std::to_string(::getpid()) + "\n";
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const int err = errno;
  ::close(fd);
  if (!ok) {
    ::unlink(path.c_str());
    throw IoError(path, "cannot write the lock file: " + errno_text(err));
  }
  return true;
}
}  // namespace

OutputLock::OutputLock(const std::string& output) : path_(output + ".lock") {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (try_create(path_)) return;
    std::ifstream in(path_);
    std::string host;
    long pid = 0;
    in >> host >> pid;
    const std::string holder = host.empty() ? "an unreadable lock" : host + " pid " + std::to_string(pid);
    // A holder on this host that no longer runs (kill(pid, 0) fails with ESRCH) is stale.
    const bool stale = host == host_name() && pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    if (!stale)
      throw IoError(output, "another run holds its lock " + path_ + " (" + holder +
                                "); wait for it, or remove the lock file if that run is gone");
    taken_over_ = host + " " + std::to_string(pid);
    ::unlink(path_.c_str());  // then create it again (another run may win the race: refused above)
  }
  throw IoError(output, "another run took the lock " + path_ + " while a stale one was being replaced");
}

OutputLock::~OutputLock() { ::unlink(path_.c_str()); }

}  // namespace flexstab::io
