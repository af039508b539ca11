#include "flexstab/analysis/flight_analysis.hpp"

#include <fmt/format.h>

#include "flexstab/core/error.hpp"

namespace flexstab::analysis {

MassProperties body_inertia(const AirplaneMass& m) {
  const Eigen::Matrix3d& J = *m.inertia;
  MassProperties b;
  b.mass = m.mass;
  b.Ixx = J(0, 0), b.Iyy = J(1, 1), b.Izz = J(2, 2);
  b.Ixz = -J(0, 2);  // integral of x z dm
  return b;
}

namespace {
double state_distance(const FlightCondition& a, const FlightCondition& b) {
  double d = std::abs(a.alpha - b.alpha) + std::abs(a.beta - b.beta) + std::abs(a.phat - b.phat) +
             std::abs(a.qhat - b.qhat) + std::abs(a.rhat - b.rhat);
  for (std::size_t i = 0; i < std::min(a.delta.size(), b.delta.size()); ++i) d += std::abs(a.delta[i] - b.delta[i]);
  return d;
}
}  // namespace

LongitudinalDerivatives longitudinal_derivatives(const StabilityResult& r) {
  const auto& d = r.derivatives;
  LongitudinalDerivatives lo;
  lo.CL = r.coefficients.CL;
  lo.CD = r.coefficients.CD;
  lo.CL_alpha = d.get("CL", "alpha");
  lo.CD_alpha = d.get("CD", "alpha");
  lo.Cm_alpha = d.get("Cm", "alpha");
  lo.Cm_q = d.get("Cm", "q");
  lo.CL_q = d.get("CL", "q");
  lo.CD_q = d.get("CD", "q");
  // Table 4 (aero/rate_influence.hpp) where the model has it: the alpha-dot derivatives
  // enter the longitudinal equations (Z_wdot, M_wdot; Etkin & Reid eq. 4.9,18).
  if (r.rate_derivatives) {
    lo.CL_alphadot = r.rate_derivatives->get("CL", "alpha_dot");
    lo.Cm_alphadot = r.rate_derivatives->get("Cm", "alpha_dot");
  }
  // Speed derivatives per u/U0 (M dC/dM; Etkin & Reid's C_X_u, eq. 4.9,18), where known.
  if (r.speed_derivatives) {
    lo.CL_u = r.speed_derivatives->get("CL", "u");
    lo.CD_u = r.speed_derivatives->get("CD", "u");
    lo.Cm_u = r.speed_derivatives->get("Cm", "u");
  }
  return lo;
}

LateralDerivatives lateral_derivatives(const StabilityResult& r) {
  const auto& d = r.derivatives;
  LateralDerivatives la;
  la.CY_beta = d.get("CY", "beta"), la.Cl_beta = d.get("Cl", "beta"), la.Cn_beta = d.get("Cn", "beta");
  la.CY_p = d.get("CY", "p"), la.Cl_p = d.get("Cl", "p"), la.Cn_p = d.get("Cn", "p");
  la.CY_r = d.get("CY", "r"), la.Cl_r = d.get("Cl", "r"), la.Cn_r = d.get("Cn", "r");
  return la;
}

ColumnResult analyse_column(const std::string& name, const ColumnInputs& in0, const FlightCondition& given,
                            const std::optional<AirData>& air, const std::optional<AirplaneMass>& mass,
                            const std::optional<TrimRequest>& request, double g) {
  if (in0.linearized) {
    // Linearize at the given state (option 3) or iterate with trim: trim the model
    // linearized at the last state until the trimmed state changes by less than 1e-10
    // rad (angles, controls; rates non-dimensional).
    // The first pass uses the model as given (linearized at `given`); the q + dq model,
    // needed only for the speed stability, is built at the final state.
    std::optional<CoefficientModel> m, mdq;
    FlightCondition at = given;
    if (at.delta.empty()) at.delta.assign(in0.model->control_count(), 0.0);
    ColumnInputs in = in0;
    in.linearized = nullptr;
    in.linearized_at_dq = nullptr;
    if (request) {
      in.model_at_dq = nullptr;
      for (int passes = 1;; ++passes) {
        const TrimResult t = analyse_column(name, in, given, air, mass, request, g).trim.value();
        const double moved = state_distance(t.condition, at);
        at = t.condition;
        if (moved < 1e-10) {
          ColumnInputs fin = in0;
          fin.linearized = nullptr;
          fin.linearized_at_dq = nullptr;
          fin.model = in.model;
          if (in0.linearized_at_dq) fin.model_at_dq = &mdq.emplace(in0.linearized_at_dq(at));
          ColumnResult r = analyse_column(name, fin, given, air, mass, request, g);
          r.linearizations = passes;
          r.notes.push_back(fmt::format("elastic airplane linearized at its trimmed state: {} passes", passes));
          return r;
        }
        if (passes >= 12)
          throw AnalysisError(fmt::format("{}: trim of the elastic airplane linearized at its trimmed state did "
                                          "not settle in 12 passes (last change {:.3g})", name, moved));
        m.emplace(in0.linearized(at));
        in.model = &*m;
      }
    }
    ColumnResult r = analyse_column(name, in, given, air, mass, request, g);
    r.linearizations = 1;
    return r;
  }
  const ColumnInputs& in = in0;
  const CoefficientModel* model = in.model;
  const CoefficientModel* model_dq = in.model_at_dq;
  std::optional<CoefficientModel> tabled, tabled_dq;
  ColumnResult r;
  r.name = name;
  FlightCondition fc = given;
  if (fc.delta.empty()) fc.delta.assign(model->control_count(), 0.0);
  const bool can_trim = air && (air->speed || (request && request->qhat)) && mass && mass->mass > 0;
  TrimTarget target;
  if (can_trim) {
    target.weight = mass->mass * g;
    target.dynamic_pressure = air->dynamic_pressure;
    target.speed = air->speed.value_or(0.0);
    target.g = g;
    if (request) {
      target.load_factor = request->load_factor;
      target.flight_path = request->flight_path;
      target.thrust = request->thrust;
      target.pitch_control = request->pitch_control;
      target.roll_control = request->roll_control;
      target.yaw_control = request->yaw_control;
      target.bank = request->bank;
      target.yawing_moment = request->yawing_moment;
      target.qhat = request->qhat;
    }
  }
  if (request && !can_trim)
    throw AnalysisError("trim needs the weight (a mass model) and the airspeed (an altitude with the Mach number)");
  const bool table = in.table && !in.table->empty();
  if (request && table) {
    TableTrim t = trim_with_table(*model, *in.rigid, *in.table, target, fc);
    r.trim = t.trim;
    r.table_passes = t.passes;
    fc = r.trim->condition;
    tabled.emplace(std::move(t.model));
    model = &*tabled;
    if (model_dq) {
      tabled_dq.emplace(with_table(*model_dq, *in.rigid, *in.table, fc.alpha));
      model_dq = &*tabled_dq;
    }
    r.trimmed = true;
    r.notes.push_back(fmt::format("trim option 2: nonlinear table in {} passes", t.passes));
  } else if (request) {
    r.trim = trim_symmetric(*model, target, fc);
    r.trimmed = true;
    fc = r.trim->condition;
  } else if (table) {
    tabled.emplace(with_table(*model, *in.rigid, *in.table, fc.alpha));
    model = &*tabled;
  }
  const CoefficientModel& m = *model;
  if (!request && can_trim) r.trim = trim_residuals(m, target, fc);
  if (r.trim) target.flight_path = r.trim->flight_path, target.thrust.reset();
  r.stability = m.analyse(fc);
  r.dcp = m.pressures(fc);
  // The model moved to the point (moments and rates about it, CoefficientModel::moved:
  // exact, the same unit solutions recombined) at the same state.
  if (in.moment_point && (*in.moment_point - m.reference().point).norm() > 0.0)
    r.about_moment_point = m.moved(*in.moment_point).analyse(fc);
  if (r.trim) {
    r.statics = static_stability(m, target, *r.trim, mass->mass, air->density.value_or(0.0), model_dq, in.dq);
  } else if (r.stability.x_np) {
    const double cla = r.stability.derivatives.get("CL", "alpha");
    r.statics.static_margin = -r.stability.derivatives.get("Cm", "alpha") / cla;
    r.statics.neutral_point = *r.stability.x_np;
  }
  if (can_trim && mass->inertia && air->density && air->speed) {
    const auto& ref = m.reference();
    DynamicStabilityInput dyn;
    dyn.geometry = {ref.area(), ref.chord(), ref.span()};
    dyn.mass = to_stability_axes(body_inertia(*mass), fc.alpha);
    dyn.flight = {*air->speed, *air->density, target.flight_path, g};
    dyn.longitudinal = longitudinal_derivatives(r.stability);
    dyn.lateral = lateral_derivatives(r.stability);
    r.dynamics = dynamic_stability(dyn);
    if (r.stability.rate_derivatives)
      for (const auto& w : reduced_frequency_warnings(*r.dynamics, ref.chord(), *air->speed))
        r.notes.push_back("warning: " + w);
    if (r.stability.rate_derivatives)
      r.notes.push_back(std::string("dynamics with the alpha-dot derivatives of the low-frequency aerodynamics "
                                    "(Table 4); beta-dot and the acceleration derivatives are printed but not in the "
                                    "equations (Etkin & Reid's model); ") +
                        (r.stability.speed_derivatives
                             ? "speed derivatives C_L_u, C_D_u, C_m_u = M dC/dM (compressibility) + 2 q dC/dq (the "
                               "elastic airplane's change with dynamic pressure; 0 for the rigid airplane)"
                             : "speed derivatives (C_L_u, C_D_u, C_m_u) absent and taken as 0"));
    else
      r.notes.push_back("dynamics quasi-static: this model was built without the rate aerodynamics (no Table 4); "
                        "speed derivatives (C_L_u, C_D_u, C_m_u) are not computed yet and are taken as 0");
  }
  return r;
}

}  // namespace flexstab::analysis
