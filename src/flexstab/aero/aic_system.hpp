// AIC: the steady lifting-pressure influence system of one Mach number.
//
//   sum_j A_ij dCp_j = rhs_i,  A_ij = n_i . v_j(P_i) / V,
// the normalwash at control point i per unit lifting pressure on panel j (FLEXSTAB's
// [LSC]^-1 relation, seed Table 1 program 2). On a configuration symmetric in y = 0 the
// system splits into a symmetric and an antisymmetric half, each with half the unknowns.
// Each system is a block-cyclic DistMatrix on a BLACS grid: every rank evaluates only the
// tiles it owns, with the kernels' block generator writing straight into its local storage,
// then ScaLAPACK factors it once (pdgetrf) and solves every right-hand side at this Mach
// number in one pdgetrs call. One process is a 1 x 1 grid: the same code path.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/parallel/blacs_grid.hpp"
#include "flexstab/parallel/communicator.hpp"
#include "flexstab/parallel/lu_solver.hpp"

namespace flexstab::aero {

enum class SymmetryMode { Automatic, Full };

struct AicOptions {
  SymmetryMode symmetry = SymmetryMode::Automatic;
  /// Ranks that share the matrices; null means MPI_COMM_WORLD. MPI must be initialised
  /// (parallel::MpiSession) before an AicSystem is built.
  const parallel::Communicator* comm = nullptr;
  int grid_rows = 0, grid_cols = 0;  ///< BLACS grid shape; 0 = nearly square over comm
  int block = 64;                    ///< block-cyclic block size (the assembly tile)
};

class AicSystem {
 public:
  AicSystem(const geometry::PanelSet& panels, double mach, const AicOptions& options = {});
  ~AicSystem();

  /// Lifting pressures on every panel of the whole aircraft for right-hand sides given on
  /// every panel (columns are independent cases), replicated on every rank: the symmetric
  /// and antisymmetric parts are split, solved on their halves, and recombined.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const;

  double mach() const { return mach_; }
  bool uses_symmetry() const { return use_symmetry_; }
  /// Number of unknowns of each factored system (one entry, or symmetric then antisymmetric).
  std::vector<std::size_t> system_sizes() const;
  const parallel::BlacsGrid& grid() const { return *grid_; }
  const parallel::Communicator& communicator() const { return *comm_; }

  /// Wall-clock seconds (slowest rank) spent assembling and factoring, summed over the
  /// systems; for benchmarks and sweep reports.
  struct Timings { double assembly = 0, factorization = 0; };
  const Timings& timings() const { return timings_; }

 private:
  const geometry::PanelSet& ps_;
  double mach_;
  bool use_symmetry_ = false;
  std::vector<int> half_;    ///< primary panels of mirrored pairs (y > 0)
  std::vector<int> centre_;  ///< panels in the plane y = 0
  std::unique_ptr<parallel::Communicator> comm_;
  std::unique_ptr<parallel::BlacsGrid> grid_;
  std::unique_ptr<parallel::LuSolver> full_, sym_, anti_;
  Timings timings_;
};

}  // namespace flexstab::aero
