// SD&SS trim (seed paper, "Trim Solution", options 1 and 3), symmetric flight.
//
// Option 1, constant coefficients: the angle of attack and one pitch control that satisfy
// the lift and pitching-moment equations of steady symmetric flight at load factor n in a
// pull-up (pitch rate q = (n - 1) g / V, so q c/2V = (n - 1) g c / (2 V^2)),
//   C_L q S = n W cos(gamma),   C_m(about the c.g.) = 0,
// solved by Newton's method on flexstab's coefficients (rigid or static-elastic: the model
// passed in). The thrust that balances the drag along the path is reported,
//   T = C_D q S + W sin(gamma),
// taken along the x stability axis through the c.g. (no thrust moment).
// Lateral-directional (when a roll and a yaw control are named): sideslip, roll control and
// yaw control for steady straight flight banked by phi, with a thrust yawing moment N_T
// (an engine out), C_Y q S = -W cos(gamma) sin(phi), C_l = 0, C_n q S b = -N_T; the lift
// equation then carries cos(phi). The symmetric and the lateral sets are solved in turn
// until both hold (they are uncoupled to first order on a symmetric airplane).
// Option 3, user-specified trim parameters: the residuals of the same equations at the
// condition as given (untrimmed manoeuvres, wind-tunnel conditions).
// The moment reference of the model must be the c.g. (the run command builds it so).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "flexstab/analysis/rigid_aerodynamics.hpp"

namespace flexstab::analysis {

struct TrimTarget {
  double weight = 0;            ///< N
  double dynamic_pressure = 0;  ///< Pa
  double speed = 0;             ///< true airspeed, m/s (for the pull-up rate)
  double load_factor = 1.0;
  double flight_path = 0.0;     ///< gamma, rad (the result's, when thrust is given)
  /// Given thrust (N, along the path) instead of the path angle: gamma then follows from
  /// T = D + W sin(gamma), solved with the other equations (a climb or a glide).
  std::optional<double> thrust;
  double g = 9.80665;
  /// The pitch rate q c/2V given instead of the pull-up's (n - 1) g c/2V^2 (a NASTRAN
  /// TRIM fixes PITCH on its own): `speed` is then not needed.
  std::optional<double> qhat;
  /// The control that trims the pitching moment (index in PanelSet::control_names);
  /// none: only the lift equation is solved and Cm is left as a residual.
  std::optional<std::size_t> pitch_control;
  /// Lateral trim: both controls named, or neither.
  std::optional<std::size_t> roll_control, yaw_control;
  double bank = 0.0;           ///< phi, rad
  double yawing_moment = 0.0;  ///< N m, thrust yawing moment (positive nose right)
};

struct TrimResult {
  FlightCondition condition;   ///< trimmed alpha, control, q-hat (other inputs as given)
  Coefficients coefficients;
  double CL_required = 0;
  double thrust = 0;           ///< N, required along the path
  double lift_residual = 0;    ///< CL - CL_required
  double moment_residual = 0;  ///< Cm about the c.g.
  double side_residual = 0;    ///< CY - CY_required
  double roll_residual = 0;    ///< Cl
  double yaw_residual = 0;     ///< Cn - Cn_required
  bool lateral = false;        ///< the lateral set was solved
  double flight_path = 0.0;    ///< gamma, rad (solved when thrust was given)
  int iterations = 0;
};

/// Option 1. AnalysisError naming the equation that cannot be met (no pitch control and
/// the moment not balanced is not an error: it is reported as the moment residual).
TrimResult trim_symmetric(const CoefficientModel& model, const TrimTarget& target, const FlightCondition& start);

/// Option 2: user tables of nonlinear coefficients against alpha (wind tunnel, CFD) that
/// replace the rigid linear-theory C_L, C_D, C_m at zero rates and controls; control, rate
/// and elastic increments stay those of linear theory:
///   C(state) = C_table(alpha) + C_model(state) - C_rigid(alpha, 0, ...).
/// Solved iteratively (seed "Trim Solution", option 2): the table's difference from the
/// rigid linear model is linearized at the current alpha (value and slope, piecewise-linear
/// interpolation) and added to the model as coefficient increments, the model is trimmed
/// by option 1, and this repeats until alpha stops changing.
struct NonlinearTable {
  std::vector<double> alpha;                 ///< rad, increasing
  std::vector<double> CL, CD, Cm;            ///< each empty or one value per alpha
  bool empty() const { return alpha.empty(); }
};

struct TableTrim {
  TrimResult trim;
  CoefficientModel model;  ///< the model with the table's linearization at the trim
  int passes = 0;
};

/// AnalysisError when the trim leaves the table's alpha range.
TableTrim trim_with_table(const CoefficientModel& model, const CoefficientModel& rigid, const NonlinearTable& table,
                          const TrimTarget& target, const FlightCondition& start);

/// The model with the table's linearization about alpha added to its increments.
CoefficientModel with_table(const CoefficientModel& model, const CoefficientModel& rigid, const NonlinearTable& table,
                            double alpha);

/// Option 3: the residuals at `fc` as given.
TrimResult trim_residuals(const CoefficientModel& model, const TrimTarget& target, const FlightCondition& fc);

}  // namespace flexstab::analysis
