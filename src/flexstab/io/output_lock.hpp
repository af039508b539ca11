// One writer per output file. A sweep holds `<output>.lock` (created exclusively, O_EXCL,
// holding "host pid") while it runs, so that a second sweep on the same output refuses
// instead of computing everything again and racing for the file. A lock left by a process
// that is no longer running on this host (kill -9, a crash) is stale and is taken over; a
// lock from another host cannot be checked from here and is refused, naming the holder.
#pragma once
#include <string>

namespace flexstab::io {

class OutputLock {
 public:
  /// Takes the lock of `output` (the file `output + ".lock"`). IoError naming the holder
  /// (host, pid) when another live process, or any process on another host, holds it.
  explicit OutputLock(const std::string& output);
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();  ///< removes the lock file

  const std::string& path() const { return path_; }
  /// Set when a stale lock was taken over: "host pid" of the dead holder (else empty).
  const std::string& taken_over() const { return taken_over_; }

 private:
  std::string path_, taken_over_;
};

/// This host's name, as written into lock files.
std::string host_name();

}  // namespace flexstab::io
