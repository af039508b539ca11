// Result files are published whole or not at all. Each is written to a temporary file in
// the same directory (so that the final rename stays on one file system and is atomic),
// flushed to disk (fsync), read back and checked, and only then renamed over the old one;
// the directory is fsynced so that the rename itself survives a crash. Any failure (disk
// full, file too large, no permission, an I/O error, a check that does not pass) throws
// IoError naming the file and the cause, removes the temporary file and leaves the
// previous complete file of that name in place.
#pragma once
#include <functional>
#include <string>

namespace flexstab::io {

/// A file under construction beside `path`: write it at temp_path(), then commit().
/// Destroyed uncommitted, it removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }
  /// fsync the temporary file, run `check(temp_path)` (it throws when the content is not
  /// what was meant), rename it to path(), fsync the directory. IoError on any failure.
  void commit(const std::function<void(const std::string&)>& check = {});

 private:
  std::string path_, temp_;
  bool committed_ = false;
};

/// `text` published at `path`: written with every write checked, read back and compared
/// byte for byte, then `check(temp_path)` if given (e.g. a JSON parse), then renamed.
void publish_text(const std::string& path, const std::string& text,
                  const std::function<void(const std::string&)>& check = {});

/// The directory and its parents, created if absent; IoError naming it when that fails.
void make_directories(const std::string& dir);

/// The text of `errno` as a cause ("No space left on device", "File too large", ...).
std::string errno_text(int err);

}  // namespace flexstab::io
