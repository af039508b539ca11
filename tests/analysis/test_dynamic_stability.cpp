// Controls-fixed dynamic stability: mode-characteristic formulas on hand-chosen roots, and
// the roots and mode names of a published transport data set.
//
// Data set: Boeing 747 at 40,000 ft, M 0.8 (Heffley & Jewell, NASA CR-2144, 1972), as
// tabulated by Etkin & Reid, Dynamics of Flight: Stability and Control, 3rd ed. (1996),
// Table 6.1 (longitudinal, body-force coefficients C_X, C_Z, C_m) and Table 6.5 (lateral).
// The book prints the longitudinal roots in sec. 6.2: short period -0.3719 +/- 0.8875i,
// phugoid -0.003289 +/- 0.06723i (and the plant matrix whose rows the independent script
// reproduces to 3-4 digits).
//
// Independent solution: tests/reference/aircraft_modes.py builds both matrices from the
// book's C_X/C_Z coefficients and printed closed forms (not from this code); ctest runs it
// first (fixture reference_aircraft_modes) and the tests below read its JSON. With numpy
// 1.24 it gives:
//   short period  -0.371662 +/- 0.886879i  omega_n 0.961606  zeta 0.386501
//   phugoid       -0.003289 +/- 0.067208i  omega_n 0.067289  zeta 0.048882
//   Dutch roll    -0.033052 +/- 0.946785i  omega_n 0.947362  zeta 0.034889,
//                 |phi/beta| 3.06008, phase 28.076 deg
//   roll          -0.563078;  spiral -0.007277
// The lateral roots of the book (sec. 6.8) were not available to check in this session;
// the lateral test compares against the script only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "flexstab/analysis/dynamic_stability.hpp"
#include "flexstab/core/error.hpp"

using namespace flexstab;
using namespace flexstab::analysis;

namespace {

/// The independent script's roots (tests/reference/aircraft_modes.py, via ctest).
nlohmann::json script_modes() {
  const char* dir = std::getenv("FLEXSTAB_REFERENCE_DIR");
  if (!dir) return nullptr;
  std::ifstream in(std::string(dir) + "/aircraft_modes.json");
  return in ? nlohmann::json::parse(in) : nlohmann::json(nullptr);
}

/// The Etkin & Reid 747 set, converted from C_X, C_Z to the C_L, C_D form this code takes:
/// C_L = -C_Z, C_Lalpha = -C_Zalpha - C_D, C_Dalpha = C_L - C_Xalpha, C_L_u = -C_Zu,
/// C_D_u = -C_Xu - 2 C_D (constant thrust), C_Lq = -C_Zq, C_Lalphadot = -C_Zalphadot.
/// C_D = 0.043 (the book's C_D0) only books the split: the matrix depends on C_D_u + 2 C_D
/// and C_Lalpha + C_D.
DynamicStabilityInput b747() {
  DynamicStabilityInput in;
  in.geometry = {511.0, 8.324, 59.64};
  in.mass.mass = 2.83176e6 / 9.81;
  in.mass.Ixx = 0.247e8;
  in.mass.Iyy = 0.449e8;
  in.mass.Izz = 0.673e8;
  in.mass.Ixz = -0.212e7;
  in.flight = {235.9, 0.3045, 0.0, 9.81};
  LongitudinalDerivatives lon;
  lon.CL = 0.654;
  lon.CD = 0.043;
  lon.CL_alpha = 4.920 - 0.043;
  lon.CD_alpha = 0.654 - 0.2193;
  lon.Cm_alpha = -1.023;
  lon.CL_q = 5.921;
  lon.CD_q = 0.0;
  lon.Cm_q = -23.92;
  lon.CL_u = 0.1060;
  lon.CD_u = 0.1080 - 2 * 0.043;
  lon.Cm_u = 0.1043;
  lon.CL_alphadot = -5.896;
  lon.Cm_alphadot = -6.314;
  in.longitudinal = lon;
  LateralDerivatives lat;
  lat.CY_beta = -0.8771;
  lat.Cl_beta = -0.2797;
  lat.Cn_beta = 0.1946;
  lat.CY_p = 0.0;
  lat.Cl_p = -0.3295;
  lat.Cn_p = -0.04073;
  lat.CY_r = 0.0;
  lat.Cl_r = 0.3040;
  lat.Cn_r = -0.2737;
  in.lateral = lat;
  return in;
}

const ModeCharacteristics& mode(const AxisDynamics& ax, const std::string& name) {
  for (const auto& m : ax.modes)
    if (m.name == name) return m;
  throw std::runtime_error("no mode named " + name);
}

double coupling(const ModeCharacteristics& m, const std::string& state, bool phase = false) {
  for (const auto& c : m.coupling)
    if (c.state == state) return phase ? c.phase_deg : c.amplitude;
  throw std::runtime_error("no state " + state);
}

}  // namespace

TEST(ModeCharacteristics, OscillatoryRootByHand) {
  // lambda = -0.5 +/- 2i: omega_n = sqrt(0.25 + 4) = 2.0615528, zeta = 0.5 / omega_n =
  // 0.2425356, P = 2 pi / 2 = pi, T_1/2 = ln 2 / 0.5 = 1.3862944, C_1/2 = T_1/2 / P =
  // 0.4412712, T_1/10 = ln 10 / 0.5 = 4.6051702, log decrement = 2 pi 0.5 / 2 = pi / 2,
  // ratio of successive maxima e^(pi/2) = 4.8104774.
  const auto m = characterise_root({-0.5, -2.0});
  ASSERT_TRUE(m.oscillatory);
  EXPECT_FALSE(m.growing);
  EXPECT_DOUBLE_EQ(m.root.imag(), 2.0);  // the positive member is kept
  EXPECT_NEAR(*m.omega_n, 2.0615528, 1e-7);
  EXPECT_NEAR(*m.zeta, 0.2425356, 1e-7);
  EXPECT_NEAR(*m.period, std::numbers::pi, 1e-12);
  EXPECT_NEAR(*m.frequency_hz, 1.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(*m.time_half_or_double, 1.3862944, 1e-7);
  EXPECT_NEAR(*m.cycles_half_or_double, 0.4412712, 1e-7);
  EXPECT_NEAR(*m.time_tenth_or_tenfold, 4.6051702, 1e-7);
  EXPECT_NEAR(*m.log_decrement, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(*m.successive_maxima_ratio, 4.8104774, 1e-7);
  EXPECT_FALSE(m.time_constant.has_value());
}

TEST(ModeCharacteristics, RealRootsIncludingAnUnstableSpiral) {
  // Subsidence lambda = -2: time constant 0.5 s, T_1/2 = ln 2 / 2 = 0.3465736 s.
  const auto roll = characterise_root({-2.0, 0.0});
  EXPECT_FALSE(roll.oscillatory);
  EXPECT_FALSE(roll.growing);
  EXPECT_NEAR(*roll.time_constant, 0.5, 1e-15);
  EXPECT_NEAR(*roll.time_half_or_double, 0.3465736, 1e-7);
  EXPECT_FALSE(roll.omega_n.has_value());
  EXPECT_FALSE(roll.period.has_value());
  // Divergent spiral lambda = +0.01: time constant 100 s, T_2 = ln 2 / 0.01 = 69.314718 s,
  // tenfold after ln 10 / 0.01 = 230.25851 s.
  const auto spiral = characterise_root({0.01, 0.0});
  EXPECT_TRUE(spiral.growing);
  EXPECT_NEAR(*spiral.time_constant, 100.0, 1e-12);
  EXPECT_NEAR(*spiral.time_half_or_double, 69.314718, 1e-6);
  EXPECT_NEAR(*spiral.time_tenth_or_tenfold, 230.25851, 1e-5);
  // A growing oscillation: T_2 and C_2.
  const auto dr = characterise_root({0.1, 1.0});
  EXPECT_TRUE(dr.growing);
  EXPECT_NEAR(*dr.zeta, -0.1 / std::sqrt(1.01), 1e-12);
  EXPECT_NEAR(*dr.cycles_half_or_double, (std::log(2.0) / 0.1) / (2 * std::numbers::pi), 1e-12);
  // Neutral roots have no time to half or double, and nothing non-finite is produced.
  const auto zero = characterise_root({0.0, 0.0});
  EXPECT_TRUE(zero.neutral);
  EXPECT_FALSE(zero.time_half_or_double.has_value());
  EXPECT_FALSE(zero.time_constant.has_value());
  EXPECT_THROW(characterise_root({std::nan(""), 0.0}), AnalysisError);
}

TEST(DynamicStability, Boeing747LongitudinalRootsMatchTheBook) {
  const auto r = dynamic_stability(b747());
  ASSERT_TRUE(r.longitudinal);
  const auto& sp = mode(*r.longitudinal, "short period");
  const auto& ph = mode(*r.longitudinal, "phugoid");
  // Etkin & Reid sec. 6.2 (book rounding: 1% on omega_n and zeta).
  const std::complex<double> sp_book(-0.3719, 0.8875), ph_book(-0.003289, 0.06723);
  EXPECT_NEAR(*sp.omega_n / std::abs(sp_book), 1.0, 0.01);
  EXPECT_NEAR(*sp.zeta / (-sp_book.real() / std::abs(sp_book)), 1.0, 0.01);
  EXPECT_NEAR(*ph.omega_n / std::abs(ph_book), 1.0, 0.01);
  EXPECT_NEAR(*ph.zeta / (-ph_book.real() / std::abs(ph_book)), 1.0, 0.01);
  // The independent script (same model, other algebra): to 1e-3 (C_L = 0.654 here against
  // the script's C_W0 = W / (q S) = 0.65407).
  const auto ref = script_modes();
  ASSERT_FALSE(ref.is_null()) << "tests/reference/aircraft_modes.py's JSON (run through ctest)";
  const auto& rsp = ref["longitudinal"]["short_period"];
  const auto& rph = ref["longitudinal"]["phugoid"];
  EXPECT_NEAR(sp.root.real(), rsp["re"].get<double>(), 1e-3 * 0.371662);
  EXPECT_NEAR(sp.root.imag(), rsp["im"].get<double>(), 1e-3 * 0.886879);
  EXPECT_NEAR(ph.root.real(), rph["re"].get<double>(), 1e-3 * 0.003289 + 2e-6);
  EXPECT_NEAR(ph.root.imag(), rph["im"].get<double>(), 1e-3 * 0.067208);
  // The plant matrix against the book's printed rows (ft units there; u, w and lengths
  // convert by 0.3048 in the M row): -0.006868, 0.01395; -0.09055, -0.3151;
  // M_u 0.0001187/ft, M_w -0.001026/ft, M_q -0.4285.
  const auto& A = r.longitudinal->A;
  EXPECT_NEAR(A(0, 0), -0.006868, 5e-6);
  EXPECT_NEAR(A(0, 1), 0.01395, 2e-5);
  EXPECT_NEAR(A(1, 0), -0.09055, 5e-5);
  EXPECT_NEAR(A(1, 1), -0.3151, 3e-4);
  EXPECT_NEAR(A(2, 0) * 0.3048, 0.0001187, 2e-7);
  EXPECT_NEAR(A(2, 1) * 0.3048, -0.001026, 2e-6);
  EXPECT_NEAR(A(2, 2), -0.4285, 5e-4);
  // Short period first, then phugoid; nothing defaulted here.
  EXPECT_EQ(r.longitudinal->modes.size(), 2u);
  EXPECT_EQ(r.longitudinal->modes[0].name, "short period");
  EXPECT_EQ(r.longitudinal->modes[1].name, "phugoid");
  for (const auto& n : r.notes) EXPECT_EQ(n.find("absent"), std::string::npos) << n;
  // Phugoid: nearly constant angle of attack, speed and pitch exchanged (|alpha| << |u/U0|).
  EXPECT_EQ(ph.reference_state, "theta");
  EXPECT_LT(coupling(ph, "alpha"), 0.1 * coupling(ph, "u/U0"));
  EXPECT_NEAR(coupling(ph, "q [rad/s]"), *ph.omega_n, 1e-9);  // q = theta' = lambda theta
  // Short period: nearly constant speed.
  EXPECT_LT(coupling(sp, "u/U0"), 0.1 * coupling(sp, "alpha"));
}

TEST(DynamicStability, Boeing747LateralRootsAndNames) {
  const auto r = dynamic_stability(b747());
  ASSERT_TRUE(r.lateral);
  const auto& ax = *r.lateral;
  ASSERT_EQ(ax.modes.size(), 3u);
  EXPECT_EQ(ax.modes[0].name, "Dutch roll");
  EXPECT_EQ(ax.modes[1].name, "roll");
  EXPECT_EQ(ax.modes[2].name, "spiral");
  const auto& dr = ax.modes[0];
  const auto ref = script_modes();
  ASSERT_FALSE(ref.is_null()) << "tests/reference/aircraft_modes.py's JSON (run through ctest)";
  const auto& rdr = ref["lateral"]["dutch_roll"];
  EXPECT_NEAR(dr.root.real(), rdr["re"].get<double>(), 1e-4 * 0.033052);
  EXPECT_NEAR(dr.root.imag(), rdr["im"].get<double>(), 1e-4);
  EXPECT_NEAR(*dr.omega_n / rdr["omega_n"].get<double>(), 1.0, 1e-4);
  EXPECT_NEAR(*dr.zeta / rdr["zeta"].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(ax.modes[1].root.real(), ref["lateral"]["roll"]["re"].get<double>(), 1e-4 * 0.563078);
  EXPECT_NEAR(ax.modes[2].root.real(), ref["lateral"]["spiral"]["re"].get<double>(), 1e-3 * 0.007277);
  // Dutch-roll coupling relative to beta: |phi/beta| and its phase.
  EXPECT_EQ(dr.reference_state, "beta");
  EXPECT_NEAR(coupling(dr, "phi"), rdr["phi_over_beta"].get<double>(), 1e-3 * 3.06008);
  EXPECT_NEAR(coupling(dr, "phi", true), rdr["phi_over_beta_phase_deg"].get<double>(), 0.05);
  EXPECT_NEAR(*ax.modes[1].time_half_or_double, std::log(2.0) / 0.563078, 1e-3);
}

TEST(DynamicStability, QuasiStaticAndDefaultedDerivativesAreReported) {
  auto in = b747();
  in.longitudinal->CL_alphadot.reset();
  in.longitudinal->Cm_alphadot.reset();
  in.longitudinal->CL_u.reset();
  in.longitudinal->CD_u.reset();
  in.longitudinal->Cm_u.reset();
  in.lateral.reset();
  const auto r = dynamic_stability(in);
  EXPECT_FALSE(r.lateral.has_value());
  bool quasi = false, speed = false;
  for (const auto& n : r.notes) {
    quasi |= n == "alpha-dot derivatives absent (quasi-static)";
    speed |= n.find("CL_u, CD_u, Cm_u absent") != std::string::npos;
  }
  EXPECT_TRUE(quasi);
  EXPECT_TRUE(speed);
  // Still a short period and a phugoid; without Cm_alphadot the short period is less damped.
  const auto full = dynamic_stability(b747());
  EXPECT_LT(*mode(*r.longitudinal, "short period").zeta, *mode(*full.longitudinal, "short period").zeta);
}

TEST(DynamicStability, RealLongitudinalRootsAreNamedReal) {
  // A statically unstable airplane (Cm_alpha > 0) has its short period split into two real
  // roots, one of them divergent.
  auto in = b747();
  in.longitudinal->Cm_alpha = +1.0;
  const auto r = dynamic_stability(in);
  bool real_sp = false, divergent = false;
  for (const auto& m : r.longitudinal->modes) {
    if (m.name == "short-period (real)") {
      real_sp = true;
      divergent |= m.growing && m.time_half_or_double.has_value();
    }
  }
  EXPECT_TRUE(real_sp);
  EXPECT_TRUE(divergent);
}

TEST(DynamicStability, InertiaAxesAndBadInput) {
  // Rotating to stability axes and back is the identity; with Ixz = 0 the product appears
  // as (Ixx - Izz) sin(2a) / 2.
  const MassProperties body{1000.0, 2.0e4, 5.0e4, 6.0e4, 1.5e3};
  const double a = 0.08;
  const auto s = to_stability_axes(body, a);
  const auto back = to_stability_axes(s, -a);
  EXPECT_NEAR(back.Ixx, body.Ixx, 1e-8);
  EXPECT_NEAR(back.Izz, body.Izz, 1e-8);
  EXPECT_NEAR(back.Ixz, body.Ixz, 1e-8);
  EXPECT_NEAR(s.Ixx + s.Izz, body.Ixx + body.Izz, 1e-8);  // the trace is invariant
  const auto p = to_stability_axes({1000.0, 2.0e4, 5.0e4, 6.0e4, 0.0}, a);
  EXPECT_NEAR(p.Ixz, 0.5 * (2.0e4 - 6.0e4) * std::sin(2 * a), 1e-8);

  auto in = b747();
  in.mass.mass = -1;
  EXPECT_THROW(dynamic_stability(in), AnalysisError);
  in = b747();
  in.mass.Ixz = 1e9;  // Ixx Izz - Ixz^2 < 0
  EXPECT_THROW(dynamic_stability(in), AnalysisError);
  in = b747();
  in.lateral->Cn_r = std::nan("");
  EXPECT_THROW(dynamic_stability(in), AnalysisError);
  in = b747();
  in.longitudinal.reset();
  in.lateral.reset();
  EXPECT_THROW(dynamic_stability(in), AnalysisError);
}

// The reduced-frequency warning of the low-frequency rate aerodynamics: an oscillatory root
// at k = omega_d c/(2V) above kLowFrequencyLimit is named with its k, one below is not, and
// real roots never are (c = 2 m, V = 100 m/s: k = omega_d / 100).
TEST(DynamicStability, RootsBeyondTheLowFrequencyRangeAreNamed) {
  analysis::DynamicStabilityResult r;
  analysis::AxisDynamics lo;
  analysis::ModeCharacteristics fast, slow, real;
  fast.name = "elastic-like", fast.oscillatory = true, fast.root = {-1.0, 8.0};   // k = 0.08
  slow.name = "short period", slow.oscillatory = true, slow.root = {-1.0, 3.0};   // k = 0.03
  real.name = "roll", real.root = {-40.0, 0.0};
  lo.modes = {fast, slow, real};
  r.longitudinal = lo;
  const auto w = analysis::reduced_frequency_warnings(r, 2.0, 100.0);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("elastic-like"), std::string::npos);
  EXPECT_NE(w[0].find("0.080"), std::string::npos);
  EXPECT_TRUE(analysis::reduced_frequency_warnings(r, 2.0, 1000.0).empty());  // k = 0.008
}
