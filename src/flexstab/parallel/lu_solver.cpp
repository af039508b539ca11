#include "flexstab/parallel/lu_solver.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "flexstab/core/error.hpp"
#include "flexstab/parallel/scalapack_decl.hpp"

namespace flexstab::parallel {

LuSolver::LuSolver(DistMatrix a, std::string what) : a_(std::move(a)), what_(std::move(what)) {
  if (a_.rows() != a_.cols())
    throw std::invalid_argument(fmt::format("LuSolver: {} is {} x {}, not square", what_, a_.rows(), a_.cols()));
  if (a_.row_block() != a_.col_block())
    throw std::invalid_argument(fmt::format(
        "LuSolver: pdgetrf needs square blocks, {} has {} x {}", what_, a_.row_block(), a_.col_block()));
  const Communicator& comm = a_.grid().comm();
  ipiv_.assign(static_cast<std::size_t>(a_.local_rows() + a_.row_block()), 0);
  int info = 0;
  if (a_.grid().in_grid() && a_.rows() > 0) {
    const int n = a_.rows(), one = 1;
    pdgetrf_(&n, &n, a_.data(), &one, &one, a_.desc(), ipiv_.data(), &info);
  }
  // Ranks outside the grid learn the outcome too, so every rank throws or none does.
  // info < 0 (an argument error) is a bug; report it before a zero pivot.
  const int worst_arg = comm.allreduce_min(info < 0 ? info : 0);
  if (worst_arg < 0)
    throw std::logic_error(fmt::format("LuSolver: pdgetrf rejected argument {} for {}", -worst_arg, what_));
  info = comm.allreduce_max(info);
  if (info > 0)
    throw SingularMatrixError(fmt::format("{} ({} x {}) is singular: zero pivot in column {} (1-based; pdgetrf info = {})",
                                          what_, a_.rows(), a_.cols(), info, info),
                              info);
  // Diagonal of U: each rank scans the diagonal entries it owns.
  double dmin = std::numeric_limits<double>::infinity(), dmax = 0.0;
  for (int k = 0; k < a_.rows(); ++k)
    if (a_.owns(k, k)) {
      const double d = std::abs(a_.local(a_.local_row(k), a_.local_col(k)));
      dmin = std::min(dmin, d);
      dmax = std::max(dmax, d);
    }
  dmin = comm.allreduce_min(dmin);
  dmax = comm.allreduce_max(dmax);
  pivot_ratio_ = a_.rows() == 0 ? 1.0 : (dmax > 0.0 ? dmin / dmax : 0.0);
}

void LuSolver::solve_in_place(DistMatrix& b) const {
  if (&b.grid() != &a_.grid())
    throw std::invalid_argument("LuSolver::solve_in_place: right-hand sides live on another grid");
  if (b.rows() != a_.rows())
    throw std::invalid_argument(fmt::format(
        "LuSolver::solve_in_place: {} has {} rows, right-hand sides have {}", what_, a_.rows(), b.rows()));
  if (b.row_block() != a_.row_block())
    throw std::invalid_argument(fmt::format(
        "LuSolver::solve_in_place: right-hand-side row block {} must equal the matrix block {}",
        b.row_block(), a_.row_block()));
  int info = 0;
  if (a_.grid().in_grid() && a_.rows() > 0 && b.cols() > 0) {
    const int n = a_.rows(), nrhs = b.cols(), one = 1;
    const char trans = 'N';
    pdgetrs_(&trans, &n, &nrhs, a_.data(), &one, &one, a_.desc(), ipiv_.data(), b.data(), &one,
             &one, b.desc(), &info);
  }
  ++pdgetrs_calls_;
  info = a_.grid().comm().allreduce_min(info);
  if (info < 0)
    throw std::logic_error(fmt::format("LuSolver: pdgetrs rejected argument {} for {}", -info, what_));
}

Eigen::MatrixXd LuSolver::solve(const Eigen::MatrixXd& rhs, int rhs_col_block) const {
  if (rhs.rows() != a_.rows())
    throw std::invalid_argument(fmt::format(
        "LuSolver::solve: {} has {} rows, right-hand sides have {}", what_, a_.rows(), rhs.rows()));
  DistMatrix b = DistMatrix::from_eigen(a_.grid(), rhs, a_.row_block(), std::max(1, rhs_col_block));
  solve_in_place(b);
  return b.gather_to_all();
}

}  // namespace flexstab::parallel
