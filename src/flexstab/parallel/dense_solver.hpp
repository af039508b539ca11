// A dense distributed system, assembled from a tile generator and factored once in the
// precision asked for; it then solves any number of right-hand sides.
//
//   double      pdgetrf / pdgetrs (LuSolver).
//   mixed       psgetrf: the factor in single precision (about half pdgetrf's time here,
//               bench_lu slu_over_lu_time), and every solution refined to double accuracy by
//               iterative refinement, x <- x + (LU)_single^-1 (b - A x), the residual
//               b - A x computed in double with the double matrix kept beside the factor
//               (Wilkinson's refinement with a low-precision factor: Higham, "Accuracy and
//               Stability of Numerical Algorithms", 2nd ed., sec. 12.1; Langou et al.,
//               "Exploiting the performance of 32 bit floating point arithmetic in obtaining
//               64 bit accuracy", SC'06, the scheme of LAPACK's dsgesv). It converges when
//               cond(A) times single precision's unit roundoff is well below 1.
//   mixed-lean  the same, keeping only the single-precision factor (half the double
//               matrix's memory): each residual regenerates the matrix's tiles through the
//               generator, one column panel at a time.
//
// Refinement is monitored per right-hand side by the normwise backward error
//   eta = ||b - A x||_inf / (||A||_inf ||x||_inf + ||b||_inf)
// (Higham eq. 7.24; Rigal & Gaches). It stops when eta <= u (u = 2^-53) or when eta no
// longer halves (LAPACK's dsgesv stops at sqrt(n) u, which leaves kappa sqrt(n) u in the
// solution). When the plain refinement stalls above n u (kappa near or beyond 1 / u_single,
// where (LU)_single^-1 is too rough a correction), the corrections come from GMRES on the
// preconditioned system (LU)_single^-1 A d = (LU)_single^-1 r instead, in double, from the
// best solution so far: GMRES-IR (Carson & Higham, SIAM J. Sci. Comput. 40 (2018) A817;
// at most 60 steps per correction, right-hand sides advanced together, one matrix pass and the
// single-precision factor applied in double per step). A system whose eta is then still
// above n u, or after
// max_iterations outer steps, falls back to the double factorization (a warning in
// stats()), and so does a single-precision factor with an exactly zero pivot. Every decision is taken from
// allreduced numbers, so all ranks take it together.
#pragma once
#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

#include "flexstab/core/error.hpp"
#include "flexstab/core/precision.hpp"
#include "flexstab/parallel/dist_matrix.hpp"
#include "flexstab/parallel/lu_solver.hpp"
#include "flexstab/parallel/matrix_buffer.hpp"

namespace flexstab::parallel {

using flexstab::Precision;
using flexstab::precision_name;

/// The generator wrote a non-finite entry (the matrix cannot be factored).
class NonFiniteMatrixError : public AnalysisError {
 public:
  using AnalysisError::AnalysisError;
};

struct DenseSolverOptions {
  Precision precision = Precision::Double;
  /// A double factor with min |U_kk| / max |U_kk| at or below this is refused as singular
  /// (AnalysisError naming `what`); 0 accepts any nonzero pivot.
  double min_pivot_ratio = 0.0;
  int max_iterations = 10;
};

/// How the system was factored and what the refinement did, over every solve so far (the
/// same on every rank; times are the slowest rank's wall seconds).
struct SolverStats {
  Precision asked = Precision::Double;  ///< the precision asked for
  Precision used = Precision::Double;   ///< what solves now (Double after a fall-back)
  std::size_t solves = 0, columns = 0;  ///< refined solve calls and right-hand sides
  int max_iterations = 0;               ///< most refinement steps one solve took
  std::size_t total_iterations = 0;     ///< over every refined solve
  std::size_t gmres_steps = 0;          ///< inner GMRES steps of the solves that needed GMRES-IR
  double worst_backward_error = 0.0;    ///< largest final eta of any refined column
  double assembly_seconds = 0.0;        ///< the generator's tiles into the factor's storage
  double factorization_seconds = 0.0;   ///< psgetrf or pdgetrf (and a fall-back's pdgetrf)
  double refinement_seconds = 0.0;      ///< every refined solve, residuals and single solves
  std::string fallback;                 ///< why the double factorization took over ("" if not)
};

class DenseSolver {
 public:
  /// Assemble the n x n matrix tile by tile (gen(i0, i1, j0, j1, tile, ld), as
  /// DistMatrix::fill_tiles) and factor it. Collective over grid().comm(). The generator is
  /// kept (mixed-lean regenerates with it) and must stay valid as long as this object.
  /// NonFiniteMatrixError for a non-finite entry, SingularMatrixError for a zero pivot.
  DenseSolver(const BlacsGrid& grid, int n, int nb, DistMatrix::TileGenerator gen, DenseSolverOptions options,
              std::string what = "matrix");
  /// Factor a matrix its caller assembled (square blocks, on `grid`), e.g. two systems filled
  /// from one kernel pass (aero/aic_layout.hpp: the symmetric and antisymmetric AICs share
  /// every entry's kernel work); `assembly_seconds` (this rank's) counts as its assembly.
  /// Double or Mixed: mixed-lean keeps no double matrix and assembles through `gen` itself
  /// (std::invalid_argument here). `gen` must generate the same matrix (fall-back, lean).
  DenseSolver(const BlacsGrid& grid, DistMatrix assembled, double assembly_seconds, DistMatrix::TileGenerator gen,
              DenseSolverOptions options, std::string what = "matrix");
  ~DenseSolver();

  int n() const { return n_; }
  /// min |U_kk| / max |U_kk| of the factor in use (single or double).
  double pivot_ratio() const;
  const SolverStats& stats() const { return stats_; }
  double assembly_seconds() const { return stats_.assembly_seconds; }
  double factorization_seconds() const { return stats_.factorization_seconds; }

  /// Every rank passes the same n x k right-hand sides and receives the whole solution
  /// (LuSolver::solve's contract). Collective.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const;

 private:
  Eigen::MatrixXd single_solve(const Eigen::MatrixXd& r) const;
  Eigen::MatrixXd residual(const Eigen::MatrixXd& b, const Eigen::MatrixXd& x) const;
  /// GMRES-IR's correction: d ~ A^-1 r by GMRES on (LU)_single^-1 A, zero start; `steps`
  /// counts the inner steps.
  Eigen::MatrixXd gmres_correction(const Eigen::MatrixXd& r, std::size_t& steps) const;
  /// (LU)_single^-1 r with the single-precision factors applied in double (pdgetrs on their
  /// double copy, made at the first call): GMRES-IR's preconditioner, whose products must be
  /// formed at the working precision (Carson & Higham 2018, sec. 3).
  Eigen::MatrixXd precondition(const Eigen::MatrixXd& r) const;
  /// Factor in the precision asked for; `assembled` is the double matrix (null: mixed-lean,
  /// assembled here tile by tile), t0 when its assembly began (this rank's MPI_Wtime).
  void factor(std::unique_ptr<DistMatrix> assembled, double t0);
  void factor_double(DistMatrix a) const;
  void fall_back(std::string why) const;

  const BlacsGrid& grid_;
  int n_, nb_;
  DistMatrix::TileGenerator gen_;
  DenseSolverOptions opt_;
  std::string what_;
  BlockCyclicLayout layout_;
  mutable std::unique_ptr<LuSolver> lu_;      ///< the double factor (double, or after a fall-back)
  mutable std::unique_ptr<DistMatrix> a_;     ///< mixed: the double matrix for residuals
  mutable MatrixBuffer single_;               ///< mixed: the single-precision factor (as floats)
  mutable std::unique_ptr<DistMatrix> promoted_;  ///< GMRES-IR: single_ in double
  std::vector<int> ipiv_;
  double single_pivot_ratio_ = 1.0;
  double anorm_ = 0.0;                        ///< ||A||_inf
  mutable SolverStats stats_;
};

}  // namespace flexstab::parallel
