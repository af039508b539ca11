// The folder tests write their scratch files under: $FLEXSTAB_TEST_SCRATCH (set by
// tests/CMakeLists.txt to a folder of its own per build tree, so that two suites running at
// once, a release and a sanitizer build, never remove each other's files), else the system
// temporary folder. Created when missing.
#pragma once
#include <cstdlib>
#include <filesystem>

namespace flexstab::support {

inline std::filesystem::path scratch_dir() {
  const char* s = std::getenv("FLEXSTAB_TEST_SCRATCH");
  const std::filesystem::path p = s && *s ? std::filesystem::path(s) : std::filesystem::temp_directory_path();
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace flexstab::support
