// A twisted tapered wing read from an AVL file: AVL lofts the incidence between two sections
// along straight chord lines (it interpolates c sin(a) and c cos(a), AVL 3.32 amake.f), which
// the reader now does too. Its zero-alpha lift and moment against AVL 3.32 on the same deck.
//
// Reference: tests/data/avl_reference/twisted_taper*_a0.st (AVL 3.32, RobotLocomotion/avl
// commit b67837f, `avl < twisted_taper.run`; README there). flexstab's values are
// Richardson-extrapolated (first order) from the deck's paneling and half of it, with linear
// forces: this checks the geometry, and at zero attitude the vortex forces' second-order
// terms are of order CL0^2 (measured: the two models agree to 6 digits here) while costing
// ~10x more at 4800 panels.
// Tolerances: CL0 within 2% (the issue's). Cm0 is a small difference (the reference point is
// the quarter chord of the MAC): it is compared as the centre of pressure of the twist load,
// Cm0 / CL0, within 0.002 Cref (2% of Cm0 would be below AVL's printed 5 decimals).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "tests/support/avl_st.hpp"

using namespace flexstab;

namespace {

/// CL and Cm at zero attitude, extrapolated from refine 0.5 and 1.
std::pair<double, double> zero_lift_and_moment(const std::string& deck) {
  const auto g = config::read_avl(support::avl_reference(deck));
  double cl[2], cm[2];
  for (int level : {0, 1}) {
    geometry::PanelingOptions po;
    po.refine = 0.5 * (level + 1);
    const auto ps = geometry::build_panels(g, po);
    const auto c = analysis::RigidAerodynamics(ps, config::reference_of(g), g.mach, 0.0, {}, {}, aero::ForceModel::linear)
                       .coefficients(analysis::FlightCondition{});
    cl[level] = c.CL, cm[level] = c.Cm;
  }
  return {2 * cl[1] - cl[0], 2 * cm[1] - cm[0]};
}

}  // namespace

// And two sections lofted equal eleven sections written at AVL's lofted stations (both decks
// give AVL the same CL0 and Cm0 to 5 digits): the same wing.
TEST(AvlLofting, TwistedTaperedWingZeroLiftAndMomentAgreeWithAvl) {
  std::map<std::string, std::pair<double, double>> ours;
  for (const std::string stem : {"twisted_taper", "twisted_taper_sections"}) {
    const auto avl = support::read_avl_reference_st(stem + "_a0.st");
    const double cl_avl = avl.totals.at("CLtot"), cm_avl = avl.totals.at("Cmtot");
    const auto [cl, cm] = ours[stem] = zero_lift_and_moment(stem + ".avl");
    EXPECT_NEAR(cl, cl_avl, 0.02 * cl_avl) << stem;
    EXPECT_NEAR(cm / cl, cm_avl / cl_avl, 0.002) << stem << ": Cm0 " << cm << " AVL " << cm_avl;
  }
  const auto [cl2, cm2] = ours["twisted_taper"];
  const auto [cl11, cm11] = ours["twisted_taper_sections"];
  EXPECT_NEAR(cl2, cl11, 1e-4 * cl2);
  EXPECT_NEAR(cm2, cm11, 1e-4 * cl2);
}
