// No NaN reaches a report: every number a report prints or writes passes through here, and
// a non-finite one is an analysis failure, said as such (exit code 3, docs/architecture.md).
#pragma once
#include <cmath>
#include <string>

#include "flexstab/core/error.hpp"

namespace flexstab::io {

/// v itself when finite; AnalysisError "result <what> is not finite" otherwise.
inline double finite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw AnalysisError("result " + what + " is not finite");
  return v;
}

}  // namespace flexstab::io
