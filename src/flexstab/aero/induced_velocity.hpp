// Induced velocity of solved lifting pressures at arbitrary field points: the velocity
// tiles of the panel kernels (the AIC's block generator, kernels/panel_influence.hpp)
// applied to pressure columns, block by block, never storing the point-by-panel matrix.
//
// On a configuration symmetric in y = 0 (every panel and every point has its mirror
// partner) only the points with y >= 0 are evaluated: the velocity at a mirrored point
// for pressures dCp is the reflection of the velocity at the point itself for the
// mirrored pressures, v(P') = R v(P; dCp o mirror), R = diag(1, -1, 1). That halves the
// kernel work. Point blocks are shared among the ranks of a communicator (each rank
// evaluates every size-th block) and summed, so every rank gets the whole result.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/parallel/communicator.hpp"

namespace flexstab::aero {

struct FieldPoints {
  const std::vector<double>& x;
  const std::vector<double>& y;
  const std::vector<double>& z;
  /// Mirror partner of each point in y = 0 (itself on the plane), or empty (no symmetry
  /// used). When given, the panel set must be symmetric.
  const std::vector<int>& mirror;
  /// Optional panel visibility (null: every point sees every panel). group[p] is point p's
  /// group (-1: every panel); group_ranges[g] the group's panel index ranges [begin, end)
  /// (any, overlapping or not); `only`: the group's points see those panels
  /// alone, else every panel but those. With mirrored points a point and its image must be in
  /// groups of mirrored panel ranges (the image's velocity comes from the point's evaluation).
  const std::vector<int>* group = nullptr;
  const std::vector<std::vector<std::pair<int, int>>>* group_ranges = nullptr;
  bool only = false;
};

/// Perturbation velocity / V at the points for each column of `dcp` (n panels x k):
/// 3 P x k, point p in rows 3p, 3p+1, 3p+2 (u, v, w, geometry axes). Points on a panel's
/// plane get the mean of its two faces, points on a side edge the principal value (the
/// edge line's own velocity excluded), as the kernels define them. A point in a panel's plane
/// gets that panel's velocity through the normalwash kernel (n w_n: the in-plane components
/// vanish there), a quarter of the full kernel's work. `comm` null: no sharing.
Eigen::MatrixXd induced_velocity(const geometry::PanelSet& panels, const FieldPoints& points, double mach,
                                 const Eigen::MatrixXd& dcp, const parallel::Communicator* comm);

}  // namespace flexstab::aero
