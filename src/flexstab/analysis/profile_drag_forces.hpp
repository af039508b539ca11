// Profile drag of the strips that carry a CDCL polar (AVL's viscous strip forces).
//
// AVL 3.32 aero.f, SUBROUTINE SFFORC, "Drag terms due to viscous effects" (the LVISC block,
// run for each strip with LVISCSTRP, i.e. a polar whose CDmin is not 0):
//  - the strip's lift coefficient CLV is its force per q and strip area along ULIFT, the
//    direction normal to the stability x axis and to the strip's span axis, taken before
//    the viscous force is added;
//  - CDV = CDCL(CLV), the section polar (cdcl.f; config::profile_cd);
//  - the force per q and strip area is CDV |VEFF| VEFF along the onset velocity at the
//    strip's quarter-chord point, VEFF = VINF + VROT, VROT = RROT x WROT ("Onset velocity at
//    strip c/4 = freestream + rotation": sideslip included, no induced velocity), RROT from
//    XYZREF to XR = RLE + 0.25 CHORD along x (RLE: the strip's midspan leading edge);
//  - it acts at that quarter-chord point (no moment about it), so it adds to the total
//    moments about XYZREF through its arm, and it is summed only over loaded surfaces
//    (LFLOAD: NOLOAD surfaces contribute nothing).
// flexstab's strip cl is the strip's normal force per q over its area from the panels'
// lifting pressures, cl = sum_j dCp_j A_j / sum_j A_j. dCp of a Woodward panel is the
// strength of its bound vorticity (aero/vortex_forces.hpp: with the free stream along x its
// force is q A dCp n), so this is AVL's CLV less the induced velocity's share of the strip's
// Kutta-Joukowski force along ULIFT, which is second order; beyond that the two differ by
// their discretizations (measured against AVL 3.32 on a rectangular wing: strip cl within
// about 0.1%, tests/validation/test_cdcl_avl.cpp). The same cl serves both force models.
// The strips are those of the panel set as built (undeformed): a static-elastic model's
// pressures change their cl, not their position or axes (analysis/static_elastic.hpp).
//
// Everything is a function of the combination c of the unit solutions (dCp = U c): cl is
// linear in c (a precomputed strips x k map), the velocity is c's wind and rotation
// (aero/boundary_conditions.hpp: V/V = w + (P - P_ref) x Omega/V). The evaluation is a
// template so that complex-step derivatives go through it.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "flexstab/aero/boundary_conditions.hpp"
#include "flexstab/config/profile_drag.hpp"
#include "flexstab/geometry/panel_set.hpp"

namespace flexstab::analysis {

/// The strips with profile drag, as plain arrays (one entry per such strip).
struct ProfileDragStrips {
  std::vector<config::ProfilePolar> polar;
  std::vector<double> weight;    ///< strip area / Sref
  std::vector<double> ax, ay, az;  ///< quarter-chord point (midspan) less the reference point
  Eigen::MatrixXd cl;            ///< strips x k: strip cl = cl.row(s) . c
  bool empty() const { return polar.empty(); }
};

/// The strips of `panels` with a non-empty polar on loaded surfaces, for unit solutions
/// with lifting pressures `dcp` (n x k) and moments about `ref.point`.
ProfileDragStrips profile_drag_strips(const geometry::PanelSet& panels, const aero::Reference& ref,
                                      const Eigen::MatrixXd& dcp);

/// Profile-drag force and moment coefficients (geometry axes; force per q Sref, moment per
/// q Sref about the reference point, length units like aero::QuadraticForces) at the
/// combination c (its first six entries: wind w and Omega/V, geometry axes).
template <class T>
void profile_drag_forces(const ProfileDragStrips& strips, const Eigen::Matrix<T, Eigen::Dynamic, 1>& c,
                         Eigen::Matrix<T, 3, 1>& force, Eigen::Matrix<T, 3, 1>& moment);

}  // namespace flexstab::analysis
