#include "flexstab/core/error.hpp"

namespace flexstab {

namespace {
// A field or a found value quoted from a malformed file can be a whole line of 100 000
// characters, or binary: a message shows its start, control characters as '?' (the
// message stays one line), and says how long it was.
std::string shown(const std::string& text) {
  constexpr std::size_t kShown = 300;
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c < 32 || c == 127) ? '?' : static_cast<char>(c);
  }
  if (text.size() > kShown) out += "... (" + std::to_string(text.size()) + " characters)";
  return out;
}

std::string compose(const std::string& file, int line, const std::string& field,
                    const std::string& expected, const std::string& found) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  std::string msg = where + ": " + shown(field) + ": expected " + expected;
  if (!found.empty()) msg += ", found " + shown(found);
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
