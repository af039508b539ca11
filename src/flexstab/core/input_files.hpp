// The files read to build one input (a case and every file it names, directly or through
// them: an .avl file's AFILE airfoils, a structure's bulk-data, OP4, CSV or HDF5 files).
// Each reader notes the file it opens; the case reader keeps a log while it reads, so the
// input fingerprint (config/input_fingerprint.hpp) covers the contents of every file
// without each caller having to know what its readers open.
#pragma once
#include <string>
#include <vector>

namespace flexstab::core {

/// While alive, this thread's note_input_file() calls land here (the innermost of nested
/// logs; a log is not shared between threads).
class InputFileLog {
 public:
  InputFileLog();
  ~InputFileLog();
  InputFileLog(const InputFileLog&) = delete;
  InputFileLog& operator=(const InputFileLog&) = delete;
  /// The files noted, in the order first opened, each once.
  const std::vector<std::string>& files() const { return files_; }

 private:
  friend void note_input_file(const std::string& path);
  std::vector<std::string> files_;
  InputFileLog* outer_;
};

/// Note that `path` was opened as input (nothing happens without a live log).
void note_input_file(const std::string& path);

}  // namespace flexstab::core
