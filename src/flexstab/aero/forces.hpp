// Forces from lifting pressures (linear theory).
//
// A constant-pressure panel carries q A dCp along its mean-plane normal, acting at its
// centroid. Induced drag: subsonic from the Trefftz plane (wake of each strip as two
// trailing vortices of the strip's circulation, evaluated at strip midpoints, as AVL);
// supersonic from the near-field pressure force on the actual surface slopes without
// leading-edge suction (drag due to lift plus camber drag of linear theory).
// All maps are linear (or quadratic, for the Trefftz drag) in dCp and are precomputed once.
#pragma once
#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "flexstab/aero/boundary_conditions.hpp"
#include "flexstab/geometry/panel_set.hpp"

namespace flexstab::aero {

struct ForceMaps {
  Eigen::MatrixXd force;     ///< 3 x n: C_F (geometry axes, on Sref) = force * dCp
  Eigen::MatrixXd moment;    ///< 3 x n: C_M (geometry axes, about Pref, on Sref, dimension L)
  Eigen::MatrixXd nearfield; ///< 3 x n: CD_near = w . (nearfield * dCp)
  /// strips x n: Gamma_s / V = circulation * dCp; one entry per panel (its strip's), sparse:
  /// dense it was strips x n doubles, 38 MB at 12000 panels.
  Eigen::SparseMatrix<double> circulation;
  Eigen::MatrixXd trefftz;   ///< strips x strips, symmetric: CDi = G^T trefftz G
};

ForceMaps build_force_maps(const geometry::PanelSet& panels, const Reference& ref);

/// Spanwise loading of each strip: c * c_l / c_ref and c_l, with the strip midpoint.
struct SpanLoad {
  std::vector<int> surface;
  std::vector<double> y, z, chord, ccl_over_cref, cl;
};
SpanLoad span_loading(const geometry::PanelSet& panels, const Reference& ref,
                      const Eigen::VectorXd& dcp);

}  // namespace flexstab::aero
