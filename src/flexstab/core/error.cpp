#include "flexstab/core/error.hpp"

namespace flexstab {

namespace {
std::string compose(const std::string& file, int line, const std::string& field,
                    const std::string& expected, const std::string& found) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  std::string msg = where + ": " + field + ": expected " + expected;
  if (!found.empty()) msg += ", found " + found;
  return msg;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string field, std::string expected,
                       std::string found)
    : std::runtime_error(compose(file, line, field, expected, found)),
      file_(std::move(file)),
      field_(std::move(field)),
      line_(line) {}

IoError::IoError(std::string path, std::string cause)
    : std::runtime_error(path + ": " + cause), path_(std::move(path)), cause_(std::move(cause)) {}

}  // namespace flexstab
