// What every fuzz target shares: an input may be refused (InputError, or AnalysisError for
// a request beyond the memory cap) and nothing else; any other exception escapes to
// libFuzzer and is a finding, like a crash or a sanitizer report. Memory is capped at
// 512 MiB through FLEXSTAB_MEMORY_LIMIT (core/memory.hpp), so that a large but legal
// request is refused as a user's would be, not reported as libFuzzer's out-of-memory.
#pragma once
#include <cstdlib>
#include <string>

#include "flexstab/core/error.hpp"

namespace flexstab::fuzz {

inline void cap_memory() {
  static const bool done = [] { return setenv("FLEXSTAB_MEMORY_LIMIT", "512M", 1) == 0; }();
  (void)done;
}

// A refusal must be what the command line prints as its one line: a message, not empty,
// with no line break. Anything else is a finding (trap: libFuzzer saves the input).
inline void check_message(const char* what) {
  const std::string m = what;
  if (m.empty() || m.find('\n') != std::string::npos) __builtin_trap();
}

template <class F>
void refused_or_read(F&& read) {
  cap_memory();
  try {
    read();
  } catch (const InputError& e) {
    check_message(e.what());
  } catch (const AnalysisError& e) {
    check_message(e.what());
  }
}

}  // namespace flexstab::fuzz
