#include "flexstab/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "flexstab/core/error.hpp"

namespace flexstab::io {
namespace fs = std::filesystem;

std::string errno_text(int err) { return std::strerror(err); }

void make_directories(const std::string& dir) {
  if (dir.empty()) return;  // the current directory
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create the directory: " + ec.message());
}

namespace {
// The temporary name: hidden, beside the final one, unique per process and per file.
std::string temp_name(const std::string& path) {
  static std::atomic<unsigned> serial{0};
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  return (dir / ("." + p.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                 std::to_string(serial++)))
      .string();
}

void fsync_path(const std::string& path, int flags, const std::string& named) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) throw IoError(named, "cannot open to flush to disk: " + errno_text(errno));
  // EINVAL: a file system that cannot sync this kind of file (some directories); not an error.
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    throw IoError(named, "cannot flush to disk: " + errno_text(err));
  }
  ::close(fd);
}
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_(temp_name(path_)) {}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);  // best effort: nothing to report from a destructor
  }
}

void AtomicFile::commit(const std::function<void(const std::string&)>& check) {
  if (!fs::exists(temp_)) throw IoError(path_, "nothing was written (no temporary file " + temp_ + ")");
  fsync_path(temp_, O_RDONLY, path_);
  if (check) {
    try {
      check(temp_);
    } catch (const IoError&) {
      throw;
    } catch (const std::exception& e) {
      throw IoError(path_, std::string("the file written does not read back: ") + e.what());
    }
  }
  if (::rename(temp_.c_str(), path_.c_str()) != 0) throw IoError(path_, "cannot rename into place: " + errno_text(errno));
  committed_ = true;
  const fs::path p(path_);
  fsync_path(p.has_parent_path() ? p.parent_path().string() : std::string("."), O_RDONLY | O_DIRECTORY, path_);
}

void publish_text(const std::string& path, const std::string& text,
                  const std::function<void(const std::string&)>& check) {
  AtomicFile file(path);
  {
    const int fd = ::open(file.temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw IoError(path, "cannot create " + file.temp_path() + ": " + errno_text(errno));
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int err = n < 0 ? errno : ENOSPC;
        ::close(fd);
        throw IoError(path, "cannot write (" + std::to_string(done) + " of " + std::to_string(text.size()) +
                                " bytes written): " + errno_text(err));
      }
      done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) throw IoError(path, "cannot write: " + errno_text(errno));
  }
  file.commit([&](const std::string& temp) {
    // Read back: what is on disk is what was meant.
    std::FILE* in = std::fopen(temp.c_str(), "rb");
    if (!in) throw IoError(path, "cannot read back " + temp + ": " + errno_text(errno));
    std::string back(text.size() + 1, '\0');
    const std::size_t n = std::fread(back.data(), 1, back.size(), in);
    std::fclose(in);
    if (n != text.size() || back.compare(0, n, text) != 0)
      throw IoError(path, "read back " + std::to_string(n) + " bytes differing from the " + std::to_string(text.size()) +
                              " written");
    if (check) check(temp);
  });
}

}  // namespace flexstab::io
