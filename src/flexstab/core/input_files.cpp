#include "flexstab/core/input_files.hpp"

#include <algorithm>

namespace flexstab::core {

namespace {
thread_local InputFileLog* active = nullptr;
}

InputFileLog::InputFileLog() : outer_(active) { active = this; }

InputFileLog::~InputFileLog() { active = outer_; }

void note_input_file(const std::string& path) {
  if (!active) return;
  auto& f = active->files_;
  if (std::find(f.begin(), f.end(), path) == f.end()) f.push_back(path);
}

}  // namespace flexstab::core
