// The low-frequency rate aerodynamics (aero/rate_influence.hpp, docs/theory.md "Low-frequency
// unsteady aerodynamics"): lifting pressures per unit rate of change of a right-hand side,
// first order in frequency. Checked against
//  - 2-D supersonic first-order linear theory (../shared/reference/dynamics-and-loads.md
//    item 1, derived there and checked against the exact Bessel-kernel solution): the
//    midspan strip of a rectangular wing, outside the tip Mach cones, is exactly 2-D;
//  - slender-wing theory (same sheet, item 3) as the aspect ratio of a delta goes to 0;
//  - an identity of the kernels: a semi-infinite load from x1 minus one from x2 is the
//    finite panel [x1, x2];
//  - convergence with chordwise paneling and with the first moment's sub-panels;
//  - at M = 0, a time-marching vortex-ring lattice (tests/reference/uvlm_ramp.py).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "flexstab/aero/boundary_conditions.hpp"
#include "flexstab/aero/rate_influence.hpp"
#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/flight_input.hpp"
#include "kernels/panel_influence.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;

namespace {

constexpr double kPi = std::numbers::pi;

struct Model {
  geometry::PanelSet panels;
  std::unique_ptr<analysis::RigidAerodynamics> aero;
  aero::UnitRhs rhs;
};

std::unique_ptr<Model> model(const config::AvlGeometry& g, double mach) {
  auto m = std::make_unique<Model>();
  geometry::PanelingOptions popt;
  popt.cp_chord_fraction = config::default_cp_fraction(mach);
  m->panels = geometry::build_panels(g, popt);
  m->aero = std::make_unique<analysis::RigidAerodynamics>(m->panels, config::reference_of(g), mach, 0.0,
                                                          aero::AicOptions{}, aero::AeroCorrections{},
                                                          aero::ForceModel::linear);
  m->rhs = aero::unit_right_hand_sides(m->panels, config::reference_of(g));
  return m;
}

aero::RateInfluence rate_of(const Model& m, int subpanels = 8) {
  aero::RateInfluenceOptions o;
  o.subpanels = subpanels;
  o.comm = &m.aero->aic().communicator();  // rows shared among the ranks (the test runs at 1 and 2)
  const auto* a = m.aero.get();
  return aero::RateInfluence(m.panels, m.aero->mach(), [a](const Eigen::MatrixXd& b) { return a->solve(b); }, o);
}

// Unit right-hand sides used below (aero/boundary_conditions.hpp): the wind's z component
// (d/d alpha at alpha = 0) and Omega_y / V (pitch rate, nose up, per unit length).
constexpr int kAlpha = aero::UnitRhs::wind + 2, kPitch = aero::UnitRhs::rotation + 1;

// Section lift and moment (about x0, nose up) coefficients of one strip's pressures, per
// unit span, on its midspan chord c: c_l = sum dCp_j c_j / c, c_m = -sum dCp_j c_j (x_j - x0) / c^2.
std::pair<double, double> section(const geometry::PanelSet& ps, int strip, const Eigen::VectorXd& dcp, double x0) {
  const auto& st = ps.strips[static_cast<std::size_t>(strip)];
  double cl = 0, cm = 0;
  for (int p = st.first_panel; p < st.first_panel + st.panel_count; ++p) {
    const double c = 0.5 * (ps.ca[p] + ps.cb[p]);
    const double x = 0.5 * (ps.xa[p] + ps.xb[p]) + 0.5 * c;
    cl += dcp(p) * c;
    cm -= dcp(p) * c * (x - x0);
  }
  return {cl / st.chord, cm / (st.chord * st.chord)};
}

int strip_nearest_root(const geometry::PanelSet& ps) {
  int best = 0;
  for (std::size_t s = 0; s < ps.strips.size(); ++s)
    if (std::abs(ps.strips[s].mid_le.y()) < std::abs(ps.strips[static_cast<std::size_t>(best)].mid_le.y()))
      best = static_cast<int>(s);
  return best;
}

struct Derivs { double cla, cma, clq, cmq, clad, cmad; };

// Section derivatives at the root strip of a rectangular wing (chord 1), pivot x0: rates
// per unit q c/(2V) and alphadot c/(2V), so d(dCp)/d(hat) = (2 / c) x (per unit of d/dt L/V).
Derivs section_derivatives(const Model& m, const aero::RateInfluence& r, double x0) {
  const Eigen::MatrixXd& u = m.aero->unit_dcp();
  // Pitch about x0: the rotation column is about the reference point (x = 0 here); about x0
  // the incidence q (x - x0) / V takes -x0 times alpha's column (CoefficientModel::moved).
  const Eigen::VectorXd pitch = u.col(kPitch) - x0 * u.col(kAlpha);
  const Eigen::MatrixXd rate = r.rate_pressures(m.rhs.columns.col(kAlpha), u.col(kAlpha));
  const int s = strip_nearest_root(m.panels);
  Derivs d{};
  std::tie(d.cla, d.cma) = section(m.panels, s, u.col(kAlpha), x0);
  std::tie(d.clq, d.cmq) = section(m.panels, s, 2.0 * pitch, x0);
  std::tie(d.clad, d.cmad) = section(m.panels, s, 2.0 * rate.col(0), x0);
  return d;
}

// 2% with an absolute floor of 0.02 (the tolerance for the 2-D limit).
void expect_close(double got, double want, const char* what, double mach, double xi0) {
  EXPECT_NEAR(got, want, std::max(0.02, 0.02 * std::abs(want))) << what << " at M " << mach << ", xi0 " << xi0;
}

}  // namespace

// Source: dynamics-and-loads.md item 1, 2-D supersonic first-order theory:
//   C_L_alphadot = -4/beta^3, C_m_alphadot = (8/beta^3)(1/3 - xi0/2), C_L_q = (4/beta)(1 - 2 xi0),
//   C_m_q = -(8/(3 beta))(1 - 3 xi0 + 3 xi0^2); its table at M 1.2, sqrt2, 2, 3.
// The root strip of a rectangular wing of semispan 4 chords lies outside the tip Mach cones
// (they reach c / beta <= 1.51 chords inboard), where the 3-D solution is the 2-D one.
// Tolerance: 2% or 0.02 (40 chordwise panels; the sheet expects < 1% there). C_L_q is not
// checked here: the steady panels take q's incidence at their control points (0.95 of the
// panel chord), a first-order offset of 0.45 panel chords, 0.09 / beta-scaled at 40 panels
// (the steady method's convergence, docs/theory.md), which the rate terms do not share.
TEST(RateInfluence, SupersonicRootStripMatchesTwoDimensionalFirstOrderTheory) {
  for (const double mach : {1.2, std::sqrt(2.0), 2.0, 3.0}) {
    const auto m = model(support::rectangular_wing(8.0, 40, 4), mach);
    const auto r = rate_of(*m);
    const double beta = std::sqrt(mach * mach - 1.0), b3 = beta * beta * beta;
    for (const double xi0 : {0.0, 0.25, 0.5}) {
      const Derivs d = section_derivatives(*m, r, xi0);
      expect_close(d.cla, 4.0 / beta, "C_L_alpha", mach, xi0);
      expect_close(d.cma, -(4.0 / beta) * (0.5 - xi0), "C_m_alpha", mach, xi0);
      expect_close(d.cmq, -(8.0 / (3.0 * beta)) * (1.0 - 3.0 * xi0 + 3.0 * xi0 * xi0), "C_m_q", mach, xi0);
      expect_close(d.clad, -4.0 / b3, "C_L_alphadot", mach, xi0);
      expect_close(d.cmad, (8.0 / b3) * (1.0 / 3.0 - xi0 / 2.0), "C_m_alphadot", mach, xi0);
    }
  }
}

// Source: dynamics-and-loads.md item 1: the pure-pitch damping sum C_m_q + C_m_alphadot is
// positive (destabilizing) for beta^2 < (1 - 1.5 xi0) / (1 - 3 xi0 + 3 xi0^2), i.e. below
// M = sqrt 2 for pivots at the leading edge and at mid-chord, negative above. Exact sign.
TEST(RateInfluence, PitchDampingChangesSignAtMachRootTwo) {
  for (const double xi0 : {0.0, 0.5})
    for (const double mach : {1.3, 1.55}) {
      const auto m = model(support::rectangular_wing(8.0, 40, 4), mach);
      const Derivs d = section_derivatives(*m, rate_of(*m), xi0);
      const double sum = d.cmq + d.cmad;
      if (mach < std::sqrt(2.0)) EXPECT_GT(sum, 0.0) << "M " << mach << " xi0 " << xi0;
      else EXPECT_LT(sum, 0.0) << "M " << mach << " xi0 " << xi0;
    }
}

// Identity of the kernels (linearity): a uniform load from x1 to +infinity minus one from
// x2 to +infinity is the panel [x1, x2] with the same load. Checks the Richardson limit of
// semi_infinite_normalwash against the finite panel's own kernel, subsonic and supersonic,
// at points ahead, beside, behind and above. Tolerance 1e-6 of the largest value.
TEST(RateInfluence, SemiInfiniteLoadsDifferByTheFinitePanel) {
  const double x1 = 0.2, x2 = 1.1;
  const std::vector<double> xa = {x1, x2}, ya = {-0.4, -0.4}, za = {0.0, 0.0};
  const std::vector<double> xb = {x1 + 0.1, x2 + 0.1}, yb = {0.5, 0.5}, zb = {0.05, 0.05}, c0 = {0.0, 0.0};
  const kernels::Panels starts{2, xa.data(), ya.data(), za.data(), c0.data(), xb.data(), yb.data(), zb.data(), c0.data()};
  const std::vector<double> cf = {x2 - x1};
  const kernels::Panels finite{1, xa.data(), ya.data(), za.data(), cf.data(), xb.data(), yb.data(), zb.data(), cf.data()};
  const std::vector<double> px = {-1.0, 0.7, 2.5, 0.6, 4.0, 1.5}, py = {0.0, 0.9, 0.1, 0.05, -0.3, 2.0},
                            pz = {0.1, 0.0, -0.2, 0.3, 0.5, 0.0};
  const std::vector<double> nx(6, 0.0), ny = {0.0, 0.0, 0.0, 0.6, 0.0, 0.0}, nz = {1.0, 1.0, 1.0, 0.8, 1.0, 1.0};
  const kernels::Points pts{6, px.data(), py.data(), pz.data()};
  const kernels::Normals nrm{6, nx.data(), ny.data(), nz.data()};
  for (const double mach : {0.0, 0.6, 1.5, 2.5}) {
    const Eigen::MatrixXd w = aero::semi_infinite_normalwash(starts, pts, nrm, mach, 5.0, 0, 6);
    Eigen::VectorXd direct(6);
    kernels::normalwash_tile(finite, pts, nrm, mach, {0, 6, 0, 1}, direct.data(), 6);
    const Eigen::VectorXd diff = w.col(0) - w.col(1);
    EXPECT_LT((diff - direct).cwiseAbs().maxCoeff(), 1e-6 * direct.cwiseAbs().maxCoeff()) << "M " << mach;
  }
}

// Source: dynamics-and-loads.md item 3 (slender-wing theory, delta wing, c_ref = root chord,
// moments about the apex): C_L_alphadot = pi A / 3, C_m_alphadot = -pi A / 4, and
// C_L_alpha = pi A / 2 as the steady control. The constant-pressure panels converge slowly
// across the span of a slender delta (its leading edge is nearly streamwise; CL_alpha / A is
// 17% high at 8 strips a side for A = 1/16), so each value is extrapolated geometrically
// (Aitken) from 16, 32 and 64 strips a side, then linearly in A from A = 1/16 and 1/8 to
// A = 0; the limit must match within 5% (the tolerance). M = 0.3.
TEST(RateInfluence, SlenderDeltaTendsToSlenderWingTheory) {
  const auto aitken = [](double a, double b, double c) {
    const double d1 = b - a, d2 = c - b;
    return std::abs(d1 - d2) > 1e-14 ? c - d2 * d2 / (d2 - d1) : c;
  };
  const std::vector<double> aspects = {0.0625, 0.125};
  std::vector<double> cla, clad, cmad;
  for (const double aspect : aspects) {
    std::vector<double> l, ld, md;
    for (const int nspan : {16, 32, 64}) {
      const auto m = model(support::delta_wing(aspect, 8, nspan), 0.3);
      const Eigen::MatrixXd p0 = m->aero->unit_dcp().col(kAlpha);
      const Eigen::MatrixXd rate = rate_of(*m).rate_pressures(m->rhs.columns.col(kAlpha), p0);
      const double sref = aspect / 4.0, cr = 1.0;  // delta_wing: S = A/4, root chord 1
      double a0 = 0, cl = 0, cm = 0;
      const auto& ps = m->panels;
      for (std::size_t p = 0; p < ps.size(); ++p) {
        const Eigen::Index i = static_cast<Eigen::Index>(p);
        a0 += p0(i, 0) * ps.area[p] * ps.nz[p];
        const double d = 2.0 / cr * rate(i, 0) * ps.area[p] * ps.nz[p];
        cl += d;
        cm -= d * ps.gx[p];
      }
      l.push_back(a0 / sref / aspect);
      ld.push_back(cl / sref / aspect);
      md.push_back(cm / (sref * cr) / aspect);
    }
    cla.push_back(aitken(l[0], l[1], l[2]));
    clad.push_back(aitken(ld[0], ld[1], ld[2]));
    cmad.push_back(aitken(md[0], md[1], md[2]));
  }
  const auto at_zero = [&](const std::vector<double>& v) {
    return v[0] - aspects[0] * (v[1] - v[0]) / (aspects[1] - aspects[0]);
  };
  EXPECT_NEAR(at_zero(cla), kPi / 2.0, 0.05 * kPi / 2.0) << "C_L_alpha / A: " << cla[0] << ", " << cla[1];
  EXPECT_NEAR(at_zero(clad), kPi / 3.0, 0.05 * kPi / 3.0) << "C_L_alphadot / A: " << clad[0] << ", " << clad[1];
  EXPECT_NEAR(at_zero(cmad), -kPi / 4.0, 0.05 * kPi / 4.0) << "C_m_alphadot / A: " << cmad[0] << ", " << cmad[1];
  RecordProperty("CL_alphadot_over_A_at_0", std::to_string(at_zero(clad)));
  RecordProperty("Cm_alphadot_over_A_at_0", std::to_string(at_zero(cmad)));
}

// Convergence with paneling (the method is first order in the panel size): a subsonic
// rectangular wing's C_L_alphadot and C_m_alphadot (whole wing, A = 4, M = 0.5, quarter-chord
// moments) at 8, 16 and 32 chordwise panels: successive changes shrink by at least 1.6x and
// the last is under 2% of the value. No closed form exists for the finite wing (the 2-D
// alphadot derivative is logarithmically infinite: dynamics-and-loads.md item 2).
TEST(RateInfluence, SubsonicAlphaDotConvergesWithChordwisePaneling) {
  std::vector<double> cl, cm;
  for (const int nc : {8, 16, 32}) {
    const auto m = model(support::rectangular_wing(4.0, nc, 8), 0.5);
    const Eigen::MatrixXd rate = rate_of(*m).rate_pressures(m->rhs.columns.col(kAlpha), m->aero->unit_dcp().col(kAlpha));
    double l = 0, mo = 0;
    const auto& ps = m->panels;
    for (std::size_t p = 0; p < ps.size(); ++p) {
      const double d = 2.0 * rate(static_cast<Eigen::Index>(p), 0) * ps.area[p];
      l += d;
      mo -= d * (ps.gx[p] - 0.25);
    }
    cl.push_back(l / 4.0);
    cm.push_back(mo / 4.0);
  }
  for (const auto* v : {&cl, &cm}) {
    const double d1 = std::abs((*v)[1] - (*v)[0]), d2 = std::abs((*v)[2] - (*v)[1]);
    EXPECT_GT(d1, 1.6 * d2) << (*v)[0] << " " << (*v)[1] << " " << (*v)[2];
    EXPECT_LT(d2, 0.02 * std::abs((*v)[2])) << (*v)[0] << " " << (*v)[1] << " " << (*v)[2];
  }
  RecordProperty("CL_alphadot", std::to_string(cl[2]));
  RecordProperty("Cm_alphadot_c4", std::to_string(cm[2]));
}

// The first moment A1 (sub-panel staircase of the linear load) converges: the rate pressures
// of a subsonic wing at M = 0.8 (where the moment term weighs most, Lambda = 1.78) change by
// less than 0.5% of their norm from 8 sub-panels to 64.
TEST(RateInfluence, FirstMomentConvergesWithSubpanels) {
  const auto m = model(support::rectangular_wing(4.0, 8, 6), 0.8);
  const Eigen::MatrixXd b = m->rhs.columns.col(kAlpha), p0 = m->aero->unit_dcp().col(kAlpha);
  const Eigen::MatrixXd r8 = rate_of(*m, 8).rate_pressures(b, p0);
  const Eigen::MatrixXd r64 = rate_of(*m, 64).rate_pressures(b, p0);
  EXPECT_LT((r8 - r64).norm(), 5e-3 * r64.norm());
}

// Independent check at M = 0 (source: tests/reference/uvlm_ramp.py, a time-marching vortex-
// ring lattice written apart from flexstab, run once with the command in its header; its
// output tests/data/aero/uvlm_ramp.json is recorded, not rerun here). A = 4 rectangular
// wing, 16 strips, incidence ramp from rest; the lattice's C_L_alphadot parts extrapolated
// to t -> inf, dt -> 0 and nchord -> inf: the dGamma/dt (apparent-mass) part and the shed-
// wake deficit. Ours, 16 x 16: the (U3) part within 3% and the wake (U4) part within 6%
// (the lattice converges like dx^0.4 there, its extrapolation is the larger uncertainty);
// their sum, a difference of two numbers near 6, within 0.35.
TEST(RateInfluence, ZeroMachAlphaDotMatchesATimeMarchingVortexLattice) {
  std::ifstream in(std::string(FLEXSTAB_SOURCE_DIR) + "/tests/data/aero/uvlm_ramp.json");
  ASSERT_TRUE(in) << "tests/data/aero/uvlm_ramp.json";
  const auto ref = nlohmann::json::parse(in);
  const auto m = model(support::rectangular_wing(4.0, 16, 8), 0.0);
  const auto r = rate_of(*m);
  const Eigen::MatrixXd p0 = m->aero->unit_dcp().col(kAlpha);
  const Eigen::MatrixXd total = r.rate_pressures(m->rhs.columns.col(kAlpha), p0);
  const Eigen::MatrixXd wake = m->aero->solve(-r.wake_normalwash(r.wake_load(p0)));
  const auto lift = [&](const Eigen::MatrixXd& dcp) {  // per alpha-dot c/2V, on S = 4
    double l = 0;
    for (std::size_t p = 0; p < m->panels.size(); ++p) l += 2.0 * dcp(static_cast<Eigen::Index>(p), 0) * m->panels.area[p];
    return l / 4.0;
  };
  const double w = lift(wake), a = lift(total) - w;
  const double w_ref = ref["wake_limit"], a_ref = ref["apparent_limit"];
  EXPECT_NEAR(a, a_ref, 0.03 * std::abs(a_ref));
  EXPECT_NEAR(w, w_ref, 0.06 * std::abs(w_ref));
  EXPECT_NEAR(a + w, a_ref + w_ref, 0.35);
  RecordProperty("apparent", std::to_string(a) + " lattice " + std::to_string(a_ref));
  RecordProperty("wake", std::to_string(w) + " lattice " + std::to_string(w_ref));
}
