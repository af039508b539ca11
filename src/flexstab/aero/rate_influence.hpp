// Low-frequency unsteady aerodynamics: the lifting pressures due to the rate of change of
// the incidence (FLEXSTAB's incidence rates, seed "Aerodynamics"; Table 4 derivatives),
// first order in frequency, subsonic and supersonic, on the steady constant-pressure panels.
//
// docs/theory.md, "Low-frequency unsteady aerodynamics" derives it: with the time shift
// tau = t + lambda x, lambda = M^2 / (V (1 - M^2)), the linearized unsteady potential equation
// is the steady Prandtl-Glauert equation at each tau, to first order in frequency (the
// phi_xt term cancels; phi_tt is second order). The steady AIC A therefore still holds; what
// changes is (U1) the boundary condition, sampled at the shifted time tau - lambda x_i,
// (U2) the pressure, read back at t = tau - lambda x, (U3) the pressure's d(phi)/dt part and
// (U4) a wake that now carries a load in the shifted frame (the shed vorticity). For right-
// hand sides b (normalwash / V per unit of a state s) with steady solutions P0 = A^-1 b, the
// lifting pressure per unit ds/dt is (R b) / V, lengths in geometry units:
//
//   R b = Lambda xbar o P0 + A^-1 ( Lambda (A1 P0 - x_cp o b) - A_w Pi_w ) + C P0 / (1 - M^2)
//   Pi_w = -T P0 / (1 - M^2),      Lambda = M^2 / (1 - M^2)                          (U5)
//
// xbar: each panel's midspan mid-chord x; x_cp: control-point x; A1: first moment of the
// kernel about xbar (near field; docs/theory.md explains why the far field is not needed);
// C: the chordwise integral of a strip's pressure from its leading edge to each panel
// (averaged over the panel); T: the whole strip's integral; A_w: the normalwash of a uniform
// load on each strip's semi-infinite wake. The same factorization solves the one extra
// system (no second LU); A1 and A_w are filled by the panel kernels' block generator
// (kernels/panel_influence.hpp), their rows shared among the ranks.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/parallel/communicator.hpp"
#include "kernels/panel_influence.hpp"

namespace flexstab::aero {

struct RateInfluenceOptions {
  /// Chordwise sub-panels per panel for the first moment A1 (convergence: tests).
  int subpanels = 8;
  /// A1 is evaluated for panels whose mid-chord point lies within this many panel sizes
  /// (the larger of chord and width) of the control point; beyond it the moment term is
  /// (dx/d)^2 / 12 of the centroid term and is left out.
  double near_radius = 4.0;
  /// Ranks that share the rows (null: none; every rank computes everything).
  const parallel::Communicator* comm = nullptr;
};

/// The rate operator R of one Mach number (U5). Collective over options.comm: every rank
/// constructs it and calls rate_pressures with the same arguments.
class RateInfluence {
 public:
  using Solver = std::function<Eigen::MatrixXd(const Eigen::MatrixXd&)>;

  /// `solve`: the steady system's solution of right-hand sides over every panel (the AIC
  /// with its corrections, as the steady solutions were obtained).
  RateInfluence(const geometry::PanelSet& panels, double mach, Solver solve, const RateInfluenceOptions& options = {});

  /// R b for right-hand sides `rhs` (n x k) given their steady solutions `steady` = A^-1 rhs:
  /// the lifting pressure per unit of (ds/dt) L / V, L the geometry's length unit.
  Eigen::MatrixXd rate_pressures(const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& steady) const;

  /// The parts of (U5), for tests: the wake load Pi_w (strips x k), the wake normalwash
  /// A_w Pi_w and the moment term A1 P0 (n x k each).
  Eigen::MatrixXd wake_load(const Eigen::MatrixXd& steady) const;
  Eigen::MatrixXd wake_normalwash(const Eigen::MatrixXd& wake_load) const;
  Eigen::MatrixXd moment_normalwash(const Eigen::MatrixXd& steady) const;

  double mach() const { return mach_; }
  /// Wall-clock seconds (slowest rank) of the kernel work (A_w and A1) and of the extra solve.
  struct Timings { double kernels = 0, solve = 0; };
  const Timings& timings() const { return timings_; }

 private:
  const geometry::PanelSet& ps_;
  double mach_;
  Solver solve_;
  RateInfluenceOptions opt_;
  std::vector<double> xbar_;             ///< per panel: midspan mid-chord x
  std::vector<int> wake_strip_;          ///< strips that shed a wake (not NOWAKE)
  Eigen::MatrixXd aw_;                   ///< n x wake strips: normalwash of unit wake load
  /// Near-field first moments, this rank's rows: A1 on points [i0, i1) x panels [j0, j1).
  struct MomentBlock {
    std::size_t i0, i1, j0, j1;
    Eigen::MatrixXd a;
  };
  std::vector<MomentBlock> a1_;
  mutable Timings timings_;
};

/// Normalwash (n_i . v / V) at points [i0, i1) of a uniform unit load dCp on semi-infinite
/// panels: panel j starts at the side-edge points (xa, ya, za), (xb, yb, zb) of `starts` (their
/// chords are ignored) and runs to x = +infinity. Computed as the limit of a panel of chord D
/// by Richardson extrapolation in 1/D, 2 W(2D) - W(D), with D = 1000 `length`: the remainder
/// (a semi-infinite panel D downstream) falls as 1/D (docs/theory.md). Supersonic: exact once
/// D passes every point's Mach cone. Returns (i1 - i0) x starts.count, column-major.
Eigen::MatrixXd semi_infinite_normalwash(const kernels::Panels& starts, const kernels::Points& points,
                                         const kernels::Normals& normals, double mach, double length, std::size_t i0,
                                         std::size_t i1);

}  // namespace flexstab::aero
