// The induced velocity at the vortex force model's points (aero/vortex_forces.hpp), as the
// model uses it: at each panel centroid, and on each side-edge segment the mean of its two
// points a small distance delta either side of the line (the velocity on the line without
// the line's own singular part; vortex_elements). The segment points are two thirds of the
// force points, and each used to be a full evaluation over every panel.
//
// Subsonic, the mean is split by distance (issue 15; bench/README.md):
//  - panels near the segment's line (strips whose span segment passes within
//    kNearOverOffset delta of the line in the cross-flow plane; every chordwise panel of
//    such a strip, its wake included) act on the two points themselves, as before;
//  - every other panel acts once, at the points' midpoint m: for a panel at distance
//    r >> delta, (v(m + delta d) + v(m - delta d)) / 2 - v(m) = O((delta / r)^2) of its
//    velocity (the first-order terms cancel; for two sides that are not opposite, at a
//    dihedral break, m is their midpoint and the same holds), below 1e-10 here.
// Supersonic the two points are evaluated over every panel: a distant edge's Mach wave may
// pass between them, where the field is not smooth.
#pragma once
#include <Eigen/Dense>

#include "flexstab/aero/vortex_forces.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/parallel/communicator.hpp"

namespace flexstab::aero {

/// Near panels reach kNearOverOffset times a segment's point offset (1e-4 strip widths,
/// vortex_forces.cpp): 10 strip widths, where (delta / r)^2 = 1e-10.
constexpr double kNearOverOffset = 1e5;

/// Perturbation velocity / V at the force points for pressures `dcp` (n x k), in
/// induced_velocity's layout (3 P x k); both points of a side-edge segment carry the
/// segment's mean. `comm`: as induced_velocity.
Eigen::MatrixXd force_point_velocity(const geometry::PanelSet& panels, const VortexElements& elements, double mach,
                                     const Eigen::MatrixXd& dcp, const parallel::Communicator* comm);

}  // namespace flexstab::aero
