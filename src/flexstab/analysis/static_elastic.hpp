// SD&SS static-elastic solution (seed paper, "Problem Analysis": the static-elastic
// airplane, Tables 5-7 columns "static-elastic free-free" and "fixed-free").
//
// With the rigid unit solutions U (dCp per unit right-hand side), the coupling's incidence
// map B (rhs per unit structural DOF) and load map L (nodal loads per unit q dCp), and the
// flexibility G (free-free on mean axes, or fixed-free), equilibrium at dynamic pressure q
// is
//   d = G F,  F = q L dCp,  dCp = U c + W d,  W = A^-1 B,
// so  (I - q G Q) d = q G P c  with  Q = L W,  P = L U.
// The AIC is factored once per Mach number (RigidAerodynamics); W costs one more solve
// with one right-hand side per structural DOF, and everything after that lives on the
// small structural space: the elastic airplane at any q and for any G is a dofs x dofs
// solve, never a refactorization of the AIC. The elastic unit solutions
//   U_e = U + W (I - q G Q)^-1 q G P
// feed the same coefficient and derivative code as the rigid ones (CoefficientModel).
//
// Divergence: I - q G Q is singular where 1/q is a real positive eigenvalue of G Q; the
// smallest such q is the divergence dynamic pressure q_D (Bisplinghoff, Ashley & Halfman,
// Aeroelasticity, 1955, sec. 8-2: the static-elastic eigenproblem).
#pragma once
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <limits>
#include <optional>

#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/structure/aero_coupling.hpp"

namespace flexstab::analysis {

/// The aerodynamic operators on the structural space, for one Mach number and coupling.
struct AeroelasticOperators {
  AeroelasticOperators(const RigidAerodynamics& rigid, const structure::AeroStructureCoupling& coupling,
                       double length_scale);

  const RigidAerodynamics& rigid;
  Eigen::MatrixXd W;  ///< panels x dofs: dCp per unit structural DOF
  Eigen::MatrixXd Q;  ///< dofs x dofs: nodal loads per unit q and unit DOF (L W)
  Eigen::MatrixXd P;  ///< dofs x unit columns: nodal loads per unit q of each rigid unit solution
  /// dofs x unit columns: nodal loads per unit q of each rigid rate solution (UnitSolutions::
  /// rate; pressure loads); empty when the rigid model has no rate aerodynamics.
  Eigen::MatrixXd Pr;
  Eigen::MatrixXd VW; ///< vortex forces: induced velocity at the force points per unit DOF (3 P x dofs)
  Eigen::MatrixXd L;  ///< dofs x panels: nodal loads per unit q dCp (the pressure-load map)
  /// dW/dM = -A^-1 (dA/dM) W (panels x dofs): the Mach tangent of the elastic incidence's
  /// pressures, for the elastic speed derivatives; empty when the rigid model has no speed
  /// models.
  Eigen::MatrixXd dW;
  /// Vortex forces: nodal loads (N, N m) per unit q of a force coefficient (per Sref) acting
  /// at each panel's centroid, dofs x 3 n (the transpose of the spline's translation map).
  Eigen::SparseMatrix<double> LT;
};

/// The divergence dynamic pressure (Pa) for flexibility G; +infinity when I - q G Q is
/// regular for every q > 0.
double divergence_pressure(const AeroelasticOperators& ops, const Eigen::MatrixXd& G);

/// The state an elastic airplane with vortex forces is linearized about: the flight
/// condition and the point its rates are taken about (the moment reference of the model
/// that will use it; the c.g. in a run).
struct ElasticReference {
  FlightCondition state;
  std::optional<Eigen::Vector3d> rates_about;  ///< none: the aerodynamic reference point
};

/// The static-elastic airplane at dynamic pressure q (Pa) with flexibility G.
///
/// Speed derivatives (where the rigid model has speed models): d/d(u/U0) at constant
/// density moves both the Mach number, M(1 + u/U0), and the dynamic pressure, q(1 + u/U0)^2,
/// so the elastic unit solutions' speed tangent is M dU_e/dM + 2 q dU_e/dq with
///   dU_e/dM = (I + W K^-1 q G L)(dU/dM + dW/dM X),   dU_e/dq = W K^-1 G L U_e,
/// K = I - q G Q, X = K^-1 q G P the unit deflections (differentiating K X = q G P). The
/// speed models are this airplane at M +- h with U_e +- (h/M) times that tangent, so that
/// StabilityResult::speed_derivatives = M dC/dM + 2 q dC/dq (seed Table 4's C_X_u of the
/// elastic airplane). With vortex forces the tangent uses the pressure-load map L (the
/// linearized vortex loads' own q and M dependence is left out: a lift-squared term).
///
/// Linear forces: the load map is linear and so is the airplane (docs/theory.md).
/// Vortex forces: the loads are quadratic in the pressures and velocities, so the
/// equilibrium d = q G F(c, d) is solved (Newton) at the reference state c0, and the
/// airplane is linear about it: d = d0 + X (c - c0), X = (I - q G dF/dd)^-1 q G dF/dc, the
/// load map being the vortex forces linearized there. Its pressures are affine in c
/// (UnitSolutions::offset). At a reference without lift the linearized load map is the
/// linear one; the divergence pressure is that of the linear map (the unloaded state).
///
/// Profile drag (CDCL polars, analysis/profile_drag_forces.hpp) is in the coefficients,
/// evaluated by CoefficientModel on the elastic pressures (each strip's cl includes its
/// elastic increment), as a force on the undeformed strips; it is not in the loads on the
/// structure (F above): it is small, acts along the flow (chordwise, where the structure
/// is stiff) and is quadratic in cl, so the linear load map cannot carry it.
class StaticElastic : public CoefficientModel {
 public:
  /// AnalysisError, naming q_D, when q is at or beyond the divergence dynamic pressure.
  /// `divergence`: q_D of (ops, G) when already known (it does not depend on q; a sweep
  /// computes it once per Mach number and support instead of once per case).
  /// `reference`: the state of the linearization (vortex forces; default: zero angles,
  /// rates and controls).
  StaticElastic(const AeroelasticOperators& ops, const Eigen::MatrixXd& G, double q,
                std::optional<double> divergence = std::nullopt, const ElasticReference& reference = {});

  double dynamic_pressure() const { return q_; }
  double divergence() const { return q_divergence_; }
  /// Newton iterations of the reference equilibrium (vortex forces; 0 for linear forces).
  int iterations() const { return iterations_; }
  /// Structural deflection (model DOFs, m and rad) of a flight condition.
  Eigen::VectorXd deflection(const FlightCondition& fc) const { return unit_deflection_ * combination(fc); }
  const Eigen::MatrixXd& unit_deflection() const { return unit_deflection_; }

 private:
  /// The speed models from the unit solutions Ue, the unit deflections X and K = I - q G Q
  /// factored (header comment above).
  void set_speed_tangent(const AeroelasticOperators& ops, const Eigen::MatrixXd& G,
                         const Eigen::PartialPivLU<Eigen::MatrixXd>& K, const Eigen::MatrixXd& Ue,
                         const Eigen::MatrixXd& X);

  double q_, q_divergence_;
  int iterations_ = 0;
  Eigen::MatrixXd unit_deflection_;  ///< dofs x unit columns (+ the offset column)
};

}  // namespace flexstab::analysis
