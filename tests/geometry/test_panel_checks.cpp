// Geometry linear theory cannot solve is refused before the AIC, naming the file, the
// SURFACE line and what to change (geometry/panel_checks.hpp); what slips past is named by
// the AIC's zero pivot (aero/aic_system.cpp). Each geometry is one a user can write by
// mistake (issue 11).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "flexstab/aero/aic_system.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/core/error.hpp"
#include "flexstab/geometry/panel_set.hpp"

using namespace flexstab;

namespace {
// A rectangular wing of span 2 and chord 1 (its SURFACE on line 6), YDUPLICATE at `ydup`,
// then `more` (other surfaces).
std::string wing(const std::string& ydup, const std::string& tip_y = "2", const std::string& more = "") {
  return "wing\n0.3\n0 0 0\n4.0 1.0 4.0\n0.25 0 0\nSURFACE\nWing\n4 1.0 8 1.0\nYDUPLICATE\n" + ydup +
         "\nSECTION\n0 0 0 1 0\nSECTION\n0 " + tip_y + " 0 1 0\n" + more;
}

std::string refusal(const std::string& avl) {
  std::istringstream in(avl);
  try {
    geometry::build_panels(config::parse_avl(in, "w.avl"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PanelChecks, AYduplicatePlaneThroughItsSurfaceIsRefused) {
  // y = 1 (the image on the wing exactly) and y = 0.7 (partly overlapping): both refused at
  // the SURFACE line; y = 0 (the root) and y = -0.5 (a gap) are fine.
  for (const char* y : {"1.0", "0.7"}) {
    const std::string m = refusal(wing(y));
    EXPECT_NE(m.find("w.avl:6: SURFACE Wing YDUPLICATE: expected a mirror plane beside the surface"), std::string::npos) << m;
  }
  EXPECT_EQ(refusal(wing("0.0")), "");
  EXPECT_EQ(refusal(wing("-0.5")), "");
}

TEST(PanelChecks, ASurfaceGivenTwiceIsRefusedNamingBoth) {
  const std::string second = "SURFACE\nWing2\n4 1.0 8 1.0\nYDUPLICATE\n0.0\nSECTION\n0 0 0 1 0\nSECTION\n0 2 0 1 0\n";
  const std::string m = refusal(wing("0.0", "2", second));
  EXPECT_NE(m.find("w.avl:15: SURFACE Wing2: expected panels apart from every other panel"), std::string::npos) << m;
  EXPECT_NE(m.find("in the place of one of SURFACE Wing (line 6)"), std::string::npos) << m;
  // The same surface 1 mm higher (a biplane gap of 1/1000 chord) is a geometry, not an error.
  std::string raised = second;
  raised.replace(raised.find("0 0 0 1 0"), 9, "0 0 0.001 1 0");
  raised.replace(raised.find("0 2 0 1 0"), 9, "0 2 0.001 1 0");
  EXPECT_EQ(refusal(wing("0.0", "2", raised)), "");
}

TEST(PanelChecks, AbsurdCoordinatesAreRefusedWithTheSizesFound) {
  // A tip at y = 1e12 (metres written as picometres?): chord 1 in an extent of 2e12.
  const std::string m = refusal(wing("0.0", "1e12"));
  EXPECT_NE(m.find("w.avl:6: SURFACE Wing: expected panels no smaller than 1e-08 of the geometry's extent"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("in a geometry 2e+12 across"), std::string::npos) << m;
  // 1e6 is extreme but representable: chord 1 in 2e6 (5e-7) passes.
  EXPECT_EQ(refusal(wing("0.0", "1e6")), "");
}

TEST(PanelChecks, AZeroPivotTheChecksMissNamesThePanelAndItsSurface) {
  // Arrange: a wing and a second one 1 m above it, then the second moved onto the first in
  // the panel set itself (past the checks): two equal rows, an exactly zero pivot.
  const std::string second = "SURFACE\nUpper\n4 1.0 8 1.0\nSECTION\n0 0 1 1 0\nSECTION\n0 2 1 1 0\n";
  std::istringstream in(wing("0.0", "2", second));
  auto ps = geometry::build_panels(config::parse_avl(in, "w.avl"));
  const std::size_t first_upper = ps.size() - 32;
  for (std::size_t i = first_upper; i < ps.size(); ++i) {
    ps.za[i] -= 1.0, ps.zb[i] -= 1.0, ps.cpz[i] -= 1.0, ps.gz[i] -= 1.0;
  }
  aero::AicOptions full;
  full.symmetry = aero::SymmetryMode::Full;
  // Act / Assert
  try {
    aero::AicSystem aic(ps, 0.3, full);
    FAIL() << "no error";
  } catch (const AnalysisError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("is singular: zero pivot"), std::string::npos) << m;
    EXPECT_NE(m.find("(surface Upper, control point"), std::string::npos) << m;
    EXPECT_NE(m.find("check the geometry there"), std::string::npos) << m;
  }
}
