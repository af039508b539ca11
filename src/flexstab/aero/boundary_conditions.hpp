// Flow incidence at the control points (FLEXSTAB's psi), as unit right-hand sides.
//
// Linearized tangency on the mean surfaces: v . n_i = -(V_rel . e_i), with e_i the
// effective normal of the cambered, twisted, deflected surface and
//   V_rel / V = w(alpha, beta) - (Omega / V) x (P_i - P_ref)
// the air velocity relative to the point of the rotating aircraft. The right-hand side is
// linear in the components of w and of Omega / V, and in each control deflection (through
// the rotation of e_i about the hinge); the unit right-hand sides below are those
// coefficients, so every flight condition is a combination of a few solves.
#pragma once
#include <Eigen/Dense>

#include "flexstab/geometry/panel_set.hpp"

namespace flexstab::aero {

/// Reference area, chord, span and moment point in the geometry's length unit (what the
/// non-dimensional coefficients use), and that unit in metres: every dimensional use (q S,
/// mu = 2 m / (rho S c), q c / 2V, the dynamics) takes area(), chord(), span(), SI.
struct Reference {
  double sref = 1, cref = 1, bref = 1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double length_unit = 1;  ///< m per geometry length unit (core::UnitSystem::length)
  double area() const { return sref * length_unit * length_unit; }  ///< m^2
  double chord() const { return cref * length_unit; }               ///< m
  double span() const { return bref * length_unit; }                ///< m
};

/// Unit right-hand sides, one column each, over every panel (rows of a NOALBE surface's
/// panels are 0 in every column, as in AVL):
///  columns 0-2: components of the unit wind vector w (geometry axes);
///  columns 3-5: components of Omega / V (geometry axes, 1/length);
///  then for each control c, three columns: its per-radian effect for each component of w.
struct UnitRhs {
  Eigen::MatrixXd columns;
  std::size_t control_count = 0;
  static constexpr int wind = 0, rotation = 3, controls = 6;
};

UnitRhs unit_right_hand_sides(const geometry::PanelSet& panels, const Reference& ref);

}  // namespace flexstab::aero
