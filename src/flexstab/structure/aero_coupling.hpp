// Aero-structure coupling: the structural displacements seen by the panels, and the
// panels' forces returned to the structure (seed paper "FLEXSTAB STRUCTURAL MODELING";
// MSC Nastran Aeroelastic Analysis User's Guide ch. 2, "Splining").
//
// Two kinds of spline (structure/spline.hpp), chosen per lifting surface:
//  - beam spline (elastic axes, FLEXSTAB's idealization): each aerodynamic point P rides
//    rigidly on the nearest point S of the axis, u(P) = u(S) + theta(S) x (P - S),
//    theta(P) = theta(S), u(S) by the element's Hermite shape functions;
//  - infinite plate spline (external or NASTRAN models, Harder & Desmarais 1972): the
//    normal deflection w of the surface through a set of structural grids, its streamwise
//    and spanwise slopes giving the rotation theta = (dw/dy) e_x - (dw/dx) e_y.
// The translation map T_u at the panel centroids carries the loads back: nodal loads =
// T_u^T F (virtual work), which conserves the total force and moment of every motion the
// spline reproduces exactly (rigid-body motion). The rotation map at the control points
// gives the change of flow incidence.
//
// Points of a surface that no spline carries stay rigid (they move with the body axes).
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "flexstab/geometry/panel_set.hpp"
#include "flexstab/structure/beam_assembly.hpp"
#include "flexstab/structure/beam_model.hpp"

namespace flexstab::structure {

/// Which surface loads each axis of the model: by surface name (PanelSet's Surface::name)
/// and side: +1 the surface as written, -1 its YDUPLICATE image.
struct AxisLoading {
  std::string surface;  ///< "" = the axis carries no panels
  int side = +1;
};

struct AeroStructureCoupling {
  /// 3 n x dofs: rotation theta at each panel's control point (rows 3i..3i+2).
  Eigen::MatrixXd rotation;
  /// 3 n x dofs: translation u at each panel's centroid.
  Eigen::MatrixXd translation;
  /// 3 n x dofs: translation u at each panel's control point (the elastic motion's
  /// normalwash, translation_incidence).
  Eigen::MatrixXd control_translation;
  std::vector<int> panel_axis;       ///< spline carrying each panel (axes first, then plates), -1 = rigid
  std::vector<std::string> rigid_surfaces;  ///< surfaces no axis carries

  /// d(rhs_i)/dq, n x dofs: the flow incidence added by the elastic rotation of the
  /// effective normal, e_i -> e_i + theta_i x e_i, in the free stream w = x
  /// (rhs_i = -(w . e_i), aero/boundary_conditions.hpp), linearized about the reference.
  Eigen::MatrixXd incidence(const geometry::PanelSet& panels) const;
  /// n x dofs: d(rhs_i)/d(q' / V), the flow incidence of the structure's velocity q' (m/s,
  /// rad/s) at the control points, per unit airspeed: rhs_i = (u'_i / V) . e_i (a point
  /// moving at u' meets the air at V w - u'; the rigid rotation columns' convention).
  Eigen::MatrixXd translation_incidence(const geometry::PanelSet& panels) const;
  /// dofs x n: the nodal loads (N, N m) of a unit dynamic pressure times dCp:
  /// F_nodes = q * load(...) * dCp, each panel's force A_i dCp_i n_i at its centroid.
  Eigen::MatrixXd load(const geometry::PanelSet& panels, double length_scale) const;
};

/// A surface carried by an infinite plate spline through structural nodes.
struct PlateSplineLoading {
  std::string surface;
  int side = +1;            ///< +1 the surface as written, -1 its YDUPLICATE image
  std::vector<int> nodes;   ///< global node indices (AssembledModel::positions) of the grids
  double smoothing = 0.0;   ///< SurfaceSplineOptions::smoothing
  int line = 0;             ///< input line, for errors
};

/// Build the coupling. Panel coordinates are in geometry units and are multiplied by
/// `length_scale` (m per geometry unit) to meet the structure (SI). `axes` (may be null
/// when `loading` is empty) has one `loading` entry per axis. A surface may be carried by
/// one spline only. InputError when a named surface is not in the panel set.
AeroStructureCoupling couple(const geometry::PanelSet& panels, double length_scale, const AssembledModel& assembled,
                             const BeamModel* axes, const std::vector<AxisLoading>& loading,
                             const std::vector<PlateSplineLoading>& plates);

/// Elastic axes only.
AeroStructureCoupling couple_axes(const geometry::PanelSet& panels, double length_scale,
                                  const BeamModel& model, const AssembledModel& assembled,
                                  const std::vector<AxisLoading>& loading);

}  // namespace flexstab::structure
