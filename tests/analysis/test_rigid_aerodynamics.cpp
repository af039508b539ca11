// The rigid airplane's Table 4 (CoefficientModel::rate_derivatives over the rate pressures
// of aero/rate_influence.hpp): what the rate derivatives must do as a table of a model.
//  - A moved moment reference (CoefficientModel::moved recombines the rate pressures as it
//    does the steady ones) gives the table of a model built about that point.
//  - Wing + tail: the tail's alpha-dot lift is the classical downwash lag,
//    C_L_alphadot(tail) = 2 a_t eta (S_t / S)(l_t / c)(d eps / d alpha)
//    (../shared/reference/dynamics-and-loads.md item 5; Etkin & Reid sec. 5.5), as a trend
//    within 20%, with its sign and its growth with the tail arm exact.
#include <gtest/gtest.h>

#include "flexstab/aero/boundary_conditions.hpp"
#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/flight_input.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

namespace {

struct Built {
  geometry::PanelSet panels;
  std::unique_ptr<analysis::RigidAerodynamics> aero;
};

std::unique_ptr<Built> build(const config::AvlGeometry& g, double mach) {
  auto b = std::make_unique<Built>();
  geometry::PanelingOptions popt;
  popt.cp_chord_fraction = config::default_cp_fraction(mach);
  b->panels = geometry::build_panels(g, popt);
  b->aero = std::make_unique<analysis::RigidAerodynamics>(b->panels, config::reference_of(g), mach);
  return b;
}

config::AvlSurface surface(const std::string& name, double x, double z, double chord, double semispan, int nchord,
                           int nspan) {
  config::AvlSurface s;
  s.name = name;
  s.nchord = nchord;
  s.yduplicate = true;
  s.sections = {support::section(x, 0, z, chord, nspan), support::section(x, semispan, z, chord)};
  return s;
}

// Wing: chord 1, span 8 (A = 8). Tail: chord 0.5, span 3, 0.25 above, leading edge at x_t.
config::AvlGeometry wing_tail(double x_tail, bool wing, bool tail) {
  auto g = support::header(8.0, 1.0, 8.0, 0.25);
  if (wing) g.surfaces.push_back(surface("wing", 0.0, 0.0, 1.0, 4.0, 8, 16));
  if (tail) g.surfaces.push_back(surface("tail", x_tail, 0.25, 0.5, 1.5, 6, 8));
  return g;
}

// The tail's share of a pressure column: its lift coefficient on the wing's area S = 8.
double tail_lift(const geometry::PanelSet& ps, const Eigen::VectorXd& dcp) {
  double cl = 0;
  for (std::size_t p = 0; p < ps.size(); ++p)
    if (ps.surfaces[static_cast<std::size_t>(ps.strips[static_cast<std::size_t>(ps.strip[p])].surface)].name == "tail")
      cl += dcp(static_cast<Eigen::Index>(p)) * ps.area[p] * ps.nz[p];
  return cl / 8.0;
}

constexpr int kAlpha = aero::UnitRhs::wind + 2;

}  // namespace

// Identity: the rate pressures are linear in (right-hand side, steady solution), and moving
// the reference recombines both in the same way, so the moved model's Table 4 is the table
// of a model built about the new point. Tolerance 1e-10 of the table's largest entry.
TEST(RigidAerodynamics, RateDerivativesOfAMovedReferenceEqualThoseOfAModelBuiltThere) {
  auto g = wing_tail(4.0, true, true);
  const auto here = build(g, 0.4);
  g.xyzref = {1.3, 0.0, 0.2};
  const auto there = build(g, 0.4);
  analysis::FlightCondition fc;
  fc.alpha = 0.05, fc.beta = 0.02, fc.qhat = 0.01;
  const auto moved = here->aero->moved(Eigen::Vector3d(1.3, 0.0, 0.2)).analyse(fc).rate_derivatives;
  const auto direct = there->aero->analyse(fc).rate_derivatives;
  ASSERT_TRUE(moved && direct);
  const double scale = direct->value.cwiseAbs().maxCoeff();
  EXPECT_LT((moved->value - direct->value).cwiseAbs().maxCoeff(), 1e-10 * scale);
  // And the alpha-dot moment transfers with the force: M' = M + (P - P') x F in geometry
  // axes, P - P' = (0.25 - 1.3, 0, -0.2), F_x = -CL sin a + CD cos a, F_z = CL cos a + CD sin a.
  const auto at = here->aero->analyse(fc).rate_derivatives;
  const double cl = at->get("CL", "alpha_dot"), cd = at->get("CD", "alpha_dot");
  const double ca = std::cos(fc.alpha), sa = std::sin(fc.alpha);
  const double fx = -cl * sa + cd * ca, fz = cl * ca + cd * sa;
  EXPECT_NEAR(direct->get("Cm", "alpha_dot"), at->get("Cm", "alpha_dot") + 1.05 * fz - 0.2 * fx, 1e-10 * scale);
}

// Source: dynamics-and-loads.md item 5 (downwash lag; Etkin & Reid, Dynamics of Flight,
// 3rd ed., sec. 5.5): the downwash at the tail is that of the wing l_t / V earlier, so the
// tail's lift due to alpha-dot is C_L_alphadot(tail) = 2 a_t eta (S_t/S)(l_t/c)(d eps/d alpha)
// per alpha-dot c/2V, with eta = 1 (no wake loss in potential flow), a_t the isolated tail's
// lift slope on S_t, d eps/d alpha = 1 - (the tail's lift slope behind the wing)/a_t, and l_t
// from the wing's to the tail's quarter chord. The estimate is a trend: within 20% (the
// issue's tolerance); its sign and its growth with l_t are exact. M = 0.2.
TEST(RigidAerodynamics, TailAlphaDotLiftFollowsTheDownwashLagEstimate) {
  const double mach = 0.2;
  std::vector<double> ours;
  for (const double x_tail : {3.0, 5.0}) {
    const auto both = build(wing_tail(x_tail, true, true), mach);
    const auto alone = build(wing_tail(x_tail, false, true), mach);
    const auto& u = both->aero->unit_solutions();
    const auto& v = alone->aero->unit_solutions();
    const double at = tail_lift(alone->panels, v.dcp.col(kAlpha)) * 8.0 / 1.5;  // on S_t = 1.5
    const double at_behind = tail_lift(both->panels, u.dcp.col(kAlpha)) * 8.0 / 1.5;
    const double deps = 1.0 - at_behind / at;
    const double lt = (x_tail + 0.125) - 0.25;
    const double classical = 2.0 * at * (1.5 / 8.0) * (lt / 1.0) * deps;
    // The tail's alpha-dot lift due to the wing: in the combination minus alone (its own
    // apparent mass and wake); per alpha-dot c/2V, d(dCp)/d(hat) = 2 / c x rate column.
    const double lag = 2.0 * (tail_lift(both->panels, u.rate.col(kAlpha)) - tail_lift(alone->panels, v.rate.col(kAlpha)));
    EXPECT_GT(deps, 0.1) << "x_tail " << x_tail;
    EXPECT_GT(lag, 0.0) << "x_tail " << x_tail;
    EXPECT_NEAR(lag, classical, 0.2 * classical) << "x_tail " << x_tail << " d eps/d alpha " << deps << " a_t " << at;
    ours.push_back(lag);
    RecordProperty("lag_x" + std::to_string(int(x_tail)), std::to_string(lag) + " classical " + std::to_string(classical));
  }
  EXPECT_GT(ours[1], ours[0]);
}

// The speed derivatives (StabilityResult::speed_derivatives, M dC/dM through the exact
// tangent of the unit solutions, aero/mach_derivative.hpp) against central differences of
// full solutions at M +- 1e-4 (new panels' AIC factored at each Mach number): within 1e-6 of
// the largest subsonic, 1e-4 supersonic, where Mach-cone membership makes the coefficients
// only piecewise smooth in M (the tolerances). Both force models, at lift, sideslip
// and roll rate (every coefficient non-zero).
TEST(RigidAerodynamics, SpeedDerivativesMatchCentralDifferencesOfFullSolutions) {
  analysis::FlightCondition fc;
  fc.alpha = 0.08, fc.beta = 0.03, fc.phat = 0.02, fc.qhat = 0.01;
  for (const double mach : {0.6, 2.0})
    for (const auto forces : {aero::ForceModel::vortex, aero::ForceModel::linear}) {
      const auto g = wing_tail(4.0, true, true);
      geometry::PanelingOptions popt;
      popt.cp_chord_fraction = config::default_cp_fraction(mach);
      const auto ps = geometry::build_panels(g, popt);
      const auto ref = config::reference_of(g);
      const auto at = [&](double m) {
        return analysis::RigidAerodynamics(ps, ref, m, 0.0, {}, {}, forces).coefficients(fc);
      };
      const auto ours = analysis::RigidAerodynamics(ps, ref, mach, 0.0, {}, {}, forces).analyse(fc).speed_derivatives;
      ASSERT_TRUE(ours);
      const double dm = 1e-4;
      const auto p = at(mach + dm), m = at(mach - dm);
      const double f = mach / (2.0 * dm);
      const double fd[6] = {f * (p.CL - m.CL), f * (p.CD - m.CD), f * (p.CY - m.CY),
                            f * (p.Cl - m.Cl), f * (p.Cm - m.Cm), f * (p.Cn - m.Cn)};
      double scale = 0;
      for (double v : fd) scale = std::max(scale, std::abs(v));
      const double tol = (mach < 1.0 ? 1e-6 : 1e-4) * scale;
      for (int o = 0; o < 6; ++o)
        EXPECT_NEAR(ours->value(o, 0), fd[o], tol)
            << analysis::DerivativeTable::outputs[o] << "_u at M " << mach << ", forces " << aero::to_string(forces);
      EXPECT_GT(scale, 1e-3) << "the speed derivatives are not all ~0 at M " << mach;
    }
}
