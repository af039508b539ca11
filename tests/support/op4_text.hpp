// Dense OUTPUT4 text of one real double matrix, 1P,3E23.16 (17 significant digits: exact
// for doubles), as NASTRAN writes it: for tests that need an OP4 file of known content.
#pragma once
#include <Eigen/Dense>

#include <cstdio>
#include <string>

namespace flexstab::support {

inline std::string op4_text(const std::string& name, const Eigen::MatrixXd& A, int form) {
  std::string s;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%8d%8d%8d%8d%-8s", int(A.cols()), int(A.rows()), form, 2, name.c_str());
  s += std::string(buf) + "1P,3E23.16\n";
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    std::snprintf(buf, sizeof buf, "%8d%8d%8d\n", int(j + 1), 1, int(A.rows()));
    s += buf;
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      std::snprintf(buf, sizeof buf, "%23.16E", A(i, j));
      s += buf;
      if (i % 3 == 2 || i + 1 == A.rows()) s += "\n";
    }
  }
  std::snprintf(buf, sizeof buf, "%8d%8d%8d\n%23.16E\n", int(A.cols() + 1), 1, 1, 1.0);
  return s + buf;
}

}  // namespace flexstab::support
