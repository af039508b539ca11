// Profile drag of CDCL polars against AVL 3.32 on the same deck: rect_a10_cdcl
// (tests/data/avl_reference/: rect_a10, a flat rectangular wing A = 10, with the polar
// CDCL -0.5 0.012 0.3 0.008 1.2 0.02 on both sections; AVL 3.32, github RobotLocomotion/avl
// commit b67837f, run as `avl < rect_a10_cdcl.run`, version, paneling and settings in the
// folder's README).
//
// AVL's profile drag is CDvis of the total forces (FT; CDp = 0 here). AVL's ST file prints no
// CD derivatives; CD_alpha is rebuilt from its body-axis file (SB, DERMATB, 6 decimals),
// whose u and w derivatives are those of the geometry-axis forces with respect to the free
// stream: in geometry axes (x aft, z up), CD = CX cos a + CZ sin a and V = (cos a, 0, sin a),
// so CD_alpha = cos a (-sin a CX_u + cos a CX_w) + sin a (-sin a CZ_u + cos a CZ_w) + CL, and
// SB prints CXu = -CX_u, CXw = -CX_w, CZu = -CZ_u, CZw = -CZ_w (standard axes, body velocity).
// The same deck run with AVL's viscous forces off (OPER option V, the `_inviscid` files) gives
// the inviscid part, so the profile drag's own share of CD_alpha is the difference.
//
// AVL 3.32's sensitivities of its viscous strip force F = CDV |V| V to the free stream V
// (aero.f, SFFORC: DCVFX_U = VEFF_U(1,N) (VEFFMAG + VEFF(1)**2/VEFFMAG) CDV + ...) keep only
// the diagonal of d(|V| V)/dV: the terms V_i V_N / |V|, i != N, are missing (VEFF_U(i,N) is 0
// off the diagonal for the free-stream components). At zero rates and sideslip each strip
// has V = (cos a, 0, sin a), |V| = 1, and the missing terms would add cd sin a cos a (to
// dF_x/dV_z and dF_z/dV_x); through the formula above AVL's CD_alpha is then short by
// CDV sin a cos a (cos^2 a - sin^2 a) = CDvis sin a cos a cos 2a (CDp = 0). The exact
// derivative of AVL's own CD at fixed strip cl has no such term (V . UDRAG = 1 for every
// alpha), so the AVL values get + CDvis sin a cos a cos 2a before the comparison: +0.000282
// at 2 deg (3.6% of the profile part), +0.000892 at 6 deg (2.9%). Measured then (flexstab against
// AVL): profile part of CD_alpha -0.007533 / -0.007518 (+0.2%) at 2 deg and 0.032065 /
// 0.032142 (-0.24%) at 6 deg; CD_alpha 0.046316 / 0.046587 (-0.6%) and 0.190996 / 0.191821
// (-0.4%), the rest being the induced drag's (inviscid part -0.5% at 6 deg); CDvis within 0.1%
// at 2-8 deg (0.008115 / 0.00811, 0.008068 / 0.00807, 0.008761 / 0.00877, 0.010307 / 0.01031),
// and its cl-dependent part CDvis - CDmin (0.008) -1.1% at 6 deg and -0.1% at 8 deg (AVL
// prints 5 decimals: +-0.7% and +-0.2% there). So the strip cl of the two codes agree to
// about 0.1% (the profile part of CD_alpha magnifies a cl difference about 3.5 times here).
//
// flexstab's values are Richardson-extrapolated (first order) from the deck's paneling
// refined by 1/4 and 1/2, as in test_derivatives_at_lift.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "tests/support/avl_st.hpp"

using namespace flexstab;
constexpr double kDeg = std::numbers::pi / 180.0;

namespace {

/// AVL's CD_alpha from its SB file at alpha (degrees), as in the header comment, with the
/// missing cross terms of its viscous-force sensitivities put back.
double avl_cd_alpha(const support::AvlStFile& sb, double alpha_deg) {
  const double a = alpha_deg * kDeg, ca = std::cos(a), sa = std::sin(a);
  const auto& d = sb.derivatives;
  const double cxu = -d.at("CXu"), cxw = -d.at("CXw"), czu = -d.at("CZu"), czw = -d.at("CZw");
  const double as_printed = ca * (-sa * cxu + ca * cxw) + sa * (-sa * czu + ca * czw) + sb.totals.at("CLtot");
  return as_printed + sb.totals.at("CDvis") * sa * ca * std::cos(2 * a);
}

struct Ours {
  double CDv = 0, CD_alpha = 0, CD_alpha_inviscid = 0;
};

/// flexstab at the angles (degrees): CDv and CD_alpha with the deck's polars, and CD_alpha of
/// the same paneling without them; Richardson-extrapolated from refine 1/4 and 1/2.
std::vector<Ours> ours(const std::vector<double>& alphas) {
  const auto g = config::read_avl(support::avl_reference("rect_a10_cdcl.avl"));
  auto g0 = g;
  for (auto& s : g0.surfaces)
    for (auto& sec : s.sections) sec.cdcl = config::ProfilePolar{};
  std::vector<std::vector<Ours>> level(2, std::vector<Ours>(alphas.size()));
  for (int l : {0, 1}) {
    geometry::PanelingOptions po;
    po.refine = 0.25 * (l + 1);
    const auto ps = geometry::build_panels(g, po), ps0 = geometry::build_panels(g0, po);
    const analysis::RigidAerodynamics with(ps, config::reference_of(g), g.mach, g.cdp);
    const analysis::RigidAerodynamics without(ps0, config::reference_of(g0), g0.mach, g0.cdp);
    for (std::size_t k = 0; k < alphas.size(); ++k) {
      analysis::FlightCondition fc;
      fc.alpha = alphas[k] * kDeg;
      const auto r = with.analyse(fc);
      level[l][k] = {r.coefficients.CDv, r.derivatives.get("CD", "alpha"),
                     without.analyse(fc).derivatives.get("CD", "alpha")};
    }
  }
  std::vector<Ours> out(alphas.size());
  for (std::size_t k = 0; k < alphas.size(); ++k) {
    const Ours &c = level[0][k], &f = level[1][k];
    out[k] = {2 * f.CDv - c.CDv, 2 * f.CD_alpha - c.CD_alpha, 2 * f.CD_alpha_inviscid - c.CD_alpha_inviscid};
  }
  return out;
}

}  // namespace

TEST(CdclAgainstAvl, ProfileDragEqualsAvlsCDvis) {
  const std::vector<double> alphas = {2, 4, 6, 8};
  const auto f = ours(alphas);
  for (std::size_t k = 0; k < alphas.size(); ++k) {
    const auto ft = support::read_avl_reference_st("rect_a10_cdcl_a" + std::to_string(static_cast<int>(alphas[k])) + ".ft");
    const double avl = ft.totals.at("CDvis");
    EXPECT_NEAR(f[k].CDv, avl, 0.02 * avl) << "alpha " << alphas[k] << ": flexstab " << f[k].CDv << " AVL " << avl;
    // The part that depends on the strips' cl (CDmin = 0.008 on the whole wing is the
    // rest), where it is large enough for AVL's 5 decimals: 2% plus the print's half unit.
    if (alphas[k] >= 6) {
      const double part = f[k].CDv - 0.008, avl_part = avl - 0.008;
      EXPECT_NEAR(part, avl_part, 0.02 * avl_part + 5e-6)
          << "alpha " << alphas[k] << ": CDv - CDmin flexstab " << part << " AVL " << avl_part;
    }
  }
}

TEST(CdclAgainstAvl, CdAlphaAndItsProfileDragPartEqualAvls) {
  const std::vector<double> alphas = {2, 6};
  const auto f = ours(alphas);
  for (std::size_t k = 0; k < alphas.size(); ++k) {
    const std::string a = std::to_string(static_cast<int>(alphas[k]));
    const double avl = avl_cd_alpha(support::read_avl_reference_st("rect_a10_cdcl_a" + a + ".sb"), alphas[k]);
    const double avl_inviscid = avl_cd_alpha(support::read_avl_reference_st("rect_a10_cdcl_inviscid_a" + a + ".sb"), alphas[k]);
    EXPECT_NEAR(f[k].CD_alpha, avl, 0.02 * std::abs(avl))
        << "alpha " << a << ": CD_alpha flexstab " << f[k].CD_alpha << " AVL " << avl;
    const double part = f[k].CD_alpha - f[k].CD_alpha_inviscid, avl_part = avl - avl_inviscid;
    EXPECT_NEAR(part, avl_part, 0.02 * std::abs(avl_part))
        << "alpha " << a << ": profile-drag part of CD_alpha flexstab " << part << " AVL " << avl_part;
  }
}
