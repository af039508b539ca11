// SD&SS for one flight condition and one airplane model (a column of the seed's Tables 5
// and 6: rigid, static-elastic free-free or static-elastic fixed-free): trim (option 1 when
// asked, else the residuals of option 3), the derivatives at the trimmed state, the static
// stability parameters and, with mass and inertias, the controls-fixed dynamic stability.
// Where the model has rate aerodynamics (the rigid column, aero/rate_influence.hpp) the
// alpha-dot derivatives of Table 4 enter the dynamics; elsewhere they are quasi-static and
// the result says so.
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flexstab/analysis/dynamic_stability.hpp"
#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/analysis/static_stability.hpp"
#include "flexstab/analysis/trim.hpp"

namespace flexstab::analysis {

/// The air the airplane flies in, SI. q always; density and speed when known (from an
/// altitude), which trim and dynamics need.
struct AirData {
  double dynamic_pressure = 0;
  std::optional<double> density, speed;
};

/// Mass model: mass (kg) and the inertia tensor about the c.g. in geometry axes (x aft,
/// y right, z up; J_xz = -integral of x z dm), or no inertia.
struct AirplaneMass {
  double mass = 0;
  std::optional<Eigen::Matrix3d> inertia;
};

struct TrimRequest {
  double load_factor = 1.0;
  double flight_path = 0.0;  ///< rad
  std::optional<double> thrust;  ///< N: given thrust, gamma solved (instead of flight_path)
  std::optional<std::size_t> pitch_control;
  std::optional<std::size_t> roll_control, yaw_control;
  double bank = 0.0;           ///< rad
  double yawing_moment = 0.0;  ///< N m
  std::optional<double> qhat;  ///< pitch rate q c/2V given (TrimTarget::qhat)
};

struct ColumnResult {
  std::string name;                   ///< "rigid", "static-elastic free-free", ...
  StabilityResult stability;          ///< at the trimmed (or given) condition
  std::optional<TrimResult> trim;     ///< option 1 result, or option 3 residuals
  bool trimmed = false;               ///< option 1 (or 2) was solved
  int table_passes = 0;               ///< option 2: iterations on the nonlinear table (0: not used)
  StaticStability statics;
  std::optional<DynamicStabilityResult> dynamics;
  Eigen::VectorXd dcp;                ///< lifting pressures at the condition
  std::vector<std::string> notes;
  int linearizations = 0;             ///< re-linearizations of an elastic model (0: none needed)
  /// The same state with moments and rates about the case's moment reference point
  /// (ColumnInputs::moment_point), when it is not the c.g.: what the reports print.
  /// `stability` (about the c.g.) is what the trim, static margins and dynamics use.
  std::optional<StabilityResult> about_moment_point;
  const StabilityResult& reported() const { return about_moment_point ? *about_moment_point : stability; }
};

struct ColumnInputs {
  const CoefficientModel* model = nullptr;
  /// The same airplane at q + dq (elastic columns), for the speed stability; may be null.
  const CoefficientModel* model_at_dq = nullptr;
  double dq = 0;
  /// Trim option 2: a nonlinear table replacing the rigid alpha dependence, and the rigid
  /// airplane it is measured against (both null: option 1).
  const NonlinearTable* table = nullptr;
  const CoefficientModel* rigid = nullptr;
  /// An elastic airplane with vortex forces is linear only about a state: the model
  /// linearized at a given state (and the same at q + dq). When set, `model` is the start
  /// and trim re-linearizes at each trimmed state until the state stops moving; the tables
  /// are then those of the model linearized at the final state.
  std::function<CoefficientModel(const FlightCondition&)> linearized, linearized_at_dq;
  /// Report moments about this point (geometry units) too: ColumnResult::about_moment_point.
  std::optional<Eigen::Vector3d> moment_point;
};

/// What an SD&SS report says about the elastic solution of the condition (absent: rigid only).
struct ElasticSummary {
  double dynamic_pressure = 0;                ///< Pa
  double divergence_free_free = 0;            ///< q_D, Pa (infinity: none)
  double divergence_fixed_free = 0;
  int clamp_node = -1;
  std::vector<std::string> carried_by;        ///< "surface: what carries it", each surface
  double max_deflection = 0;                  ///< m, largest nodal translation (free-free)
  double max_twist = 0;                       ///< rad, largest nodal rotation (free-free)
};

/// The condition an SD&SS report is about: its name, Mach number, air data, mass and
/// moment reference, the control names of its columns.
struct ConditionHeader {
  std::string name, title, geometry_file;
  double mach = 0;
  std::optional<double> altitude, density, speed;  ///< SI
  double dynamic_pressure = 0;                     ///< Pa (0: not given)
  std::optional<double> mass;                      ///< kg
  /// Geometry units: the point the reported moments and derivatives are about, and the
  /// c.g. the trim, the static margins and the dynamics are about (the same unless the
  /// case gives a moment_reference).
  std::array<double, 3> moment_reference{0, 0, 0};
  std::array<double, 3> cg_reference{0, 0, 0};
  std::vector<std::string> controls;
};

/// The geometry-axes inertia (x aft, z up) to FLEXSTAB's body axes (x forward, z down):
/// a half turn about y leaves the moments and the x-z product unchanged. Needs the inertia.
MassProperties body_inertia(const AirplaneMass& m);

/// The derivatives the dynamics take from a stability result: Etkin & Reid's model, with
/// Table 4's alpha-dot pair and the speed derivatives where the result has them.
LongitudinalDerivatives longitudinal_derivatives(const StabilityResult& r);
LateralDerivatives lateral_derivatives(const StabilityResult& r);

ColumnResult analyse_column(const std::string& name, const ColumnInputs& in, const FlightCondition& given,
                            const std::optional<AirData>& air, const std::optional<AirplaneMass>& mass,
                            const std::optional<TrimRequest>& trim, double g = 9.80665);

}  // namespace flexstab::analysis
