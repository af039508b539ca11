// Unit right-hand sides (aero/boundary_conditions.hpp) and AVL's NOALBE: the tangency of a
// NOALBE surface is not affected by the free-stream direction and rotation (AVL asetup.f,
// GUCALC: LVALBE false), so its rows are 0 in every wind, rotation and control column.
// Expected values by hand from the geometry: a flat, untwisted wing has e = +z, so
// rhs_wind = (0, 0, -1) and rhs_rot = (e_k x rho) . e = (rho_y, -rho_x, 0), rho = P - P_ref.
#include <gtest/gtest.h>

#include <sstream>

#include "flexstab/aero/aic_system.hpp"
#include "flexstab/aero/boundary_conditions.hpp"
#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/flight_input.hpp"
#include "flexstab/geometry/panel_set.hpp"

using namespace flexstab;

namespace {

config::AvlGeometry avl(const std::string& text) {
  std::istringstream in(text);
  return config::parse_avl(in, "inline.avl");
}

// A flat wing with a flap, and a flat NOALBE "wall" surface with the same flap name.
std::string wing_and_wall(bool noalbe) {
  return std::string("WW\n0.0\n0 0 0.0\n6.0 1.0 6.0\n0.25 0.0 0.1\n") +
         "SURFACE\nWing\n4 0.0 4 0.0\nYDUPLICATE\n0\nSECTION\n0 0 0 1 0\nCONTROL\nflap 1 0.5 0 0 0 1\n"
         "SECTION\n0 3 0 1 0\nCONTROL\nflap 1 0.5 0 0 0 1\n"
         "SURFACE\nWall\n2 0.0 2 0.0\n" + (noalbe ? "NOALBE\n" : "") + "YDUPLICATE\n0\n"
         "SECTION\n2 0 -1 1 0\nCONTROL\nflap 1 0.5 0 0 0 1\nSECTION\n2 2 -1 1 0\nCONTROL\nflap 1 0.5 0 0 0 1\n";
}

}  // namespace

TEST(BoundaryConditions, NoalbeRowsAreZeroAndTheOthersAreTheFlatPlateValues) {
  const auto g = avl(wing_and_wall(true));
  const auto ps = geometry::build_panels(g);
  const auto ref = config::reference_of(g);
  const auto r = aero::unit_right_hand_sides(ps, ref).columns;
  ASSERT_EQ(r.cols(), 6 + 3);
  int wall = 0, wing_flap = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const bool noalbe = ps.surfaces[ps.strips[ps.strip[i]].surface].noalbe;
    const auto row = r.row(static_cast<Eigen::Index>(i));
    if (noalbe) {
      ++wall;
      EXPECT_EQ(row.norm(), 0.0) << i;
      continue;
    }
    EXPECT_NEAR(row(0), 0.0, 1e-15);
    EXPECT_NEAR(row(1), 0.0, 1e-15);
    EXPECT_NEAR(row(2), -1.0, 1e-15);
    EXPECT_NEAR(row(3), ps.cpy[i] - 0.0, 1e-15);
    EXPECT_NEAR(row(4), -(ps.cpx[i] - 0.25), 1e-15);
    EXPECT_NEAR(row(5), 0.0, 1e-15);
    // Flap (hinge along y, gain 1, per radian): de = h x e = (0, 1, 0) x (0, 0, 1) = (1, 0, 0)
    // on the panels aft of x/c = 0.5, so the x-wind column gets -1 there.
    if (ps.cpx[i] > 0.5) {
      ++wing_flap;
      EXPECT_NEAR(row(6), -1.0, 1e-15);
    } else {
      EXPECT_EQ(row(6), 0.0);
    }
  }
  EXPECT_EQ(wall, 2 * 2 * 2);
  EXPECT_EQ(wing_flap, 2 * 4 * 2);
  // The same file without NOALBE: the wall rows are the flat-plate values too, the wing rows
  // are unchanged.
  const auto g2 = avl(wing_and_wall(false));
  const auto ps2 = geometry::build_panels(g2);
  const auto r2 = aero::unit_right_hand_sides(ps2, config::reference_of(g2)).columns;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const bool noalbe = ps.surfaces[ps.strips[ps.strip[i]].surface].noalbe;
    if (!noalbe) EXPECT_EQ((r.row(i) - r2.row(i)).norm(), 0.0);
    else EXPECT_NEAR(r2(i, 2), -1.0, 1e-15);
  }
}

// A NOALBE surface alone sees no free stream: no load at any angle, rate or deflection.
TEST(BoundaryConditions, NoalbeSurfaceAloneCarriesNoLoad) {
  const auto g = avl("W\n0.0\n0 0 0.0\n2.0 1.0 2.0\n0 0 0\nSURFACE\nWall\n2 0.0 2 0.0\nNOALBE\nYDUPLICATE\n0\n"
                     "SECTION\n0 0 0 1 3\nSECTION\n0 1 0 1 3\n");
  const auto ps = geometry::build_panels(g);
  const aero::AicSystem aic(ps, 0.3);
  EXPECT_EQ(aic.solve(aero::unit_right_hand_sides(ps, config::reference_of(g)).columns).norm(), 0.0);
}
