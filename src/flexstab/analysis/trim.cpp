#include "flexstab/analysis/trim.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "flexstab/core/error.hpp"
#include "flexstab/core/units.hpp"

namespace flexstab::analysis {

using core::kDegPerRad;

namespace {

/// Linear theory has no business beyond this angle of attack; a trim there is refused.
constexpr double kAlphaLimit = 25.0 * core::kRadPerDeg;
constexpr double kControlLimit = 45.0 * core::kRadPerDeg;

void check_target(const TrimTarget& t) {
  if (!(t.weight > 0)) throw AnalysisError(fmt::format("trim: weight {} N, expected > 0", t.weight));
  if (!(t.dynamic_pressure > 0))
    throw AnalysisError(fmt::format("trim: dynamic pressure {} Pa, expected > 0", t.dynamic_pressure));
  if (!t.qhat && !(t.speed > 0)) throw AnalysisError(fmt::format("trim: airspeed {} m/s, expected > 0", t.speed));
}

double required_cl(const CoefficientModel& m, const TrimTarget& t) {
  return t.load_factor * t.weight * std::cos(t.flight_path) * std::cos(t.bank) / (t.dynamic_pressure * m.reference().area());
}
double required_cy(const CoefficientModel& m, const TrimTarget& t) {
  return -t.weight * std::cos(t.flight_path) * std::sin(t.bank) / (t.dynamic_pressure * m.reference().area());
}
double required_cn(const CoefficientModel& m, const TrimTarget& t) {
  return -t.yawing_moment / (t.dynamic_pressure * m.reference().area() * m.reference().span());
}

double pullup_qhat(const CoefficientModel& m, const TrimTarget& t) {
  return (t.load_factor - 1.0) * t.g * m.reference().chord() / (2.0 * t.speed * t.speed);
}

TrimResult finish(const CoefficientModel& m, const TrimTarget& t, const FlightCondition& fc, int it) {
  TrimResult r;
  r.condition = fc;
  r.coefficients = m.coefficients(fc);
  r.CL_required = required_cl(m, t);
  r.lift_residual = r.coefficients.CL - r.CL_required;
  r.moment_residual = r.coefficients.Cm;
  r.side_residual = r.coefficients.CY - required_cy(m, t);
  r.roll_residual = r.coefficients.Cl;
  r.yaw_residual = r.coefficients.Cn - required_cn(m, t);
  r.thrust = r.coefficients.CD * t.dynamic_pressure * m.reference().area() + t.weight * std::sin(t.flight_path);
  r.flight_path = t.flight_path;
  r.iterations = it;
  return r;
}

}  // namespace

TrimResult trim_residuals(const CoefficientModel& m, const TrimTarget& t, const FlightCondition& fc) {
  check_target(t);
  return finish(m, t, fc, 0);
}

namespace {

/// The symmetric set (lift, pitching moment) in alpha and the pitch control, by Newton.
int symmetric_solve(const CoefficientModel& m, const TrimTarget& t, FlightCondition& fc) {
  const double clreq = required_cl(m, t);
  const bool pitch = t.pitch_control.has_value();
  const std::size_t k = pitch ? *t.pitch_control : 0;
  if (pitch && k >= m.control_count()) throw std::out_of_range("trim: pitch control index");
  const std::string control = pitch ? m.panels().control_names[k] : "";
  // Newton on (alpha[, delta]); the coefficients are smooth (cos/sin of alpha in the wind
  // vector and the quadratic drag), and converge in a few steps.
  for (int it = 1; it <= 30; ++it) {
    const StabilityResult s = m.analyse(fc);
    const double f1 = s.coefficients.CL - clreq, f2 = s.coefficients.Cm;
    const double a11 = s.derivatives.get("CL", "alpha"), a21 = s.derivatives.get("Cm", "alpha");
    double da = 0, dd = 0;
    if (pitch) {
      const double a12 = s.derivatives.get("CL", control), a22 = s.derivatives.get("Cm", control);
      const double det = a11 * a22 - a12 * a21;
      // Relative to the size of the whole Jacobian, so that a control with no effect at all
      // (both of its entries at round-off) is caught as well as proportional effects.
      const double scale = (std::abs(a11) + std::abs(a12)) * (std::abs(a21) + std::abs(a22));
      if (!(std::abs(det) > 1e-9 * scale))
        throw AnalysisError(fmt::format(
            "untrimmable: the lift and pitching-moment equations cannot be met together with alpha and '{}' "
            "(their effects are proportional: CL_alpha Cm_delta - CL_delta Cm_alpha = {:.3g})", control, det));
      da = -(a22 * f1 - a12 * f2) / det;
      dd = -(-a21 * f1 + a11 * f2) / det;
    } else {
      if (!(std::abs(a11) > 1e-12))
        throw AnalysisError("untrimmable: the lift equation cannot be met: CL_alpha = 0");
      da = -f1 / a11;
    }
    fc.alpha += da;
    if (pitch) fc.delta[k] += dd;
    if (std::abs(fc.alpha) > kAlphaLimit)
      throw AnalysisError(fmt::format(
          "untrimmable: the lift equation needs alpha beyond {:.0f} deg (CL required {:.4g}, CL_alpha {:.4g}); "
          "linear theory does not apply there", kAlphaLimit * kDegPerRad, clreq, a11));
    if (pitch && std::abs(fc.delta[k]) > kControlLimit)
      throw AnalysisError(fmt::format(
          "untrimmable: the pitching-moment equation needs '{}' beyond {:.0f} deg (Cm {:.4g}, Cm_{} {:.4g})",
          control, kControlLimit * kDegPerRad, f2, control, s.derivatives.get("Cm", control)));
    if (std::abs(da) < 1e-13 && std::abs(dd) < 1e-13) return it;
  }
  throw AnalysisError("trim: Newton iteration did not converge in 30 steps");
}

/// The lateral set (side force, rolling and yawing moments) in beta, roll and yaw control.
int lateral_solve(const CoefficientModel& m, const TrimTarget& t, FlightCondition& fc) {
  const std::size_t ka = *t.roll_control, kr = *t.yaw_control;
  const auto& names = m.panels().control_names;
  const double cyreq = required_cy(m, t), cnreq = required_cn(m, t);
  for (int it = 1; it <= 30; ++it) {
    const StabilityResult s = m.analyse(fc);
    const Eigen::Vector3d f(s.coefficients.CY - cyreq, s.coefficients.Cl, s.coefficients.Cn - cnreq);
    Eigen::Matrix3d J;
    const char* outs[3] = {"CY", "Cl", "Cn"};
    for (int r = 0; r < 3; ++r) {
      J(r, 0) = s.derivatives.get(outs[r], "beta");
      J(r, 1) = s.derivatives.get(outs[r], names[ka]);
      J(r, 2) = s.derivatives.get(outs[r], names[kr]);
    }
    Eigen::FullPivLU<Eigen::Matrix3d> lu(J);
    lu.setThreshold(1e-9);
    if (lu.rank() < 3)
      throw AnalysisError(fmt::format(
          "untrimmable: the side-force, rolling- and yawing-moment equations cannot be met together with beta, "
          "'{}' and '{}' (their effects are not independent)", names[ka], names[kr]));
    const Eigen::Vector3d dx = -lu.solve(f);
    fc.beta += dx(0), fc.delta[ka] += dx(1), fc.delta[kr] += dx(2);
    if (std::abs(fc.beta) > kAlphaLimit)
      throw AnalysisError(fmt::format("untrimmable: the side-force equation needs sideslip beyond {:.0f} deg",
                                      kAlphaLimit * kDegPerRad));
    for (std::size_t k : {ka, kr})
      if (std::abs(fc.delta[k]) > kControlLimit)
        throw AnalysisError(fmt::format("untrimmable: the {} equation needs '{}' beyond {:.0f} deg",
                                        k == ka ? "rolling-moment" : "yawing-moment", names[k], kControlLimit * kDegPerRad));
    if (dx.cwiseAbs().maxCoeff() < 1e-13) return it;
  }
  throw AnalysisError("trim: lateral Newton iteration did not converge in 30 steps");
}

}  // namespace

TrimResult trim_symmetric(const CoefficientModel& m, const TrimTarget& target, const FlightCondition& start) {
  check_target(target);
  TrimTarget t = target;
  if (t.roll_control.has_value() != t.yaw_control.has_value())
    throw AnalysisError("lateral trim needs both a roll control and a yaw control");
  for (const auto& k : {t.pitch_control, t.roll_control, t.yaw_control})
    if (k && *k >= m.control_count()) throw std::out_of_range("trim: control index");
  FlightCondition fc = start;
  if (fc.delta.empty()) fc.delta.assign(m.control_count(), 0.0);
  fc.qhat = t.qhat ? *t.qhat : pullup_qhat(m, t);
  const bool lateral = t.roll_control.has_value();
  int iterations = 0;
  // Alternate the two sets until a pass changes nothing (one extra pass on a symmetric
  // airplane, where they are uncoupled to first order).
  for (int pass = 0; pass < 50; ++pass) {
    const FlightCondition before = fc;
    const double gamma_before = t.flight_path;
    iterations += symmetric_solve(m, t, fc);
    if (t.thrust) {
      // The path angle that the given thrust holds against this drag (fixed point: the
      // drag changes little with gamma through cos(gamma) in the lift).
      const double drag = m.coefficients(fc).CD * t.dynamic_pressure * m.reference().area();
      const double s = (*t.thrust - drag) / t.weight;
      if (!(std::abs(s) < 1.0))
        throw AnalysisError(fmt::format("untrimmable: the thrust equation cannot be met: thrust {:.6g} N against drag "
                                        "{:.6g} N needs sin(gamma) = {:.4g}", *t.thrust, drag, s));
      t.flight_path = std::asin(s);
    }
    const bool gamma_done = std::abs(t.flight_path - gamma_before) < 1e-12;
    if (!lateral && gamma_done) return finish(m, t, fc, iterations);
    if (!lateral) continue;
    iterations += lateral_solve(m, t, fc);
    double change = std::abs(fc.alpha - before.alpha) + std::abs(fc.beta - before.beta);
    for (std::size_t k = 0; k < fc.delta.size(); ++k) change += std::abs(fc.delta[k] - before.delta[k]);
    if (change < 1e-12 && gamma_done) {
      TrimResult r = finish(m, t, fc, iterations);
      r.lateral = true;
      return r;
    }
  }
  throw AnalysisError("trim: the symmetric, lateral and thrust equations did not converge together in 50 passes");
}

CoefficientModel with_table(const CoefficientModel& model, const CoefficientModel& rigid, const NonlinearTable& t,
                            double alpha) {
  const std::size_t n = t.alpha.size();
  if (alpha < t.alpha.front() - 1e-12 || alpha > t.alpha.back() + 1e-12)
    throw AnalysisError(fmt::format("trim option 2: alpha {:.4f} deg is outside the nonlinear table ({:.4f} .. {:.4f} deg)",
                                    alpha * kDegPerRad, t.alpha.front() * kDegPerRad, t.alpha.back() * kDegPerRad));
  std::size_t k = 0;
  while (k + 2 < n && alpha > t.alpha[k + 1]) ++k;
  const double h = t.alpha[k + 1] - t.alpha[k], w = (alpha - t.alpha[k]) / h;
  FlightCondition at;
  at.alpha = alpha;
  const StabilityResult lin = rigid.analyse(at);
  CoefficientIncrements inc = model.increments();
  auto add = [&](const std::vector<double>& tab, const char* name, double value, double slope) {
    if (tab.empty()) return;
    const double tv = tab[k] + w * (tab[k + 1] - tab[k]), ts = (tab[k + 1] - tab[k]) / h;
    // Tangent of (table - rigid linear) at alpha: d0 + d1 alpha.
    const double d1 = ts - slope, d0 = (tv - value) - d1 * alpha;
    inc.values.emplace_back(name, d0);
    inc.values.emplace_back(std::string(name) + "_alpha", d1);
  };
  add(t.CL, "CL", lin.coefficients.CL, lin.derivatives.get("CL", "alpha"));
  add(t.CD, "CD", lin.coefficients.CD, lin.derivatives.get("CD", "alpha"));
  add(t.Cm, "Cm", lin.coefficients.Cm, lin.derivatives.get("Cm", "alpha"));
  CoefficientModel out = model;
  out.set_increments(inc);
  return out;
}

TableTrim trim_with_table(const CoefficientModel& model, const CoefficientModel& rigid, const NonlinearTable& t,
                          const TrimTarget& target, const FlightCondition& start) {
  if (t.alpha.size() < 2) throw AnalysisError("trim option 2: the nonlinear table needs at least two alphas");
  double alpha = std::clamp(start.alpha, t.alpha.front(), t.alpha.back());
  FlightCondition fc = start;
  for (int pass = 1; pass <= 50; ++pass) {
    CoefficientModel m = with_table(model, rigid, t, alpha);
    TrimResult r = trim_symmetric(m, target, fc);
    const double next = r.condition.alpha;
    if (next < t.alpha.front() || next > t.alpha.back())
      throw AnalysisError(fmt::format(
          "untrimmable with the nonlinear table: the lift equation needs alpha {:.3f} deg, outside the table "
          "({:.3f} .. {:.3f} deg)", next * kDegPerRad, t.alpha.front() * kDegPerRad, t.alpha.back() * kDegPerRad));
    fc = r.condition;
    if (std::abs(next - alpha) < 1e-12) return {std::move(r), with_table(model, rigid, t, next), pass};
    alpha = next;
  }
  throw AnalysisError("trim option 2: the iteration on the nonlinear table did not converge in 50 passes");
}

}  // namespace flexstab::analysis
