// Residual-elastic dynamic stability (seed paper, "Problem Analysis": the residual-elastic
// airplane; Table 8 for the flexible airplane): the free airplane on mean axes with its
// rigid-body states and a chosen set of free-free elastic modes as dynamic states, the
// truncated modes kept as quasi-static residual flexibility (FLEXSTAB NM; Craig & Kurdila,
// Fundamentals of Structural Dynamics, 2006, sec. 14.5), docs/theory.md "Residual-elastic
// dynamics".
//
// Structural deflection d = Phi eta + d_r: Phi the retained mass-normalised modes, d_r =
// G_r F the residual part (G_r = G_ff - Phi Omega^-2 Phi^T, or 0 without residual
// flexibility), F = q L dCp the pressure loads. On mean axes the rigid-body and elastic
// inertias decouple (Phi^T M Phi_rigid = 0) and gravity does no work on an elastic mode, so
//   eta'' + 2 zeta omega eta' + omega^2 eta = q Phi^T L dCp
// with the pressures of the rigid states, of eta (the modes' slopes, W Phi), of eta' (the
// points' normal velocity, Bt Phi / V, and the rate of the slopes, R B Phi) and of eta''
// (the rate of the normal velocity, R Bt Phi / V), each with the residual flexibility's
// quasi-static response: p -> p + W (I - q G_r Q)^-1 q G_r L p (AeroelasticOperators'
// notation). The rigid-body equations are Etkin & Reid's (analysis/dynamic_stability.hpp)
// with the derivatives of the residual-flexibility airplane (StaticElastic with G_r) plus
// the elastic states' forces and moments. With no retained mode and G_r = G_ff it is the
// quasi-static (static-elastic free-free) airplane exactly.
//
// The reference coefficients (C_L, C_D carrying the weight) are the static-elastic free-free
// airplane's (at rest every mode is static); the speed perturbation changes the modal loads
// by 2 u/U0 of the reference load plus the pressures' Mach and residual change.
//
// What is left out (docs/theory.md says why): the elastic velocity in the
// vortex forces' onset flow (a term in lift times the elastic velocity); with vortex forces
// the modes' residual response uses the pressure-load map (the rigid states' the linearized
// vortex loads, as the static-elastic airplane), and the vortex forces are linearized about
// the residual airplane's own reference deformation (G_r's, without the retained modes'
// static part): terms of order lift times elastic deformation.
#pragma once
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "flexstab/analysis/dynamic_stability.hpp"
#include "flexstab/analysis/static_elastic.hpp"
#include "flexstab/structure/normal_modes.hpp"

namespace flexstab::analysis {

/// The retained elastic modes and their damping.
struct ResidualElasticOptions {
  /// Elastic mode numbers, 1-based in ascending frequency among the free-free elastic modes.
  std::vector<int> modes;
  /// Damping ratio zeta of each retained mode (one per mode), >= 0.
  std::vector<double> zeta;
  /// Keep the truncated modes as residual flexibility (false: truncated, G_r = 0).
  bool residual = true;
  /// Print the roots for 0, 1, ..., all of the retained modes, with and without residual
  /// flexibility (the modal truncation study).
  bool truncation_study = true;
};

/// Everything the equations need; pointers are borrowed for the call.
struct ResidualElasticInput {
  const RigidAerodynamics* rigid = nullptr;                  ///< the AIC's solves and rate operator
  const AeroelasticOperators* ops = nullptr;                 ///< W, Q for this coupling
  const structure::AeroStructureCoupling* coupling = nullptr;
  const structure::NormalModes* modes = nullptr;             ///< free-free
  const Eigen::MatrixXd* free_free = nullptr;                ///< G_ff over the model DOFs
  double length_scale = 1.0;                                 ///< m per geometry unit
  Eigen::Vector3d moment_reference = Eigen::Vector3d::Zero();  ///< c.g., geometry units
  FlightCondition condition;                                 ///< the (trimmed) reference state
  ReferenceGeometry geometry;                                ///< SI
  MassProperties mass;                                       ///< stability axes
  ReferenceFlight flight;
  ResidualElasticOptions options;
};

/// One root of a residual-elastic system, named by its eigenvector.
struct ResidualElasticRoot {
  ModeCharacteristics mode;  ///< name, root, Table 8 characteristics, shape (rigid states, eta_k)
  /// Share of the mode's kinetic energy (rigid body: m |V|^2 + omega^T I omega; mode k:
  /// |eta_k'|^2, mass-normalised) in the rigid-body motion and in each retained mode.
  double rigid_energy = 0;
  std::vector<double> elastic_energy;
};

/// One set of equations that decouples from the others: the longitudinal states with the
/// symmetric modes, the lateral-directional ones with the antisymmetric modes, or all of
/// them ("coupled") when some mode is neither (a configuration that is not symmetric).
struct ResidualElasticSystem {
  std::string name;                 ///< "longitudinal", "lateral-directional", "coupled"
  std::vector<std::string> states;  ///< with units
  std::vector<int> modes;           ///< its elastic mode numbers (1-based)
  Eigen::MatrixXd A;                ///< x' = A x, SI
  std::vector<std::complex<double>> roots;
  Eigen::MatrixXcd eigenvectors;    ///< columns, in the states' units
  std::vector<ResidualElasticRoot> named;  ///< one per real root or oscillatory pair
};

/// The generalized aerodynamic forces on the retained modes (N m / sqrt(kg)... per unit of
/// each input: the modal force q Phi_k^T L dCp of mass-normalised shapes) and the elastic
/// states' coefficients on the airplane, residual flexibility included.
struct GeneralizedAerodynamics {
  std::vector<std::string> rigid_inputs;  ///< alpha beta p q r (rates non-dimensional) alpha_dot (per alpha-dot c/2V)
  Eigen::MatrixXd rigid;                  ///< modes x rigid_inputs
  /// modes: per u/U0 (the dynamic pressure's and the Mach number's change of the modal
  /// loads); empty without speed models.
  Eigen::VectorXd speed;
  Eigen::MatrixXd stiffness, damping, inertia;  ///< modes x modes: per eta, eta', eta''
  /// 6 x modes each: d(CL CD CY Cl Cm Cn)/d(eta), /d(eta'), /d(eta''), stability axes.
  Eigen::MatrixXd coefficients_eta, coefficients_rate, coefficients_acceleration;
};

/// One line of the truncation study: the roots with the first `retained` of the chosen
/// modes, with or without the others' residual flexibility.
struct TruncationRow {
  int retained = 0;
  bool residual = true;
  std::vector<std::pair<std::string, std::complex<double>>> roots;  ///< name, root (Im >= 0)
};

struct ResidualElasticResult {
  std::vector<int> modes;            ///< retained elastic mode numbers (1-based)
  std::vector<double> frequency_hz;  ///< their in-vacuo frequencies
  std::vector<double> zeta;          ///< their damping ratios
  bool residual = true;
  std::vector<ResidualElasticSystem> systems;
  GeneralizedAerodynamics aerodynamics;
  StabilityResult residual_airplane;  ///< derivatives of the rigid states with G_r (the quasi-static part)
  std::vector<TruncationRow> truncation;
  std::vector<std::string> notes;    ///< what was left out, reduced-frequency warnings
};

/// The residual-elastic airplane at the condition. Collective over the AIC's ranks.
/// AnalysisError for a mode number that was not computed, a negative or non-finite damping
/// ratio, a dynamic pressure at or beyond the residual airplane's divergence, or a singular
/// or non-finite system.
ResidualElasticResult residual_elastic(const ResidualElasticInput& in);

}  // namespace flexstab::analysis
