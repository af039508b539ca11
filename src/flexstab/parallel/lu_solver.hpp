// Distributed LU: pdgetrf once, pdgetrs for any number of right-hand sides per call.
//
// The solver takes the matrix (square blocks, mb == nb, as pdgetrf requires) and
// factors it in place on construction; construction is collective over the grid's
// communicator. A zero pivot (pdgetrf info > 0: U(k, k) exactly zero) throws
// AnalysisError naming the column; pivot_ratio() gives min |U_kk| / max |U_kk| so callers
// can refuse nearly singular systems the way the serial AIC does (1e-13).
#pragma once
#include <Eigen/Dense>

#include <cstddef>
#include <string>
#include <vector>

#include "flexstab/core/error.hpp"
#include "flexstab/parallel/dist_matrix.hpp"

namespace flexstab::parallel {

/// pdgetrf met an exactly zero pivot: the column (1-based) it was in, for callers that can
/// name what the column stands for (aero/aic_system.cpp names the panel and its surface).
class SingularMatrixError : public AnalysisError {
 public:
  SingularMatrixError(const std::string& what, int column) : AnalysisError(what), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
};

class LuSolver {
 public:
  /// Factor `a` (taken over; its storage becomes L and U). `what` names the matrix in
  /// error messages ("symmetric AIC at Mach 0.8").
  explicit LuSolver(DistMatrix a, std::string what = "matrix");

  int n() const { return a_.rows(); }
  const DistMatrix& factors() const { return a_; }
  /// min |U_kk| / max |U_kk| over the diagonal (1 for an empty matrix); same on every rank.
  double pivot_ratio() const { return pivot_ratio_; }

  /// Solve A X = B in place, all columns of B in one pdgetrs call. B must live on the
  /// same grid with B's row block equal to A's block (ScaLAPACK's alignment rule); its
  /// column block is free. Collective over the grid's communicator.
  void solve_in_place(DistMatrix& b) const;
  /// Replicated helper: every rank passes the same n x k right-hand sides and receives
  /// the whole solution. `rhs_col_block` is the column block of the distributed B.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs, int rhs_col_block = 64) const;

  /// Number of pdgetrs calls made so far (a test checks "one call for many RHS").
  std::size_t pdgetrs_calls() const { return pdgetrs_calls_; }

 private:
  DistMatrix a_;
  std::string what_;
  std::vector<int> ipiv_;
  double pivot_ratio_ = 1.0;
  mutable std::size_t pdgetrs_calls_ = 0;
};

}  // namespace flexstab::parallel
