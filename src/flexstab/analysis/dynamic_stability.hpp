// Controls-fixed dynamic stability of the airplane about a trimmed, wings-level reference
// flight (the dynamic part of SD&SS: roots and mode characteristics, seed Table 8).
//
// Small-perturbation equations in stability axes (x forward along the reference velocity,
// z down, reference angle of attack 0, pitch attitude theta0 = flight-path angle),
// quasi-static aerodynamics from NON-DIMENSIONAL derivatives, as in Etkin & Reid,
// Dynamics of Flight: Stability and Control, 3rd ed. (1996), eqs. 4.9,18-19 with the
// dimensional derivatives of Tables 4.4-4.5; Nelson, Flight Stability and Automatic Control,
// 2nd ed., Tables 3.5 and 3.6, gives the same. Derivatives are per radian; rates are
// non-dimensional as p b/2V, q c/2V, r b/2V and alpha-dot c/2V (the project's convention,
// rigid_aerodynamics.hpp); speed derivatives are per u/U0 (C_L_u = dC_L/d(u/U0) = M dC_L/dM).
//
// Thrust is taken constant with speed and along the x stability axis (a jet, Nelson
// sec. 3.6); the aerodynamic coefficients CL and CD are those of the airframe alone.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "flexstab/analysis/mode_characteristics.hpp"

namespace flexstab::analysis {

/// Reference area and lengths, SI (m^2, m).
struct ReferenceGeometry {
  double S = 0, c = 0, b = 0;
};

/// Mass and inertias, kg and kg m^2. Products of inertia as Ixz = integral of x z dm
/// (the sign is the same in geometry axes x aft z up and in flight axes x forward z down).
struct MassProperties {
  double mass = 0;
  double Ixx = 0, Iyy = 0, Izz = 0, Ixz = 0;
};

/// Body-axis inertias to stability axes, the body x axis lying alpha_body (rad) above the
/// reference velocity: the inertia tensor rotated about y, by direct substitution of
/// x_s = x_b cos a + z_b sin a, z_s = -x_b sin a + z_b cos a in the inertia integrals
/// (the relations Etkin & Reid tabulate for the change from body to stability axes).
MassProperties to_stability_axes(const MassProperties& body, double alpha_body);

/// The reference (trimmed, wings-level) flight.
struct ReferenceFlight {
  double V = 0;        ///< true airspeed U0, m/s
  double rho = 0;      ///< density, kg/m^3
  double gamma = 0;    ///< flight-path angle = theta0 in stability axes, rad
  double g = 9.80665;  ///< m/s^2
};

/// Symmetric derivatives. Optional ones that are absent are taken as 0 (and the result's
/// notes say so); alpha-dot derivatives absent means a quasi-static model without them.
struct LongitudinalDerivatives {
  double CL = 0, CD = 0;                          ///< trimmed coefficients
  double CL_alpha = 0, CD_alpha = 0, Cm_alpha = 0;  ///< per rad
  double Cm_q = 0;                                ///< per q c/2V
  std::optional<double> CL_q, CD_q;               ///< per q c/2V (absent: 0)
  std::optional<double> CL_u, CD_u, Cm_u;         ///< per u/U0 (absent: 0)
  std::optional<double> CL_alphadot, Cm_alphadot; ///< per alpha-dot c/2V (absent: quasi-static)
};

/// Antisymmetric derivatives, per rad and per p b/2V, r b/2V.
struct LateralDerivatives {
  double CY_beta = 0, Cl_beta = 0, Cn_beta = 0;
  double CY_p = 0, Cl_p = 0, Cn_p = 0;
  double CY_r = 0, Cl_r = 0, Cn_r = 0;
};

/// Everything the equations need. Either axis may be absent (not analysed).
/// A static-elastic analysis fills this with its own (elastic) derivatives.
struct DynamicStabilityInput {
  ReferenceGeometry geometry;
  MassProperties mass;  ///< stability axes (see to_stability_axes)
  ReferenceFlight flight;
  std::optional<LongitudinalDerivatives> longitudinal;
  std::optional<LateralDerivatives> lateral;
};

/// One set of perturbation equations x' = A x, its roots and its modes.
struct AxisDynamics {
  std::array<std::string, 4> states;  ///< names and units of x
  Eigen::Matrix4d A;                  ///< plant matrix, SI
  std::vector<std::complex<double>> roots;  ///< the four eigenvalues, 1/s
  std::vector<ModeCharacteristics> modes;   ///< one per real root or oscillatory pair
};

struct DynamicStabilityResult {
  std::optional<AxisDynamics> longitudinal;  ///< x = (u m/s, w m/s, q rad/s, theta rad)
  std::optional<AxisDynamics> lateral;       ///< x = (beta rad, p rad/s, r rad/s, phi rad)
  double dynamic_pressure = 0;               ///< Pa
  double weight_coefficient = 0;             ///< C_W = m g / (q S)
  double mu_longitudinal = 0;                ///< 2 m / (rho S c)
  double mu_lateral = 0;                     ///< 2 m / (rho S b)
  std::vector<std::string> notes;            ///< defaults taken, consistency remarks
};

/// The perturbation equations before E is inverted, E x' = F x (Etkin & Reid eqs. 4.9,18
/// and 4.9,19 with the inertia-like terms on the left), checked input: what a larger system
/// (the residual-elastic airplane, analysis/residual_elastic.hpp) embeds unchanged.
struct PlantEquations {
  Eigen::Matrix4d E, F;
};
PlantEquations longitudinal_equations(const ReferenceGeometry& g, const MassProperties& m, const ReferenceFlight& f,
                                      const LongitudinalDerivatives& d);
PlantEquations lateral_equations(const ReferenceGeometry& g, const MassProperties& m, const ReferenceFlight& f,
                                 const LateralDerivatives& d);

/// One named mode of an axis: a root (for a pair, its member of positive imaginary part) by
/// its index among the axis' four roots, and the state (index among the axis' four) its
/// mode shape is taken relative to (theta; beta for the Dutch roll, phi for roll and spiral).
struct NamedRoot {
  std::size_t index = 0;
  bool pair = false;
  std::string name;
  std::size_t reference = 0;
};
/// The four roots of the longitudinal (u, w, q, theta) or lateral (beta, p, r, phi)
/// equations named by the classical separation, in Table 8's order: short period (the pair
/// of largest modulus) then phugoid; Dutch roll, roll (the real root of large modulus),
/// spiral (Etkin & Reid secs. 6.2, 6.8). Other patterns are named for what they are.
std::vector<NamedRoot> longitudinal_modes(const std::vector<std::complex<double>>& roots);
std::vector<NamedRoot> lateral_modes(const std::vector<std::complex<double>>& roots);
/// The test the modes use for an oscillatory root (|Im| > 1e-9 |lambda|).
bool is_oscillatory(std::complex<double> root);

/// Plant matrices (Etkin & Reid eqs. 4.9,18 and 4.9,19), checked input.
Eigen::Matrix4d longitudinal_matrix(const ReferenceGeometry& g, const MassProperties& m, const ReferenceFlight& f,
                                    const LongitudinalDerivatives& d);
Eigen::Matrix4d lateral_matrix(const ReferenceGeometry& g, const MassProperties& m, const ReferenceFlight& f,
                               const LateralDerivatives& d);

/// Roots, names and characteristics of both axes. Refuses (AnalysisError) non-positive
/// mass, inertias, areas, speeds or density, an inertia matrix that is not positive
/// definite, a non-finite derivative, and any eigenvalue that is not finite.
DynamicStabilityResult dynamic_stability(const DynamicStabilityInput& in);

/// The reduced frequency above which the low-frequency (first-order in frequency) rate
/// aerodynamics are out of their range, k = omega_d c / (2V) (chord-based for every root:
/// the chord sets the aerodynamic lag). In 2-D incompressible flow the first-order expansion
/// of Theodorsen's C(k) misses G(k) by 7% at k = 0.02, 19% at 0.05 and 40% at 0.1
/// (../shared/reference/dynamics-and-loads.md item 2, its table against its expansion); a
/// finite wing's trailing vortices cut the logarithm, so 0.05 is taken as the bound.
inline constexpr double kLowFrequencyLimit = 0.05;

/// One sentence for each oscillatory root of `r` whose reduced frequency omega_d c/(2V)
/// exceeds `limit` (c the reference chord, m; V m/s), naming the mode, k and the limit.
std::vector<std::string> reduced_frequency_warnings(const DynamicStabilityResult& r, double c, double V,
                                                    double limit = kLowFrequencyLimit);

}  // namespace flexstab::analysis
