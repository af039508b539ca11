// The program's identity, as printed by --version and recorded in every result file and
// in the input fingerprint (config/input_fingerprint.hpp): the project version and the
// git commit the build came from (written at each build by cmake/write_version.cmake).
#pragma once
#include <string>

namespace flexstab::core {

const char* version();     ///< "0.1.0"
const char* git_commit();  ///< 12 hex digits, "+dirty" when the tree had changes, or "unknown"

/// "0.1.0 (git 82bf804e1a2b)": what --version prints and result files record.
inline std::string program_version() { return std::string(version()) + " (git " + git_commit() + ")"; }

}  // namespace flexstab::core
