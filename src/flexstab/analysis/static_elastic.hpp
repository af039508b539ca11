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
  Eigen::MatrixXd VW; ///< vortex forces: induced velocity at the force points per unit DOF (3 P x dofs)
};

/// The divergence dynamic pressure (Pa) for flexibility G; +infinity when I - q G Q is
/// regular for every q > 0.
double divergence_pressure(const AeroelasticOperators& ops, const Eigen::MatrixXd& G);

/// The static-elastic airplane at dynamic pressure q (Pa) with flexibility G.
class StaticElastic : public CoefficientModel {
 public:
  /// AnalysisError, naming q_D, when q is at or beyond the divergence dynamic pressure.
  /// `divergence`: q_D of (ops, G) when already known (it does not depend on q; a sweep
  /// computes it once per Mach number and support instead of once per case).
  StaticElastic(const AeroelasticOperators& ops, const Eigen::MatrixXd& G, double q,
                std::optional<double> divergence = std::nullopt);

  double dynamic_pressure() const { return q_; }
  double divergence() const { return q_divergence_; }
  /// Structural deflection (model DOFs, m and rad) of a flight condition.
  Eigen::VectorXd deflection(const FlightCondition& fc) const { return unit_deflection_ * combination(fc); }
  const Eigen::MatrixXd& unit_deflection() const { return unit_deflection_; }

 private:
  double q_, q_divergence_;
  Eigen::MatrixXd unit_deflection_;  ///< dofs x unit columns
};

}  // namespace flexstab::analysis
