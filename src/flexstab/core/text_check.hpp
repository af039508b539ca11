// Text input files (AVL geometry, NASTRAN bulk data) must be text: a control character
// other than tab, carriage return, form feed or vertical tab means a binary file given by
// mistake (an .h5, a binary OP4, an executable). Said at once with the line and the byte,
// instead of whatever the first reader's field makes of it.
#pragma once
#include <fmt/format.h>

#include <string>

#include "flexstab/core/error.hpp"

namespace flexstab::core {

inline void refuse_binary(const std::string& line, const std::string& file, int line_no, const std::string& expected) {
  for (const char ch : line) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if ((c < 32 && c != '\t' && c != '\r' && c != '\f' && c != '\v') || c == 127)
      throw InputError(file, line_no, "file", expected, fmt::format("binary data (byte 0x{:02X})", c));
  }
}

}  // namespace flexstab::core
