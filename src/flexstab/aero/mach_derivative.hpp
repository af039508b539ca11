// The Mach-number derivative of the steady influence system, for the speed derivatives of
// Table 4 (C_L_u = M dC_L/dM, ...).
//
// The unit right-hand sides do not depend on M, so the unit solutions U = A(M)^-1 B have
// dU/dM = -A^-1 (dA/dM) U: one more solve with the factored AIC. dA/dM is applied without
// being stored: the kernels' block generator fills row blocks of A at M + h and M - h, and
// (A(M + h) - A(M - h)) / 2h times the columns is accumulated block by block (central
// difference of the kernel alone, O(h^2) with h = 1e-4 M; the strip conditions, CLAF's 2-D
// rows and NOWAKE's circulation rows, at each Mach number as the AIC has them). On a
// symmetric panel set through the symmetric and antisymmetric systems, whose pair part
// shares its kernel work (aic_layout.hpp): n^2 / 2 kernel evaluations per Mach number. Supersonic
// kernels are only piecewise smooth in M (Mach-cone membership): h stays inside a piece
// for every geometry but those with a point on a Mach line.
#pragma once
#include <Eigen/Dense>

#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/parallel/communicator.hpp"

namespace flexstab::aero {

/// The step of the central difference at Mach `mach`: 1e-4 M, kept inside the kernels'
/// range (M - h >= 0; |M +- h - 1| >= 0.02); 0 at M = 0, where dA/dM = 0 (beta is stationary).
double mach_step(double mach);

/// (dA/dM) x for columns x (n x k) over every panel, A the whole aircraft's AIC with its
/// strip conditions. Row blocks are shared among the ranks of `comm` (null: none) and summed.
Eigen::MatrixXd aic_mach_derivative_times(const geometry::PanelSet& panels, double mach, const Eigen::MatrixXd& x,
                                          const parallel::Communicator* comm);

}  // namespace flexstab::aero
