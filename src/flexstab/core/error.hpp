// Errors carry their context (file, line, field, expected vs found) and are caught once,
// at the command line, which prints the message and exits non-zero.
#pragma once
#include <stdexcept>
#include <string>

namespace flexstab {

/// Bad input: a file, a line (0 if none), a field, what was expected and what was found.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, std::string expected,
             std::string found);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_, field_;
  int line_;
};

/// A condition linear theory or the numerics cannot handle (Mach too close to 1,
/// singular system, divergent elastic case), reported instead of returning NaN.
class AnalysisError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file that cannot be written, read back or published (disk full, file too large, no
/// permission, an I/O error): the file and the cause, in one line. The previous complete
/// file of that name, if any, is left in place (io/atomic_file.hpp).
class IoError : public std::runtime_error {
 public:
  IoError(std::string path, std::string cause);
  const std::string& path() const { return path_; }
  const std::string& cause() const { return cause_; }

 private:
  std::string path_, cause_;
};

}  // namespace flexstab
