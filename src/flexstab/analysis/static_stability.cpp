#include "flexstab/analysis/static_stability.hpp"

#include <cmath>

namespace flexstab::analysis {

StaticStability static_stability(const CoefficientModel& m, const TrimTarget& t, const TrimResult& trim,
                                 double mass, double rho, const CoefficientModel* at_dq, double dq) {
  StaticStability out;
  const auto& ref = m.reference();
  const StabilityResult s = m.analyse(trim.condition);
  const auto& d = s.derivatives;
  const double cla = d.get("CL", "alpha"), cma = d.get("Cm", "alpha");
  const double clq = d.get("CL", "q"), cmq = d.get("Cm", "q");
  const double scale = std::max(1.0, d.value.cwiseAbs().maxCoeff());
  if (std::abs(cla) <= 1e-12 * scale) return out;  // no lift due to alpha: none of these exist
  const double sm = -cma / cla;
  out.static_margin = sm;
  out.neutral_point = ref.point.x() + sm * ref.cref;
  if (mass > 0 && rho > 0) {
    const double mu = 2.0 * mass / (rho * ref.area() * ref.chord());
    out.maneuver_margin = sm - cmq / (2.0 * mu);
    out.maneuver_point = ref.point.x() + *out.maneuver_margin * ref.cref;
  }
  // Per g and per unit speed need the airspeed (a NASTRAN TRIM gives q and the pitch rate
  // only): left out without it.
  if (!t.pitch_control || !(t.speed > 0)) return out;
  const std::string control = m.panels().control_names[*t.pitch_control];
  const double cld = d.get("CL", control), cmd = d.get("Cm", control);
  const double det = cla * cmd - cld * cma;
  if (!(std::abs(det) > 1e-9 * (std::abs(cla) + std::abs(cld)) * (std::abs(cma) + std::abs(cmd)))) return out;
  const double V = t.speed, cw = t.weight * std::cos(t.flight_path) / (t.dynamic_pressure * ref.area());
  // d/dn of the pull-up equations: right-hand sides (C_W - C_L_q dq^/dn, -C_m_q dq^/dn).
  const double dqhat = t.g * ref.chord() / (2.0 * V * V);
  const double r1 = cw - clq * dqhat, r2 = -cmq * dqhat;
  out.alpha_per_g = (cmd * r1 - cld * r2) / det;
  out.elevator_per_g = (cla * r2 - cma * r1) / det;
  // d/dV at 1 g: C_W n -> C_W (V/V0)^-2, so dC_W/dV = -2 C_W / V; the elastic
  // coefficients' change with q (dq/dV = 2 q / V) moves CL and Cm at fixed alpha, delta.
  double s1 = -2.0 * t.load_factor * cw / V, s2 = 0.0;
  // With speed derivatives (the whole d/d(u/U0): M dC/dM, and 2 q dC/dq for an elastic
  // airplane, static_elastic.hpp), dC_X/dV = C_X_u / V at fixed alpha and controls;
  // without them, the elastic change with q alone by the difference of the q + dq airplane.
  if (s.speed_derivatives) {
    s1 -= s.speed_derivatives->get("CL", "u") / V;
    s2 -= s.speed_derivatives->get("Cm", "u") / V;
  } else if (at_dq && dq > 0) {
    const Coefficients c0 = m.coefficients(trim.condition), c1 = at_dq->coefficients(trim.condition);
    const double dqdv = 2.0 * t.dynamic_pressure / V;
    s1 -= (c1.CL - c0.CL) / dq * dqdv;
    s2 -= (c1.Cm - c0.Cm) / dq * dqdv;
  }
  out.alpha_per_speed = (cmd * s1 - cld * s2) / det;
  out.elevator_per_speed = (cla * s2 - cma * s1) / det;
  return out;
}

}  // namespace flexstab::analysis
