// Subsonic lifting surfaces against lifting-line and lifting-surface theory (sources named
// at each test): S1 elliptic loading and span efficiency, S2/S3
// Helmbold / DATCOM lift-slope bands, S4 the Prandtl-Glauert (Goethert) identity, S5 roll
// damping of the elliptic wing, S6 the chordwise convergence of the aerodynamic centre.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "flexstab/aero/forces.hpp"
#include "tests/support/solve.hpp"
#include "tests/support/wings.hpp"

using namespace flexstab;
constexpr double pi = std::numbers::pi;

// S1: an elliptic planform loads elliptically, with e = 1 and CL_alpha just below 2 pi A/(A+2).
TEST(EllipticWing, SpanLoadIsEllipticAndEfficiencyIsOne) {
  // A = 20: lifting-line theory is the high-A limit; at low A the lifting-surface load of
  // an elliptic planform departs from elliptic near the tips by a few percent.
  const double aspect = 20.0;
  double prev_e_err = 1e9;
  // The Trefftz drag of strip circulations evaluated at strip midpoints (as AVL) converges
  // as O(1/N) from above; 32 and 64 strips per half show it.
  for (int level : {0, 1}) {
    const auto g = support::elliptic_wing(aspect, 8, 32 << level);
    const auto s = support::solve(g, 0.0, 4.0 * pi / 180);
    const auto& c = s.result.coefficients;
    // The Trefftz-plane drag (the near-field drag of the vortex forces is checked against it
    // in tests/aero/test_vortex_forces.cpp).
    const double e = c.CL * c.CL / (pi * aspect * *s.result.CDi_trefftz);
    EXPECT_NEAR(e, 1.0, level == 0 ? 0.02 : 0.01) << "level " << level;
    EXPECT_LT(std::abs(e - 1.0), 0.7 * prev_e_err);
    prev_e_err = std::abs(e - 1.0);
    const double cla = s.result.derivatives.get("CL", "alpha");
    const double lifting_line = 2 * pi * aspect / (aspect + 2);
    EXPECT_LT(cla, lifting_line);
    EXPECT_GT(cla, 0.94 * lifting_line);
    // Shape: c cl (y) = (4 CL S / (pi b)) sqrt(1 - (2y/b)^2).
    analysis::FlightCondition fc;
    fc.alpha = 4.0 * pi / 180;
    const auto load = aero::span_loading(s.panels, s.aero->reference(), s.aero->pressures(fc));
    const double b = g.bref, S = g.sref;
    for (std::size_t k = 0; k < load.y.size(); ++k) {
      const double eta = 2 * std::abs(load.y[k]) / b;
      // Strip midpoints: chord-weighted centre differs from mid_le.y only by the strip width.
      if (eta > 0.85) continue;
      const double ell = 4 * c.CL * S / (pi * b) * std::sqrt(1 - eta * eta) / g.cref;
      EXPECT_NEAR(load.ccl_over_cref[k] / ell, 1.0, 0.01) << "level " << level << " eta " << eta;
    }
  }
}

struct Helmbold { double aspect, sweep_deg, mach, cla; };
class HelmboldBand : public ::testing::TestWithParam<Helmbold> {};

/// The first reference record of `key` in tests/reference/vlm_horseshoe.py's JSON (run by
/// ctest first, fixture reference_vlm_horseshoe) for which `match` holds; null if none.
nlohmann::json vlm_reference(const std::string& key, const std::function<bool(const nlohmann::json&)>& match) {
  const char* dir = std::getenv("FLEXSTAB_REFERENCE_DIR");
  if (!dir) return nullptr;
  std::ifstream in(std::string(dir) + "/vlm_horseshoe.json");
  if (!in) return nullptr;
  const auto all = nlohmann::json::parse(in);
  for (const auto& r : all[key])
    if (match(r)) return r;
  return nullptr;
}

// S2/S3: lift slope of constant-chord wings swept about their mid-chord line, two-sided
// against an independent lifting-surface value: the horseshoe vortex lattice of
// tests/reference/vlm_horseshoe.py (compressibility by the Prandtl-Glauert-Goethert rule),
// both codes Richardson-extrapolated (flexstab from 8 x 4A and 16 x 8A per half, cosine;
// the lattice from 4 x 24 and 8 x 48). Measured (flexstab / lattice - 1): A 2 -0.10%, A 4
// -0.24%, A 6 -0.28%, A 10 -0.31% (AVL 3.32's converged rect_a10: 4.8385, flexstab 4.8262),
// A 6 M 0.6 -0.27%, A 4 45 deg -0.07%, A 4 45 deg M 0.7 -0.00%. Asserted: 1%. The DATCOM
// (Helmbold) fit CL_alpha = 2 pi A / (2 + sqrt(A^2 B^2 (1 + tan^2(L_c/2) / B^2) + 4))
// (USAF DATCOM 4.1.3.2) is only printed with a failure: it lies 3-7% above both lattices
// for these untapered wings, a band too wide to test anything.
TEST_P(HelmboldBand, LiftSlopeEqualsAnIndependentVortexLattice) {
  const auto [aspect, sweep, mach, cla_datcom] = GetParam();
  const auto ref = vlm_reference("lift_slope", [&](const nlohmann::json& r) {
    return r["aspect"].get<double>() == aspect && r["sweep_half_chord_deg"].get<double>() == sweep &&
           r["mach"].get<double>() == mach;
  });
  if (!std::getenv("FLEXSTAB_REFERENCE_DIR")) GTEST_SKIP() << "FLEXSTAB_REFERENCE_DIR not set (run through ctest)";
  ASSERT_FALSE(ref.is_null()) << "no lattice value for A " << aspect << " sweep " << sweep << " M " << mach;
  double cla[2];
  for (int level : {0, 1}) {
    // Constant-chord wing swept about its mid-chord line (Lambda_c/2 = sweep), chord 1.
    auto g = support::rectangular_wing(aspect, 8 << level, static_cast<int>(std::lround(4 * aspect)) << level, 1.0, 1.0);
    g.surfaces[0].sections[1].xle[0] = std::tan(sweep * pi / 180) * 0.5 * aspect;
    cla[level] = support::solve(g, mach).result.derivatives.get("CL", "alpha");
  }
  const double extrapolated = 2.0 * cla[1] - cla[0];
  EXPECT_NEAR(extrapolated / ref["CL_alpha_extrapolated"].get<double>(), 1.0, 0.01)
      << "A " << aspect << " sweep " << sweep << " M " << mach << " (DATCOM fit " << cla_datcom << ")";
}

INSTANTIATE_TEST_SUITE_P(Datcom, HelmboldBand,
                         ::testing::Values(Helmbold{2, 0, 0, 2.6026}, Helmbold{4, 0, 0, 3.8832},
                                           Helmbold{6, 0, 0, 4.5287}, Helmbold{10, 0, 0, 5.1510},
                                           Helmbold{6, 0, 0.6, 5.236}, Helmbold{4, 45, 0, 3.142},
                                           Helmbold{4, 45, 0.7, 3.440}));

// S4: CL_alpha(M; A) = (1/B) CL_alpha(0; B A): the wing at Mach M equals the incompressible
// wing stretched in x by 1/B. Exact within linear theory, so to rounding.
TEST(PrandtlGlauert, CompressibleWingEqualsStretchedIncompressibleWing) {
  const double mach = 0.6, B = std::sqrt(1 - mach * mach), aspect = 4.0;
  auto g = support::rectangular_wing(aspect, 6, 10, 1.0, 1.0);
  g.surfaces[0].sections[1].xle[0] = 0.8;  // sweep, so that the stretch changes the shape
  auto h = g;
  for (auto& sec : h.surfaces[0].sections) {
    sec.xle[0] /= B;
    sec.chord /= B;
  }
  h.sref = g.sref / B;
  h.cref = g.cref / B;
  const auto s = support::solve(g, mach);
  const auto t = support::solve(h, 0.0, 0.0, aero::SymmetryMode::Automatic, 0.85);
  EXPECT_NEAR(s.result.derivatives.get("CL", "alpha") * B / t.result.derivatives.get("CL", "alpha"), 1.0, 1e-10);
}

class EllipticRollDamping : public ::testing::TestWithParam<double> {};

// S5: roll damping of elliptic wings against an independent lifting-surface value: the
// horseshoe vortex lattice of tests/reference/vlm_horseshoe.py (run by ctest before this
// test, fixture reference_vlm_horseshoe), Richardson-extrapolated from 4 x 24 and 8 x 48.
// flexstab extrapolated from 6 x 24 and 12 x 48. Measured (flexstab / VLM - 1): A 4 -0.2%,
// A 6 -0.2%, A 10 -0.3%; asserted within 1.5%. Both lie below lifting line's
// -pi A / (4 (A + 4)) in magnitude (0.81, 0.87, 0.92 of it).
TEST_P(EllipticRollDamping, RollDampingEqualsAnIndependentVortexLattice) {
  const double aspect = GetParam();
  const char* dir = std::getenv("FLEXSTAB_REFERENCE_DIR");
  if (!dir) GTEST_SKIP() << "FLEXSTAB_REFERENCE_DIR not set (run through ctest)";
  std::ifstream in(std::string(dir) + "/vlm_horseshoe.json");
  ASSERT_TRUE(in) << "run the reference_vlm_horseshoe test first (ctest does)";
  const auto ref = nlohmann::json::parse(in);
  double vlm = 0, lifting_line = 0;
  for (const auto& r : ref["elliptic_roll_damping"])
    if (r["aspect"].get<double>() == aspect)
      vlm = r["Cl_p_extrapolated"].get<double>(), lifting_line = r["Cl_p_lifting_line"].get<double>();
  ASSERT_LT(vlm, 0.0) << "aspect " << aspect << " not in the reference file";
  const double coarse = support::solve(support::elliptic_wing(aspect, 6, 24), 0.0).result.derivatives.get("Cl", "p");
  const double fine = support::solve(support::elliptic_wing(aspect, 12, 48), 0.0).result.derivatives.get("Cl", "p");
  const double clp = 2.0 * fine - coarse;
  EXPECT_NEAR(clp / vlm, 1.0, 0.015) << "flexstab " << clp << ", vortex lattice " << vlm;
  EXPECT_LT(clp / lifting_line, 1.0);
}

INSTANTIATE_TEST_SUITE_P(VortexLattice, EllipticRollDamping, ::testing::Values(4.0, 6.0, 10.0));

// S6: the aerodynamic centre of constant-pressure panels converges at first order in the
// chordwise panel size, by about 0.18 c / N (docs/theory.md, "Panels"; the 2-D version is
// tests/reference/plate_2d.py). A = 8 rectangle, 48 cosine strips per half, uniform chordwise
// N = 8, 16, 32, against the horseshoe lattice of tests/reference/vlm_horseshoe.py (its
// 1/4-3/4 rule has the 2-D a.c. exact at any N; Richardson in span from 48 and 96 strips):
// x_ac 0.24214 c. Measured: x_np 0.26500, 0.25342, 0.24781 c, errors N e = 0.183, 0.180,
// 0.181 c, ratios 0.49, 0.50; flexstab's chordwise Richardson 0.24220 (+6e-5 c). Asserted:
// N e within 0.16-0.20 c, ratio per halving 0.45-0.55, the Richardson value within 3e-4 c.
TEST(AerodynamicCentre, ChordwiseErrorIsFirstOrderAndItsSizeIsAsDocumented) {
  const auto ref = vlm_reference("aerodynamic_centre", [](const nlohmann::json& r) { return r["aspect"] == 8; });
  if (!std::getenv("FLEXSTAB_REFERENCE_DIR")) GTEST_SKIP() << "FLEXSTAB_REFERENCE_DIR not set (run through ctest)";
  ASSERT_FALSE(ref.is_null()) << "no aerodynamic_centre record in vlm_horseshoe.json";
  const double x_ref = ref["x_ac_extrapolated"].get<double>();
  double x[3], err[3];
  for (int level : {0, 1, 2}) {
    const int n = 8 << level;
    const auto s = support::solve(support::rectangular_wing(8.0, n, 48, 0.0, 1.0), 0.0);
    ASSERT_TRUE(s.result.x_np);
    x[level] = *s.result.x_np;  // chord 1, leading edge at x = 0
    err[level] = x[level] - x_ref;
    EXPECT_NEAR(n * err[level], 0.18, 0.02) << "N " << n << " x_np " << x[level];
  }
  EXPECT_NEAR(err[1] / err[0], 0.5, 0.05);
  EXPECT_NEAR(err[2] / err[1], 0.5, 0.05);
  EXPECT_NEAR(2.0 * x[2] - x[1], x_ref, 3e-4);
}
