// Trim against another code: the T-tail deck (tests/data/avl_reference/wing_ttail_fin.avl,
// sweep 10 deg, dihedral 4 deg, T-tail elevator with its hinge at 70% chord) trimmed to
// CL = 0.5 with Cm = 0 by the elevator, against AVL 3.32's trim of the same deck
// (`avl < wing_ttail_fin_trim.run`: OPER, `A C 0.5`, `D3 PM 0`; output
// wing_ttail_fin_trim_cl05.st; AVL built as for the other reference files, README there):
// alpha 5.80500 deg, elevator -9.42579 deg.
//
// flexstab (vortex forces, Newton trim) at the deck's paneling refined by 1/2, 3/4 and 1
// (1200, 2783, 4800 panels), measured: alpha 5.7630, 5.7779, 5.7850 deg (-0.7, -0.5, -0.3%),
// elevator -9.4708, -9.5787, -9.4457 deg (+0.5, +1.6, +0.2%). Asserted: alpha within 1% and
// the elevator within 2.5% of AVL's at every level, and the elevator's spread over the three
// levels within 2.5% (measured 1.4%). Before the hinge became a panel edge
// (geometry/panel_set.cpp) the elevator was -9.02, -9.07, -9.48 deg: a 5% spread from where
// the control points fell relative to the hinge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flexstab/analysis/rigid_aerodynamics.hpp"
#include "flexstab/analysis/trim.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/core/units.hpp"
#include "flexstab/geometry/panel_set.hpp"
#include "tests/support/avl_st.hpp"

using namespace flexstab;

TEST(TrimAgainstAvl, TTailDeckTrimmedToCl05MatchesAvlsTrimAtEveryPaneling) {
  const auto g = config::read_avl(support::avl_reference("wing_ttail_fin.avl"));
  const auto avl = support::read_avl_reference_st("wing_ttail_fin_trim_cl05.st");
  const double alpha_avl = avl.totals.at("Alpha"), de_avl = avl.totals.at("elevator");
  ASSERT_NEAR(avl.totals.at("CLtot"), 0.5, 1e-5);
  double lo = 1e9, hi = -1e9;
  for (double refine : {0.5, 0.75, 1.0}) {
    geometry::PanelingOptions po;
    po.refine = refine;
    const auto ps = geometry::build_panels(g, po);
    const analysis::RigidAerodynamics a(ps, config::reference_of(g), g.mach, 0.0);
    const auto& names = ps.control_names;
    const auto elevator = std::find(names.begin(), names.end(), "elevator");
    ASSERT_NE(elevator, names.end());
    analysis::TrimTarget t;
    t.dynamic_pressure = 1000.0;
    t.speed = 40.0;
    t.weight = 0.5 * t.dynamic_pressure * g.sref;  // C_W = 0.5
    t.pitch_control = static_cast<std::size_t>(elevator - names.begin());

    const auto r = analysis::trim_symmetric(a, t, {});

    ASSERT_NEAR(r.coefficients.CL, 0.5, 1e-10);
    ASSERT_NEAR(r.coefficients.Cm, 0.0, 1e-10);
    const double alpha = r.condition.alpha * core::kDegPerRad;
    const double de = r.condition.delta[*t.pitch_control] * core::kDegPerRad;
    EXPECT_NEAR(alpha / alpha_avl, 1.0, 0.01) << "refine " << refine << ": alpha " << alpha << " deg";
    EXPECT_NEAR(de / de_avl, 1.0, 0.025) << "refine " << refine << ": elevator " << de << " deg";
    lo = std::min(lo, de), hi = std::max(hi, de);
  }
  EXPECT_LT((hi - lo) / std::abs(de_avl), 0.025) << "elevator from " << lo << " to " << hi << " deg";
}
